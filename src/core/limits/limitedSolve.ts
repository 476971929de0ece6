/**
 * The arm solve with joint limits: `limits: "off"` is `solveArm` itself; `"clamp"` keeps every
 * joint of the arm inside its limits.
 *
 * Clamp, in order:
 * 1. The wrist angles (an input) are clamped into their ranges and written back to `ik.wrist`.
 * 2. The exact feasible elevations are computed (`feasibleElevation.ts`). If there are any, the
 *    solve uses the feasible elevation nearest to the requested one (around the circle, kept
 *    within π of the request so that a slider never jumps by a turn), and the articulator is on
 *    the target as usual (`ok`, or `unreachable` for a target out of reach).
 * 3. If none: the target cannot be reached within the limits. The arm is solved at the candidate
 *    elevation that breaks the limits least — among the requested one, the one that points the
 *    upper arm deepest into its cone, the ends of the cone's arc and the two elevations where
 *    the twist is exactly at a range end, the one with the least summed excess (cone + twist) —
 *    and its shoulder rotation is then projected onto the limits: the upper arm is swung the
 *    shortest way back onto the cone's boundary, then the twist is clamped into its range (a
 *    twist about the bone does not move the bone, so the cone stays met). That pose is within
 *    limits but can be far off, so the target is then moved from where its articulator is
 *    towards the requested one, as far as a feasible elevation exists (bisection on the fraction
 *    of the way, 2⁻³⁰), and the arm is solved there at the feasible elevation nearest the
 *    request. The status is `limited` and `ik.distance` is how far the articulator ends from the
 *    requested target. (A search along one segment, not a global search for the nearest point the
 *    arm can reach within limits — exact where it stops, cheap, and repeatable.)
 * The result is always a pose within the arm's limits (to rounding, `LIMIT_TOLERANCE`).
 */
import type { ArmChain } from "../armChain.ts";
import type { ArmIk, ArmStatus } from "../armIk.ts";
import { articulatorAtRest, canonicalToWorld, forearmVector, shoulderFrame, worldToCanonical } from "../armGeometry.ts";
import { solveArm } from "../armSolver.ts";
import type { BodyModel } from "../bodyModel.ts";
import type { FkData } from "../forwardKinematics.ts";
import { jointRotation, swingTwistAngles } from "../jointRotation.ts";
import { type Quat, multiplyConjQuat, multiplyQuat, multiplyQuatConj, quat, rotateVec3 } from "../math/quat.ts";
import { type Vec3, cross3, vec3 } from "../math/vec3.ts";
import type { Pose } from "../pose.ts";
import { type ArcSet, createArcSet, nearestInArcSetIn, setFullCircle } from "./circleArcs.ts";
import { type CollisionModel, collisionModelOf } from "../collision/bodyCollisionModel.ts";
import { collisionFreeDeltaArcs, intersectArcSets, leastPenetratingDelta } from "../collision/collisionFreeElevation.ts";
import { type ShoulderFamily, createShoulderFamily, feasibleDeltaArcs } from "./feasibleElevation.ts";
import { type LimitModel, limitModelOf } from "./limitModel.ts";
import { type ShoulderExcess, type ShoulderLimit, shoulderExcess } from "./shoulderLimit.ts";
import { FieldError } from "../fieldError.ts";
import { assertArmInput } from "../armInput.ts";

export type LimitMode = "off" | "clamp";

/** `avoid`: keep the upper arm and forearm outside the torso, neck and head (docs/limits.md). */
export type CollisionMode = "ignore" | "avoid";

/** What a solve with `collisions: "avoid"` found: whether the arm is outside, else how deep it had to stay in. */
export interface AvoidanceReport {
  /** True when an elevation (within the limits, if clamped) keeps the arm outside the body. */
  free: boolean;
  /** How deep the upper arm or forearm is in the torso, neck or head (metres; 0 when free). */
  depth: number;
}

/**
 * The solve's status with limits: `limited` when no elevation keeps the arm within its limits
 * on the target, so the arm stops at the limits short of it (`ik.status` then says
 * `unreachable`, which is what it is for the plain solve's readers, with `ik.distance`).
 */
export type LimitedArmStatus = ArmStatus | "limited";

/**
 * With `collisions: "avoid"` also `penetrating`: the target is reached within the limits, but no
 * elevation keeps the arm outside the body (the arm is where it goes least deep; see `avoidance`).
 */
export type AvoidingArmStatus = LimitedArmStatus | "penetrating";

