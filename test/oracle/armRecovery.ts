// FROZEN ORACLE — do not edit. A verbatim copy of src/core/armRecovery.ts at commit 7aaf815 (before the
// issue 17 optimisation), imports redirected: test/armOracle.test.ts checks that the live solver and
// recovery agree with it within 1e-12. Delete this folder once issue 17's rewrite has landed.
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
import type { ArmChain } from "../../src/core/armChain.ts";
import type { ArmIk } from "../../src/core/armIk.ts";
import { TINY, aimRotation, armLocalRotation, alignRotation, articulatorAtRest, canonicalToWorld, forearmVector, shoulderFrame } from "./armGeometry.ts";
import type { BodyModel } from "../../src/core/bodyModel.ts";
import type { FkData } from "./forwardKinematics.ts";
import { multiplyConjQuat, multiplyQuatConj, quat, rotateVec3 } from "./math/quat.ts";
import { vec3 } from "./math/vec3.ts";
import type { Pose } from "../../src/core/pose.ts";
import { hypot2, hypot3 } from "./math/hypot.ts";
import { assertArmSide } from "../../src/core/armInput.ts";

const _shoulder = vec3();
const _b = vec3();
const _a0 = vec3();
const _t = vec3();
const _dir = vec3();
const _q = quat();
const _m = quat();
const _rs = quat();
const _rt = quat();
const _r = quat();
const Y_AXIS = vec3(0, 1, 0);

/** Fills every IK parameter of `ik` from `pose` (articulator and mode are kept). Allocation-free. */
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
  forearmVector(model, chain, pose, data, ik, _b);
  articulatorAtRest(chain, _b, gamma, _a0);
  alignRotation(_a0, ik, _rs);

  // M = K⁻¹ · q · G⁻¹ from the shoulder's own rotation q.
  armLocalRotation(model, chain, pose, data, chain.shoulder, _q);
  multiplyConjQuat(_m, chain.canonical, _q);
  multiplyQuatConj(_m, _m, chain.childToCanonical);

  rotateVec3(_t, _m, _a0); // t = M · A0
  const d = hypot3(_t[0], _t[1], _t[2]);
  if (d > TINY) {
    _dir[0] = _t[0] / d;
    _dir[1] = _t[1] / d;
    _dir[2] = _t[2] / d;
  } else {
    rotateVec3(_dir, ik.aim, Y_AXIS); // articulator at the shoulder: the aim is free, keep it
  }
  aimRotation(_dir, ik.mode, ik, _rt);

  // R_y(δ) = R_t⁻¹ · M · R_s⁻¹
  multiplyConjQuat(_r, _rt, _m);
  multiplyQuatConj(_r, _r, _rs);
  const sign = _r[3] < 0 ? -1 : 1;
  const delta = 2 * Math.atan2(sign * _r[1], sign * _r[3]);
  ik.elevation = -delta;
  ik.elevationResidual = hypot2(_r[0], _r[2]);

  canonicalToWorld(chain, collarRotation, _shoulder, _t, ik.target);
  ik.status = "ok";
  ik.distance = 0;
  return ik;
}

