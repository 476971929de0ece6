/**
 * The request fields the commands share (stature, pose, arm, articulator, target, elevation,
 * wrist), validated with zod, and their resolution against the model. Errors are RequestErrors
 * naming the field.
 */
import { z } from "zod";
import {
  type Articulator,
  type FkData,
  type Pose,
  type Side,
  type Vec3,
  createArticulator,
  handLandmarkNames,
  isInHand,
  vec3,
} from "../core/index.ts";
import { parseDocument, suggestName } from "../formats/documentError.ts";
import { closedObject, degreeList, degrees, finiteNumber, point3 } from "../formats/jsonValues.ts";
import { poseDocumentSchema, poseFromDocument } from "../formats/poseDocument.ts";
import type { ModelContext } from "./modelContext.ts";
import { RequestError, asRequestError } from "./requestError.ts";

export const statureField = finiteNumber("the stature in metres").optional();
/** The path of a .vrm/.glb/.gltf avatar whose model the request works on (loaded by `main`). */
export const avatarField = z.string({ error: "expected the path of a .vrm, .glb or .gltf file" }).optional();
export const poseField = poseDocumentSchema;
export const armField = z.enum(["left", "right"], { error: 'expected "left" or "right"' });
export const elevationModeField = z.enum(["swing", "spherical"], { error: 'expected "swing" or "spherical"' }).optional();
export const elevationField = degrees("the elevation in degrees").optional();
export const wristField = degreeList(["twist", "flexion", "deviation"]).optional();
/** Checked by `resolveArticulator`, which knows the arm. */
export const articulatorField = z.unknown().optional();
/** Checked by `resolveTarget`, which knows the arm and the pose. */
export const targetField = z.unknown().optional();

/** Compiled request schemas by description and field names: building one costs more than a solve. */
const requestSchemas = new Map<string, z.ZodType>();

/**
 * Validates a request object whose fields are `shape`; `what` describes it for errors and, with
 * the field names, identifies the request type (its schema is built once).
 */
export function parseRequest<S extends z.ZodRawShape>(shape: S, what: string, request: unknown): z.output<z.ZodObject<S, z.core.$strict>> {
  const key = `${what}\u0000${Object.keys(shape).join(",")}`;
  let schema = requestSchemas.get(key);
  if (!schema) requestSchemas.set(key, (schema = closedObject(shape, what)));
  const s = schema;
  return asRequestError("", () => parseDocument(s, request, "")) as z.output<z.ZodObject<S, z.core.$strict>>;
}

export function requirePresent<T>(value: T | undefined, field: string, expected: string): T {
  if (value === undefined) throw new RequestError(field, `expected ${expected}, got nothing (the field is missing)`);
  return value;
}

/** The request's pose document (or the rest pose) as a core pose of this model. */
export function requestPose(context: ModelContext, doc: z.output<typeof poseField> | undefined): Pose {
  return poseFromDocument(context.model, doc ?? {});
}

const articulatorObject = closedObject(
  { joint: z.string({ error: "expected a bone name of the hand or a finger" }), offset: point3("[x, y, z] in metres, in that joint's frame") },
  `an articulator { "joint", "offset" }`,
);

/** A landmark name of `side`'s hand or `{ joint, offset }` in one of its joints' frames. */
export function resolveArticulator(context: ModelContext, side: Side, spec: unknown): Articulator {
  const { model } = context;
  if (typeof spec === "string") {
    const names = handLandmarkNames(model, side);
    if (!names.includes(spec)) {
      const known = model.landmarkIndex.has(spec) ? `"${spec}" is not a landmark of the ${side} hand` : `unknown landmark "${spec}"`;
      throw new RequestError("articulator", `${known}${suggestName(spec, names)}; the ${side} hand has ${names.join(", ")}`);
    }
    return createArticulator(model, side, spec);
  }
  if (spec === undefined) throw new RequestError("articulator", `expected a ${side}-hand landmark name or { "joint", "offset" }, got nothing (the field is missing)`);
  const parsed = asRequestError("", () => parseDocument(articulatorObject, spec, "articulator"));
  return asRequestError("articulator", () => createArticulator(model, side, parsed));
}

const pointTarget = point3("[x, y, z], a world point in metres");
const landmarkTarget = closedObject({ landmark: z.string({ error: "expected a landmark name" }) }, `a target { "landmark": name }`);

/**
 * The target as a world point: `[x, y, z]`, or a landmark placed by FK of `pose` (`fk` must hold
 * that FK). A landmark that the solved arm carries would move with the solve: an error.
 */
export function resolveTarget(context: ModelContext, fk: FkData, side: Side, spec: unknown): Vec3 {
  const { model } = context;
  if (Array.isArray(spec)) {
    const p = asRequestError("", () => parseDocument(pointTarget, spec, "target"));
    return vec3(p[0], p[1], p[2]);
  }
  if (spec === null || typeof spec !== "object") {
    throw new RequestError("target", `expected [x, y, z] in metres or { "landmark": name }, got ${spec === undefined ? "nothing (the field is missing)" : JSON.stringify(spec)}`);
  }
  const { landmark } = asRequestError("", () => parseDocument(landmarkTarget, spec, "target"));
  const index = model.landmarkIndex.get(landmark);
  if (index === undefined) {
    throw new RequestError("target.landmark", `unknown landmark "${landmark}"${suggestName(landmark, model.landmarkIndex.keys())}`);
  }
  const joint = model.landmarks[index].joint;
  const chain = context.chains[side];
  if (isInHand(model, side, joint) || joint === chain.shoulder || joint === chain.elbow) {
    throw new RequestError("target.landmark", `"${landmark}" is on the ${side} arm being solved, so it would move with the solve; use a landmark elsewhere or a point`);
  }
  const p = fk.landmarkPosition[index];
  return vec3(p[0], p[1], p[2]);
}
