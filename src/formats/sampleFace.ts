/**
 * The face of a project at a time, as plain data for exporters (VRMA expression and look-at
 * channels, glb morph weights) and the CLI:
 *
 *   sampleFace(project, time) → { time, expressions: { name: weight }, gaze }
 *
 * `gaze.left/right` are each eye's yaw and pitch in degrees (head frame; yaw positive towards the
 * figure's left, pitch up; clamped to the eyes' range, `clamped` says so), `gaze.lookAt` the two
 * eyes' mean (what a VRM look-at's yaw/pitch takes), `gaze.target` the world point looked at
 * (metres; a VRMA look-at node's translation), `gaze.active` whether the gaze track has keys.
 * The body is evaluated at the same time (gaze targets on the body move with it). For many
 * frames, `createFaceSampler(project)` keeps the scratch between calls.
 */
import { createFkData, createPose, forwardKinematics } from "../core/index.ts";
import { createEvaluator, createFaceEvaluator, createFaceFrame, evaluate, evaluateFace } from "../animation/index.ts";
import type { Project } from "./projectDocument.ts";
import { projectDuration } from "./sampleProject.ts";
import { FieldError } from "../core/fieldError.ts";

export interface EyeSample {
  /** Degrees. */
  yaw: number;
  pitch: number;
  clamped: boolean;
}

export interface FaceSample {
  time: number;
  expressions: Record<string, number>;
  gaze: { active: boolean; left: EyeSample; right: EyeSample; lookAt: { yaw: number; pitch: number }; target: [number, number, number] };
}

const DEG = Math.PI / 180;

export type FaceSampler = (time: number) => FaceSample;

export function createFaceSampler(project: Project): FaceSampler {
  const model = project.model;
  const ev = createEvaluator(model);
  const fev = createFaceEvaluator(model);
  const pose = createPose(model);
  const fk = createFkData(model);
  const frame = createFaceFrame();
  const viewer = Float64Array.from(project.camera.position);
  return (time) => {
    if (!Number.isFinite(time) || time < 0) throw new FieldError(`time`, `expected seconds ≥ 0, got ${String(time)}`);
    evaluate(project.animation, time, pose, ev);
    forwardKinematics(model, pose, fk);
    evaluateFace(project.face, time, fk, viewer, fev, frame);
    const g = frame.gaze;
    const eye = (a: typeof g.left): EyeSample => ({ yaw: a.yaw / DEG, pitch: a.pitch / DEG, clamped: a.clamped });
    const expressions: Record<string, number> = {};
    for (const t of project.face.expressions) expressions[t.name] = frame.weights[t.name];
    return {
      time,
      expressions,
      gaze: {
        active: g.active,
        left: eye(g.left),
        right: eye(g.right),
        lookAt: { yaw: (g.left.yaw + g.right.yaw) / 2 / DEG, pitch: (g.left.pitch + g.right.pitch) / 2 / DEG },
        target: [g.target[0], g.target[1], g.target[2]],
      },
    };
  };
}

/** The face of `project` at `time` seconds. */
export function sampleFace(project: Project, time: number): FaceSample {
  return createFaceSampler(project)(time);
}

/** The face at every frame from 0 to the project's last key, at `fps` (default the project's). */
export function sampleFaceFrames(project: Project, fps: number = project.fps): FaceSample[] {
  if (!Number.isFinite(fps) || fps <= 0 || fps > 240) throw new FieldError(`fps`, `expected 1 to 240 frames per second, got ${String(fps)}`);
  const count = Math.ceil(projectDuration(project) * fps - 1e-9) + 1;
  const sample = createFaceSampler(project);
  return Array.from({ length: count }, (_, i) => sample(i / fps));
}
