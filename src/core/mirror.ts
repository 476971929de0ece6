/**
 * Left ↔ right mirroring through the sagittal plane x = 0 (S = diag(−1, 1, 1)).
 * Paired joints have mirrored DOF axes, so their angles swap unchanged; a centre joint's angle
 * keeps or flips its sign with its axis (`model.dofMirrorSign`).
 */
import type { BodyModel } from "./bodyModel.ts";
import type { Side } from "./boneNames.ts";
import { mirrorQuat } from "./math/quat.ts";
import type { Pose } from "./pose.ts";

const _angles = new Float64Array(1024);

/** out = the mirror image of `pose` (root included). `out` may be `pose`. */
export function mirrorPose(model: BodyModel, pose: Pose, out: Pose): Pose {
  const n = model.dofCount;
  const scratch = n <= _angles.length ? _angles : new Float64Array(n);
  for (let i = 0; i < n; i++) scratch[i] = model.dofMirrorSign[i] * pose.angles[model.dofMirrorIndex[i]];
  out.angles.set(scratch.subarray(0, n));
  out.rootPosition[0] = -pose.rootPosition[0];
  out.rootPosition[1] = pose.rootPosition[1];
  out.rootPosition[2] = pose.rootPosition[2];
  mirrorQuat(out.rootRotation, pose.rootRotation);
  return out;
}

/**
 * Copies the angles of one arm (collar, shoulder, elbow, wrist and fingers) onto the other, as
 * its mirror image; the rest of `pose` is untouched.
 */
export function copyArmToOther(model: BodyModel, pose: Pose, from: Side): Pose {
  for (const j of model.joints) {
    if (j.side !== from) continue;
    const m = model.joints[j.mirror];
    for (let k = 0; k < j.dofs.length; k++) pose.angles[m.dofOffset + k] = pose.angles[j.dofOffset + k];
  }
  return pose;
}
