/**
 * Between projects and clips. Export samples a project at its frame rate (or a given one).
 * `projectFromClip` keys every frame of a clip on every track ("body" keys at frame times), and
 * `importBvhProject` then reduces them (`simplifyKeys`); arm keys get
 * their IK parameters by recovery from the frame's pose (`keyPose` runs core `recoverArm`), so an
 * animator can change an imported arm's elevation or move its hand path and the rest stays put.
 */
import { type EvaluatorOptions, type SimplifyResult, type SimplifyTolerance, createEvaluator, evaluate, keyPose, simplifyKeys } from "../../animation/index.ts";
import { createBodyModel, createPose, resetPose } from "../../core/index.ts";
import type { FrameSource } from "./bvhExport.ts";
import { FieldError } from "../../core/fieldError.ts";
import { MAX_COORDINATE } from "../jsonValues.ts";
import { type Project, createProject, projectFromJson, projectToJson } from "../projectDocument.ts";
import { projectFrameCount, sampleProject } from "../sampleProject.ts";
import { type BvhImportOptions, type BvhImportResult, importBvh } from "./bvhImport.ts";
import { type BvhDocument, parseBvh } from "./bvhParse.ts";
import type { MotionClip } from "./motionClip.ts";

/**
 * The project's frames at `fps`, evaluated one at a time into one pose (for streaming export):
 * frame i is the animation at i / fps, as `sampleProject` gives it.
 */
export function projectFrames(project: Project, fps: number = project.fps, options: EvaluatorOptions = {}): FrameSource {
  const count = projectFrameCount(project, fps);
  const evaluator = createEvaluator(project.model, options);
  const pose = createPose(project.model);
  // Each frame starts from rest, as each of sampleProject's fresh poses does (the arm solve keeps
  // the elbow root nearest the pose's own, so a reused pose could pick another root).
  return { fps, count, frame: (i) => evaluate(project.animation, i / fps, resetPose(project.model, pose), evaluator) };
}

export function clipFromProject(project: Project, fps: number = project.fps, options: EvaluatorOptions = {}): MotionClip {
  return { fps, frames: sampleProject(project, fps, options).map((f) => f.pose) };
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
  assertImportable(doc, clip, report.scale, options.scale !== undefined);
  const project = projectFromClip(clip, model.stature);
  const simplify = options.simplify ?? true;
  const keys = simplify === false ? null : simplifyKeys(project.animation, project.fps, simplify === true ? {} : simplify);
  // The last check is the reader's own: what import writes, every reader of projects accepts.
  try {
    projectFromJson(projectToJson(project));
  } catch (e) {
    if (e instanceof FieldError) throw new FieldError("bvh", `the motion does not make a valid project (${e.message})`);
    throw e;
  }
  return { project, report: { ...report, keys } };
}

/**
 * How far from the origin an imported root may be, metres: the project's coordinate bound less
 * room for the body around it (the IK targets of its hands must be within the bound too).
 */
export const MAX_IMPORTED_ROOT = MAX_COORDINATE - 10;

/**
 * Checks what the project document would refuse, naming the file's line or the scale: a frame
 * rate outside 1–240 fps, a root position beyond ±MAX_IMPORTED_ROOT or not finite (a huge
 * `scale`, km-sized bones, far-off root channels), any non-finite angle.
 */
function assertImportable(doc: BvhDocument, clip: MotionClip, scale: number, scaleGiven: boolean): void {
  if (!(clip.fps >= 1 && clip.fps <= 240)) {
    throw new FieldError(`line ${doc.frameTimeLine ?? 0}`, `Frame Time ${doc.frameTime} s is ${clip.fps} frames per second, expected 1 to 240`);
  }
  clip.frames.forEach((pose, f) => {
    const p = pose.rootPosition;
    const where = `line ${doc.frameLines?.[f] ?? 0}`;
    for (let k = 0; k < 3; k++) {
      if (!(Math.abs(p[k]) <= MAX_IMPORTED_ROOT)) {
        const at = `the root at ${Number.isFinite(p[k]) ? `${p[k].toPrecision(3)} m` : "a non-finite position"} in frame ${f + 1}`;
        throw scaleGiven
          ? new FieldError("scale", `${scale} m per unit puts ${at}, beyond ±${MAX_IMPORTED_ROOT} m`)
          : new FieldError(where, `${at} (at ${scale.toPrecision(3)} m per unit), beyond ±${MAX_IMPORTED_ROOT} m`);
      }
    }
    for (let k = 0; k < pose.angles.length; k++) {
      if (!Number.isFinite(pose.angles[k])) throw new FieldError(where, `the motion gives a non-finite angle in frame ${f + 1}`);
    }
    for (let k = 0; k < 4; k++) {
      if (!Number.isFinite(pose.rootRotation[k])) throw new FieldError(where, `the motion gives a non-finite root rotation in frame ${f + 1}`);
    }
  });
}
