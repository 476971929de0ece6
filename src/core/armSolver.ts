/**
 * The analytic solve of a seven-degree-of-freedom arm (McDonald et al., GI 2002 / WSCG 2005):
 * IK parameters → joint angles, with the articulator exactly on the target.
 *
 *   t = target in the canonical shoulder frame, d = |t|
 *   γ: |A0(γ)| = d, A0(γ) = L1·ẑ + R_x(−γ)·b     (elbow)
 *   M = R_t · R_y(δ) · R_s                        (shoulder; M·A0 = t)
 *
 * Torso and collar stay as they are: the target is expressed through them.
 */
import type { ArmChain } from "./armChain.ts";
import type { ArmIk } from "./armIk.ts";
import { TINY, aimRotationScaled, alignRotationScaled, forearmVectorPosed, shoulderFrame } from "./armGeometry.ts";
import type { BodyModel } from "./bodyModel.ts";
import type { FkData } from "./forwardKinematics.ts";
import { swingTwistAngles } from "./jointRotation.ts";
import { quat } from "./math/quat.ts";
import { type ReadonlyVec3, vec3 } from "./math/vec3.ts";
import type { Pose } from "./pose.ts";
import { hypot2 } from "./math/hypot.ts";
import { assertArmInput } from "./armInput.ts";

/** A solve lands within this of the target or reports `unreachable` (metres). */
export const REACH_TOLERANCE = 1e-9;

const _shoulder = vec3();
/** The canonical target and, at index 3, its distance d (see aimRotationScaled). */
const _t = new Float64Array(4);
const _b = vec3();
/** A0 and, at index 3, |A0| (see alignRotationScaled). */
const _a0 = new Float64Array(4);
const _rs = quat();
const _rt = quat();
const _ry = quat();
const _m = quat();

/** Wraps an angle by whole turns into [lo, lo + 2π). */
function wrapFrom(angle: number, lo: number): number {
  const turn = 2 * Math.PI;
  return angle - turn * Math.floor((angle - lo) / turn);
}

/**
 * Elbow flexion γ in [min, max] with |A0(γ)| = d: of the two roots the one closest to `current`.
 * With no root in range, the γ whose reach is closest to d (the arm then points at the target).
 */
export function chooseElbow(chain: ArmChain, b: ReadonlyVec3, d: number, current: number): number {
  _elbowIo[0] = d;
  _elbowIo[1] = current;
  chooseElbowInto(chain, b, _elbowIo);
  return _elbowIo[2];
}

const _elbowIo = new Float64Array(3);

/**
 * `chooseElbow` with its scalars in `io` ([d, current] in, γ at index 2 out): the solve calls it
 * on its unreachable path, where a double passed to or returned from a call V8 does not inline
 * would be boxed on the heap.
 */
export function chooseElbowInto(chain: ArmChain, b: ReadonlyVec3, io: Float64Array): void {
  const d = io[0], current = io[1];
  const L1 = chain.upperArm;
  const lo = chain.elbowMin, hi = chain.elbowMax;
  // hypot2, dot3 and wrapFrom written out here: feasibleDeltaArcs and the collision check's hand
  // placement call this at every request, and where V8 keeps those helpers out of line (seen in the
  // bench process) each double crossing them is boxed on the heap. Same operations.
  const b0 = b[0], b1 = b[1], b2 = b[2];
  const rr = b1 * b1 + b2 * b2;
  const r = rr > 1e-280 && rr < 1e280 ? Math.sqrt(rr) : b1 === 0 && b2 === 0 ? 0 : Math.hypot(b1, b2);
  const bb = b0 * b0 + b1 * b1 + b2 * b2;
  const turn = 2 * Math.PI;
  const alpha = Math.atan2(b1, b2);
  const c = (d * d - L1 * L1 - bb) / (2 * L1);
  // Keep the current elbow when it already gives this reach: the root it is is ill-conditioned
  // near a straight arm (acos near ±1), and keeping it makes recover → solve exact.
  if (current >= lo && current <= hi && Math.abs(r * Math.cos(current + alpha) - c) <= 1e-14 * Math.max(1, L1)) {
    io[2] = current;
    return;
  }
  if (r > TINY && Math.abs(c) <= r) {
    const k = Math.acos(Math.max(-1, Math.min(1, c / r)));
    let best = Number.NaN;
    for (let n = 0; n < 2; n++) {
      const root = n === 0 ? -alpha + k : -alpha - k; // (an array literal here allocates per solve)
      const g = root - turn * Math.floor((root - (lo - 1e-12)) / turn); // wrapFrom(root, lo − 1e-12)
      if (g > hi + 1e-12) continue;
      const clamped = Math.min(hi, Math.max(lo, g));
      if (Number.isNaN(best) || Math.abs(clamped - current) < Math.abs(best - current)) best = clamped;
    }
    if (!Number.isNaN(best)) {
      io[2] = best;
      return;
    }
  }
  // Unreachable: |A0(γ)|² = L1² + |b|² + 2·L1·r·cos(γ + α) is extremal at γ = −α, π − α.
  let best = lo;
  let bestError = Infinity;
  for (let n = 0; n < 4; n++) {
    const angle = n === 2 ? -alpha : Math.PI - alpha;
    const candidate = n === 0 ? lo : n === 1 ? hi : angle - turn * Math.floor((angle - lo) / turn); // wrapFrom(angle, lo)
    if (candidate < lo || candidate > hi) continue;
    const reach2 = L1 * L1 + bb + 2 * L1 * r * Math.cos(candidate + alpha);
    const error = Math.abs(Math.sqrt(Math.max(0, reach2)) - d);
    if (error < bestError) {
      bestError = error;
      best = candidate;
    }
  }
  io[2] = best;
}

