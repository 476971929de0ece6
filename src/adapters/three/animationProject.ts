/**
 * .vrma and glTF animation files ↔ projects: export samples the project at its frame rate (or a
 * given one) into a clip; import keys every frame (`projectFromClip`, arm IK recovered) as BVH
 * import does, and a .vrma's look-at onto the gaze track (`gazeFromLookAt`).
 */
import { createBodyModel } from "../../core/index.ts";
import { projectFromClip } from "../../formats/bvh/projectClip.ts";
import type { Project } from "../../formats/projectDocument.ts";
import { type GazeImport, gazeFromLookAt } from "../../formats/vrma/vrmaGaze.ts";
import { type AnimationImportOptions, type AnimationImportResult, importGltfAnimation, importVrma } from "./animationImport.ts";

export async function importAnimationProject(
  format: "vrma" | "glb",
  bytes: Uint8Array,
  options: AnimationImportOptions & { readonly stature?: number } = {},
): Promise<{ project: Project; report: Omit<AnimationImportResult, "clip" | "lookAt"> & { readonly gaze?: GazeImport } }> {
  const model = createBodyModel(options.stature === undefined ? {} : { stature: options.stature });
  const result = format === "vrma" ? await importVrma(model, bytes, options) : await importGltfAnimation(model, bytes, options);
  const { clip, lookAt, ...report } = result;
  const project = projectFromClip(clip, model.stature);
  if (!lookAt) return { project, report };
  return { project, report: { ...report, gaze: gazeFromLookAt(project.model, clip, lookAt.yaw, lookAt.pitch, project.face) } };
}
