/**
 * The project document: an animation and the settings it is worked on with, as versioned JSON
 * (degrees and metres):
 *
 *   { "format": "elbowroom-project", "version": 2,
 *     "model": { "stature": 1.75 }, "fps": 30,
 *     "camera": { "position": [x, y, z], "target": [x, y, z], "fov": deg },
 *     "reference": { "front": clip | null, "side": clip | null },
 *     "keys": [{ "id", "time", "part", "pose": <pose document>, "ik"?, "interpolation"? }],
 *     "face"?: <face document, see faceDocument.ts> }
 *
 * A key's `pose` is a pose document (see poseDocument.ts) holding only the joints of its part
 * (torso keys also the root). Arm keys carry `ik`: articulator, elevation mode, target, elevation,
 * wrist and an optional contact. Parsing validates everything — schema, names against the model,
 * cross-key rules — before it builds anything, and returns a new project or throws a
 * DocumentError naming the field (`keys[3].pose.joints.leftHand.angles[1]: expected …`); it never
 * changes a project that exists, so a bad file cannot half-apply.
 *
 * Version 2 added the face (expression and gaze tracks, marker mappings); a version-1 file is
 * migrated by `migrateProject` and opens with an empty face, everything else unchanged.
 */
import { z } from "zod";
import {
  type BodyModel,
  type ElevationMode,
  type Side,
  DEFAULT_STATURE,
  createArticulator,
  createBodyModel,
  createPose,
} from "../core/index.ts";
import {
  type Animation,
  type Contact,
  type Interpolation,
  type Key,
  type TrackName,
  allKeys,
  createAnimation,
  createArmKeyIk,
  createContact,
  createKey,
  easings,
  insertKey,
  interpolationModes,
  isArmTrack,
  pathCurves,
  sideOfTrack,
  trackJoints,
  trackNames,
} from "../animation/index.ts";
import { excerpt, quoteName } from "../core/fieldError.ts";
import { type AvatarRecord, avatarRecordSchema, modelFromAvatarRecord } from "./avatarRecord.ts";
import { DocumentError, describeValue, parseDocument } from "./documentError.ts";
import { INPUT_BOUNDS } from "./inputBounds.ts";
import { type AvatarMarkerMappings, faceFromJson, faceSchema, faceToJson } from "./faceDocument.ts";
import { type FaceAnimation, createFaceAnimation } from "../animation/index.ts";
import { type Proportions, PROPORTION_RANGE, proportionNames, proportionedModel } from "../core/proportions.ts";
import { closedObject, degreeList, degrees, finiteNumber, point3 } from "./jsonValues.ts";
import { type PoseDocument, type Vec3Json, poseDocumentSchema, poseFromDocument } from "./poseDocument.ts";

export const PROJECT_FORMAT = "elbowroom-project";
export const PROJECT_VERSION = 2;

export interface CameraSettings {
  position: Vec3Json;
  target: Vec3Json;
  /** Vertical field of view, degrees. */
  fov: number;
}

/** Reference footage shown behind one view; the file itself stays outside the project. */
export interface ReferenceClip {
  /** The file's name, to find it again. */
  source: string;
  kind: "video" | "image";
  /** 0 (invisible) to 1. */
  opacity: number;
  /** Seconds into the clip at animation time 0. */
  offset: number;
}

export interface ReferenceSettings {
  front: ReferenceClip | null;
  side: ReferenceClip | null;
}

export interface Project {
  readonly model: BodyModel;
  /** The avatar the project is made on (OPTIONAL project field `avatar`, avatarRecord.ts). */
  avatar?: AvatarRecord;
  readonly animation: Animation;
  fps: number;
  camera: CameraSettings;
  reference: ReferenceSettings;
  /** Expression and gaze tracks (version 2). */
  readonly face: FaceAnimation;
  /** Per avatar, the non-manual marker mappings edited for it (version 2). */
  markers: AvatarMarkerMappings;
}

export const DEFAULT_FPS = 30;

export function defaultCamera(): CameraSettings {
  return { position: [0, 1.45, 2.4], target: [0, 1.3, 0], fov: 35 };
}

export function createProject(stature: number = DEFAULT_STATURE): Project {
  const model = createBodyModel({ stature });
  return { model, animation: createAnimation(model), fps: DEFAULT_FPS, camera: defaultCamera(), reference: { front: null, side: null }, face: createFaceAnimation(), markers: {} };
}

const DEG = Math.PI / 180;

