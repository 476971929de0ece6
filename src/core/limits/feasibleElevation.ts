/**
 * The exact set of elevation angles at which every joint of one arm is inside its limits, for a
 * given target, articulator and wrist — computed from the structure of the solve, not sampled.
 *
 * For fixed target, articulator and wrist the solve fixes the elbow γ, R_s and R_t, so the
 * shoulder's local rotation is a one-parameter family in δ (the internal elevation, −ik.elevation):
 *
 *   q(δ) = P · R_y(δ) · Q,   P = K · R_t,  Q = R_s · G        (armSolver.ts)
 *
 * - Cone: the upper arm's direction d(δ) = q(δ)·r = P·R_y(δ)·(Q·r) runs on a circle, so
 *   axis·d(δ) ≥ cos(half-angle) reads A·cos δ + B·sin δ ≥ C: one arc, in closed form.
 * - Twist: with R_y(δ) = cos(δ/2) + sin(δ/2)·ŷ the quaternion q(δ) is linear in
 *   (cos δ/2, sin δ/2): q = cos(δ/2)·q₀ + sin(δ/2)·q₁. The twist about the bone axis t is
 *   τ = 2·atan2(p, w) with p = q⃗·t and w = q_w, both linear in (cos δ/2, sin δ/2). Then
 *   τ ∈ [τmin, τmax] (a range under 2π) ⇔ sin(τ/2 − τmin/2) · sin(τmax/2 − τ/2) ≥ 0 — the product
 *   form is blind to the sign of q, as it must be — i.e. F₁(δ)·F₂(δ) ≥ 0 with each Fᵢ linear in
 *   (cos δ/2, sin δ/2). Each Fᵢ has exactly one zero on the δ circle, in closed form; the product
 *   keeps its sign between them, so the twist condition is one arc bounded by the two zeros.
 * - Elbow and wrist: γ and the wrist angles do not depend on δ; either every δ or none.
 * The feasible set is the intersection: at most two arcs. Nothing is sampled and nothing is
 * iterated, so an arc of any width, however narrow, is found.
 */
import type { ArmChain } from "../armChain.ts";
import { type ArmIk, copyArmIk, createArmIk } from "../armIk.ts";
import { TINY, aimRotation, alignRotation, forearmVector, shoulderFrame, worldToCanonical } from "../armGeometry.ts";
import { chooseElbowInto } from "../armSolver.ts";
import type { BodyModel } from "../bodyModel.ts";
import type { FkData } from "../forwardKinematics.ts";
import { type Quat, multiplyQuat, quat, rotateVec3, rotateVec3Inverse } from "../math/quat.ts";
import { type Vec3, vec3 } from "../math/vec3.ts";
import type { Pose } from "../pose.ts";
import { type ArcSet, createArcSet, intersectArcIn, intersectCosineConditionIn, setFullCircle } from "./circleArcs.ts";
import { type LimitModel, limitModelOf } from "./limitModel.ts";
import { assertArmInput } from "../armInput.ts";

const TURN = 2 * Math.PI;

/** Feasible elevations in the user's convention (radians, `ik.elevation`), within [−π, π], sorted. */
export interface ElevationIntervals {
  count: number;
  readonly from: Float64Array;
  readonly to: Float64Array;
}

export function createElevationIntervals(): ElevationIntervals {
  return { count: 0, from: new Float64Array(8), to: new Float64Array(8) };
}

/**
 * The δ-family of one arm's solve: what `feasibleDeltaArcs` derives and the clamped solve reuses.
 * Valid after a call, until the next one.
 */
export interface ShoulderFamily {
  /** P = K·R_t and Q = R_s·G: q(δ) = P·R_y(δ)·Q. */
  readonly P: Quat;
  readonly Q: Quat;
  /** Elbow flexion the solve will choose. */
  gamma: number;
  /** Whether γ and the wrist angles are inside their ranges (independent of δ). */
  elbowAndWristOk: boolean;
  /** The cone condition A·cos δ + B·sin δ ≥ C. */
  coneA: number;
  coneB: number;
  coneC: number;
  /** Where each twist factor is zero (δ), the twist range's two ends. */
  twistZero0: number;
  twistZero1: number;
}

