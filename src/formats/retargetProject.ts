/**
 * A project carried onto another body model (another stature, other proportions, an avatar's
 * measured model) by `retargetAnimation`: the same settings, the animation solved again on the
 * new model, and the report. The source project is unchanged.
 */
import type { BodyModel } from "../core/index.ts";
import { type RetargetOptions, type RetargetReport, retargetAnimation } from "../animation/retarget.ts";
import type { Project } from "./projectDocument.ts";

export function retargetProject(project: Project, target: BodyModel, options: RetargetOptions = {}): { project: Project; report: RetargetReport } {
  const { animation, report } = retargetAnimation(project.animation, target, { fps: project.fps, ...options });
  const camera = { position: [...project.camera.position] as typeof project.camera.position, target: [...project.camera.target] as typeof project.camera.target, fov: project.camera.fov };
  return { project: { model: target, animation, fps: project.fps, camera, reference: { ...project.reference } }, report };
}