export interface SolveLimitOptions {
  /** Default `"off"`: the plain solve, limits ignored. */
  readonly limits?: LimitMode;
  /** Default: the model's own (`limitModelOf`). */
  readonly limitModel?: LimitModel;
  /** Default `"ignore"`. `"avoid"` solves at the elevation nearest the request that keeps the arm outside the body. */
  readonly collisions?: CollisionMode;
  /** Default: the model's own (`collisionModelOf`). */
  readonly collisionModel?: CollisionModel;
  /** Filled by a solve with `collisions: "avoid"`. */
  readonly avoidance?: AvoidanceReport;
}

const _family = createShoulderFamily();
const _arcs = createArcSet();
const _free = createArcSet();
const _both = createArcSet();
const _least = new Float64Array(2);
/** [x] in, the nearest point of an arc set out at [1] (nearestInArcSetIn). */
const _nearest = new Float64Array(2);
const _excess: ShoulderExcess = { cone: 0, twist: 0 };
const _q = quat();
const _r = quat();
const _m = quat();
const _d = vec3();
const _n = vec3();
const _b = vec3();
const _a0 = vec3();
const _p = vec3();
const _t = vec3();
const _shoulder = vec3();
const X_AXIS = vec3(1, 0, 0);
const Z_AXIS = vec3(0, 0, 1);

/**
 * The scalars of the limited path's helpers: [0] the δ to consider (in), [1] the best δ so far and
 * [2] its summed excess (leastViolatingDelta's result), [3] a summed excess (summedExcess's
 * result), [4] the fraction of the way (targetAlong). Through an array because a double passed to
 * or returned from a call V8 does not inline is boxed on the heap, and so is every double stored
 * in a module-level `let` (the best δ and excess were two such: 16 bytes per candidate).
 */
const _lv = new Float64Array(5);

/** q(δ) = P·R_y(δ)·Q of the family, δ = _lv[0]. */
function familyRotation(family: ShoulderFamily, out: Quat): Quat {
  const h = 0.5 * _lv[0]; // rotationYQuat(_r, δ), written out (δ would cross the call boxed)
  _r[0] = 0;
  _r[1] = Math.sin(h);
  _r[2] = 0;
  _r[3] = Math.cos(h);
  multiplyQuat(out, family.P, _r);
  return multiplyQuat(out, out, family.Q);
}

/** The summed excess (cone + |twist|) at δ = _lv[0], into _lv[3]. */
function summedExcess(limit: ShoulderLimit, family: ShoulderFamily): void {
  shoulderExcess(limit, familyRotation(family, _q), _excess);
  _lv[3] = _excess.cone + Math.abs(_excess.twist);
}

/** Takes δ = _lv[0] as the best so far if its summed excess is less. */
function consider(limit: ShoulderLimit, family: ShoulderFamily): void {
  summedExcess(limit, family);
  if (_lv[3] < _lv[2]) {
    _lv[2] = _lv[3];
    _lv[1] = _lv[0];
  }
}

/** The least-violating elevation of step 3 (internal δ), for the requested δ in _lv[0]; into _lv[1]. */
function leastViolatingDelta(limit: ShoulderLimit, family: ShoulderFamily): void {
  _lv[1] = _lv[0];
  summedExcess(limit, family);
  _lv[2] = _lv[3];
  const A = family.coneA, B = family.coneB, C = family.coneC;
  const rr = A * A + B * B;
  const R = rr > 1e-280 && rr < 1e280 ? Math.sqrt(rr) : A === 0 && B === 0 ? 0 : Math.hypot(A, B); // hypot2, written out
  const psi = Math.atan2(B, A);
  _lv[0] = psi;
  consider(limit, family);
  if (R > 0 && Math.abs(C) <= R) {
    const half = Math.acos(C / R);
    _lv[0] = psi - half;
    consider(limit, family);
    _lv[0] = psi + half;
    consider(limit, family);
  }
  _lv[0] = family.twistZero0;
  consider(limit, family);
  _lv[0] = family.twistZero1;
  consider(limit, family);
}

