/**
 * `export --format bvh|glb`: a project on stdin → a BVH file (text) or a .glb (binary) on stdout,
 * sampled at the project's frame rate (or `--fps`). As a JSON request (no `--format`):
 * `{ "project", "fps"? }` → `{ "bvh": "<file text>" }`; glTF is binary, so only `--format glb`.
 */
import { z } from "zod";
import { exportBvh } from "../../formats/bvh/bvhExport.ts";
import { clipFromProject } from "../../formats/bvh/projectClip.ts";
import { exportGlb } from "../../formats/gltf/glbExport.ts";
import { type Project, parseProject, projectFromJson } from "../../formats/projectDocument.ts";
import { DocumentError } from "../../formats/documentError.ts";
import { RequestError } from "../requestError.ts";
import { parseRequest, requirePresent } from "../requestFields.ts";
import type { Command } from "./command.ts";

const FORMATS = ["bvh", "glb"] as const;

/** Runs `fn`, reporting a bad project document as a RequestError on its field (under `prefix`). */
export function readProject(fn: () => Project, prefix: string): Project {
  try {
    return fn();
  } catch (e) {
    if (!(e instanceof DocumentError)) throw e;
    const field = prefix === "" ? e.path : e.path === "project" ? prefix : `${prefix}.${e.path}`;
    throw new RequestError(field, e.message.slice(e.path.length + 2));
  }
}

function fpsOption(text: string | undefined): number | undefined {
  if (text === undefined) return undefined;
  const fps = Number(text);
  if (!Number.isInteger(fps) || fps < 1 || fps > 240) throw new RequestError("--fps", `expected a whole number of frames per second from 1 to 240, got "${text}"`);
  return fps;
}

export const exportCommand: Command = {
  summary: '--format bvh|glb [--fps n]: project on stdin → BVH text / .glb bytes on stdout ({ "project" } → { "bvh" } as JSON)',
  options: ["format", "fps"],
  run(request) {
    const req = parseRequest({ project: z.unknown().optional(), fps: z.number().int().min(1).max(240).optional() }, 'an export request { "project", "fps"? }', request);
    const p = readProject(() => projectFromJson(requirePresent(req.project, "project", "a project document")), "project");
    return { bvh: exportBvh(p.model, clipFromProject(p, req.fps)) };
  },
  async stream(input, options) {
    const format = options.format;
    if (!FORMATS.includes(format as (typeof FORMATS)[number])) throw new RequestError("--format", `expected bvh or glb, got "${format ?? ""}"`);
    const fps = fpsOption(options.fps);
    const p = readProject(() => parseProject(input), "");
    const clip = clipFromProject(p, fps);
    return format === "bvh" ? exportBvh(p.model, clip) : new Uint8Array(await exportGlb(p.model, clip));
  },
};