export function createShoulderFamily(): ShoulderFamily {
  return { P: quat(), Q: quat(), gamma: 0, elbowAndWristOk: true, coneA: 0, coneB: 0, coneC: 0, twistZero0: 0, twistZero1: 0 };
}

const _ik: ArmIk = createArmIk("right", { joint: 0, offset: vec3() });
const _shoulder = vec3();
const _t = vec3();
const _dir = vec3();
const _b = vec3();
const _a0 = vec3();
const _v: Vec3 = vec3();
const _w: Vec3 = vec3();
const _rs = quat();
const _rt = quat();
const _q0 = quat();
const _q1 = quat();
const Y_AXIS = vec3(0, 1, 0);
const Y_PURE = quat(0, 1, 0, 0);

/** [A, B, C] of the cone condition, for intersectCosineConditionIn. */
const _cone = new Float64Array(3);
/** [start, length] for intersectArcIn. */
const _arc = new Float64Array(2);

/** [a1, b1, a2, b2, δ] in, the product at [5] out, of `twistProduct`. */
const _twist = new Float64Array(6);

/**
 * F₁(δ)·F₂(δ), each factor a·cos(δ/2) + b·sin(δ/2) (from `_twist`, into `_twist[5]`): ≥ 0 exactly
 * where the twist is in range.
 */
function twistProduct(): void {
  const a1 = _twist[0], b1 = _twist[1], a2 = _twist[2], b2 = _twist[3], delta = _twist[4];
  const c = Math.cos(0.5 * delta), s = Math.sin(0.5 * delta);
  _twist[5] = (a1 * c + b1 * s) * (a2 * c + b2 * s);
}

/** Whether values[i] is within the range of `angle` (the value read here, so no double crosses the call). */
function inRange(limits: LimitModel, angle: number, values: Float64Array, i: number): boolean {
  const r = limits.ranges[limits.rangeOfAngle[angle]];
  const value = values[i];
  return value >= r.min && value <= r.max;
}

/** [d, current elbow] in, γ at index 2 out (chooseElbowInto). */
const _elbowIo = new Float64Array(3);

/**
 * Fills `family` for the solve of `ik` (target, articulator, wrist, mode; the elevation is not
 * read) and writes the feasible δ arcs to `arcs`. Mirrors the first half of `solveArm` step by
 * step, on a copy of `ik`, so it leaves `ik` and `pose` untouched. `data` is scratch for the
 * torso and collar, as in the solve. Throws a TypeError naming the field for a non-finite target
 * or wrist. Allocation-free.
 */
