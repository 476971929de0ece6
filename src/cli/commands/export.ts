/**
 * `export --format bvh|glb|vrma`: a project on stdin → a BVH file (text), a .glb or a VRM Animation (.vrma, binary) on stdout,
 * sampled at the project's frame rate (or `--fps`); a pose document on stdin → a one-frame file.
 * As a JSON request (no `--format`):
 * `{ "project", "fps"? }` → `{ "bvh": "<file text>" }`; glTF is binary, so only `--format glb`.
 */
import { z } from "zod";
import { exportBvh } from "../../formats/bvh/bvhExport.ts";
import { clipFromProject } from "../../formats/bvh/projectClip.ts";
import { exportGlb } from "../../formats/gltf/glbExport.ts";
import { exportVrma } from "../../formats/vrma/vrmaExport.ts";
import { exportOntoAvatar } from "./avatarExport.ts";
import { type BodyModel, createBodyModel } from "../../core/index.ts";
import { type MotionClip, singleFrameClip } from "../../formats/bvh/motionClip.ts";
import { readPose } from "../../formats/poseDocument.ts";
import { parseProject, projectFromJson } from "../../formats/projectDocument.ts";
import { DocumentError } from "../../formats/documentError.ts";
import { RequestError } from "../requestError.ts";
import { modelContext } from "../modelContext.ts";
import { avatarField, parseRequest, requirePresent } from "../requestFields.ts";
import type { Command } from "./command.ts";

const FORMATS = ["bvh", "glb", "vrma"] as const;

/** A pose document (it has `joints` or `root` and no `version`), or null for anything else. */
function poseInput(text: string): unknown {
  try {
    const value: unknown = JSON.parse(text);
    if (value === null || typeof value !== "object" || Array.isArray(value) || "version" in value) return null;
    return "joints" in value || "root" in value ? value : null;
  } catch {
    return null;
  }
}

/** Runs `fn`, reporting a bad document as a RequestError on its field (under `prefix`). */
export function readProject<T>(fn: () => T, prefix: string): T {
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
  summary: '--format bvh|glb|vrma [--fps n] [--avatar file]: project (or pose) on stdin → BVH text / .glb / .vrma bytes on stdout ({ "project" } → { "bvh" } as JSON)',
  options: ["format", "fps", "avatar"],
  run(request) {
    const req = parseRequest({ project: z.unknown().optional(), fps: z.number().int().min(1).max(240).optional(), avatar: avatarField }, 'an export request { "project", "fps"?, "avatar"? }', request);
    const on = req.avatar === undefined ? {} : { model: modelContext(undefined, req.avatar).model };
    const p = readProject(() => projectFromJson(requirePresent(req.project, "project", "a project document"), on), "project");
    return { bvh: exportBvh(p.model, clipFromProject(p, req.fps)) };
  },
  async stream(input, options) {
    const format = options.format;
    if (!FORMATS.includes(format as (typeof FORMATS)[number])) throw new RequestError("--format", `expected bvh, glb or vrma, got "${format ?? ""}"`);
    const fps = fpsOption(options.fps);
    const pose = poseInput(input);
    if (options.avatar !== undefined) return exportOntoAvatar(format as (typeof FORMATS)[number], input, pose, options.avatar, fps, (fn) => readProject(fn, ""));
    let model: BodyModel, clip: MotionClip;
    const avatarModel = options.avatar === undefined ? undefined : modelContext(undefined, options.avatar).model;
    if (pose) {
      const m = avatarModel ?? createBodyModel();
      model = m;
      clip = singleFrameClip(readProject(() => readPose(m, pose, "pose"), ""), fps);
    } else {
      const p = readProject(() => parseProject(input, avatarModel ? { model: avatarModel } : {}), "");
      model = p.model;
      clip = clipFromProject(p, fps);
    }
    if (format === "vrma") return new Uint8Array(await exportVrma(model, clip));
    return format === "bvh" ? exportBvh(model, clip) : new Uint8Array(await exportGlb(model, clip));
  },
};