/** Projects a right-arm-form shoulder rotation onto the cone and the twist range, in place. */
export function projectShoulderOntoLimits(limit: ShoulderLimit, q: Quat): Quat {
  shoulderExcess(limit, q, _excess);
  if (_excess.cone > 0) {
    rotateVec3(_d, q, limit.restDirection);
    cross3(_n, _d, limit.axis);
    // (hypot3 and axisAngleQuat written out: a double crossing a call V8 does not inline is boxed)
    let nn = _n[0] * _n[0] + _n[1] * _n[1] + _n[2] * _n[2];
    let n = nn > 1e-280 && nn < 1e280 ? Math.sqrt(nn) : _n[0] === 0 && _n[1] === 0 && _n[2] === 0 ? 0 : Math.hypot(_n[0], _n[1], _n[2]);
    if (n < 1e-12) {
      // Pointing straight away from the axis: every way back is as short; take any perpendicular.
      cross3(_n, _d, Math.abs(_d[0]) < 0.9 ? X_AXIS : Z_AXIS); // |d·x̂|
      nn = _n[0] * _n[0] + _n[1] * _n[1] + _n[2] * _n[2];
      n = nn > 1e-280 && nn < 1e280 ? Math.sqrt(nn) : _n[0] === 0 && _n[1] === 0 && _n[2] === 0 ? 0 : Math.hypot(_n[0], _n[1], _n[2]);
    }
    _n[0] /= n;
    _n[1] /= n;
    _n[2] /= n;
    const h = 0.5 * _excess.cone, s = Math.sin(h);
    _r[0] = _n[0] * s;
    _r[1] = _n[1] * s;
    _r[2] = _n[2] * s;
    _r[3] = Math.cos(h);
    multiplyQuat(q, _r, q);
    shoulderExcess(limit, q, _excess);
  }
  if (_excess.twist !== 0) {
    const h = 0.5 * -_excess.twist, s = Math.sin(h), a = limit.twistAxis; // about the bone, in the arm's own frame
    _r[0] = a[0] * s;
    _r[1] = a[1] * s;
    _r[2] = a[2] * s;
    _r[3] = Math.cos(h);
    multiplyQuat(q, q, _r);
  }
  return q;
}

/**
 * The solve among the elevations `allowed` (the limits' arcs, or the whole circle) that also keeps
 * the upper arm and forearm outside the body: the nearest such elevation to the request, or, if
 * there is none, the allowed elevation where the arm goes least deep (status `penetrating`).
 */
function solveOutside(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, ik: ArmIk, options: SolveLimitOptions, allowed: ArcSet): AvoidingArmStatus {
  const collision = options.collisionModel ?? collisionModelOf(model);
  collisionFreeDeltaArcs(model, chain, pose, data, _family, collision, _free);
  intersectArcSets(_free, allowed, _both);
  const requested = -ik.elevation;
  const report = options.avoidance;
  if (_both.count > 0) {
    _nearest[0] = requested;
    nearestInArcSetIn(_both, _nearest);
    ik.elevation = -_nearest[1];
    if (report) {
      report.free = true;
      report.depth = 0;
    }
    return solveArm(model, chain, pose, data, ik).status;
  }
  _least[0] = requested;
  leastPenetratingDelta(allowed, _least);
  ik.elevation = -_least[0];
  if (report) {
    report.free = false;
    report.depth = _least[1];
  }
  solveArm(model, chain, pose, data, ik);
  return ik.status === "ok" ? "penetrating" : ik.status;
}

/** Bisection steps along the way to the target in the limited case: 2⁻³⁰ of the way. */
const APPROACH_STEPS = 30;
const _from = vec3();
const _goal = vec3();

/** The target the fraction _lv[4] of the way from _from to _goal. */
function targetAlong(ik: ArmIk): void {
  const fraction = _lv[4];
  for (let k = 0; k < 3; k++) ik.target[k] = _from[k] + fraction * (_goal[k] - _from[k]);
}

/** The articulator of `pose`'s arm in the canonical frame: M·A0 with M = K⁻¹·q·G⁻¹. */
function articulatorCanonical(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, ik: ArmIk, out: Vec3): Vec3 {
  forearmVector(model, chain, pose, data, ik, _b);
  articulatorAtRest(chain, _b, pose.angles[model.joints[chain.elbow].dofOffset], _a0);
  jointRotation(_q, chain.shoulderJoint, pose.angles, model.joints[chain.shoulder].dofOffset);
  multiplyConjQuat(_m, chain.canonical, _q);
  multiplyQuatConj(_m, _m, chain.childToCanonical);
  return rotateVec3(out, _m, _a0);
}

/**
 * `solveArm` with joint limits (see the file comment); returns the status. With
 * `limits: "clamp"` it may change `ik.wrist` and `ik.elevation` to the values it used.
 * Allocation-free.
 */