export function feasibleDeltaArcs(
  model: BodyModel,
  chain: ArmChain,
  pose: Pose,
  data: FkData,
  ik: ArmIk,
  limits: LimitModel,
  family: ShoulderFamily,
  arcs: ArcSet,
): ArcSet {
  assertArmInput(chain, ik, false);
  copyArmIk(_ik, ik);
  const wristOffset = model.joints[chain.wrist].dofOffset;
  const elbowIndex = model.joints[chain.elbow].dofOffset;

  const collarRotation = shoulderFrame(model, chain, pose, data, _shoulder);
  worldToCanonical(chain, collarRotation, _shoulder, ik.target, _t);
  // (hypot3, chooseElbow, articulatorAtRest and inRange written out or fed through arrays: a
  // double passed to or returned from a call V8 does not inline is boxed on the heap.)
  const t0 = _t[0], t1 = _t[1], t2 = _t[2];
  const dd = t0 * t0 + t1 * t1 + t2 * t2;
  const d = dd > 1e-280 && dd < 1e280 ? Math.sqrt(dd) : t0 === 0 && t1 === 0 && t2 === 0 ? 0 : Math.hypot(t0, t1, t2);
  // The forearm vector reads the wrist from the pose: put the requested wrist there for the
  // call, as the solve does, and give the pose back its own.
  const own0 = pose.angles[wristOffset], own1 = pose.angles[wristOffset + 1], own2 = pose.angles[wristOffset + 2];
  pose.angles[wristOffset] = ik.wrist[0];
  pose.angles[wristOffset + 1] = ik.wrist[1];
  pose.angles[wristOffset + 2] = ik.wrist[2];
  forearmVector(model, chain, pose, data, _ik, _b);
  pose.angles[wristOffset] = own0;
  pose.angles[wristOffset + 1] = own1;
  pose.angles[wristOffset + 2] = own2;
  _elbowIo[0] = d;
  _elbowIo[1] = pose.angles[elbowIndex];
  chooseElbowInto(chain, _b, _elbowIo);
  const gamma = _elbowIo[2];
  family.gamma = gamma;
  {
    // articulatorAtRest(chain, _b, γ, _a0)
    const c = Math.cos(gamma), sg = Math.sin(gamma);
    const by = _b[1], bz = _b[2];
    _a0[0] = _b[0];
    _a0[1] = c * by + sg * bz;
    _a0[2] = chain.upperArm - sg * by + c * bz;
  }
  alignRotation(_a0, _ik, _rs);
  if (d > TINY) {
    _dir[0] = _t[0] / d;
    _dir[1] = _t[1] / d;
    _dir[2] = _t[2] / d;
  } else {
    rotateVec3(_dir, _ik.aim, Y_AXIS);
  }
  aimRotation(_dir, _ik.mode, _ik, _rt);
  const P = multiplyQuat(family.P, chain.canonical, _rt);
  const Q = multiplyQuat(family.Q, _rs, chain.childToCanonical);

  family.elbowAndWristOk =
    inRange(limits, elbowIndex, _elbowIo, 2) &&
    inRange(limits, wristOffset, ik.wrist, 0) &&
    inRange(limits, wristOffset + 1, ik.wrist, 1) &&
    inRange(limits, wristOffset + 2, ik.wrist, 2);

  const s = limits.shoulder;
  // Cone: axis·(P·R_y(δ)·v) = w·R_y(δ)·v with v = Q·r, w = P⁻¹·axis.
  rotateVec3(_v, Q, s.restDirection);
  rotateVec3Inverse(_w, P, s.axis);
  family.coneA = _w[0] * _v[0] + _w[2] * _v[2];
  family.coneB = _w[0] * _v[2] - _w[2] * _v[0];
  family.coneC = s.cosHalfAngle - _w[1] * _v[1];

  // Twist: q(δ) = cos(δ/2)·q₀ + sin(δ/2)·q₁.
  multiplyQuat(_q0, P, Q);
  multiplyQuat(_q1, P, Y_PURE);
  multiplyQuat(_q1, _q1, Q);
  const t = s.twistAxis;
  const p0 = _q0[0] * t[0] + _q0[1] * t[1] + _q0[2] * t[2], w0 = _q0[3];
  const p1 = _q1[0] * t[0] + _q1[1] * t[1] + _q1[2] * t[2], w1 = _q1[3];
  const cLo = Math.cos(0.5 * s.twistMin), sLo = Math.sin(0.5 * s.twistMin);
  const cHi = Math.cos(0.5 * s.twistMax), sHi = Math.sin(0.5 * s.twistMax);
  // F₁ = r·sin(τ/2 − lo) = p·cos lo − w·sin lo;  F₂ = r·sin(hi − τ/2) = w·sin hi − p·cos hi.
  const a1 = p0 * cLo - w0 * sLo, b1 = p1 * cLo - w1 * sLo;
  const a2 = w0 * sHi - p0 * cHi, b2 = w1 * sHi - p1 * cHi;
  // a·cos(δ/2) + b·sin(δ/2) = 0 at δ/2 = atan2(−a, b) (mod π), so at δ = 2·atan2(−a, b) (mod 2π).
  family.twistZero0 = 2 * Math.atan2(-a1, b1);
  family.twistZero1 = 2 * Math.atan2(-a2, b2);

  if (!family.elbowAndWristOk) {
    arcs.count = 0;
    return arcs;
  }
  setFullCircle(arcs);
  _cone[0] = family.coneA;
  _cone[1] = family.coneB;
  _cone[2] = family.coneC;
  intersectCosineConditionIn(arcs, _cone);
  if (arcs.count === 0) return arcs;

  if ((a1 === 0 && b1 === 0) || (a2 === 0 && b2 === 0)) return arcs; // a factor ≡ 0: on the limit for every δ
  const z0 = family.twistZero0;
  const wrapped = (family.twistZero1 - z0) % TURN; // wrapFrom(twistZero1, z0), written out
  const span = wrapped < 0 ? wrapped + TURN : wrapped;
  // twistProduct's factors and δ through an array (doubles passed to a call are boxed)
  _twist[0] = a1;
  _twist[1] = b1;
  _twist[2] = a2;
  _twist[3] = b2;
  if (span === 0) {
    // A double zero: the product touches 0 there and keeps one sign elsewhere.
    _twist[4] = z0 + Math.PI;
    twistProduct();
    if (_twist[5] < 0) {
      _arc[0] = z0;
      _arc[1] = 0;
      intersectArcIn(arcs, _arc);
    }
  } else if (((_twist[4] = z0 + 0.5 * span), twistProduct(), _twist[5] >= 0)) {
    _arc[0] = z0;
    _arc[1] = span;
    intersectArcIn(arcs, _arc);
  } else {
    _arc[0] = z0 + span;
    _arc[1] = TURN - span;
    intersectArcIn(arcs, _arc);
  }
  return arcs;
}

