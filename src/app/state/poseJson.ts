/** A pose as plain JSON in degrees — what the dev hook and the readouts show. */
import type { BodyModel } from "../../core/bodyModel.ts";
import type { Pose } from "../../core/pose.ts";

export interface PoseJson {
  rootPosition: [number, number, number];
  rootRotation: [number, number, number, number];
  /** joint name → DOF name → degrees. */
  joints: Record<string, Record<string, number>>;
}

export function poseToJson(model: BodyModel, pose: Pose): PoseJson {
  const joints: Record<string, Record<string, number>> = {};
  for (const j of model.joints) {
    if (j.dofs.length === 0) continue;
    const dofs: Record<string, number> = {};
    j.dofs.forEach((d, k) => (dofs[d.name] = (pose.angles[j.dofOffset + k] * 180) / Math.PI));
    joints[j.name] = dofs;
  }
  const p = pose.rootPosition, q = pose.rootRotation;
  return { rootPosition: [p[0], p[1], p[2]], rootRotation: [q[0], q[1], q[2], q[3]], joints };
}