const bodyPoint = closedObject({ joint: z.string({ error: "expected a bone name" }), offset: point3("[x, y, z] in metres, in that joint's frame") }, `a point { "joint", "offset" }`);
const articulatorSchema = z.union([z.string(), bodyPoint], { error: `expected a hand landmark name or { "joint", "offset" }` });
const contactSchema = z.union([closedObject({ landmark: z.string({ error: "expected a landmark name" }) }, `a contact { "landmark" }`), bodyPoint], {
  error: `expected a contact { "landmark" } or { "joint", "offset" }`,
});

const ikSchema = closedObject(
  {
    articulator: articulatorSchema,
    mode: z.enum(["swing", "spherical"], { error: 'expected "swing" or "spherical"' }).default("swing"),
    target: point3("[x, y, z]: the articulator's world position in metres"),
    elevation: degrees("the elevation in degrees"),
    wrist: degreeList(["twist", "flexion", "deviation"]),
    contact: contactSchema.nullable().default(null),
  },
  `arm IK { "articulator", "mode"?, "target", "elevation", "wrist", "contact"? }`,
);

const interpolationSchema = closedObject(
  {
    mode: z.enum(interpolationModes, { error: `expected one of ${interpolationModes.join(", ")}` }).default("joint"),
    curve: z.enum(pathCurves, { error: `expected one of ${pathCurves.join(", ")}` }).default("line"),
    ease: z.enum(easings, { error: `expected one of ${easings.join(", ")}` }).default("inOut"),
  },
  `an interpolation { "mode"?, "curve"?, "ease"? }`,
);

/** Which joints each track's keys may hold (names do not depend on stature). */
const trackJointNames: Record<TrackName, ReadonlySet<string>> = (() => {
  const model = createBodyModel();
  const out = {} as Record<TrackName, Set<string>>;
  for (const track of trackNames) out[track] = new Set(trackJoints(model, track).map((j) => model.joints[j].name));
  return out;
})();

const keySchema = closedObject(
  {
    id: z
      .string({ error: "expected a key id (a string)" })
      .min(1, { error: "expected a non-empty key id" })
      .max(INPUT_BOUNDS.nameLength, { error: `expected a key id of at most ${INPUT_BOUNDS.nameLength} characters` }),
    time: finiteNumber("a time in seconds")
      .min(0, { error: "expected a time of 0 seconds or more" })
      .max(INPUT_BOUNDS.duration, { error: `expected a time of at most ${INPUT_BOUNDS.duration} seconds (the longest project, see "Bounds on input" in docs/cli.md)` }),
    part: z.enum(trackNames, { error: `expected a part: one of ${trackNames.join(", ")}` }),
    pose: poseDocumentSchema,
    ik: ikSchema.optional(),
    interpolation: interpolationSchema.default({ mode: "joint", curve: "line", ease: "inOut" }),
  },
  `a key { "id", "time", "part", "pose", "ik"?, "interpolation"? }`,
).superRefine((key, ctx) => {
  const allowed = trackJointNames[key.part];
  for (const name of Object.keys(key.pose.joints ?? {})) {
    if (!allowed.has(name)) {
      ctx.addIssue({ code: "custom", path: ["pose", "joints", name], message: `joint ${quoteName(name)} is not part of ${key.part} (it has ${[...allowed].join(", ")})` });
    }
  }
  if (key.pose.root && key.part !== "torso") ctx.addIssue({ code: "custom", path: ["pose", "root"], message: `only torso keys hold the root, this key is ${key.part}` });
  const arm = isArmTrack(key.part);
  if (arm && !key.ik) ctx.addIssue({ code: "custom", path: ["ik"], message: `${key.part} keys need their IK parameters { "articulator", "target", "elevation", "wrist" }` });
  if (!arm && key.ik) ctx.addIssue({ code: "custom", path: ["ik"], message: `only arm keys hold IK parameters, this key is ${key.part}` });
  if (!arm && key.interpolation.mode === "path") ctx.addIssue({ code: "custom", path: ["interpolation", "mode"], message: `"path" is for arm keys only, this key is ${key.part}` });
});

const clipSchema = closedObject(
  {
    source: z.string({ error: "expected the file name of the footage" }).max(INPUT_BOUNDS.nameLength, { error: `expected a file name of at most ${INPUT_BOUNDS.nameLength} characters` }),
    kind: z.enum(["video", "image"], { error: 'expected "video" or "image"' }).default("video"),
    opacity: finiteNumber("an opacity from 0 to 1").min(0, { error: "expected an opacity from 0 to 1" }).max(1, { error: "expected an opacity from 0 to 1" }).default(0.5),
    offset: finiteNumber("seconds into the clip at time 0").default(0),
  },
  `a reference clip { "source", "kind"?, "opacity"?, "offset"? }`,
);

