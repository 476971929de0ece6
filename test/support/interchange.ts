/** Shared pieces of the interchange tests (BVH, glTF, adapter): seeded clips and FK lookups. */
import fc from "fast-check";
import type { Bone, KeyframeTrack } from "three";
import { type BodyModel, type Pose, clonePose, createFkData, forwardKinematics } from "../../src/core/index.ts";
import type { MotionClip } from "../../src/formats/bvh/motionClip.ts";
import { poseArb } from "./arbitraries.ts";

/** `frames` random poses at 30 fps, drawn with `seed`. */
export function randomClip(model: BodyModel, seed: number, frames: number): MotionClip {
  return { fps: 30, frames: fc.sample(poseArb(model), { seed, numRuns: frames }).map((p: Pose) => clonePose(p)) };
}

/** World positions of every joint and landmark of each frame. */
export function fkFrames(model: BodyModel, clip: MotionClip): { joints: Float64Array[]; landmarks: Float64Array[] }[] {
  return clip.frames.map((pose) => {
    const fk = forwardKinematics(model, pose, createFkData(model));
    return { joints: fk.worldPosition.map((p) => p.slice()), landmarks: fk.landmarkPosition.map((p) => p.slice()) };
  });
}

/** Sets every bone of a three.js clip's tracks to keyframe `frame` (no interpolation). */
export function applyKeyframe(tracks: readonly KeyframeTrack[], bones: ReadonlyMap<string, Bone>, frame: number): void {
  for (const track of tracks) {
    const [name, property] = track.name.split(".");
    const bone = bones.get(name);
    if (!bone) continue;
    const size = track.getValueSize();
    const v = track.values.subarray(frame * size, (frame + 1) * size);
    if (property === "quaternion") bone.quaternion.set(v[0], v[1], v[2], v[3]);
    else if (property === "position") bone.position.set(v[0], v[1], v[2]);
  }
}
