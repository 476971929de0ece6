/**
 * Mirroring a time range of an animation left ↔ right (through the body's sagittal plane, as
 * `mirrorPose` does for one pose): in [start, end] the torso's keys become their mirror images,
 * the left arm's and hand's keys become the right's and the other way round (angles through
 * `mirrorPose`; IK parameters — articulator, target, contact — mirrored too), the gaze looks at the
 * mirrored point or hand, and the face's left/right expressions (blinkLeft, lookRight, …) swap.
 * Keys outside the range are untouched; keys keep their ids and segment settings.
 */
import type { BodyModel } from "../core/bodyModel.ts";
import type { Articulator } from "../core/articulator.ts";
import { mirrorQuat } from "../core/math/quat.ts";
import { vec3 } from "../core/math/vec3.ts";
import { mirrorPose } from "../core/mirror.ts";
import { createPose } from "../core/pose.ts";
import { FieldError } from "../core/fieldError.ts";
import type { Animation } from "./animation.ts";
import { type Contact, createContact } from "./contact.ts";
import type { ExpressionKey, FaceAnimation, GazeTarget } from "./face.ts";
import { type Key, cloneKey } from "./key.ts";
import { insertByTime } from "./keyTimes.ts";
import { type TrackName, sideOfTrack } from "./track.ts";

const EPS = 1e-9;
const inRange = (t: number, start: number, end: number) => t >= start - EPS && t <= end + EPS;

/** "leftEye" ↔ "rightEye", "blinkLeft" ↔ "blinkRight"; other names unchanged. */
export function mirrorSideName(name: string): string {
  if (name.startsWith("left")) return "right" + name.slice(4);
  if (name.startsWith("right")) return "left" + name.slice(5);
  if (name.endsWith("Left")) return name.slice(0, -4) + "Right";
  if (name.endsWith("Right")) return name.slice(0, -5) + "Left";
  return name;
}

function mirrorArticulator(model: BodyModel, a: Articulator): Articulator {
  const joint = model.joints[a.joint].mirror;
  const offset = vec3(-a.offset[0], a.offset[1], a.offset[2]);
  return a.landmark === undefined ? { joint, offset } : { joint, offset, landmark: mirrorSideName(a.landmark) };
}

function mirrorContact(model: BodyModel, c: Contact, arm: "left" | "right"): Contact {
  const landmark = c.landmark === undefined ? undefined : model.landmarkIndex.get(c.landmark);
  if (landmark !== undefined) return createContact(model, { landmark: model.landmarks[model.landmarks[landmark].mirror].name }, "contact", arm);
  return createContact(model, { joint: model.joints[model.joints[c.joint].mirror].name, offset: [-c.offset[0], c.offset[1], c.offset[2]] }, "contact", arm);
}

const MIRROR_TRACK: Record<TrackName, TrackName> = { torso: "torso", leftArm: "rightArm", rightArm: "leftArm", leftHand: "rightHand", rightHand: "leftHand" };

/** Mirrors the keys of [start, end] (seconds) in place; returns how many keys were mirrored. */
export function mirrorAnimationRange(animation: Animation, face: FaceAnimation | null, start: number, end: number): number {
  if (!Number.isFinite(start) || !Number.isFinite(end) || start < 0 || end < start) throw new FieldError("range", `expected 0 ≤ start ≤ end seconds, got ${start}…${end}`);
  const model = animation.model;
  const pose = createPose(model);
  const mirrored = createPose(model);
  const taken = new Map<TrackName, Key[]>();
  for (const track of ["torso", "leftArm", "rightArm", "leftHand", "rightHand"] as const) {
    const keys = animation.tracks[track].keys;
    taken.set(track, keys.filter((k) => inRange(k.time, start, end)));
  }
  const made: Key[] = [];
  for (const [from, keys] of taken) {
    const to = MIRROR_TRACK[from];
    const src = animation.tracks[from].dofs;
    const dst = animation.tracks[to].dofs;
    for (const key of keys) {
      pose.angles.fill(0);
      for (let i = 0; i < src.length; i++) pose.angles[src[i]] = key.angles[i];
      mirrorPose(model, pose, mirrored);
      const copy = cloneKey(key, key.id, key.time);
      const out: Key = { ...copy, track: to, angles: new Float64Array(dst.length) };
      for (let i = 0; i < dst.length; i++) out.angles[i] = mirrored.angles[dst[i]];
      if (out.root && key.root) {
        out.root.position[0] = -key.root.position[0];
        mirrorQuat(out.root.rotation, key.root.rotation);
      }
      if (out.arm && key.arm) {
        const side = sideOfTrack(to as "leftArm" | "rightArm");
        out.arm.articulator = mirrorArticulator(model, key.arm.articulator);
        out.arm.target[0] = -key.arm.target[0];
        out.arm.contact = key.arm.contact ? mirrorContact(model, key.arm.contact, side) : null;
      }
      made.push(out);
    }
  }
  for (const [track, keys] of taken) {
    const list = animation.tracks[track].keys;
    for (const k of keys) list.splice(list.indexOf(k), 1);
  }
  for (const key of made) insertByTime(animation.tracks[key.track].keys, key);
  return made.length + (face ? mirrorFaceRange(model, face, start, end) : 0);
}

function mirrorGazeTarget(model: BodyModel, t: GazeTarget): GazeTarget {
  switch (t.kind) {
    case "point":
      return { kind: "point", point: vec3(-t.point[0], t.point[1], t.point[2]) };
    case "landmark": {
      const index = model.landmarks[t.index].mirror;
      return { kind: "landmark", landmark: model.landmarks[index].name, index };
    }
    case "articulator": {
      const side = t.side === "left" ? "right" : "left";
      return { kind: "articulator", side, articulator: mirrorArticulator(model, t.articulator) };
    }
    default:
      return t;
  }
}

function mirrorFaceRange(model: BodyModel, face: FaceAnimation, start: number, end: number): number {
  let n = 0;
  face.gaze.forEach((k, i) => {
    if (!inRange(k.time, start, end)) return;
    face.gaze[i] = { ...k, target: mirrorGazeTarget(model, k.target) };
    n++;
  });
  // Left/right expressions swap tracks within the range (all out first, then all in).
  const moving: { name: string; key: ExpressionKey }[] = [];
  for (const track of face.expressions) {
    const other = mirrorSideName(track.name);
    if (other === track.name) continue;
    for (const key of track.keys.filter((k) => inRange(k.time, start, end))) {
      track.keys.splice(track.keys.indexOf(key), 1);
      moving.push({ name: other, key });
    }
  }
  for (const { name, key } of moving) {
    let track = face.expressions.find((t) => t.name === name);
    if (!track) {
      track = { name, keys: [] };
      face.expressions.push(track);
    }
    insertByTime(track.keys, key);
    n++;
  }
  for (let t = face.expressions.length - 1; t >= 0; t--) if (face.expressions[t].keys.length === 0) face.expressions.splice(t, 1);
  return n;
}
