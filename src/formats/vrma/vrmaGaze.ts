/**
 * A project's gaze as VRM Animation's look-at channel, and back.
 *
 * VRM looks with one yaw and pitch for both eyes, from a point between them; elbowroom turns each
 * eye to its target (they converge on a near target). Export writes the two eyes' mean
 * (`sampleFace`'s `gaze.lookAt`, in the head's frame) with the origin between the eyes' centres.
 *
 * Import keys the gaze track at every frame onto a point far along the file's gaze direction
 * (`LOOK_DISTANCE` from between the eyes, so the two eyes' angles differ from it by ±1e-4 rad and
 * their mean by ~1e-8 rad — both eyes then look where the file says). A file whose gaze stays
 * straight ahead gives no gaze keys (the eyes look ahead without them). Where the eyes' range
 * clamps one eye, the mean differs from the file's angle (the report counts those frames).
 */
import { createFkData, createPose, forwardKinematics } from "../../core/index.ts";
import { rotateVec3 } from "../../core/math/quat.ts";
import { type FaceAnimation, MAX_FACE_KEYS, createFaceEvaluator, createFaceFrame, evaluateFace, keyGaze, placeEyes } from "../../animation/index.ts";
import { vec3 } from "../../core/math/vec3.ts";
import type { MotionClip } from "../bvh/motionClip.ts";
import type { BodyModel } from "../../core/index.ts";
import type { Project } from "../projectDocument.ts";
import { createFaceSampler } from "../sampleFace.ts";
import type { VrmaLookAt } from "./vrmaExport.ts";

const DEG = Math.PI / 180;
const ORIGIN = vec3(0, 0, 0);

/** Distance of an imported gaze point from between the eyes, metres. */
export const LOOK_DISTANCE = 100;

/** Between the eyes' centres of rotation, in the head's frame (VRM's `offsetFromHeadBone`). */
export function lookAtOrigin(model: BodyModel): [number, number, number] {
  const { eyeOffset } = createFaceEvaluator(model);
  return [0, 1, 2].map((c) => 0.5 * (eyeOffset.left[c] + eyeOffset.right[c])) as [number, number, number];
}

/** The project's gaze at each of `clip`'s frames (times i / clip.fps), or null when it has no gaze keys. */
export function vrmaLookAt(project: Project, clip: MotionClip): VrmaLookAt | null {
  if (project.face.gaze.length === 0) return null;
  const sample = createFaceSampler(project);
  const n = clip.frames.length;
  const yaw = new Float64Array(n), pitch = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const g = sample(i / clip.fps).gaze.lookAt;
    yaw[i] = g.yaw * DEG;
    pitch[i] = g.pitch * DEG;
  }
  return { yaw, pitch, offsetFromHeadBone: lookAtOrigin(project.model) };
}

/** How an imported look-at channel went onto the gaze track. */
export interface GazeImport {
  /** Gaze keys made (0: the file looks straight ahead throughout, or has no look-at). */
  readonly keys: number;
  /** Frames where an eye's range clamped the imported gaze. */
  readonly clampedFrames: number;
}

/**
 * Keys `face`'s gaze at every frame of `clip` onto the point the file's look-at (`yaw`, `pitch`
 * per frame, radians, head frame) points at, `LOOK_DISTANCE` from between the eyes of the clip's
 * pose. Nothing is keyed when every angle is below 1e-9 rad.
 */
export function gazeFromLookAt(model: BodyModel, clip: MotionClip, yaw: ArrayLike<number>, pitch: ArrayLike<number>, face: FaceAnimation): GazeImport {
  let any = false;
  for (let i = 0; i < yaw.length && !any; i++) any = Math.abs(yaw[i]) > 1e-9 || Math.abs(pitch[i]) > 1e-9;
  if (!any) return { keys: 0, clampedFrames: 0 };
  const ev = createFaceEvaluator(model);
  const fk = createFkData(model);
  const frame = createFaceFrame();
  const pose = createPose(model);
  const dir = new Float64Array(3);
  let clampedFrames = 0, keys = 0;
  // At most MAX_FACE_KEYS keys: a long clip is keyed every `stride` frames (and at its last).
  const n = clip.frames.length, stride = Math.ceil(n / MAX_FACE_KEYS);
  for (let i = 0; i < n; i++) {
    if (i % stride !== 0 && i !== n - 1) continue;
    pose.angles.set(clip.frames[i].angles);
    pose.rootPosition.set(clip.frames[i].rootPosition);
    pose.rootRotation.set(clip.frames[i].rootRotation);
    forwardKinematics(model, pose, fk);
    placeEyes(ev, fk);
    const y = yaw[Math.min(i, yaw.length - 1)], p = pitch[Math.min(i, pitch.length - 1)];
    dir[0] = Math.sin(y) * Math.cos(p);
    dir[1] = Math.sin(p);
    dir[2] = Math.cos(y) * Math.cos(p);
    rotateVec3(dir, fk.worldRotation[ev.head], dir);
    const point = [0, 1, 2].map((c) => 0.5 * (ev.eye.left[c] + ev.eye.right[c]) + LOOK_DISTANCE * dir[c]);
    const time = i / clip.fps;
    keyGaze(face, { time, target: { kind: "point", point: vec3(point[0], point[1], point[2]) }, interpolation: { mode: "blend", ease: "linear" } });
    keys++;
    evaluateFace(face, time, fk, ORIGIN, ev, frame);
    if (frame.gaze.left.clamped || frame.gaze.right.clamped) clampedFrames++;
  }
  return { keys, clampedFrames };
}
