/**
 * Face tracks: one weight track per expression (a VRM preset or a custom name) and one eye-gaze
 * track. Keys sit at times like the body's keys; the segment settings belong to a segment's first
 * key: `blend` (the weight, or the eyes' yaw and pitch, move eased from key to key) or `hold` (the
 * first key's value until the next key). Before the first key a track has its first key's value,
 * after the last its last key's value.
 *
 * The expression tracks are kept by name whether or not the current avatar has that expression:
 * a key for a shape the avatar lacks is reported (see `missingExpressions`) but never dropped,
 * so another avatar can play it.
 */
import type { BodyModel } from "../core/bodyModel.ts";
import type { Side } from "../core/boneNames.ts";
import { type Articulator, createArticulator } from "../core/articulator.ts";
import { type Vec3, vec3 } from "../core/math/vec3.ts";
import { MAX_EXPRESSION_TRACKS, MAX_FACE_KEYS, checkExpressionName } from "./faceExpressions.ts";
import { type Easing, easings } from "./interpolation.ts";
import { FieldError } from "../core/fieldError.ts";
import { insertByTime } from "./keyTimes.ts";

export const faceInterpolationModes = ["blend", "hold"] as const;
export type FaceInterpolationMode = (typeof faceInterpolationModes)[number];

export interface FaceInterpolation {
  mode: FaceInterpolationMode;
  ease: Easing;
}

export function defaultFaceInterpolation(): FaceInterpolation {
  return { mode: "blend", ease: "inOut" };
}

export interface ExpressionKey {
  readonly id: string;
  time: number;
  /** 0 (off) to 1 (full). */
  weight: number;
  readonly interpolation: FaceInterpolation;
}

/**
 * Where the eyes look: a fixed world point (metres), a landmark of the body (followed as it
 * moves), the viewer (the project's camera), an arm's articulator (the eyes follow that hand), or
 * straight ahead.
 */
export type GazeTarget =
  | { readonly kind: "ahead" }
  | { readonly kind: "point"; readonly point: Vec3 }
  | { readonly kind: "landmark"; readonly landmark: string; readonly index: number }
  | { readonly kind: "viewer" }
  | { readonly kind: "articulator"; readonly side: Side; readonly articulator: Articulator };

export type GazeTargetSpec =
  | { readonly kind: "ahead" }
  | { readonly kind: "point"; readonly point: ArrayLike<number> }
  | { readonly kind: "landmark"; readonly landmark: string }
  | { readonly kind: "viewer" }
  | { readonly kind: "articulator"; readonly side: Side; readonly articulator?: string };

export const gazeTargetKinds = ["ahead", "point", "landmark", "viewer", "articulator"] as const;

export interface GazeKey {
  readonly id: string;
  time: number;
  target: GazeTarget;
  readonly interpolation: FaceInterpolation;
}

export interface ExpressionTrack {
  readonly name: string;
  /** Sorted by time; no two at the same time. */
  readonly keys: ExpressionKey[];
}

export interface FaceAnimation {
  /** In the order they were added (the timeline shows them so). */
  readonly expressions: ExpressionTrack[];
  readonly gaze: GazeKey[];
  /** Number for the next generated face key id (`f1`, `f2`, …). */
  nextKeyNumber: number;
}

export function createFaceAnimation(): FaceAnimation {
  return { expressions: [], gaze: [], nextKeyNumber: 1 };
}

