/**
 * Recovery — the paper's contribution: recompute every IK parameter of an arm from its pose, so
 * that the next IK edit starts exactly where the pose is and nothing jumps. Run it after every
 * FK edit (of any joint: the arm's, the fingers', the torso's, the collar's or the root's).
 *
 * The elevation comes from the decomposition M = R_t · R_y(δ) · R_s itself:
 *   R_y(δ) = R_t⁻¹ · M · R_s⁻¹,
 * which is a pure rotation about y by construction. (The paper's printed inversion trades the
 * s- and a-factors between the sides; it is not a y-rotation and would re-create the jump.)
 */
import type { ArmChain } from "./armChain.ts";
import type { ArmIk } from "./armIk.ts";
import { aimRotationScaled, alignRotationScaled, armLocalRotation, canonicalToWorld, forearmVectorPosed, shoulderFrame } from "./armGeometry.ts";
import type { BodyModel } from "./bodyModel.ts";
import { type FkData, localRotation } from "./forwardKinematics.ts";
import { quat, rotateVec3 } from "./math/quat.ts";
import { vec3 } from "./math/vec3.ts";
import type { Pose } from "./pose.ts";
import { assertArmSide } from "./armInput.ts";

const _shoulder = vec3();
const _b = vec3();
/** A0 and, at index 3, |A0| (see alignRotationScaled). */
const _a0 = new Float64Array(4);
/** t = M·A0 and, at index 3, its length (see aimRotationScaled). */
const _t = new Float64Array(4);
const _q = quat();
const _m = quat();
const _rs = quat();
const _rt = quat();

/**
 * Fills every IK parameter of `ik` from `pose` (articulator and mode are kept). Allocation-free.
 * As in the solve, rotations travel as quaternions: cos γ and sin γ come from FK's memoised
 * elbow rotation, R_s and R_t from half-angle forms, and only φs, θs, φa, θa and δ are angles —
 * 10 transcendental calls when FK has seen the pose (bench/core-transcendentals).
 */
export function recoverArm(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, ik: ArmIk): ArmIk {
  assertArmSide(chain, ik);
  const angles = pose.angles;
  const wristOffset = model.joints[chain.wrist].dofOffset;
  ik.wrist[0] = angles[wristOffset];
  ik.wrist[1] = angles[wristOffset + 1];
  ik.wrist[2] = angles[wristOffset + 2];
  const gamma = angles[model.joints[chain.elbow].dofOffset];
  ik.elbow = gamma;

  const collarRotation = shoulderFrame(model, chain, pose, data, _shoulder);
  forearmVectorPosed(model, chain, pose, data, ik, _b);

  // cos γ, sin γ from the elbow's local rotation (axis·sin(γ/2), cos(γ/2)), memoised by FK.
  const elbowJoint = model.joints[chain.elbow];
  let cg: number, sg: number;
  if (elbowJoint.dofs.length === 1 && elbowJoint.rotation !== "swingTwist") {
    const q = localRotation(model, pose, data, chain.elbow), a = elbowJoint.dofs[0].axis;
    const sh = q[0] * a[0] + q[1] * a[1] + q[2] * a[2], ch = q[3];
    cg = ch * ch - sh * sh;
    sg = 2 * sh * ch;
  } else {
    cg = Math.cos(gamma);
    sg = Math.sin(gamma);
  }
  const bx = _b[0], by = _b[1], bz = _b[2];
  const a0y = cg * by + sg * bz, a0z = chain.upperArm - sg * by + cg * bz;
  _a0[0] = bx;
  _a0[1] = a0y;
  _a0[2] = a0z;
  // |t| = |M·A0| = |A0|: one square root for both.
  const dd = bx * bx + a0y * a0y + a0z * a0z;
  const d = dd > 1e-280 && dd < 1e280 ? Math.sqrt(dd) : Math.hypot(bx, a0y, a0z); // hypot3, written out: no boxed doubles
  _a0[3] = d;
  alignRotationScaled(_a0, ik, _rs);

  // M = K⁻¹ · q · G⁻¹ from the shoulder's own rotation q.
  armLocalRotation(model, chain, pose, data, chain.shoulder, _q);
  // (multiplyConjQuat then multiplyQuatConj written out, the same operations: called, V8 kept
  // them out of line, as in the solve)
  {
    const k = chain.canonical, g = chain.childToCanonical;
    let ax = -k[0], ay = -k[1], az = -k[2], aw = k[3];
    let bx = _q[0], by = _q[1], bz = _q[2], bw = _q[3];
    const x = aw * bx + ax * bw + ay * bz - az * by;
    const y = aw * by - ax * bz + ay * bw + az * bx;
    const z = aw * bz + ax * by - ay * bx + az * bw;
    const w = aw * bw - ax * bx - ay * by - az * bz;
    ax = x; ay = y; az = z; aw = w;
    bx = -g[0]; by = -g[1]; bz = -g[2]; bw = g[3];
    _m[0] = aw * bx + ax * bw + ay * bz - az * by;
    _m[1] = aw * by - ax * bz + ay * bw + az * bx;
    _m[2] = aw * bz + ax * by - ay * bx + az * bw;
    _m[3] = aw * bw - ax * bx - ay * by - az * bz;
  }

  rotateVec3(_t, _m, _a0); // t = M · A0
  _t[3] = d;
  aimRotationScaled(_t, ik, _rt);

  // R_y(δ) = R_t⁻¹ · M · R_s⁻¹, up to the positive factor R_s carries (δ and the residual do not
  // depend on it).
  let rx: number, ry: number, rz: number, rw: number;
  {
    let ax = -_rt[0], ay = -_rt[1], az = -_rt[2], aw = _rt[3];
    let bx = _m[0], by = _m[1], bz = _m[2], bw = _m[3];
    const x = aw * bx + ax * bw + ay * bz - az * by;
    const y = aw * by - ax * bz + ay * bw + az * bx;
    const z = aw * bz + ax * by - ay * bx + az * bw;
    const w = aw * bw - ax * bx - ay * by - az * bz;
    ax = x; ay = y; az = z; aw = w;
    bx = -_rs[0]; by = -_rs[1]; bz = -_rs[2]; bw = _rs[3];
    rx = aw * bx + ax * bw + ay * bz - az * by;
    ry = aw * by - ax * bz + ay * bw + az * bx;
    rz = aw * bz + ax * by - ay * bx + az * bw;
    rw = aw * bw - ax * bx - ay * by - az * bz;
  }
  const sign = rw < 0 ? -1 : 1;
  const delta = 2 * Math.atan2(sign * ry, sign * rw);
  ik.elevation = -delta;
  const off2 = rx * rx + rz * rz, all2 = off2 + ry * ry + rw * rw;
  ik.elevationResidual = all2 > 0 ? Math.sqrt(off2 / all2) : 0;

  canonicalToWorld(chain, collarRotation, _shoulder, _t, ik.target);
  ik.status = "ok";
  ik.distance = 0;
  return ik;
}
