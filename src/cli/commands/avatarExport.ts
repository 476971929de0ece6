/**
 * `export --format glb|bvh|vrma --avatar <file>`: the project retargeted onto the avatar's
 * measured model (contacts kept, `retarget`'s report available from that command), then written
 * onto the avatar: glb — its own mesh and skeleton with the motion on its bones; bvh — its bone
 * names and rest pose; vrma — VRM Animation of the avatar's proportions (humanoid rotations are
 * relative to the T-pose, so any VRM plays it).
 */
import { readFile, stat } from "node:fs/promises";
import path from "node:path";
import { exportAvatarBvh, exportAvatarGlb } from "../../adapters/three/avatarAnimationExport.ts";
import { type AvatarFile, AvatarError, MAX_AVATAR_BYTES, readAvatar } from "../../formats/avatar/avatarFile.ts";
import { clipFromProject } from "../../formats/bvh/projectClip.ts";
import { parseProject } from "../../formats/projectDocument.ts";
import { retargetProject } from "../../formats/retargetProject.ts";
import { exportVrma } from "../../formats/vrma/vrmaExport.ts";
import { RequestError } from "../requestError.ts";

async function readAvatarFile(file: string): Promise<AvatarFile> {
  let size: number;
  try {
    const info = await stat(file);
    if (!info.isFile()) throw new RequestError("--avatar", `${JSON.stringify(file)} is not a file`);
    size = info.size;
  } catch (e) {
    if (e instanceof RequestError) throw e;
    throw new RequestError("--avatar", `cannot read ${JSON.stringify(file)} (${(e as NodeJS.ErrnoException).code ?? (e as Error).message})`);
  }
  if (size > MAX_AVATAR_BYTES) throw new RequestError("--avatar", `${JSON.stringify(file)} is ${size} bytes, above the limit of ${MAX_AVATAR_BYTES}`);
  try {
    return await readAvatar(await readFile(file), path.basename(file));
  } catch (e) {
    if (e instanceof AvatarError) throw new RequestError("--avatar", e.message);
    throw e;
  }
}

/** The project text `input` exported onto the avatar at `avatarPath` in `format`. `readProject` reports a bad project. */
export async function exportOntoAvatar(format: "bvh" | "glb" | "vrma", input: string, avatarPath: string, fps: number | undefined, readProject: <T>(fn: () => T) => T): Promise<string | Uint8Array> {
  if (avatarPath === "") throw new RequestError("--avatar", "expected the path of a .vrm, .glb or .gltf file");
  const project = readProject(() => parseProject(input));
  const file = await readAvatarFile(avatarPath);
  const onAvatar = retargetProject(project, file.avatar.model).project;
  const clip = clipFromProject(onAvatar, fps);
  if (format === "bvh") return exportAvatarBvh(file, clip);
  if (format === "glb") return new Uint8Array(await exportAvatarGlb(file, clip));
  return new Uint8Array(await exportVrma(file.avatar.model, clip));
}