/** Resolves a gaze target against the model; throws a RangeError naming `field`. */
export function createGazeTarget(model: BodyModel, spec: GazeTargetSpec, field = "target"): GazeTarget {
  if (spec === null || typeof spec !== "object") throw new FieldError(`${field}`, `expected a gaze target { "kind", … }`);
  switch (spec.kind) {
    case "ahead":
    case "viewer":
      return { kind: spec.kind };
    case "point": {
      const p = spec.point;
      if (!p || p.length !== 3 || ![0, 1, 2].every((i) => Number.isFinite(p[i]) && Math.abs(p[i]) <= 1000)) {
        throw new FieldError(`${field}.point`, `expected [x, y, z], three finite numbers within ±1000 m`);
      }
      return { kind: "point", point: vec3(p[0], p[1], p[2]) };
    }
    case "landmark": {
      const index = model.landmarkIndex.get(spec.landmark);
      if (index === undefined) throw new FieldError(`${field}.landmark`, `unknown landmark "${String(spec.landmark)}"`);
      return { kind: "landmark", landmark: spec.landmark, index };
    }
    case "articulator": {
      if (spec.side !== "left" && spec.side !== "right") throw new FieldError(`${field}.side`, `expected "left" or "right", got ${JSON.stringify(spec.side)}`);
      const articulator = createArticulator(model, spec.side, spec.articulator ?? `${spec.side}IndexTip`, `${field}.articulator`);
      return { kind: "articulator", side: spec.side, articulator };
    }
    default:
      throw new FieldError(`${field}.kind`, `expected one of ${gazeTargetKinds.join(", ")}, got ${JSON.stringify((spec as { kind?: unknown }).kind)}`);
  }
}

/** A gaze target as its spec (what the project file holds). */
export function gazeTargetSpec(target: GazeTarget): GazeTargetSpec {
  switch (target.kind) {
    case "point":
      return { kind: "point", point: [target.point[0], target.point[1], target.point[2]] };
    case "landmark":
      return { kind: "landmark", landmark: target.landmark };
    case "articulator":
      return { kind: "articulator", side: target.side, articulator: target.articulator.landmark };
    default:
      return { kind: target.kind };
  }
}

function checkTime(time: number, field: string): void {
  if (!Number.isFinite(time) || time < 0 || time > 3600) throw new FieldError(`${field}`, `expected seconds from 0 to 3600, got ${String(time)}`);
}

function checkWeight(weight: number, field: string): void {
  if (!Number.isFinite(weight) || weight < 0 || weight > 1) throw new FieldError(`${field}`, `expected a weight from 0 to 1, got ${String(weight)}`);
}

function checkInterpolation(i: Partial<FaceInterpolation> | undefined, field: string): FaceInterpolation {
  const out = defaultFaceInterpolation();
  if (!i) return out;
  if (i.mode !== undefined) {
    if (!(faceInterpolationModes as readonly string[]).includes(i.mode)) throw new FieldError(`${field}.mode`, `expected one of ${faceInterpolationModes.join(", ")}`);
    out.mode = i.mode;
  }
  if (i.ease !== undefined) {
    if (!(easings as readonly string[]).includes(i.ease)) throw new FieldError(`${field}.ease`, `expected one of ${easings.join(", ")}`);
    out.ease = i.ease;
  }
  return out;
}

/** A fresh face key id, unique among the face keys (body key ids are `k…`, these `f…`). */
export function newFaceKeyId(face: FaceAnimation): string {
  for (;;) {
    const id = `f${face.nextKeyNumber++}`;
    if (!findFaceKey(face, id)) return id;
  }
}

export function findExpressionTrack(face: FaceAnimation, name: string): ExpressionTrack | undefined {
  return face.expressions.find((t) => t.name === name);
}

export function findFaceKey(face: FaceAnimation, id: string): ExpressionKey | GazeKey | undefined {
  for (const t of face.expressions) {
    const k = t.keys.find((key) => key.id === id);
    if (k) return k;
  }
  return face.gaze.find((k) => k.id === id);
}

export interface ExpressionKeyOptions {
  readonly expression: string;
  readonly time: number;
  readonly weight: number;
  readonly interpolation?: Partial<FaceInterpolation>;
  /** Default: a new `f…` id. */
  readonly id?: string;
}

/**
 * Keys an expression weight (creating its track). A key already at that time on the track is
 * replaced and returned, as keying the same moment again updates it.
 */
