/**
 * Elbowroom poses on the user's avatar as read by `readAvatar`: a `HumanoidPoseAdapter` on the
 * file's own (raw) bones, aligned with the avatar's model exactly — its frame is the file's
 * facing turn (and wherever the app has placed the avatar's scene), its corrections the joint
 * frames the model was measured with (`restFrames`) — so every bone is where the model's FK puts
 * its joint, in every pose, and the skinned mesh follows. Make it while the avatar is at rest
 * (as loaded). For VRM, drive the raw bones only: load with three-vrm's `autoUpdateHumanBones`
 * off (`readAvatar`'s default), or `vrm.update` copies the normalized rig's rest over them.
 */
import { Quaternion, Vector3 } from "three";
import type { AvatarFile } from "../../formats/avatar/avatarFile.ts";
import { HumanoidPoseAdapter } from "./humanoidPoseAdapter.ts";

export function createAvatarPoseAdapter(file: Pick<AvatarFile, "gltf" | "bones" | "facing" | "avatar">): HumanoidPoseAdapter {
  const scene = file.gltf.scene;
  scene.updateWorldMatrix(true, true);
  const placement = scene.getWorldQuaternion(new Quaternion());
  const scale = scene.getWorldScale(new Vector3());
  const facing = new Quaternion(file.facing[0], file.facing[1], file.facing[2], file.facing[3]);
  const frame = placement.multiply(facing.invert()); // model world → the avatar's place in the app's world
  return new HumanoidPoseAdapter(file.avatar.model, file.bones, { frame: frame.toArray(), scale: scale.x, corrections: file.avatar.restFrames });
}
