/**
 * `export --format glb|bvh|vrma --avatar <file>`: the project retargeted onto the avatar's
 * measured model (contacts kept, `retarget`'s report available from that command), then written
 * onto the avatar: glb — its own mesh and skeleton with the motion on its bones; bvh — its bone
 * names and rest pose; vrma — VRM Animation of the avatar's proportions, its rotations relative
 * to the avatar's own rest (a VRM's normalized bones start from it), so its bones land where the
 * model's FK puts them even where that rest is not an exact T-pose.
 */
import { exportAvatarBvh, exportAvatarGlb } from "../../adapters/three/avatarAnimationExport.ts";
import { clipFromProject } from "../../formats/bvh/projectClip.ts";
import { parseProject } from "../../formats/projectDocument.ts";
import { retargetProject } from "../../formats/retargetProject.ts";
import { exportVrma } from "../../formats/vrma/vrmaExport.ts";
import { vrmaExpressionWeights } from "../../formats/vrma/vrmaExpressions.ts";
import { singleFrameClip } from "../../formats/bvh/motionClip.ts";
import { readPose } from "../../formats/poseDocument.ts";
import { avatarContext } from "../avatarContext.ts";
import type { EvaluatorOptions } from "../../animation/index.ts";

/**
 * The project text `input` (or a pose document, `pose`) exported onto the avatar `main` has
 * loaded from `avatarPath`, in `format`. `readProject` reports a bad project or pose; `playback`:
 * the evaluator's options (`--collisions`).
 */
export async function exportOntoAvatar(format: "bvh" | "glb" | "vrma", input: string, pose: unknown, avatarPath: string, fps: number | undefined, readProject: <T>(fn: () => T) => T, playback: EvaluatorOptions = {}): Promise<string | Uint8Array> {
  const file = avatarContext(avatarPath).file;
  const model = file.avatar.model;
  const project = pose !== null ? null : retargetProject(readProject(() => parseProject(input)), model).project;
  const clip = project === null ? singleFrameClip(readProject(() => readPose(model, pose, "pose")), fps) : clipFromProject(project, fps, playback);
  if (format === "bvh") return exportAvatarBvh(file, clip);
  if (format === "glb") return new Uint8Array(await exportAvatarGlb(file, clip));
  // Rotations relative to the avatar's own rest: what its normalized bones start from. The face's
  // expressions go by name, as on elbowroom's skeleton. Look-at is not written onto an avatar yet:
  // the gaze would need correcting for the avatar's head at rest (docs/interchange.md).
  const expressions = project === null ? undefined : vrmaExpressionWeights(project, clip);
  return new Uint8Array(await exportVrma(file.avatar.model, clip, { rest: file.avatar.restPose, ...(expressions ? { expressions } : {}) }));
}