const proportionFactor = finiteNumber("a length factor")
  .min(PROPORTION_RANGE[0], { error: `expected a factor from ${PROPORTION_RANGE[0]} to ${PROPORTION_RANGE[1]}` })
  .max(PROPORTION_RANGE[1], { error: `expected a factor from ${PROPORTION_RANGE[0]} to ${PROPORTION_RANGE[1]}` })
  .optional();
/** Optional (added after version 1 without a version change): segment factors, see core/proportions.ts. */
const proportionsSchema = closedObject(
  Object.fromEntries(proportionNames.map((n) => [n, proportionFactor])) as Record<(typeof proportionNames)[number], typeof proportionFactor>,
  `segment factors { ${proportionNames.map((n) => `"${n}"?`).join(", ")} }`,
);

const projectSchema = closedObject(
  {
    format: z.literal(PROJECT_FORMAT, { error: `expected "${PROJECT_FORMAT}"` }).optional(),
    version: z.literal(PROJECT_VERSION),
    model: closedObject(
      {
        stature: finiteNumber("the stature in metres").min(0.5, { error: "expected a stature from 0.5 to 2.5 m" }).max(2.5, { error: "expected a stature from 0.5 to 2.5 m" }).default(DEFAULT_STATURE),
        proportions: proportionsSchema.optional(),
      },
      `model settings { "stature"?, "proportions"? }`,
    ).default({ stature: DEFAULT_STATURE }),
    // Whole rates, and the broadcast ones BVH import keeps as files state them (29.97, 59.94, 23.976).
    fps: z
      .number({ error: "expected frames per second" })
      .min(1, { error: "expected 1 to 240 frames per second" })
      .max(240, { error: "expected 1 to 240 frames per second" })
      .refine((v) => Math.abs(v * 1000 - Math.round(v * 1000)) < 1e-6, { error: "expected frames per second with at most 3 decimals (29.97)" })
      .default(DEFAULT_FPS),
    camera: closedObject(
      { position: point3("[x, y, z]: the camera's position in metres"), target: point3("[x, y, z]: the point the camera looks at"), fov: finiteNumber("a field of view in degrees").min(5, { error: "expected a field of view from 5 to 120 degrees" }).max(120, { error: "expected a field of view from 5 to 120 degrees" }) },
      `a camera { "position", "target", "fov" }`,
    ).default(defaultCamera),
    reference: closedObject({ front: clipSchema.nullable().default(null), side: clipSchema.nullable().default(null) }, `reference footage { "front"?, "side"? }`).default({ front: null, side: null }),
    keys: z.array(keySchema, { error: "expected an array of keys" }).default([]),
    avatar: avatarRecordSchema.optional(),
    face: faceSchema,
  },
  `a project { "format"?, "version", "model"?, "fps"?, "camera"?, "reference"?, "keys"?, "avatar"?, "face"? }`,
);

type ParsedProject = z.output<typeof projectSchema>;
type KeyJson = ParsedProject["keys"][number];

/**
 * Upgrade steps, each from the version before it (index 0: 1 → 2). A step returns a new object
 * and never changes its input.
 *
 * 1 → 2: the face arrives (an empty face); nothing of version 1 changes meaning.
 */
const upgrades: ((doc: Record<string, unknown>) => Record<string, unknown>)[] = [
  (doc) => ({ ...doc, version: 2, face: doc.face ?? { expressions: [], gaze: [] } }),
];

/**
 * Brings a document of any version this code knows to the current one, or says why it cannot.
 * Fields added within a version must be optional with defaults in the schema; a change that is not
 * (a rename, a new unit, a new part) adds a step to `upgrades` and raises PROJECT_VERSION.
 */
export function migrateProject(value: unknown): unknown {
  if (value === null || typeof value !== "object" || Array.isArray(value)) {
    throw new DocumentError("project", `expected a project object, got ${describeValue(value)}`);
  }
  const version = (value as { version?: unknown }).version;
  if (version === undefined) {
    throw new DocumentError("version", `missing: expected the project format version (${PROJECT_VERSION}) — is this an elbowroom project file?`);
  }
  if (typeof version !== "number" || !Number.isInteger(version) || version < 1) {
    throw new DocumentError("version", `expected a project format version (${PROJECT_VERSION}), got ${describeValue(version)}`);
  }
  if (version > PROJECT_VERSION) {
    throw new DocumentError("version", `this file is version ${version}, written by a newer elbowroom; this one reads versions up to ${PROJECT_VERSION}`);
  }
  if (version < PROJECT_VERSION && (value as { face?: unknown }).face !== undefined) {
    throw new DocumentError("face", `a version-${version} file has no face (faces arrived in version 2)`);
  }
  let doc = value as Record<string, unknown>;
  for (let v = version; v < PROJECT_VERSION; v++) doc = upgrades[v - 1](doc);
  return doc;
}