export function solveArmWithLimits(
  model: BodyModel,
  chain: ArmChain,
  pose: Pose,
  data: FkData,
  ik: ArmIk,
  options: SolveLimitOptions & { readonly collisions: "avoid" },
): AvoidingArmStatus;
export function solveArmWithLimits(
  model: BodyModel,
  chain: ArmChain,
  pose: Pose,
  data: FkData,
  ik: ArmIk,
  options?: SolveLimitOptions & { readonly collisions?: "ignore" },
): LimitedArmStatus;
export function solveArmWithLimits(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, ik: ArmIk, options?: SolveLimitOptions): AvoidingArmStatus;
export function solveArmWithLimits(
  model: BodyModel,
  chain: ArmChain,
  pose: Pose,
  data: FkData,
  ik: ArmIk,
  options: SolveLimitOptions = {},
): AvoidingArmStatus {
  const mode = options.limits ?? "off";
  const collisions = options.collisions ?? "ignore";
  if (collisions !== "ignore" && collisions !== "avoid") throw new FieldError("collisions", `expected "ignore" or "avoid", got ${JSON.stringify(collisions)}`);
  if (mode === "off" && collisions === "ignore") return solveArm(model, chain, pose, data, ik).status;
  if (mode !== "clamp" && mode !== "off") throw new FieldError("limits", `expected "off" or "clamp", got ${JSON.stringify(mode)}`);
  assertArmInput(chain, ik, true);
  const limits = options.limitModel ?? limitModelOf(model);
  if (mode === "off") {
    feasibleDeltaArcs(model, chain, pose, data, ik, limits, _family, _arcs);
    return solveOutside(model, chain, pose, data, ik, options, setFullCircle(_arcs));
  }

  const wristOffset = model.joints[chain.wrist].dofOffset;
  for (let k = 0; k < 3; k++) {
    const r = limits.ranges[limits.rangeOfAngle[wristOffset + k]];
    ik.wrist[k] = Math.min(r.max, Math.max(r.min, ik.wrist[k]));
  }

  feasibleDeltaArcs(model, chain, pose, data, ik, limits, _family, _arcs);
  const requested = -ik.elevation;
  if (_arcs.count > 0) {
    if (collisions === "avoid") return solveOutside(model, chain, pose, data, ik, options, _arcs);
    _nearest[0] = requested;
    nearestInArcSetIn(_arcs, _nearest);
    ik.elevation = -_nearest[1];
    return solveArm(model, chain, pose, data, ik).status;
  }
  if (options.avoidance) {
    // No elevation within the limits at all: the limited pose below, collisions not considered.
    options.avoidance.free = false;
    options.avoidance.depth = Number.NaN;
  }

  _lv[0] = requested;
  leastViolatingDelta(limits.shoulder, _family);
  ik.elevation = -_lv[1];
  solveArm(model, chain, pose, data, ik);
  const shoulderOffset = model.joints[chain.shoulder].dofOffset;
  jointRotation(_q, chain.shoulderJoint, pose.angles, shoulderOffset);
  projectShoulderOntoLimits(limits.shoulder, _q);
  swingTwistAngles(pose.angles, chain.shoulderJoint, _q, shoulderOffset);

  // The projected pose is within limits but may be far off. Move the target from where its
  // articulator is towards the requested one, as far as a feasible elevation exists (bisection on
  // the fraction of the way), and solve there.
  const collarRotation = shoulderFrame(model, chain, pose, data, _shoulder);
  articulatorCanonical(model, chain, pose, data, ik, _p);
  canonicalToWorld(chain, collarRotation, _shoulder, _p, _from);
  _goal.set(ik.target);
  ik.target.set(_from);
  feasibleDeltaArcs(model, chain, pose, data, ik, limits, _family, _arcs);
  if (_arcs.count > 0) {
    let lo = 0, hi = 1;
    for (let i = 0; i < APPROACH_STEPS; i++) {
      const mid = 0.5 * (lo + hi);
      _lv[4] = mid;
      targetAlong(ik);
      feasibleDeltaArcs(model, chain, pose, data, ik, limits, _family, _arcs);
      if (_arcs.count > 0) lo = mid;
      else hi = mid;
    }
    _lv[4] = lo;
    targetAlong(ik);
    feasibleDeltaArcs(model, chain, pose, data, ik, limits, _family, _arcs);
    if (_arcs.count > 0) {
      _nearest[0] = requested;
      nearestInArcSetIn(_arcs, _nearest);
      ik.elevation = -_nearest[1];
      solveArm(model, chain, pose, data, ik);
      articulatorCanonical(model, chain, pose, data, ik, _p);
    }
  }
  ik.target.set(_goal);
  worldToCanonical(chain, shoulderFrame(model, chain, pose, data, _shoulder), _shoulder, ik.target, _t);
  const e0 = _p[0] - _t[0], e1 = _p[1] - _t[1], e2 = _p[2] - _t[2];
  const ee = e0 * e0 + e1 * e1 + e2 * e2;
  ik.distance = ee > 1e-280 && ee < 1e280 ? Math.sqrt(ee) : e0 === 0 && e1 === 0 && e2 === 0 ? 0 : Math.hypot(e0, e1, e2); // hypot3, written out
  ik.status = "unreachable";
  return "limited";
}
