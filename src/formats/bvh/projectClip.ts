/**
 * Between projects and clips. Export samples a project at its frame rate (or a given one).
 * Import keys every frame of a clip on every track ("body" keys at frame times): arm keys get
 * their IK parameters by recovery from the frame's pose (`keyPose` runs core `recoverArm`), so an
 * animator can change an imported arm's elevation or move its hand path and the rest stays put.
 */
import { createEvaluator, evaluate, frameCount, keyPose } from "../../animation/index.ts";
import { createBodyModel, createPose, resetPose } from "../../core/index.ts";
import type { FrameSource } from "./bvhExport.ts";
import { type Project, createProject } from "../projectDocument.ts";
import { sampleProject } from "../sampleProject.ts";
import { type BvhImportOptions, type BvhImportResult, importBvh } from "./bvhImport.ts";
import { parseBvh } from "./bvhParse.ts";
import type { MotionClip } from "./motionClip.ts";

/**
 * The project's frames at `fps`, evaluated one at a time into one pose (for streaming export):
 * frame i is the animation at i / fps, as `sampleProject` gives it.
 */
export function projectFrames(project: Project, fps: number = project.fps): FrameSource {
  const count = frameCount(project.animation, fps);
  const evaluator = createEvaluator(project.model);
  const pose = createPose(project.model);
  // Each frame starts from rest, as each of sampleProject's fresh poses does (the arm solve keeps
  // the elbow root nearest the pose's own, so a reused pose could pick another root).
  return { fps, count, frame: (i) => evaluate(project.animation, i / fps, resetPose(project.model, pose), evaluator) };
}

export function clipFromProject(project: Project, fps: number = project.fps): MotionClip {
  return { fps, frames: sampleProject(project, fps).map((f) => f.pose) };
}

/** A new project of a figure of `stature` with one key per track and frame of `clip`. */
export function projectFromClip(clip: MotionClip, stature?: number): Project {
  const project = createProject(stature);
  project.fps = clip.fps;
  clip.frames.forEach((pose, i) => keyPose(project.animation, { part: "body", time: i / clip.fps, pose }));
  return project;
}

/**
 * BVH file text → a new project retargeted onto a figure of `stature`, and the retargeting
 * report (mapping, missing and ignored joints, scale, projection). Throws a DocumentError naming
 * the line of a malformed file before anything is built.
 */
export function importBvhProject(text: string, options: BvhImportOptions & { readonly stature?: number } = {}): { project: Project; report: Omit<BvhImportResult, "clip"> } {
  const doc = parseBvh(text);
  const model = createBodyModel(options.stature === undefined ? {} : { stature: options.stature });
  const { clip, ...report } = importBvh(model, doc, options.scale === undefined ? {} : { scale: options.scale });
  return { project: projectFromClip(clip, model.stature), report };
}
