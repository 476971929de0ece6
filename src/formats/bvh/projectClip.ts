/**
 * Between projects and clips. Export samples a project at its frame rate (or a given one).
 * `projectFromClip` keys every frame of a clip on every track ("body" keys at frame times), and
 * `importBvhProject` then reduces them (`simplifyKeys`); arm keys get
 * their IK parameters by recovery from the frame's pose (`keyPose` runs core `recoverArm`), so an
 * animator can change an imported arm's elevation or move its hand path and the rest stays put.
 */
import { type SimplifyResult, type SimplifyTolerance, keyPose, simplifyKeys } from "../../animation/index.ts";
import { createBodyModel } from "../../core/index.ts";
import { type Project, createProject } from "../projectDocument.ts";
import { sampleProject } from "../sampleProject.ts";
import { type BvhImportOptions, type BvhImportResult, importBvh } from "./bvhImport.ts";
import { parseBvh } from "./bvhParse.ts";
import type { MotionClip } from "./motionClip.ts";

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

/** What `importBvhProject` takes: the retargeting options, the figure's stature and the key reduction. */
export interface BvhProjectOptions extends BvhImportOptions {
  readonly stature?: number;
  /**
   * Key reduction after import (`simplifyKeys`): true (the default) for the default tolerance
   * (0.5 mm at the fingertips, 0.2° at every joint), a tolerance, or false to keep a key on
   * every frame.
   */
  readonly simplify?: boolean | Partial<SimplifyTolerance>;
}

/**
 * BVH file text → a new project retargeted onto a figure of `stature`, and the retargeting
 * report (mapping, missing and ignored joints, scale, projection) with the key reduction's
 * (`keys`: counts before and after, reached error; null when not reduced). Throws a
 * DocumentError naming the line of a malformed file before anything is built.
 */
export function importBvhProject(text: string, options: BvhProjectOptions = {}): { project: Project; report: Omit<BvhImportResult, "clip"> & { keys: SimplifyResult | null } } {
  const doc = parseBvh(text);
  const model = createBodyModel(options.stature === undefined ? {} : { stature: options.stature });
  const { clip, ...report } = importBvh(model, doc, options.scale === undefined ? {} : { scale: options.scale });
  const project = projectFromClip(clip, model.stature);
  const simplify = options.simplify ?? true;
  const keys = simplify === false ? null : simplifyKeys(project.animation, project.fps, simplify === true ? {} : simplify);
  return { project, report: { ...report, keys } };
}