/**
 * cos and sin of the last elbow flexion each arm's solve wrote (right, left: [γ, cos γ, sin γ]),
 * so the next solve's "keep the current elbow" check costs no trigonometry during a drag.
 * Keyed by the value of γ itself, so it is right for any figure.
 */
const _lastElbow = Float64Array.of(Number.NaN, 1, 0, Number.NaN, 1, 0);

/**
 * Puts the articulator of `ik` on `ik.target` with elevation `ik.elevation` and wrist `ik.wrist`,
 * writing the shoulder, elbow and wrist angles of `pose`. Fills the derived fields of `ik`
 * (elbow, φs, θs, aim, status, distance). Never throws for a geometric case: an unreachable target
 * gives the closest reach pointing at it and `status: "unreachable"`. Throws a TypeError naming
 * the field for non-finite input. `data` is scratch for the torso and collar placement; its other
 * joints are left untouched (run `forwardKinematics` after for world positions).
 *
 * Rotations travel as quaternions built from the vectors' own components (the elbow's cos γ and
 * sin γ from the reach equation, R_s and R_t by half-angle forms); angles are produced only where
 * they are read: γ, φs, θs, φa, θa and the shoulder's swing–twist angles. Torso, collar, wrist
 * and finger rotations come from FK's memo. A reachable solve in the swing mode with those memoised
 * takes 15 calls of Math's transcendental functions and square root (bench/core-transcendentals).
 */
