/**
 * The arm with the hand held in the world: the articulator stays on its target AND the hand keeps
 * its world rotation while the elbow swings. The hand is then fixed as a whole, so the wrist
 * centre is fixed too, and the arm is the classic seven-DOF chain with the wrist centre as its
 * end: the same solve with the articulator at the wrist, whose elevation is the swivel of the
 * elbow about the shoulder–wrist line (that is what `ik.elevation` means here). The wrist angles
 * are whatever turns the forearm into the held hand:
 *
 *   W(δ) = (C · q(δ) · E(γ))⁻¹ · H       (C collar, q shoulder, E elbow, H hand; world rotations)
 *
 * so the wrist, too, now depends on δ, and its limits join the shoulder's. In the right arm's
 * form, with q(δ) = P·R_y(δ)·Q (`feasibleElevation.ts`), W(δ) = U · R_y(−δ) · V with U = E⁻¹·Q⁻¹
 * and V = P⁻¹·C⁻¹·H fixed, so every entry of W's matrix is linear in (cos δ, sin δ, 1). With
 * W = R_x(a)·R_z(b)·R_y(c) (twist, flexion, deviation): sin b = −W₀₁, and cos b > 0 across the
 * flexion range, so a = atan2(W₂₁, W₁₁) and c = atan2(W₀₂, W₀₀). Each bound is then one more
 * condition x·cos δ + y·sin δ + z ≥ 0 — sin b ≥ sin b_min, sin b ≤ sin b_max, and for a range
 * [lo, hi] narrower than π, sin(a − lo)·cos b ≥ 0 and sin(hi − a)·cos b ≥ 0 — one arc each,
 * in closed form like the shoulder's.
 */
import type { ArmChain } from "../armChain.ts";
import { type ArmIk, copyArmIk, createArmIk } from "../armIk.ts";
import { solveArm } from "../armSolver.ts";
import type { Articulator } from "../articulator.ts";
import { articulatorInHand } from "../articulator.ts";
import type { BodyModel } from "../bodyModel.ts";
import { type FkData, localRotation } from "../forwardKinematics.ts";
import { jointAngles } from "../jointAngles.ts";
import {
  type ReadonlyQuat,
  axisAngleQuat,
  conjugateQuat,
  copyQuat,
  mirrorQuat,
  multiplyConjQuat,
  multiplyQuat,
  quat,
  rotateVec3,
} from "../math/quat.ts";
import { vec3 } from "../math/vec3.ts";
import type { Pose } from "../pose.ts";
import { type ArcSet, createArcSet, intersectCosineCondition } from "./circleArcs.ts";
import { type ElevationIntervals, arcsToElevationIntervals, createShoulderFamily, feasibleDeltaArcs } from "./feasibleElevation.ts";
import { type LimitModel, limitModelOf } from "./limitModel.ts";
import { hypot4 } from "../math/hypot.ts";
import { FieldError } from "../fieldError.ts";

/** Scratch IK of the wrist-centre solve, one per side (an IK state belongs to one arm). */
const _subs = { left: createArmIk("left", { joint: 0, offset: vec3() }), right: createArmIk("right", { joint: 0, offset: vec3() }) };
const _wristPoints = new Map<number, Articulator>();
const _a = vec3();
const _q = quat();
const _c = quat();
const _u = quat();
const _v = quat();
const _h = quat();
const U = new Float64Array(9);
const V = new Float64Array(9);
const Wc = new Float64Array(9);
const Ws = new Float64Array(9);
const W1 = new Float64Array(9);
const _family = createShoulderFamily();
const _arcs: ArcSet = createArcSet();

function wristPoint(chain: ArmChain): Articulator {
  let a = _wristPoints.get(chain.wrist);
  if (!a) {
    a = { joint: chain.wrist, offset: vec3() };
    _wristPoints.set(chain.wrist, a);
  }
  return a;
}

function assertUnitQuat(q: ReadonlyQuat): void {
  const n = q && q.length === 4 ? hypot4(q[0], q[1], q[2], q[3]) : Number.NaN;
  if (!(Math.abs(n - 1) < 1e-6)) throw new FieldError("hand", "expected a unit quaternion [x, y, z, w]");
}

/** The wrist-centre solve of `ik` with the hand at world rotation `hand`, into `_sub`. */
function wristCentreIk(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, ik: ArmIk, hand: ReadonlyQuat): ArmIk {
  assertUnitQuat(hand);
  const _sub = _subs[chain.side];
  copyArmIk(_sub, ik);
  articulatorInHand(model, pose, data, ik.articulator, chain.wrist, _a);
  rotateVec3(_a, hand, _a);
  _sub.articulator = wristPoint(chain);
  _sub.target[0] = ik.target[0] - _a[0];
  _sub.target[1] = ik.target[1] - _a[1];
  _sub.target[2] = ik.target[2] - _a[2];
  _sub.wrist.fill(0); // no effect on a wrist-centre solve; zero is inside the wrist's range
  return _sub;
}

/**
 * Solves `ik` with the hand held at world rotation `hand`: the articulator on `ik.target`, the
 * hand turned to `hand`, the elbow at swivel `ik.elevation` about the shoulder–wrist line. Writes
 * the shoulder, elbow and wrist angles of `pose` and fills `ik` (its `wrist` with the angles it
 * took; `phiS`, `thetaS` and the aim are those of the wrist centre). Angles are not limited.
 */
