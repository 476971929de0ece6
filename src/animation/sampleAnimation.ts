/**
 * Sampling an animation into uniformly spaced frames of core poses — what BVH export, the CLI's
 * `sample` and the tests consume. Frames start at 0 and run until the last key (a last frame
 * past it, when it does not fall on one, holds the last key's pose).
 */
import type { Pose } from "../core/pose.ts";
import { createPose } from "../core/pose.ts";
import { type Animation, animationDuration } from "./animation.ts";
import { type EvaluatorOptions, createEvaluator, evaluate } from "./evaluator.ts";
import { FieldError } from "../core/fieldError.ts";

export interface Frame {
  /** Seconds: frame index / fps. */
  readonly time: number;
  readonly pose: Pose;
  /**
   * The hand capsules resting on a contact at this frame (indices into the body's collision model,
   * `evaluator.avoidance.excused`): a penetration report of the frame leaves them out against the
   * body, as the timeline's marks do. Empty when no hand is on a contact.
   */
  readonly resting: readonly number[];
}

/**
 * Frames from 0 to the last key at `fps` (or to `duration` seconds, when the face tracks run
 * longer than the body's); tracks without keys stay at rest.
 */
export function frameCount(animation: Animation, fps: number, duration: number = animationDuration(animation)): number {
  if (!Number.isFinite(fps) || fps <= 0) throw new FieldError("fps", `expected frames per second above 0, got ${String(fps)}`);
  // The small slack keeps a duration that is a whole number of frames from gaining one by rounding.
  return Math.ceil(duration * fps - 1e-9) + 1;
}

/** `options`: the evaluator's (default: collision avoidance on, as in playback). */
export function sampleAnimation(animation: Animation, fps: number, duration: number = animationDuration(animation), options: EvaluatorOptions = {}): Frame[] {
  const count = frameCount(animation, fps, duration);
  const evaluator = createEvaluator(animation.model, options);
  const frames: Frame[] = [];
  for (let i = 0; i < count; i++) {
    const time = i / fps;
    const pose = evaluate(animation, time, createPose(animation.model), evaluator);
    const { left, right } = evaluator.avoidance.excused;
    frames.push({ time, pose, resting: [left, right].filter((i) => i >= 0) });
  }
  return frames;
}