function checkKeysTogether(keys: readonly KeyJson[]): void {
  const ids = new Map<string, number>();
  const times = new Map<string, number>();
  keys.forEach((key, i) => {
    const sameId = ids.get(key.id);
    if (sameId !== undefined) throw new DocumentError(`keys[${i}].id`, `${quoteName(key.id)} is already the id of keys[${sameId}]`);
    ids.set(key.id, i);
    const slot = `${key.part}@${key.time}`;
    const sameTime = times.get(slot);
    if (sameTime !== undefined) throw new DocumentError(`keys[${i}].time`, `${key.part} already has a key at ${key.time} s (keys[${sameTime}])`);
    times.set(slot, i);
  });
}

function contactFrom(model: BodyModel, spec: { landmark: string } | { joint: string; offset: number[] }, field: string, side: Side): Contact {
  return createContact(model, spec, field, side);
}

function keyFrom(model: BodyModel, animation: Animation, json: KeyJson, i: number): Key {
  const field = `keys[${i}]`;
  const track = animation.tracks[json.part];
  let arm = null;
  if (json.ik) {
    const side: Side = sideOfTrack(json.part as "leftArm" | "rightArm");
    const ik = json.ik;
    const articulator = createArticulator(model, side, ik.articulator, `${field}.ik.articulator`);
    arm = createArmKeyIk(articulator, ik.mode);
    arm.target.set(ik.target);
    arm.elevation = ik.elevation * DEG;
    for (let c = 0; c < 3; c++) arm.wrist[c] = ik.wrist[c] * DEG;
    arm.contact = ik.contact ? contactFrom(model, ik.contact, `${field}.ik.contact`, side) : null;
  }
  const key = createKey(json.id, json.time, json.part, track.dofs.length, arm);
  const pose = poseFromDocument(model, json.pose as PoseDocument, createPose(model));
  for (let k = 0; k < track.dofs.length; k++) key.angles[k] = pose.angles[track.dofs[k]];
  if (key.root) {
    key.root.position.set(pose.rootPosition);
    key.root.rotation.set(pose.rootRotation);
  }
  key.interpolation.mode = json.interpolation.mode;
  key.interpolation.curve = json.interpolation.curve;
  key.interpolation.ease = json.interpolation.ease;
  return key;
}

/** Proportions a model was made with (by `proportionedModel`), so that saving writes them back. */
const modelProportions = new WeakMap<BodyModel, Proportions>();

/** Records that `model` is `proportionedModel(createBodyModel({ stature }), proportions)`, for saving. */
export function recordProportions(model: BodyModel, proportions: Proportions): BodyModel {
  modelProportions.set(model, { ...proportions });
  return model;
}

/** Two arms pinned to each other's hands at one time would make each solve wait for the other. */
function checkHandContacts(keys: readonly Key[], json: readonly KeyJson[]): void {
  const onHand = new Map<number, number>();
  keys.forEach((k, i) => {
    if (k.track !== "leftArm" || k.arm?.contact?.hand === undefined) return;
    onHand.set(k.time, i);
  });
  keys.forEach((k, i) => {
    if (k.track !== "rightArm" || k.arm?.contact?.hand === undefined) return;
    const left = onHand.get(k.time);
    if (left !== undefined) {
      throw new DocumentError(`keys[${i}].ik.contact`, `both hands are pinned to each other at ${json[i].time} s (keys[${left}] pins the left hand to the right); pin one hand to the other, not both`);
    }
  });
}

/**
 * A JSON value (already parsed from text) → a new project. Throws a DocumentError naming the
 * field. `options.model`: the model to build it on instead of the default figure of its stature
 * (an avatar's; the keys' joint and DOF names are the same on every model).
 */
