/**
 * Per-pose data: the root placement and every joint angle (radians, in `JointDef.dofOffset`
 * order). Plain typed arrays, so a pose is cheap to copy and allocates nothing to change.
 */
import type { BodyModel } from "./bodyModel.ts";
import type { BoneName } from "./boneNames.ts";
import { type Quat, quat } from "./math/quat.ts";
import { type Vec3, vec3 } from "./math/vec3.ts";
import { FieldError, quoteName } from "./fieldError.ts";

export interface Pose {
  /** World position of the hips. */
  readonly rootPosition: Vec3;
  /** World rotation of the hips, a unit quaternion [x, y, z, w]. */
  readonly rootRotation: Quat;
  /** Joint angles in radians. */
  readonly angles: Float64Array;
}

/** The rest pose: hips at their rest height, every angle zero (a T-pose). */
export function createPose(model: BodyModel): Pose {
  const hips = model.joints[0].offset;
  return { rootPosition: vec3(hips[0], hips[1], hips[2]), rootRotation: quat(), angles: new Float64Array(model.dofCount) };
}

export function copyPose(out: Pose, a: Pose): Pose {
  out.rootPosition.set(a.rootPosition);
  out.rootRotation.set(a.rootRotation);
  out.angles.set(a.angles);
  return out;
}

export function clonePose(a: Pose): Pose {
  return { rootPosition: a.rootPosition.slice(), rootRotation: a.rootRotation.slice(), angles: a.angles.slice() };
}

export function resetPose(model: BodyModel, out: Pose): Pose {
  return copyPose(out, createPose(model));
}

/** Index in `Pose.angles` of a joint's DOF, by names; throws naming what is unknown. */
export function dofIndex(model: BodyModel, joint: BoneName, dofName: string): number {
  const j = model.joints[model.jointIndex[joint]];
  if (!j) throw new FieldError("joint", `unknown joint ${quoteName(joint)}`);
  const k = j.dofs.findIndex((d) => d.name === dofName);
  if (k < 0) throw new FieldError(joint, `no DOF ${quoteName(dofName)} (has ${j.dofs.map((d) => d.name).join(", ") || "none"})`);
  return j.dofOffset + k;
}

export function getAngle(model: BodyModel, pose: Pose, joint: BoneName, dofName: string): number {
  return pose.angles[dofIndex(model, joint, dofName)];
}

export function setAngle(model: BodyModel, pose: Pose, joint: BoneName, dofName: string, radians: number): void {
  pose.angles[dofIndex(model, joint, dofName)] = radians;
}

/** The largest absolute difference between two poses' angles, radians. */
export function maxAngleDifference(a: Pose, b: Pose): number {
  let m = 0;
  for (let i = 0; i < a.angles.length; i++) m = Math.max(m, Math.abs(a.angles[i] - b.angles[i]));
  return m;
}
