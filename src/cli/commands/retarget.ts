/**
 * `retarget`: `{ "project", "avatar"? | "model"? }` → `{ "project", "report" }`. The project's
 * animation is carried onto the new body in joint space and every arm key is solved again there
 * onto its contact or its body-relative goal (src/animation/retarget.ts). The new body is an
 * avatar file's measured model (`avatar`: a path to a .vrm, .glb or .gltf, read by `readAvatar`)
 * or a described one (`model`: `{ "stature"?, "proportions"? }`, as in a project's `model`).
 * `--lines` retargets a stream of such requests (an avatar file is read once per stream).
 */
import { readFile, stat } from "node:fs/promises";
import path from "node:path";
import { z } from "zod";
import type { BodyModel } from "../../core/index.ts";
import { AvatarError, MAX_AVATAR_BYTES, readAvatar } from "../../formats/avatar/avatarFile.ts";
import { projectFromJson, projectToJson } from "../../formats/projectDocument.ts";
import { retargetProject } from "../../formats/retargetProject.ts";
import { RequestError } from "../requestError.ts";
import { parseRequest, requirePresent } from "../requestFields.ts";
import type { Command } from "./command.ts";
import { readProject } from "./export.ts";

/** The body described by a request's `model` field, checked as a project's `model` is. */
function describedModel(spec: unknown): BodyModel {
  // A project document with only a model validates the field with the project's own schema.
  return readProject(() => projectFromJson({ version: 1, model: spec }), "").model;
}

/** Avatar models by path, size and modification time, so a `--lines` batch on one avatar reads it once. */
const avatarCache = new Map<string, BodyModel>();

/** Reads an avatar file (.vrm, .glb, .gltf) into its measured model; errors name the `avatar` field. */
export async function avatarModelFromFile(file: string): Promise<BodyModel> {
  let info;
  try {
    info = await stat(file);
  } catch (e) {
    throw new RequestError("avatar", `cannot read ${JSON.stringify(file)} (${(e as NodeJS.ErrnoException).code ?? (e as Error).message})`);
  }
  if (!info.isFile()) throw new RequestError("avatar", `${JSON.stringify(file)} is not a file`);
  if (info.size > MAX_AVATAR_BYTES) throw new RequestError("avatar", `${JSON.stringify(file)} is ${info.size} bytes, above the limit of ${MAX_AVATAR_BYTES}`);
  const key = `${path.resolve(file)}\u0000${info.size}\u0000${info.mtimeMs}`;
  const cached = avatarCache.get(key);
  if (cached) return cached;
  try {
    const avatar = await readAvatar(await readFile(file), path.basename(file));
    if (avatarCache.size >= 4) avatarCache.delete(avatarCache.keys().next().value!);
    avatarCache.set(key, avatar.avatar.model);
    return avatar.avatar.model;
  } catch (e) {
    if (e instanceof AvatarError) throw new RequestError("avatar", e.message);
    throw e;
  }
}

function parse(request: unknown) {
  return parseRequest(
    {
      project: z.unknown().optional(),
      avatar: z.string({ error: "expected the path of a .vrm, .glb or .gltf file" }).max(4096, { error: "expected a path of up to 4096 characters" }).optional(),
      model: z.unknown().optional(),
    },
    'a retarget request { "project", "avatar" | "model" }',
    request,
  );
}

function retarget(req: ReturnType<typeof parse>, target: () => BodyModel) {
  const project = readProject(() => projectFromJson(requirePresent(req.project, "project", "a project document")), "project");
  const out = retargetProject(project, target());
  return { project: projectToJson(out.project), report: out.report };
}

const NO_BODY = 'the new body: "avatar" (a .vrm/.glb file) or "model" { "stature"?, "proportions"? }';

export const retargetCommand: Command = {
  summary: '{ "project", "avatar" | "model" } → { "project", "report" }: the animation solved again on another body, contacts kept',
  run(request) {
    const req = parse(request);
    if (req.avatar !== undefined && req.model !== undefined) throw new RequestError("avatar", 'give either "avatar" (a file) or "model" (a described body), not both');
    if (req.avatar !== undefined) throw new RequestError("avatar", "an avatar file is read asynchronously: use runAsync (the CLI does)");
    return retarget(req, () => describedModel(requirePresent(req.model, "model", NO_BODY)));
  },
  async runAsync(request) {
    const req = parse(request);
    if (req.avatar === undefined || req.model !== undefined) return retargetCommand.run(request);
    requirePresent(req.project, "project", "a project document");
    const model = await avatarModelFromFile(req.avatar);
    return retarget(req, () => model);
  },
};
