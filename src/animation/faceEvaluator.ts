/**
 * Evaluating the face tracks at a time: each expression's weight, and each eye's yaw and pitch
 * towards the gaze target (clamped to the eyes' range). Gaze targets are resolved through FK of
 * the frame's pose — run `forwardKinematics` on the evaluated body pose first — so a landmark or a
 * hand is followed as it moves. Between two gaze keys in `blend` mode the eyes' angles (each key's
 * target seen from the current frame) interpolate, eased; the look-at point interpolates on the
 * straight line between the two targets.
 *
 * The evaluator owns its scratch; a frame allocates nothing once every expression name has been
 * seen in `out.weights`.
 */
import type { BodyModel } from "../core/bodyModel.ts";
import type { Side } from "../core/boneNames.ts";
import { type EyeAngles, type EyeRange, DEFAULT_EYE_RANGE, checkEyeRange, createEyeAngles, eyeAnglesTo } from "../core/eyeGaze.ts";
import type { FkData } from "../core/forwardKinematics.ts";
import { rotateVec3 } from "../core/math/quat.ts";
import { type ReadonlyVec3, type Vec3, add3, copy3, vec3 } from "../core/math/vec3.ts";
import type { ExpressionKey, FaceAnimation, FaceInterpolation, GazeTarget } from "./face.ts";
import { easeInPlace } from "./interpolation.ts";
import { FieldError } from "../core/fieldError.ts";
import { keyIndexAt } from "./keyTimes.ts";

/** Eyeball radius on a 1.75 m adult: the eye turns about a centre this far behind the eye landmark. */
const EYEBALL_RADIUS = 0.012;

export interface FaceEvaluator {
  readonly model: BodyModel;
  readonly range: EyeRange;
  readonly head: number;
  /** Each eye's centre of rotation in the head's frame. */
  readonly eyeOffset: Readonly<Record<Side, Vec3>>;
  readonly eye: Readonly<Record<Side, Vec3>>;
  readonly anglesA: EyeAngles;
  readonly anglesB: EyeAngles;
  readonly pointA: Vec3;
  readonly pointB: Vec3;
  readonly u: Float64Array;
}

export interface GazeFrame {
  /** Whether the gaze track has keys (without, the eyes look straight ahead: all zero). */
  active: boolean;
  readonly left: EyeAngles;
  readonly right: EyeAngles;
  /** World point looked at (for a VRM look-at target); 1 m ahead of the eyes when looking ahead. */
  readonly target: Vec3;
}

export interface FaceFrame {
  /** Weight of every keyed expression, 0 to 1. */
  readonly weights: Record<string, number>;
  readonly gaze: GazeFrame;
}

export function createFaceFrame(): FaceFrame {
  return { weights: {}, gaze: { active: false, left: createEyeAngles(), right: createEyeAngles(), target: vec3() } };
}

export function createFaceEvaluator(model: BodyModel, range: EyeRange = DEFAULT_EYE_RANGE): FaceEvaluator {
  checkEyeRange(range);
  const head = model.jointIndex.head;
  const offset = (side: Side): Vec3 => {
    const index = model.landmarkIndex.get(`${side}Eye`);
    if (index === undefined) throw new FieldError(`model`, `no ${side}Eye landmark`);
    const l = model.landmarks[index];
    if (l.joint !== head) throw new FieldError(`model`, `the ${side}Eye landmark is not on the head`);
    return vec3(l.offset[0], l.offset[1], l.offset[2] - EYEBALL_RADIUS * (model.stature / 1.75));
  };
  return {
    model,
    range,
    head,
    eyeOffset: { left: offset("left"), right: offset("right") },
    eye: { left: vec3(), right: vec3() },
    anglesA: createEyeAngles(),
    anglesB: createEyeAngles(),
    pointA: vec3(),
    pointB: vec3(),
    u: new Float64Array(1),
  };
}

/** Segment parameter at `time` from key a to key b, eased by a's settings, in `u[0]`. */
function segmentParameter(u: Float64Array, a: { time: number; interpolation: FaceInterpolation }, bTime: number, time: number): void {
  u[0] = (time - a.time) / (bTime - a.time);
  easeInPlace(u, a.interpolation.ease);
}

const _u = new Float64Array(1);
const AHEAD: GazeTarget = { kind: "ahead" };
const SIDES = ["left", "right"] as const;

/** The weight of an expression track at `time`. */
export function expressionWeightAt(keys: readonly ExpressionKey[], time: number): number {
  if (keys.length === 0) return 0;
  const i = keyIndexAt(keys, time);
  if (i < 0) return keys[0].weight;
  const a = keys[i];
  if (i === keys.length - 1 || a.interpolation.mode === "hold") return a.weight;
  const b = keys[i + 1];
  segmentParameter(_u, a, b.time, time);
  return a.weight + (b.weight - a.weight) * _u[0];
}

