/**
 * Elbowroom poses as three-vrm `VRMPose` objects and back, for `vrm.humanoid.setNormalizedPose`
 * / `getNormalizedPose`. Both describe rotations relative to a T-pose whose bone frames are
 * aligned with the world, so a joint's local rotation *is* the VRMPose rotation of its bone (the
 * model's names are the VRM 1.0 names); only the facing differs between VRM versions: VRM 1.0
 * avatars face +Z like the model, VRM 0.x avatars face −Z (unless turned with
 * `VRMUtils.rotateVRM0`), which is the model turned half a turn about Y.
 *
 * The hips' position is written as the offset from the model's rest hips, in metres times
 * `scale` (the avatar's size against the model's); for an avatar of another build, prefer
 * `createVrmPoseAdapter`, which measures the avatar.
 */
import type { VRMHumanBoneName, VRMPose } from "@pixiv/three-vrm";
import { type BodyModel, type Pose, type Quat, createPose, jointRotation, multiplyConjQuat, multiplyQuat, quat } from "../../core/index.ts";
import { jointAngles } from "../../core/jointAngles.ts";
import { FieldError } from "../../core/fieldError.ts";

export interface VrmPoseOptions {
  /** Which way the avatar faces: "+z" (VRM 1.0, default) or "-z" (VRM 0.x). */
  readonly facing?: "+z" | "-z";
  /** Avatar size per model size, for the hips' position (default 1). */
  readonly scale?: number;
}

/** Half a turn about Y: x and z change sign in vectors and in a rotation's axis. */
function turn(v: number[], facing: "+z" | "-z"): number[] {
  if (facing === "+z") return v;
  return v.length === 4 ? [-v[0], v[1], -v[2], v[3]] : [-v[0], v[1], -v[2]];
}

function options(o: VrmPoseOptions): { facing: "+z" | "-z"; scale: number } {
  const facing = o.facing ?? "+z";
  if (facing !== "+z" && facing !== "-z") throw new FieldError("facing", `expected "+z" or "-z", got ${JSON.stringify(facing)}`);
  const scale = o.scale ?? 1;
  if (!(scale > 0) || !Number.isFinite(scale)) throw new FieldError("scale", `expected a positive number, got ${String(scale)}`);
  return { facing, scale };
}

/** The pose as a VRMPose of every bone (rotations relative to the T-pose, hips position offset). */
export function vrmPoseFromPose(model: BodyModel, pose: Pose, opts: VrmPoseOptions = {}): VRMPose {
  const { facing, scale } = options(opts);
  const out: VRMPose = {};
  const q = quat();
  for (const joint of model.joints) {
    jointRotation(q, joint, pose.angles);
    if (joint.parent < 0) multiplyQuat(q, pose.rootRotation, q);
    out[joint.name as VRMHumanBoneName] = { rotation: turn([q[0], q[1], q[2], q[3]], facing) as [number, number, number, number] };
  }
  const rest = model.joints[0].offset, p = pose.rootPosition;
  out.hips!.position = turn([(p[0] - rest[0]) * scale, (p[1] - rest[1]) * scale, (p[2] - rest[2]) * scale], facing) as [number, number, number];
  return out;
}

/**
 * A VRMPose as a pose of the model: bones it lacks at rest, rotations a joint cannot make
 * projected onto the nearest it can (`jointAngles`); returns the pose and the largest angle
 * projected away.
 */
export function poseFromVrmPose(model: BodyModel, vrmPose: VRMPose, opts: VrmPoseOptions = {}, out: Pose = createPose(model)): { pose: Pose; projection: number } {
  const { facing, scale } = options(opts);
  // The world rotations the VRMPose asks for, and those the model's joints make of them: each
  // joint is solved against its parent as made, so what one cannot make the next can.
  const wanted: Quat[] = model.joints.map(() => quat());
  const made: Quat[] = model.joints.map(() => quat());
  const local = quat();
  let projection = 0;
  out.angles.fill(0);
  for (const joint of model.joints) {
    const r = vrmPose[joint.name as VRMHumanBoneName]?.rotation;
    if (r && (r.length !== 4 || r.some((v) => !Number.isFinite(v)))) throw new FieldError(`${joint.name}.rotation`, "expected a quaternion [x, y, z, w] of finite numbers");
    local.set(r ? turn(r, facing) : [0, 0, 0, 1]);
    if (joint.parent < 0) {
      out.rootRotation.set(local);
      wanted[joint.index].set(local);
      made[joint.index].set(local);
      continue;
    }
    multiplyQuat(wanted[joint.index], wanted[joint.parent], local);
    multiplyConjQuat(local, made[joint.parent], wanted[joint.index]);
    projection = Math.max(projection, jointAngles(out.angles, joint, local));
    jointRotation(local, joint, out.angles);
    multiplyQuat(made[joint.index], made[joint.parent], local);
  }
  const rest = model.joints[0].offset;
  const d = vrmPose.hips?.position ? turn(vrmPose.hips.position, facing) : [0, 0, 0];
  for (let c = 0; c < 3; c++) out.rootPosition[c] = rest[c] + d[c] / scale;
  return { pose: out, projection };
}
