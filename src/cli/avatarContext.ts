/**
 * The CLI on the user's avatar: `"avatar": "<path>"` in a request, or `--avatar <path>` for
 * every request. Reading a file is asynchronous (GLTFLoader) and commands are not, so `main`
 * loads each avatar a request names first (`loadAvatarContext`) and the command then finds its
 * model here (`avatarContext`). Each file is read once per process and kept (a `--lines` stream
 * of thousands of poses on one avatar reads it once).
 */
import { readFile, stat } from "node:fs/promises";
import { resolve } from "node:path";
import { createArmChain, createFkData } from "../core/index.ts";
import type { AvatarFile } from "../formats/avatar/index.ts";
import type { ModelContext } from "./modelContext.ts";
import { RequestError } from "./requestError.ts";

export interface AvatarContext extends ModelContext {
  readonly file: AvatarFile;
}

/** Avatars kept at once. */
const CACHE_SIZE = 4;
const loaded = new Map<string, AvatarContext>();

/** Reads the avatar at `path` (relative to the working directory) unless it is already loaded. */
export async function loadAvatarContext(path: string, field = "avatar"): Promise<AvatarContext> {
  const key = resolve(path);
  const have = loaded.get(key);
  if (have) return have;
  if (path.length === 0 || path.length > 4096) throw new RequestError(field, "expected the path of a .vrm, .glb or .gltf file");
  // Reading avatars needs three.js (a peer dependency of the package): loaded only when asked for.
  const { AvatarError, MAX_AVATAR_BYTES, readAvatar } = await import("../formats/avatar/index.ts");
  let bytes: Uint8Array;
  try {
    const info = await stat(key);
    if (!info.isFile()) throw new RequestError(field, `${path} is not a file`);
    if (info.size > MAX_AVATAR_BYTES) throw new RequestError(field, `${path} is too large: ${(info.size / 2 ** 20).toFixed(1)} MiB, the limit is ${MAX_AVATAR_BYTES / 2 ** 20} MiB`);
    bytes = await readFile(key);
  } catch (e) {
    if (e instanceof RequestError) throw e;
    throw new RequestError(field, `cannot read ${path} (${(e as NodeJS.ErrnoException).code ?? (e as Error).message})`);
  }
  let file: AvatarFile;
  try {
    file = await readAvatar(bytes, path);
  } catch (e) {
    if (e instanceof AvatarError) throw new RequestError(field, e.message.replace(/^avatar /, ""));
    throw e;
  }
  const model = file.avatar.model;
  const context: AvatarContext = { model, fk: createFkData(model), chains: { left: createArmChain(model, "left"), right: createArmChain(model, "right") }, file };
  if (loaded.size >= CACHE_SIZE) loaded.delete(loaded.keys().next().value!);
  loaded.set(key, context);
  return context;
}

/** The context of an avatar `main` has loaded for this request. */
export function avatarContext(path: string): AvatarContext {
  const context = loaded.get(resolve(path));
  if (!context) throw new Error(`internal error: avatar ${path} was not loaded before the command ran`);
  return context;
}