export function keyExpression(face: FaceAnimation, options: ExpressionKeyOptions): { key: ExpressionKey; replaced?: ExpressionKey } {
  const name = checkExpressionName(options.expression, "expression");
  checkTime(options.time, "time");
  checkWeight(options.weight, "weight");
  const interpolation = checkInterpolation(options.interpolation, "interpolation");
  let track = findExpressionTrack(face, name);
  if (!track) {
    if (face.expressions.length >= MAX_EXPRESSION_TRACKS) throw new FieldError(`expression`, `at most ${MAX_EXPRESSION_TRACKS} expression tracks`);
    track = { name, keys: [] };
    face.expressions.push(track);
  }
  if (track.keys.length >= MAX_FACE_KEYS) throw new FieldError(`expression`, `at most ${MAX_FACE_KEYS} keys on the "${name}" track`);
  if (options.id !== undefined && findFaceKey(face, options.id)) throw new FieldError(`id`, `face key "${options.id}" already exists`);
  const key: ExpressionKey = { id: options.id ?? newFaceKeyId(face), time: options.time, weight: options.weight, interpolation };
  return { key, replaced: insertByTime(track.keys, key) };
}

export interface GazeKeyOptions {
  readonly time: number;
  readonly target: GazeTarget;
  readonly interpolation?: Partial<FaceInterpolation>;
  readonly id?: string;
}

export function keyGaze(face: FaceAnimation, options: GazeKeyOptions): { key: GazeKey; replaced?: GazeKey } {
  checkTime(options.time, "time");
  const interpolation = checkInterpolation(options.interpolation, "interpolation");
  if (face.gaze.length >= MAX_FACE_KEYS) throw new FieldError(`gaze`, `at most ${MAX_FACE_KEYS} gaze keys`);
  if (options.id !== undefined && findFaceKey(face, options.id)) throw new FieldError(`id`, `face key "${options.id}" already exists`);
  const key: GazeKey = { id: options.id ?? newFaceKeyId(face), time: options.time, target: options.target, interpolation };
  return { key, replaced: insertByTime(face.gaze, key) };
}

/** Removes a face key by id (an expression track left without keys is removed too). */
export function removeFaceKey(face: FaceAnimation, id: string): ExpressionKey | GazeKey | undefined {
  for (let t = 0; t < face.expressions.length; t++) {
    const keys = face.expressions[t].keys;
    const i = keys.findIndex((k) => k.id === id);
    if (i >= 0) {
      const [key] = keys.splice(i, 1);
      if (keys.length === 0) face.expressions.splice(t, 1);
      return key;
    }
  }
  const g = face.gaze.findIndex((k) => k.id === id);
  return g >= 0 ? face.gaze.splice(g, 1)[0] : undefined;
}

/** The time of the last face key (0 when there is none). */
export function faceDuration(face: FaceAnimation): number {
  let end = 0;
  for (const t of face.expressions) if (t.keys.length > 0) end = Math.max(end, t.keys[t.keys.length - 1].time);
  if (face.gaze.length > 0) end = Math.max(end, face.gaze[face.gaze.length - 1].time);
  return end;
}

export function faceKeyCount(face: FaceAnimation): number {
  let n = face.gaze.length;
  for (const t of face.expressions) n += t.keys.length;
  return n;
}

/** The expressions keyed in `face` that `available` (an avatar's expression names) lacks. */
export function missingExpressions(face: FaceAnimation, available: Iterable<string>): string[] {
  const have = new Set(available);
  return face.expressions.filter((t) => !have.has(t.name)).map((t) => t.name);
}

/** The notice shown for expressions the avatar lacks (null when it has them all). */
export function missingExpressionsNotice(missing: readonly string[], avatar = "this avatar"): string | null {
  if (missing.length === 0) return null;
  const list = missing.map((n) => `"${n}"`).join(", ");
  return `${avatar} has no expression ${list}: the key${missing.length > 1 ? "s are" : " is"} kept and play${missing.length > 1 ? "" : "s"} on avatars that have ${missing.length > 1 ? "them" : "it"}`;
}
