// FROZEN ORACLE — do not edit. A verbatim copy of src/core/jointRotation.ts at commit 7aaf815 (before the
// issue 17 optimisation), imports redirected: test/armOracle.test.ts checks that the live solver and
// recovery agree with it within 1e-12. Delete this folder once issue 17's rewrite has landed.
/**
 * A joint's local rotation from its angles, and back. The forward direction is what FK runs for
 * every joint; the inverse is what the arm solver uses to write a shoulder rotation as angles.
 */
import type { JointDef } from "../../src/core/bodyModel.ts";
import {
  type Quat,
  type ReadonlyQuat,
  axisAngleQuat,
  fromRotationVector,
  identityQuat,
  multiplyConjQuat,
  multiplyQuat,
  quat,
  rotateVec3,
  swingQuat,
  toRotationVector,
} from "./math/quat.ts";
import { type ReadonlyVec3, dot3, vec3 } from "./math/vec3.ts";
import { hypot2 } from "./math/hypot.ts";

const _q = quat();
const _v = vec3();
const _d = vec3();
const _swing = quat();
const _twist = quat();

/** Writes the local rotation of `joint` for the angles starting at `angles[offset]`. */
export function jointRotation(out: Quat, joint: JointDef, angles: ArrayLike<number>, offset = joint.dofOffset): Quat {
  const dofs = joint.dofs;
  if (joint.rotation === "swingTwist") {
    const a0 = dofs[0].axis, a1 = dofs[1].axis;
    const s0 = angles[offset], s1 = angles[offset + 1];
    fromRotationVector(out, s0 * a0[0] + s1 * a1[0], s0 * a0[1] + s1 * a1[1], s0 * a0[2] + s1 * a1[2]);
    axisAngleQuat(_q, dofs[2].axis, angles[offset + 2]);
    return multiplyQuat(out, out, _q);
  }
  identityQuat(out);
  for (let k = 0; k < dofs.length; k++) {
    axisAngleQuat(_q, dofs[k].axis, angles[offset + k]);
    multiplyQuat(out, out, _q);
  }
  return out;
}

/**
 * Swing–twist angles [swing about axis0, swing about axis1, twist about axis2] of rotation `q`,
 * for a `swingTwist` joint (axis0 and axis1 perpendicular to the twist axis). At the swing
 * singularity (the twist axis turned exactly around) it keeps `out`'s previous swing direction.
 */
export function swingTwistAngles(out: Float64Array | number[], joint: JointDef, q: ReadonlyQuat, outOffset = 0): void {
  const a0 = joint.dofs[0].axis, a1 = joint.dofs[1].axis, t = joint.dofs[2].axis;
  rotateVec3(_d, q, t);
  if (!swingQuat(_swing, t, _d)) {
    // Exactly reversed: a 180° swing about the previous swing direction (or axis0).
    const p0 = out[outOffset], p1 = out[outOffset + 1];
    const n = hypot2(p0, p1);
    const u0 = n > 0 ? p0 / n : 1, u1 = n > 0 ? p1 / n : 0;
    fromRotationVector(_swing, Math.PI * (u0 * a0[0] + u1 * a1[0]), Math.PI * (u0 * a0[1] + u1 * a1[1]), Math.PI * (u0 * a0[2] + u1 * a1[2]));
  }
  multiplyConjQuat(_twist, _swing, q); // twist = swing⁻¹ · q, a rotation about t
  toRotationVector(_v, _swing); // the shorter way: swings stay below 180° wherever the arm can go
  out[outOffset] = dot3(_v, a0);
  out[outOffset + 1] = dot3(_v, a1);
  out[outOffset + 2] = twistAngle(_twist, t);
}

/** The angle of a rotation about unit axis `t`, in (−π, π]. */
export function twistAngle(q: ReadonlyQuat, t: ReadonlyVec3): number {
  const p = q[0] * t[0] + q[1] * t[1] + q[2] * t[2];
  let a = 2 * Math.atan2(p, q[3]);
  if (a > Math.PI) a -= 2 * Math.PI;
  else if (a <= -Math.PI) a += 2 * Math.PI;
  return a;
}