export function solveArm(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, ik: ArmIk): ArmIk {
  assertArmInput(chain, ik, true);

  const angles = pose.angles;
  const wristOffset = model.joints[chain.wrist].dofOffset;
  angles[wristOffset] = ik.wrist[0];
  angles[wristOffset + 1] = ik.wrist[1];
  angles[wristOffset + 2] = ik.wrist[2];

  const collarRotation = shoulderFrame(model, chain, pose, data, _shoulder);
  // worldToCanonical(chain, collarRotation, _shoulder, ik.target, _t), written out (its two
  // rotateVec3Inverse calls stayed out of line in a profile of an IK drag): the same operations
  // in the same order, so the same values.
  let t0: number, t1: number, t2: number;
  {
    const target = ik.target;
    const vx = target[0] - _shoulder[0], vy = target[1] - _shoulder[1], vz = target[2] - _shoulder[2];
    let qx = -collarRotation[0], qy = -collarRotation[1], qz = -collarRotation[2], qw = collarRotation[3];
    let tx = 2 * (qy * vz - qz * vy), ty = 2 * (qz * vx - qx * vz), tz = 2 * (qx * vy - qy * vx);
    let ux = vx + qw * tx + (qy * tz - qz * ty);
    const uy = vy + qw * ty + (qz * tx - qx * tz);
    const uz = vz + qw * tz + (qx * ty - qy * tx);
    if (chain.mirrored) ux = -ux;
    const k = chain.canonical;
    qx = -k[0];
    qy = -k[1];
    qz = -k[2];
    qw = k[3];
    tx = 2 * (qy * uz - qz * uy);
    ty = 2 * (qz * ux - qx * uz);
    tz = 2 * (qx * uy - qy * ux);
    t0 = ux + qw * tx + (qy * tz - qz * ty);
    t1 = uy + qw * ty + (qz * tx - qx * tz);
    t2 = uz + qw * tz + (qx * ty - qy * tx);
    _t[0] = t0;
    _t[1] = t1;
    _t[2] = t2;
  }
  // (hypot3 written out, as every call below that would take or give a double: such a call,
  // when V8 does not inline it, boxes the double on the heap — the solve allocates nothing.)
  const dd = t0 * t0 + t1 * t1 + t2 * t2;
  const d = dd > 1e-280 && dd < 1e280 ? Math.sqrt(dd) : t0 === 0 && t1 === 0 && t2 === 0 ? 0 : Math.hypot(t0, t1, t2);
  _t[3] = d;

  forearmVectorPosed(model, chain, pose, data, ik, _b);
  const bx = _b[0], by = _b[1], bz = _b[2];
  const L1 = chain.upperArm;
  const lo = chain.elbowMin, hi = chain.elbowMax;
  const c = (d * d - L1 * L1 - (bx * bx + by * by + bz * bz)) / (2 * L1);
  const elbowIndex = model.joints[chain.elbow].dofOffset;
  const current = angles[elbowIndex];

  // γ with b_z·cos γ − b_y·sin γ = c (|A0(γ)| = d), as chooseElbow picks it, with cos γ and sin γ.
  let gamma = Number.NaN, cg = 1, sg = 0;
  let exact = false; // γ solves the reach equation to rounding (so |A0| = d)
  if (current >= lo && current <= hi) {
    // Keep the current elbow when it already gives this reach (see chooseElbow).
    const m = chain.mirrored ? 3 : 0;
    let cc: number, sc: number;
    if (current === _lastElbow[m]) {
      cc = _lastElbow[m + 1];
      sc = _lastElbow[m + 2];
    } else if (data.localAngles[elbowIndex] === current && _elbowHalf(model, chain, data)) {
      cc = _half[0];
      sc = _half[1];
    } else {
      cc = Math.cos(current);
      sc = Math.sin(current);
    }
    if (Math.abs(cc * bz - sc * by - c) <= 1e-14 * Math.max(1, L1)) {
      gamma = current;
      cg = cc;
      sg = sc;
      exact = true;
    }
  }
  const r2 = by * by + bz * bz;
  if (!exact && r2 > TINY * TINY && c * c <= r2) {
    // (cos γ, sin γ) = (c·(b_z, −b_y) ± S·(b_y, b_z)) / r², S = √(r² − c²): the roots −α ± k.
    const S = Math.sqrt(r2 - c * c);
    const c1 = (c * bz + S * by) / r2, s1 = (S * bz - c * by) / r2;
    const c2 = (c * bz - S * by) / r2, s2 = (-S * bz - c * by) / r2;
    // wrapFrom(·, lo − 1e-12), written out
    const turn = 2 * Math.PI, from = lo - 1e-12;
    const r1 = Math.atan2(s1, c1), r2r = Math.atan2(s2, c2);
    const g1 = r1 - turn * Math.floor((r1 - from) / turn);
    const g2 = r2r - turn * Math.floor((r2r - from) / turn);
    let best = Number.NaN, which = 0;
    if (g1 <= hi + 1e-12) {
      best = Math.min(hi, Math.max(lo, g1));
      which = 1;
    }
    if (g2 <= hi + 1e-12) {
      const clamped = Math.min(hi, Math.max(lo, g2));
      const d1 = Math.abs(best - current), d2 = Math.abs(clamped - current);
      if (Number.isNaN(best) || d2 < d1) {
        best = clamped;
        which = 2;
      }
      if (which !== 0 && Math.abs(d1 - d2) < 1e-9 && nearerRootIsSecond(chain, _b, c, current) !== (which === 2)) {
        // Both roots (nearly) equally far from the current elbow: decide as chooseElbow's
        // arithmetic does, so that the tie breaks the same way (rare, so its three calls do not count).
        which = 3 - which;
        best = which === 1 ? Math.min(hi, Math.max(lo, g1)) : clamped;
      }
    }
    if (which !== 0) {
      gamma = best;
      if (which === 1 ? best === g1 : best === g2) {
        cg = which === 1 ? c1 : c2;
        sg = which === 1 ? s1 : s2;
        exact = true;
      } else {
        cg = Math.cos(best); // clamped into the range by at most 1e-12
        sg = Math.sin(best);
      }
    }
  }
  if (Number.isNaN(gamma)) {
    _elbowIo[0] = d; // unreachable: the closest reach (rare, so the plain route)
    _elbowIo[1] = current;
    chooseElbowInto(chain, _b, _elbowIo);
    gamma = _elbowIo[2];
    cg = Math.cos(gamma);
    sg = Math.sin(gamma);
  }

  // A0(γ) = L1·ẑ + R_x(−γ)·b, and |A0|: on an exact root |A0|² − d² is rounding, and
  // |A0| − d = (|A0|² − d²) / (|A0| + d) to first order, without a square root.
  const a0y = cg * by + sg * bz, a0z = L1 - sg * by + cg * bz;
  _a0[0] = bx;
  _a0[1] = a0y;
  _a0[2] = a0z;
  const reach2 = bx * bx + a0y * a0y + a0z * a0z;
  const reach = exact && d > TINY ? d + (reach2 - d * d) / (2 * d) : Math.sqrt(reach2);
  _a0[3] = reach;

  alignRotationScaled(_a0, ik, _rs);
  aimRotationScaled(_t, ik, _rt);
  // R_y(δ), δ = −elevation (the internal δ is the negated user elevation: elbow up and out), up
  // to a positive factor from τ = tan(δ/4): (sin δ/2, cos δ/2) ∝ (2τ, 1 − τ²). One call.
  const tau = Math.tan(-0.25 * ik.elevation);
  _ry[0] = 0;
  _ry[1] = 2 * tau;
  _ry[2] = 0;
  _ry[3] = 1 - tau * tau;

  // M = R_t · R_y(δ) · R_s, then the shoulder's local rotation q = K · M · G (unnormalised:
  // swingTwistAngles does not depend on the length).
  // (the four products written out as multiplyQuat computes them, same operations in the same
  // order so the same values: called, V8 kept them out of line — a profile of an IK drag showed them)
  {
    let ax = _rt[0], ay = _rt[1], az = _rt[2], aw = _rt[3];
    let bx = _ry[0], by = _ry[1], bz = _ry[2], bw = _ry[3];
    let x = aw * bx + ax * bw + ay * bz - az * by;
    let y = aw * by - ax * bz + ay * bw + az * bx;
    let z = aw * bz + ax * by - ay * bx + az * bw;
    let w = aw * bw - ax * bx - ay * by - az * bz;
    ax = x; ay = y; az = z; aw = w;
    bx = _rs[0]; by = _rs[1]; bz = _rs[2]; bw = _rs[3];
    x = aw * bx + ax * bw + ay * bz - az * by;
    y = aw * by - ax * bz + ay * bw + az * bx;
    z = aw * bz + ax * by - ay * bx + az * bw;
    w = aw * bw - ax * bx - ay * by - az * bz;
    const k = chain.canonical;
    bx = x; by = y; bz = z; bw = w;
    ax = k[0]; ay = k[1]; az = k[2]; aw = k[3];
    x = aw * bx + ax * bw + ay * bz - az * by;
    y = aw * by - ax * bz + ay * bw + az * bx;
    z = aw * bz + ax * by - ay * bx + az * bw;
    w = aw * bw - ax * bx - ay * by - az * bz;
    const g = chain.childToCanonical;
    ax = x; ay = y; az = z; aw = w;
    bx = g[0]; by = g[1]; bz = g[2]; bw = g[3];
    _m[0] = aw * bx + ax * bw + ay * bz - az * by;
    _m[1] = aw * by - ax * bz + ay * bw + az * bx;
    _m[2] = aw * bz + ax * by - ay * bx + az * bw;
    _m[3] = aw * bw - ax * bx - ay * by - az * bz;
  }
  swingTwistAngles(angles, chain.shoulderJoint, _m, model.joints[chain.shoulder].dofOffset);
  angles[elbowIndex] = gamma;
  const m = chain.mirrored ? 3 : 0;
  _lastElbow[m] = gamma;
  _lastElbow[m + 1] = cg;
  _lastElbow[m + 2] = sg;

  ik.elbow = gamma;
  ik.distance = Math.abs(d - reach);
  ik.status = ik.distance > REACH_TOLERANCE ? "unreachable" : "ok";
  return ik;
}

