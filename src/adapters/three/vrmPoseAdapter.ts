/**
 * Elbowroom poses on a VRM avatar (@pixiv/three-vrm), through its normalized humanoid bones:
 * three-vrm gives every avatar, VRM 0.x or 1.0, a normalized rig in T-pose with world-aligned
 * bone frames, and copies it onto the avatar's own bones in `vrm.update(delta)` (or
 * `vrm.humanoid.update()`), whatever their rest pose and axes. The model's bone names are VRM 1.0
 * names, so the mapping is one to one; the normalized rig's facing (VRM 0.x avatars face −Z
 * unless turned with `VRMUtils.rotateVRM0`) and size are measured like any other character's.
 */
import type { VRMHumanBoneName, VRMHumanoid } from "@pixiv/three-vrm";
import { type BodyModel, boneNames } from "../../core/index.ts";
import { type HumanoidBones, HumanoidPoseAdapter } from "./humanoidPoseAdapter.ts";

/** An adapter driving `vrm.humanoid`'s normalized bones (which it first resets to their rest). */
export function createVrmPoseAdapter(model: BodyModel, vrm: { readonly humanoid: VRMHumanoid }): HumanoidPoseAdapter {
  vrm.humanoid.resetNormalizedPose();
  const bones: HumanoidBones = {};
  for (const name of boneNames) {
    const node = vrm.humanoid.getNormalizedBoneNode(name as VRMHumanBoneName);
    if (node) bones[name] = node;
  }
  return new HumanoidPoseAdapter(model, bones);
}