const _family = createShoulderFamily();
const _arcs = createArcSet();

/** Converts δ arcs to sorted elevation intervals in [−π, π] (elevation = −δ; an arc across ±π splits in two). */
export function arcsToElevationIntervals(arcs: ArcSet, out: ElevationIntervals): ElevationIntervals {
  out.count = 0;
  for (let k = 0; k < arcs.count; k++) {
    const length = arcs.length[k];
    if (length >= TURN) {
      out.from[0] = -Math.PI;
      out.to[0] = Math.PI;
      out.count = 1;
      return out;
    }
    const r = (-(arcs.start[k] + length) + Math.PI) % TURN; // wrapFrom(−(start + length), −π), written out
    const from = -Math.PI + (r < 0 ? r + TURN : r);
    const to = from + length;
    // (the interval through an array: doubles passed to a call V8 does not inline are boxed)
    if (to > Math.PI) {
      _interval[0] = from;
      _interval[1] = Math.PI;
      push(out);
      _interval[0] = -Math.PI;
      _interval[1] = to - TURN;
      push(out);
    } else {
      _interval[0] = from;
      _interval[1] = to;
      push(out);
    }
  }
  return out;
}

/** [from, to] of the interval `push` inserts. */
const _interval = new Float64Array(2);

function push(out: ElevationIntervals): void {
  const from = _interval[0], to = _interval[1];
  // Insertion keeps them sorted by `from`; there are at most a few.
  let i = out.count++;
  while (i > 0 && out.from[i - 1] > from) {
    out.from[i] = out.from[i - 1];
    out.to[i] = out.to[i - 1];
    i--;
  }
  out.from[i] = from;
  out.to[i] = to;
}

/**
 * The feasible elevations of the solve of `ik` (its target, articulator, wrist and mode), in the
 * user's convention, written to `out`. Empty when the elbow or the wrist is out of range, or
 * when no elevation keeps the shoulder in its cone and twist range. Allocation-free.
 */
export function feasibleElevation(
  model: BodyModel,
  chain: ArmChain,
  pose: Pose,
  data: FkData,
  ik: ArmIk,
  out: ElevationIntervals,
  limits: LimitModel = limitModelOf(model),
): ElevationIntervals {
  feasibleDeltaArcs(model, chain, pose, data, ik, limits, _family, _arcs);
  return arcsToElevationIntervals(_arcs, out);
}

/** The intervals as [from, to] pairs in degrees, for JSON. */
export function elevationIntervalsToDegrees(set: ElevationIntervals): [number, number][] {
  const k = 180 / Math.PI;
  const out: [number, number][] = [];
  for (let i = 0; i < set.count; i++) out.push([set.from[i] * k, set.to[i] * k]);
  return out;
}