export function projectFromJson(value: unknown, options: { readonly model?: BodyModel } = {}): Project {
  const json = parseDocument(projectSchema, migrateProject(value), "", "project");
  checkKeysTogether(json.keys);
  const base = json.avatar ? null : createBodyModel({ stature: json.model.stature });
  const proportioned = base && json.model.proportions ? recordProportions(proportionedModel(base, json.model.proportions), json.model.proportions) : base;
  const model = options.model ?? (json.avatar ? modelFromAvatarRecord(json.avatar) : proportioned!);
  const animation = createAnimation(model);
  const keys = json.keys.map((k, i) => keyFrom(model, animation, k, i));
  checkHandContacts(keys, json.keys);
  for (const key of keys) insertKey(animation, key);
  let highest = 0;
  for (const key of keys) {
    const m = /^k(\d+)$/.exec(key.id);
    if (m) highest = Math.max(highest, Number(m[1]));
  }
  animation.nextKeyNumber = highest + 1;
  const { face, markers } = faceFromJson(model, json.face, new Set(json.keys.map((k) => k.id)));
  const { position, target, fov } = json.camera;
  const camera: CameraSettings = { position: [position[0], position[1], position[2]], target: [target[0], target[1], target[2]], fov };
  const project: Project = { model, animation, fps: json.fps, camera, reference: json.reference, face, markers };
  if (json.avatar) project.avatar = json.avatar;
  return project;
}

/** Project file text → a new project. Throws a DocumentError naming what is wrong and where. */
export function parseProject(text: string, options: { readonly model?: BodyModel } = {}): Project {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (e) {
    throw new DocumentError("project", `not JSON (${excerpt((e as Error).message, 120)})`);
  }
  return projectFromJson(value, options);
}

function jointsJson(model: BodyModel, track: TrackName, angles: Float64Array): Record<string, { angles: number[] }> {
  const out: Record<string, { angles: number[] }> = {};
  let k = 0;
  for (const j of trackJoints(model, track)) {
    const joint = model.joints[j];
    const values: number[] = [];
    for (let d = 0; d < joint.dofs.length; d++) values.push(angles[k++] / DEG);
    out[joint.name] = { angles: values };
  }
  return out;
}

function pointJson(model: BodyModel, joint: number, offset: Float64Array): PointJson {
  return { joint: model.joints[joint].name, offset: [offset[0], offset[1], offset[2]] };
}

type PointJson = { joint: string; offset: number[] };

/** A key as `projectToJson` writes it. */
export interface KeyDocument {
  id: string;
  time: number;
  part: TrackName;
  pose: { joints: Record<string, { angles: number[] }>; root?: { position: number[]; rotation: number[] } };
  ik?: {
    articulator: string | PointJson;
    mode: ElevationMode;
    target: number[];
    elevation: number;
    wrist: number[];
    contact: { landmark: string } | PointJson | null;
  };
  interpolation: Interpolation;
}

function keyJson(model: BodyModel, key: Key): KeyDocument {
  const pose: KeyDocument["pose"] = { joints: jointsJson(model, key.track, key.angles) };
  if (key.root) pose.root = { position: Array.from(key.root.position), rotation: Array.from(key.root.rotation) };
  const out: KeyDocument = { id: key.id, time: key.time, part: key.track, pose, interpolation: { ...key.interpolation } };
  if (key.arm) {
    const a = key.arm;
    const c = a.contact;
    out.ik = {
      articulator: a.articulator.landmark ?? pointJson(model, a.articulator.joint, a.articulator.offset),
      mode: a.mode,
      target: Array.from(a.target),
      elevation: a.elevation / DEG,
      wrist: Array.from(a.wrist, (w) => w / DEG),
      contact: c === null ? null : c.landmark !== undefined ? { landmark: c.landmark } : pointJson(model, c.joint, c.offset),
    };
  }
  // Written in this order, whatever order the fields were set in: files read top-down.
  const { id, time, part, ik, interpolation } = out;
  return ik ? { id, time, part, pose, ik, interpolation } : { id, time, part, pose, interpolation };
}

/** A project document as written by `projectToJson`: plain JSON data. */
export type ProjectJson = ReturnType<typeof projectToJson>;

function modelJson(model: BodyModel): { stature: number; proportions?: Proportions } {
  const proportions = modelProportions.get(model);
  return proportions ? { stature: model.stature, proportions } : { stature: model.stature };
}

/** The project as a JSON-ready document of the current version. */
export function projectToJson(project: Project) {
  return {
    format: PROJECT_FORMAT,
    version: PROJECT_VERSION,
    model: modelJson(project.model),
    fps: project.fps,
    camera: project.camera,
    reference: project.reference,
    keys: allKeys(project.animation).map((k) => keyJson(project.model, k)),
    ...(project.avatar ? { avatar: project.avatar } : {}),
    face: faceToJson(project.face, project.markers),
  };
}

/** Project file text: indented, with arrays of numbers kept on one line so keys stay readable. */
export function serializeProject(project: Project): string {
  const text = JSON.stringify(projectToJson(project), null, 2);
  return `${text.replace(/\[\s+([-\d.e+,\s]*?)\s+\]/g, (_, inner: string) => `[${inner.split(/,\s+/).join(", ")}]`)}\n`;
}