const _half = new Float64Array(2);

/** Whether chooseElbow's roots −α ± k (in that order) pick the second as nearer to `current`. */
function nearerRootIsSecond(chain: ArmChain, b: ReadonlyVec3, c: number, current: number): boolean {
  const lo = chain.elbowMin, hi = chain.elbowMax;
  const r = hypot2(b[1], b[2]);
  const alpha = Math.atan2(b[1], b[2]);
  const k = Math.acos(Math.max(-1, Math.min(1, c / r)));
  const g1 = Math.min(hi, Math.max(lo, wrapFrom(-alpha + k, lo - 1e-12)));
  const g2 = Math.min(hi, Math.max(lo, wrapFrom(-alpha - k, lo - 1e-12)));
  return Math.abs(g2 - current) < Math.abs(g1 - current);
}

/**
 * cos γ and sin γ of the elbow from FK's memoised local rotation (axis·sin(γ/2), cos(γ/2)) into
 * `_half` (through an array: doubles returned from a call V8 does not inline are boxed). False if
 * the elbow is not a one-axis joint.
 */
function _elbowHalf(model: BodyModel, chain: ArmChain, data: FkData): boolean {
  const joint = model.joints[chain.elbow];
  if (joint.dofs.length !== 1 || joint.rotation === "swingTwist") return false;
  const q = data.localRotation[chain.elbow], a = joint.dofs[0].axis;
  const s = q[0] * a[0] + q[1] * a[1] + q[2] * a[2], w = q[3];
  _half[0] = w * w - s * s;
  _half[1] = 2 * s * w;
  return true;
}