export function solveArmHoldingHand(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, ik: ArmIk, hand: ReadonlyQuat): ArmIk {
  const sub = wristCentreIk(model, chain, pose, data, ik, hand);
  solveArm(model, chain, pose, data, sub);
  // W = (C · q_shoulder · q_elbow)⁻¹ · H, in the arm's own (not mirrored) frames.
  multiplyQuat(_q, data.worldRotation[chain.collar], localRotation(model, pose, data, chain.shoulder));
  multiplyQuat(_q, _q, localRotation(model, pose, data, chain.elbow));
  multiplyConjQuat(_q, _q, hand);
  const wrist = model.joints[chain.wrist];
  jointAngles(pose.angles, wrist, _q);
  const articulator = ik.articulator;
  _a.set(ik.target);
  copyArmIk(ik, sub);
  ik.articulator = articulator;
  ik.target.set(_a);
  for (let k = 0; k < 3; k++) ik.wrist[k] = pose.angles[wrist.dofOffset + k];
  return ik;
}

function toMatrix(out: Float64Array, q: ReadonlyQuat): void {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  out[0] = 1 - 2 * (y * y + z * z);
  out[1] = 2 * (x * y - z * w);
  out[2] = 2 * (x * z + y * w);
  out[3] = 2 * (x * y + z * w);
  out[4] = 1 - 2 * (x * x + z * z);
  out[5] = 2 * (y * z - x * w);
  out[6] = 2 * (x * z - y * w);
  out[7] = 2 * (y * z + x * w);
  out[8] = 1 - 2 * (x * x + y * y);
}

/** x·cos δ + y·sin δ + z ≥ 0 for the entry combination Σ kᵢ·W[eᵢ] + k0. */
function condition(arcs: ArcSet, e1: number, k1: number, e2: number, k2: number, k0: number): void {
  const x = k1 * Wc[e1] + k2 * Wc[e2];
  const y = k1 * Ws[e1] + k2 * Ws[e2];
  const z = k1 * W1[e1] + k2 * W1[e2] + k0;
  intersectCosineCondition(arcs, x, y, -z);
}

/** Intersects with the range [lo, hi] (narrower than π) of the angle atan2(W[sinEntry], W[cosEntry]). */
function angleRange(arcs: ArcSet, sinEntry: number, cosEntry: number, lo: number, hi: number): void {
  condition(arcs, sinEntry, Math.cos(lo), cosEntry, -Math.sin(lo), 0); // sin(θ − lo) ≥ 0
  condition(arcs, cosEntry, Math.sin(hi), sinEntry, -Math.cos(hi), 0); // sin(hi − θ) ≥ 0
}

/**
 * The feasible elevations (the swivel of `solveArmHoldingHand`) with the hand held at world
 * rotation `hand`: the shoulder's cone and twist, the elbow, and the wrist's three ranges, which
 * now move with δ. Exact, closed-form, allocation-free; user convention, as `feasibleElevation`.
 */
export function feasibleElevationHoldingHand(
  model: BodyModel,
  chain: ArmChain,
  pose: Pose,
  data: FkData,
  ik: ArmIk,
  hand: ReadonlyQuat,
  out: ElevationIntervals,
  limits: LimitModel = limitModelOf(model),
): ElevationIntervals {
  const sub = wristCentreIk(model, chain, pose, data, ik, hand);
  feasibleDeltaArcs(model, chain, pose, data, sub, limits, _family, _arcs);
  if (_arcs.count > 0) {
    // Right-arm form: C, E and H mirrored for the left arm, like q(δ) = P·R_y(δ)·Q already is.
    axisAngleQuat(_q, model.joints[model.jointIndex.rightLowerArm].dofs[0].axis, _family.gamma);
    multiplyQuat(_u, _family.Q, _q);
    conjugateQuat(_u, _u); // U = (Q·E)⁻¹ = E⁻¹·Q⁻¹
    const collar = data.worldRotation[chain.collar];
    if (chain.mirrored) {
      mirrorQuat(_c, collar);
      mirrorQuat(_h, hand);
    } else {
      copyQuat(_c, collar);
      copyQuat(_h, hand);
    }
    multiplyQuat(_v, _c, _family.P);
    multiplyConjQuat(_v, _v, _h); // V = (C·P)⁻¹·H
    toMatrix(U, _u);
    toMatrix(V, _v);
    // W = U · R_y(−δ) · V, R_y(−δ) = cos δ·diag(1,0,1) + sin δ·[[0,0,−1],[0,0,0],[1,0,0]] + diag(0,1,0).
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) {
        const u0 = U[3 * i], u1 = U[3 * i + 1], u2 = U[3 * i + 2];
        const v0 = V[j], v1 = V[3 + j], v2 = V[6 + j];
        Wc[3 * i + j] = u0 * v0 + u2 * v2;
        Ws[3 * i + j] = u2 * v0 - u0 * v2;
        W1[3 * i + j] = u1 * v1;
      }
    }
    const first = model.joints[chain.wrist].dofOffset;
    const twist = limits.ranges[limits.rangeOfAngle[first]];
    const flexion = limits.ranges[limits.rangeOfAngle[first + 1]];
    const deviation = limits.ranges[limits.rangeOfAngle[first + 2]];
    condition(_arcs, 1, -1, 1, 0, -Math.sin(flexion.min)); // sin b = −W₀₁ ≥ sin b_min
    condition(_arcs, 1, 1, 1, 0, Math.sin(flexion.max)); // sin b ≤ sin b_max
    angleRange(_arcs, 7, 4, twist.min, twist.max); // a = atan2(W₂₁, W₁₁)
    angleRange(_arcs, 2, 0, deviation.min, deviation.max); // c = atan2(W₀₂, W₀₀)
  }
  return arcsToElevationIntervals(_arcs, out);
}
