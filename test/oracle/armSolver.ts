// FROZEN ORACLE — do not edit. A verbatim copy of src/core/armSolver.ts at commit 7aaf815 (before the
// issue 17 optimisation), imports redirected: test/armOracle.test.ts checks that the live solver and
// recovery agree with it within 1e-12. Delete this folder once issue 17's rewrite has landed.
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
import type { ArmChain } from "../../src/core/armChain.ts";
import type { ArmIk } from "../../src/core/armIk.ts";
import { TINY, aimRotation, alignRotation, articulatorAtRest, forearmVector, shoulderFrame, worldToCanonical } from "./armGeometry.ts";
import type { BodyModel } from "../../src/core/bodyModel.ts";
import type { FkData } from "./forwardKinematics.ts";
import { swingTwistAngles } from "./jointRotation.ts";
import { multiplyQuat, quat, rotateVec3, rotationYQuat } from "./math/quat.ts";
import { type ReadonlyVec3, dot3, vec3 } from "./math/vec3.ts";
import type { Pose } from "../../src/core/pose.ts";
import { hypot2, hypot3 } from "./math/hypot.ts";
import { assertArmInput } from "../../src/core/armInput.ts";

/** A solve lands within this of the target or reports `unreachable` (metres). */
export const REACH_TOLERANCE = 1e-9;

const _shoulder = vec3();
const _t = vec3();
const _dir = vec3();
const _b = vec3();
const _a0 = vec3();
const _rs = quat();
const _rt = quat();
const _ry = quat();
const _m = quat();
const Y_AXIS = vec3(0, 1, 0);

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
  const L1 = chain.upperArm;
  const lo = chain.elbowMin, hi = chain.elbowMax;
  const r = hypot2(b[1], b[2]);
  const alpha = Math.atan2(b[1], b[2]);
  const c = (d * d - L1 * L1 - dot3(b, b)) / (2 * L1);
  // Keep the current elbow when it already gives this reach: the root it is is ill-conditioned
  // near a straight arm (acos near ±1), and keeping it makes recover → solve exact.
  if (current >= lo && current <= hi && Math.abs(r * Math.cos(current + alpha) - c) <= 1e-14 * Math.max(1, L1)) return current;
  if (r > TINY && Math.abs(c) <= r) {
    const k = Math.acos(Math.max(-1, Math.min(1, c / r)));
    let best = Number.NaN;
    for (let n = 0; n < 2; n++) {
      const root = n === 0 ? -alpha + k : -alpha - k; // (an array literal here allocates per solve)
      const g = wrapFrom(root, lo - 1e-12);
      if (g > hi + 1e-12) continue;
      const clamped = Math.min(hi, Math.max(lo, g));
      if (Number.isNaN(best) || Math.abs(clamped - current) < Math.abs(best - current)) best = clamped;
    }
    if (!Number.isNaN(best)) return best;
  }
  // Unreachable: |A0(γ)|² = L1² + |b|² + 2·L1·r·cos(γ + α) is extremal at γ = −α, π − α.
  let best = lo;
  let bestError = Infinity;
  for (let n = 0; n < 4; n++) {
    const candidate = n === 0 ? lo : n === 1 ? hi : wrapFrom(n === 2 ? -alpha : Math.PI - alpha, lo);
    if (candidate < lo || candidate > hi) continue;
    const reach2 = L1 * L1 + dot3(b, b) + 2 * L1 * r * Math.cos(candidate + alpha);
    const error = Math.abs(Math.sqrt(Math.max(0, reach2)) - d);
    if (error < bestError) {
      bestError = error;
      best = candidate;
    }
  }
  return best;
}

/**
 * Puts the articulator of `ik` on `ik.target` with elevation `ik.elevation` and wrist `ik.wrist`,
 * writing the shoulder, elbow and wrist angles of `pose`. Fills the derived fields of `ik`
 * (elbow, φs, θs, aim, status, distance). Never throws for a geometric case: an unreachable target
 * gives the closest reach pointing at it and `status: "unreachable"`. Throws a TypeError naming
 * the field for non-finite input. `data` is scratch for the torso and collar placement; its other
 * joints are left untouched (run `forwardKinematics` after for world positions).
 */
export function solveArm(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, ik: ArmIk): ArmIk {
  assertArmInput(chain, ik, true);

  const wristOffset = model.joints[chain.wrist].dofOffset;
  pose.angles[wristOffset] = ik.wrist[0];
  pose.angles[wristOffset + 1] = ik.wrist[1];
  pose.angles[wristOffset + 2] = ik.wrist[2];

  const collarRotation = shoulderFrame(model, chain, pose, data, _shoulder);
  worldToCanonical(chain, collarRotation, _shoulder, ik.target, _t);
  const d = hypot3(_t[0], _t[1], _t[2]);

  forearmVector(model, chain, pose, data, ik, _b);
  const elbowIndex = model.joints[chain.elbow].dofOffset;
  const gamma = chooseElbow(chain, _b, d, pose.angles[elbowIndex]);
  articulatorAtRest(chain, _b, gamma, _a0);
  const reach = hypot3(_a0[0], _a0[1], _a0[2]);

  alignRotation(_a0, ik, _rs);
  if (d > TINY) {
    _dir[0] = _t[0] / d;
    _dir[1] = _t[1] / d;
    _dir[2] = _t[2] / d;
  } else {
    rotateVec3(_dir, ik.aim, Y_AXIS); // the target is at the shoulder: keep the previous aim
  }
  aimRotation(_dir, ik.mode, ik, _rt);
  rotationYQuat(_ry, -ik.elevation); // the internal δ is the negated user elevation (elbow up and out)

  // M = R_t · R_y(δ) · R_s, then the shoulder's local rotation q = K · M · G.
  multiplyQuat(_m, _rt, _ry);
  multiplyQuat(_m, _m, _rs);
  multiplyQuat(_m, chain.canonical, _m);
  multiplyQuat(_m, _m, chain.childToCanonical);
  swingTwistAngles(pose.angles, chain.shoulderJoint, _m, model.joints[chain.shoulder].dofOffset);
  pose.angles[elbowIndex] = gamma;

  ik.elbow = gamma;
  ik.distance = Math.abs(d - reach);
  ik.status = ik.distance > REACH_TOLERANCE ? "unreachable" : "ok";
  return ik;
}
