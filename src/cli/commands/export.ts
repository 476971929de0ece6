/**
 * `export --format bvh|glb|vrma`: a project on stdin → a BVH file (text), a .glb or a VRM Animation (.vrma, binary) on stdout,
 * sampled at the project's frame rate (or `--fps`); a pose document on stdin → a one-frame file.
 * As a JSON request (no `--format`):
 * `{ "project", "fps"? }` → `{ "bvh": "<file text>" }`; glTF is binary, so only `--format glb`.
 */
import { z } from "zod";
import { bvhChunks, clipFrames, exportBvh } from "../../formats/bvh/bvhExport.ts";
import { clipFromProject, projectFrames } from "../../formats/bvh/projectClip.ts";
import { projectFrameCount } from "../../formats/sampleProject.ts";
import { INPUT_BOUNDS, assertFrameCount } from "../../formats/inputBounds.ts";
import type { Project } from "../../formats/projectDocument.ts";
import type { FaceClip } from "../../formats/gltf/faceMorphs.ts";
import { sampleFaceFrames } from "../../formats/sampleFace.ts";
import { faceKeyCount } from "../../animation/index.ts";
import type { VrmaLookAt } from "../../formats/vrma/vrmaExport.ts";
import { vrmaLookAt } from "../../formats/vrma/vrmaGaze.ts";
import { vrmaExpressionWeights } from "../../formats/vrma/vrmaExpressions.ts";
import { type BodyModel, createBodyModel } from "../../core/index.ts";
import { type MotionClip, singleFrameClip } from "../../formats/bvh/motionClip.ts";
import { readPose } from "../../formats/poseDocument.ts";
import { parseProject, projectFromJson } from "../../formats/projectDocument.ts";
import { FieldError, quoteName } from "../../core/fieldError.ts";
import { RequestError } from "../requestError.ts";
import { modelContext } from "../modelContext.ts";
import { playbackCollisionsField, playbackCollisionsOption, playbackOptions } from "../playbackCollisions.ts";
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
    if (!(e instanceof FieldError)) throw e;
    throw prefix === "" || e.field === "project" ? (prefix === "" ? e : new FieldError(prefix, e.problem)) : e.under(prefix);
  }
}

/**
 * The frame count of exporting `project` at `fps`, checked against `limit` before any frame is
 * sampled. The field named is the one to change: `fps` (or `--fps`) when given, else the project.
 */
function checkedFrames(project: Project, fps: number | undefined, limit: number, fpsField: string): number {
  const rate = fps ?? project.fps;
  const count = projectFrameCount(project, rate);
  assertFrameCount(count, limit, fps === undefined ? "project" : fpsField, `the export (${(count - 1) / rate} s at ${rate} fps)`);
  return count;
}

function fpsOption(text: string | undefined): number | undefined {
  if (text === undefined) return undefined;
  // Decimal digits only: Number() would also read "0x10" as 16 and "" as 0.
  const fps = /^[0-9]{1,3}$/.test(text) ? Number(text) : Number.NaN;
  if (!Number.isInteger(fps) || fps < 1 || fps > 240) throw new RequestError("--fps", `expected a whole number of frames per second from 1 to 240, got ${quoteName(text)}`);
  return fps;
}

export const exportCommand: Command = {
  summary: '--format bvh|glb|vrma [--fps n] [--avatar file] [--collisions avoid|ignore]: project (or pose) on stdin → BVH text / .glb / .vrma bytes on stdout ({ "project" } → { "bvh" } as JSON)',
  options: ["format", "fps", "avatar", "collisions"],
  run(request) {
    const req = parseRequest({ project: z.unknown().optional(), fps: z.number().int().min(1).max(240).optional(), avatar: avatarField, collisions: playbackCollisionsField }, 'an export request { "project", "fps"?, "avatar"?, "collisions"? }', request);
    const on = req.avatar === undefined ? {} : { model: modelContext(undefined, req.avatar).model };
    const p = readProject(() => projectFromJson(requirePresent(req.project, "project", "a project document"), on), "project");
    checkedFrames(p, req.fps, INPUT_BOUNDS.wholeExportFrames, "fps");
    return { bvh: exportBvh(p.model, clipFromProject(p, req.fps, playbackOptions(req.collisions))) };
  },
  async stream(input, options) {
    const format = options.format;
    if (!FORMATS.includes(format as (typeof FORMATS)[number])) throw new RequestError("--format", `expected bvh, glb or vrma, got ${quoteName(format ?? "")}`);
    const fps = fpsOption(options.fps);
    const playback = playbackOptions(playbackCollisionsOption(options.collisions));
    const pose = poseInput(input);
    if (options.avatar !== undefined) {
      // On an avatar's own skeleton: three.js is needed (a peer dependency), loaded only then.
      const { exportOntoAvatar } = await import("./avatarExport.ts");
      return exportOntoAvatar(format as (typeof FORMATS)[number], input, pose, options.avatar, fps, (fn) => readProject(fn, ""), playback);
    }
    let model: BodyModel, clip: MotionClip;
    const avatarModel = options.avatar === undefined ? undefined : modelContext(undefined, options.avatar).model;
    let face: FaceClip | undefined;
    let expressions: Record<string, Float64Array> | undefined;
    let lookAt: VrmaLookAt | null = null;
    if (pose) {
      const m = avatarModel ?? createBodyModel();
      model = m;
      clip = singleFrameClip(readProject(() => readPose(m, pose, "pose"), ""), fps);
    } else {
      const p = readProject(() => parseProject(input, avatarModel ? { model: avatarModel } : {}), "");
      if (format === "bvh") {
        // Streamed: one pose at a time, a chunk of text at a time, so an hour at 240 fps fits.
        checkedFrames(p, fps, INPUT_BOUNDS.bvhExportFrames, "--fps");
        return bvhChunks(p.model, projectFrames(p, fps, playback));
      }
      checkedFrames(p, fps, INPUT_BOUNDS.wholeExportFrames, "--fps");
      model = p.model;
      clip = clipFromProject(p, fps, playback);
      if (format === "glb" && faceKeyCount(p.face) > 0) {
        const { faceClipFromSamples } = await import("../../formats/gltf/faceMorphs.ts"); // three.js, loaded only for glb
        face = faceClipFromSamples(sampleFaceFrames(p, clip.fps), clip.fps);
      }
      if (format === "vrma") expressions = vrmaExpressionWeights(p, clip);
      if (format === "vrma") lookAt = vrmaLookAt(p, clip);
    }
    if (format === "bvh") return bvhChunks(model, clipFrames(clip));
    if (format === "vrma") {
      const { exportVrma } = await import("../../formats/vrma/vrmaExport.ts");
      return new Uint8Array(await exportVrma(model, clip, { ...(expressions ? { expressions } : {}), ...(lookAt ? { lookAt } : {}) }));
    }
    // glTF export needs three.js (a peer dependency of the package): loaded only when asked for.
    const { exportGlb } = await import("../../formats/gltf/glbExport.ts");
    return new Uint8Array(await exportGlb(model, clip, face));
  },
};
