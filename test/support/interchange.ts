/** Shared pieces of the interchange tests (BVH, glTF, adapter): seeded clips and FK lookups. */
import fc from "fast-check";
import { type AnimationClip, AnimationMixer, LoopOnce, type Object3D } from "three";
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

/**
 * A three.js AnimationMixer playing `clip` once on `root`, posed at a time by `at(seconds)` —
 * the way an application would play a loaded file.
 */
export function player(root: Object3D, clip: AnimationClip): { at(seconds: number): void } {
  const mixer = new AnimationMixer(root);
  const action = mixer.clipAction(clip);
  action.setLoop(LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  return {
    at(seconds: number) {
      mixer.setTime(seconds);
      root.updateMatrixWorld(true);
    },
  };
}
