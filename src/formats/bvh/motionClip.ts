/**
 * The neutral form of an animation for interchange: evenly spaced poses. BVH and glTF export
 * write one, BVH import reads one; the project document's keys are sampled into one (see
 * `projectClip.ts`).
 */
import type { Pose } from "../../core/index.ts";
import { FieldError } from "../../core/fieldError.ts";

export interface MotionClip {
  /** Frames per second, > 0. */
  readonly fps: number;
  /** One pose per frame, frame i at time i / fps seconds. */
  readonly frames: readonly Pose[];
}

/** The current pose as a one-frame clip. */
export function singleFrameClip(pose: Pose, fps = 30): MotionClip {
  return { fps, frames: [pose] };
}

/** Throws a RangeError naming the field when `clip` cannot be written out. */
export function assertClip(clip: MotionClip, dofCount: number): void {
  if (!(clip.fps > 0) || !Number.isFinite(clip.fps)) throw new FieldError("clip.fps", `expected a positive number, got ${String(clip.fps)}`);
  if (clip.frames.length === 0) throw new FieldError("clip.frames", "expected at least one frame, got none");
  clip.frames.forEach((f, i) => {
    if (f.angles.length !== dofCount) throw new FieldError(`clip.frames[${i}].angles`, `expected ${dofCount} angles, got ${f.angles.length}`);
    for (const [field, values] of [["angles", f.angles], ["rootPosition", f.rootPosition], ["rootRotation", f.rootRotation]] as const) {
      const k = values.findIndex((v) => !Number.isFinite(v));
      if (k >= 0) throw new FieldError(`clip.frames[${i}].${field}[${k}]`, `expected a finite number, got ${String(values[k])}`);
    }
  });
}
