/** A project's animation as frames of core poses at the project's frame rate or a given one. */
import { type EvaluatorOptions, type Frame, animationDuration, faceDuration, frameCount, sampleAnimation } from "../animation/index.ts";
import type { Project } from "./projectDocument.ts";

/** The time of the project's last key, body or face, seconds. */
export function projectDuration(project: Project): number {
  return Math.max(animationDuration(project.animation), faceDuration(project.face));
}

/** How many frames `sampleProject` gives at `fps`: 0 to the last key, body or face. */
export function projectFrameCount(project: Project, fps: number = project.fps): number {
  return frameCount(project.animation, fps, projectDuration(project));
}

/** `options`: the evaluator's (default: collision avoidance on, as in playback). */
export function sampleProject(project: Project, fps: number = project.fps, options: EvaluatorOptions = {}): Frame[] {
  return sampleAnimation(project.animation, fps, projectDuration(project), options);
}
