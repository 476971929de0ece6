/** A project's animation as frames of core poses at the project's frame rate or a given one. */
import { type Frame, sampleAnimation } from "../animation/index.ts";
import type { Project } from "./projectDocument.ts";

export function sampleProject(project: Project, fps: number = project.fps): Frame[] {
  return sampleAnimation(project.animation, fps);
}
