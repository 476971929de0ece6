/**
 * A project carried onto another body model (another stature, other proportions, an avatar's
 * measured model) by `retargetAnimation`: the same settings, the animation solved again on the
 * new model, and the report. The source project is unchanged.
 *
 * The avatar record (project field `avatar`) follows the new body: `onto.avatar` — the record of
 * the avatar file `target` was measured from — is what the result records; without it the
 * result records none, unless `target` is the source's own model (then its record stays). A
 * record of the old avatar on a project solved for another body would reopen on the wrong body.
 */
import type { BodyModel } from "../core/index.ts";
import { type RetargetOptions, type RetargetReport, retargetAnimation } from "../animation/retarget.ts";
import { allKeys } from "../animation/index.ts";
import { faceFromJson, faceToJson } from "./faceDocument.ts";
import type { Project } from "./projectDocument.ts";
import type { AvatarRecord } from "./avatarRecord.ts";

export function retargetProject(project: Project, target: BodyModel, options: RetargetOptions = {}, onto: { readonly avatar?: AvatarRecord } = {}): { project: Project; report: RetargetReport } {
  const { animation, report } = retargetAnimation(project.animation, target, { fps: project.fps, ...options });
  const camera = { position: [...project.camera.position] as typeof project.camera.position, target: [...project.camera.target] as typeof project.camera.target, fov: project.camera.fov };
  // The face goes through its document form, so gaze targets on landmarks resolve on the new model.
  const { face, markers } = faceFromJson(target, JSON.parse(JSON.stringify(faceToJson(project.face, project.markers))) as Parameters<typeof faceFromJson>[1], new Set(allKeys(animation).map((k) => k.id)));
  const out: Project = { model: target, animation, fps: project.fps, camera, reference: { ...project.reference }, face, markers };
  const avatar = onto.avatar ?? (target === project.model ? project.avatar : undefined);
  if (avatar) out.avatar = avatar;
  return { project: out, report };
}