/** World position of a gaze target at this frame (`fk` placed for the frame's pose). */
export function gazeTargetPoint(ev: FaceEvaluator, fk: FkData, target: GazeTarget, viewer: ReadonlyVec3, out: Vec3): Vec3 {
  switch (target.kind) {
    case "point":
      return copy3(out, target.point);
    case "landmark":
      return copy3(out, fk.landmarkPosition[target.index]);
    case "viewer":
      return copy3(out, viewer);
    case "articulator": {
      const a = target.articulator;
      rotateVec3(out, fk.worldRotation[a.joint], a.offset);
      return add3(out, out, fk.worldPosition[a.joint]);
    }
    default: {
      // Ahead: 1 m along the head's forward axis from between the eyes.
      const h = fk.worldRotation[ev.head];
      out[0] = 0; out[1] = 0; out[2] = 1;
      rotateVec3(out, h, out);
      out[0] += 0.5 * (ev.eye.left[0] + ev.eye.right[0]);
      out[1] += 0.5 * (ev.eye.left[1] + ev.eye.right[1]);
      out[2] += 0.5 * (ev.eye.left[2] + ev.eye.right[2]);
      return out;
    }
  }
}

/** Places each eye's centre (world) for the frame in `fk`. */
export function placeEyes(ev: FaceEvaluator, fk: FkData): void {
  const q = fk.worldRotation[ev.head], p = fk.worldPosition[ev.head];
  rotateVec3(ev.eye.left, q, ev.eyeOffset.left);
  add3(ev.eye.left, ev.eye.left, p);
  rotateVec3(ev.eye.right, q, ev.eyeOffset.right);
  add3(ev.eye.right, ev.eye.right, p);
}

function eyeAngles(ev: FaceEvaluator, fk: FkData, side: Side, point: ReadonlyVec3, out: EyeAngles): EyeAngles {
  return eyeAnglesTo(side, ev.eye[side], fk.worldRotation[ev.head], point, ev.range, out);
}

function gazeAt(face: FaceAnimation, time: number, fk: FkData, viewer: ReadonlyVec3, ev: FaceEvaluator, gaze: GazeFrame): void {
  const keys = face.gaze;
  placeEyes(ev, fk);
  gaze.active = keys.length > 0;
  if (keys.length === 0) {
    for (const side of SIDES) {
      gaze[side].yaw = 0;
      gaze[side].pitch = 0;
      gaze[side].clamped = false;
    }
    gazeTargetPoint(ev, fk, AHEAD, viewer, gaze.target);
    return;
  }
  let i = keyIndexAt(keys, time);
  if (i < 0) i = 0;
  const a = keys[i];
  gazeTargetPoint(ev, fk, a.target, viewer, ev.pointA);
  const blend = i < keys.length - 1 && a.interpolation.mode === "blend" && time > a.time;
  if (!blend) {
    copy3(gaze.target, ev.pointA);
    eyeAngles(ev, fk, "left", ev.pointA, gaze.left);
    eyeAngles(ev, fk, "right", ev.pointA, gaze.right);
    return;
  }
  const b = keys[i + 1];
  gazeTargetPoint(ev, fk, b.target, viewer, ev.pointB);
  segmentParameter(ev.u, a, b.time, time);
  const s = ev.u[0];
  for (let c = 0; c < 3; c++) gaze.target[c] = ev.pointA[c] + (ev.pointB[c] - ev.pointA[c]) * s;
  for (const side of SIDES) {
    eyeAngles(ev, fk, side, ev.pointA, ev.anglesA);
    eyeAngles(ev, fk, side, ev.pointB, ev.anglesB);
    const out = gaze[side];
    out.yaw = ev.anglesA.yaw + (ev.anglesB.yaw - ev.anglesA.yaw) * s;
    out.pitch = ev.anglesA.pitch + (ev.anglesB.pitch - ev.anglesA.pitch) * s;
    out.clamped = (s < 1 && ev.anglesA.clamped) || (s > 0 && ev.anglesB.clamped);
  }
}

/**
 * The face at `time`: `fk` must hold the frame's body (full `forwardKinematics`), `viewer` is the
 * camera's world position (for gaze keys that look at the viewer).
 */
export function evaluateFace(face: FaceAnimation, time: number, fk: FkData, viewer: ReadonlyVec3, ev: FaceEvaluator, out: FaceFrame): FaceFrame {
  for (const name in out.weights) out.weights[name] = 0;
  for (const track of face.expressions) out.weights[track.name] = expressionWeightAt(track.keys, time);
  gazeAt(face, time, fk, viewer, ev, out.gaze);
  return out;
}
