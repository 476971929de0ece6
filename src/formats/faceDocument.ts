/**
 * The face part of a project document (version 2): expression tracks, the gaze track and the
 * per-avatar non-manual marker mappings.
 *
 *   "face": {
 *     "expressions": [{ "name": "browRaise", "keys": [{ "id": "f1", "time": 0.1, "weight": 1,
 *                                                        "interpolation": { "mode": "hold", "ease": "inOut" } }] }],
 *     "gaze": [{ "id": "f9", "time": 0, "target": { "kind": "viewer" }, "interpolation"? }],
 *     "markers": { "<avatar>": { "yesNoQuestion": { "expressions": { "browRaise": 1 }, "head": …, "motion": … } } }
 *   }
 *
 * Targets: { "kind": "ahead" | "viewer" }, { "kind": "point", "point": [x, y, z] },
 * { "kind": "landmark", "landmark": name }, { "kind": "articulator", "side", "articulator"? }.
 * `markers` holds, per avatar (the default figure is "figure"), the marker mappings edited for it;
 * markers not listed use the defaults. Every field but the track contents is optional.
 */
import { z } from "zod";
import type { BodyModel } from "../core/index.ts";
import {
  type FaceAnimation,
  type GazeTargetSpec,
  type MarkerMapping,
  type MarkerName,
  MAX_EXPRESSION_NAME,
  MAX_EXPRESSION_TRACKS,
  MAX_FACE_KEYS,
  createFaceAnimation,
  createGazeTarget,
  easings,
  expressionNameProblem,
  faceInterpolationModes,
  gazeTargetKinds,
  gazeTargetSpec,
  markerNames,
} from "../animation/index.ts";
import { DocumentError } from "./documentError.ts";
import { closedObject, finiteNumber, point3 } from "./jsonValues.ts";

const expressionName = z.string({ error: "expected an expression name (a string)" }).superRefine((name, ctx) => {
  const problem = expressionNameProblem(name);
  if (problem) ctx.addIssue({ code: "custom", message: problem });
});

const faceInterpolation = closedObject(
  {
    mode: z.enum(faceInterpolationModes, { error: `expected one of ${faceInterpolationModes.join(", ")}` }).default("blend"),
    ease: z.enum(easings, { error: `expected one of ${easings.join(", ")}` }).default("inOut"),
  },
  `an interpolation { "mode"?, "ease"? }`,
).default({ mode: "blend", ease: "inOut" });

const keyId = z.string({ error: "expected a key id (a string)" }).min(1, { error: "expected a non-empty key id" }).max(64, { error: "expected a key id of at most 64 characters" });
const keyTime = finiteNumber("a time in seconds").min(0, { error: "expected a time of 0 to 3600 seconds" }).max(3600, { error: "expected a time of 0 to 3600 seconds" });

const expressionKey = closedObject(
  {
    id: keyId,
    time: keyTime,
    weight: finiteNumber("a weight from 0 to 1").min(0, { error: "expected a weight from 0 to 1" }).max(1, { error: "expected a weight from 0 to 1" }),
    interpolation: faceInterpolation,
  },
  `an expression key { "id", "time", "weight", "interpolation"? }`,
);

const gazeTarget = z.discriminatedUnion(
  "kind",
  [
    closedObject({ kind: z.literal("ahead") }, `a target { "kind": "ahead" }`),
    closedObject({ kind: z.literal("viewer") }, `a target { "kind": "viewer" }`),
    closedObject({ kind: z.literal("point"), point: point3("[x, y, z]: the point looked at, metres") }, `a target { "kind": "point", "point" }`),
    closedObject({ kind: z.literal("landmark"), landmark: z.string({ error: "expected a landmark name" }) }, `a target { "kind": "landmark", "landmark" }`),
    closedObject(
      { kind: z.literal("articulator"), side: z.enum(["left", "right"], { error: 'expected "left" or "right"' }), articulator: z.string({ error: "expected a hand landmark name" }).optional() },
      `a target { "kind": "articulator", "side", "articulator"? }`,
    ),
  ],
  { error: `expected a gaze target { "kind": ${gazeTargetKinds.join(" | ")}, … }` },
);

const gazeKey = closedObject({ id: keyId, time: keyTime, target: gazeTarget, interpolation: faceInterpolation }, `a gaze key { "id", "time", "target", "interpolation"? }`);

const degrees3 = z.array(finiteNumber("degrees").min(-45, { error: "expected degrees within ±45" }).max(45, { error: "expected degrees within ±45" }), { error: "expected [flexion, lateralBend, twist] in degrees" }).length(3, { error: "expected 3 numbers [flexion, lateralBend, twist]" });

export const markerMappingSchema = closedObject(
  {
    expressions: z
      .record(expressionName, finiteNumber("a weight from 0 to 1").min(0, { error: "expected a weight from 0 to 1" }).max(1, { error: "expected a weight from 0 to 1" }), { error: "expected { expression name: weight }" })
      .refine((r) => Object.keys(r).length <= 16, { error: "expected at most 16 expressions" })
      .default({}),
    head: closedObject({ neck: degrees3, head: degrees3 }, `head offsets { "neck", "head" }`).nullable().default(null),
    motion: closedObject(
      {
        kind: z.enum(["nod", "shake"], { error: 'expected "nod" or "shake"' }),
        amplitude: finiteNumber("degrees").gt(0, { error: "expected more than 0 and at most 40 degrees" }).max(40, { error: "expected more than 0 and at most 40 degrees" }),
        cycles: z.number({ error: "expected a number of swings" }).int({ error: "expected a whole number of swings" }).min(1, { error: "expected 1 to 10 swings" }).max(10, { error: "expected 1 to 10 swings" }),
      },
      `a head motion { "kind", "amplitude", "cycles" }`,
    ).nullable().default(null),
  },
  `a marker mapping { "expressions"?, "head"?, "motion"? }`,
);

const avatarMarkers = z.partialRecord(z.enum(markerNames, { error: `expected a marker: one of ${markerNames.join(", ")}` }), markerMappingSchema, { error: "expected { marker: mapping }" });

export const faceSchema = closedObject(
  {
    expressions: z
      .array(closedObject({ name: expressionName, keys: z.array(expressionKey, { error: "expected an array of keys" }).max(MAX_FACE_KEYS, { error: `expected at most ${MAX_FACE_KEYS} keys` }) }, `an expression track { "name", "keys" }`), { error: "expected an array of expression tracks" })
      .max(MAX_EXPRESSION_TRACKS, { error: `expected at most ${MAX_EXPRESSION_TRACKS} expression tracks` })
      .default([]),
    gaze: z.array(gazeKey, { error: "expected an array of gaze keys" }).max(MAX_FACE_KEYS, { error: `expected at most ${MAX_FACE_KEYS} gaze keys` }).default([]),
    markers: z
      .record(z.string().min(1, { error: "expected an avatar name" }).max(MAX_EXPRESSION_NAME, { error: `expected an avatar name of at most ${MAX_EXPRESSION_NAME} characters` }), avatarMarkers, { error: "expected { avatar: { marker: mapping } }" })
      .refine((r) => Object.keys(r).length <= 64, { error: "expected mappings for at most 64 avatars" })
      .optional(),
  },
  `the face { "expressions"?, "gaze"?, "markers"? }`,
).default({ expressions: [], gaze: [] });

export type FaceJson = z.output<typeof faceSchema>;

/** Per avatar, the marker mappings edited for it (markers not listed use the defaults). */
export type AvatarMarkerMappings = Record<string, Partial<Record<MarkerName, MarkerMapping>>>;

/**
 * Builds the face animation from a parsed face document; `field` is the document path (`face`).
 * `bodyKeyIds` are the body keys' ids, which face key ids must not repeat.
 */
export function faceFromJson(model: BodyModel, json: FaceJson, bodyKeyIds: ReadonlySet<string>, field = "face"): { face: FaceAnimation; markers: AvatarMarkerMappings } {
  const face = createFaceAnimation();
  const ids = new Map<string, string>();
  const claim = (id: string, at: string) => {
    if (bodyKeyIds.has(id)) throw new DocumentError(`${at}.id`, `"${id}" is already the id of a body key`);
    const other = ids.get(id);
    if (other) throw new DocumentError(`${at}.id`, `"${id}" is already the id of ${other}`);
    ids.set(id, at);
  };
  const names = new Map<string, number>();
  json.expressions.forEach((track, t) => {
    const at = `${field}.expressions[${t}]`;
    const same = names.get(track.name);
    if (same !== undefined) throw new DocumentError(`${at}.name`, `"${track.name}" already has a track (${field}.expressions[${same}])`);
    names.set(track.name, t);
    const times = new Map<number, number>();
    const keys = track.keys.map((k, i) => {
      claim(k.id, `${at}.keys[${i}]`);
      const other = times.get(k.time);
      if (other !== undefined) throw new DocumentError(`${at}.keys[${i}].time`, `the "${track.name}" track already has a key at ${k.time} s (keys[${other}])`);
      times.set(k.time, i);
      return { id: k.id, time: k.time, weight: k.weight, interpolation: { mode: k.interpolation.mode, ease: k.interpolation.ease } };
    });
    keys.sort((a, b) => a.time - b.time);
    face.expressions.push({ name: track.name, keys });
  });
  const gazeTimes = new Map<number, number>();
  json.gaze.forEach((k, i) => {
    const at = `${field}.gaze[${i}]`;
    claim(k.id, at);
    const other = gazeTimes.get(k.time);
    if (other !== undefined) throw new DocumentError(`${at}.time`, `the gaze track already has a key at ${k.time} s (gaze[${other}])`);
    gazeTimes.set(k.time, i);
    let target;
    try {
      target = createGazeTarget(model, k.target as GazeTargetSpec, `${at}.target`);
    } catch (e) {
      const m = (e as Error).message;
      const colon = m.indexOf(": ");
      throw new DocumentError(m.slice(0, colon), m.slice(colon + 2));
    }
    face.gaze.push({ id: k.id, time: k.time, target, interpolation: { mode: k.interpolation.mode, ease: k.interpolation.ease } });
  });
  face.gaze.sort((a, b) => a.time - b.time);
  let highest = 0;
  for (const id of ids.keys()) {
    const m = /^f(\d+)$/.exec(id);
    if (m) highest = Math.max(highest, Number(m[1]));
  }
  face.nextKeyNumber = highest + 1;
  return { face, markers: (json.markers ?? {}) as AvatarMarkerMappings };
}

/** A face key as `faceToJson` writes it. */
export function faceToJson(face: FaceAnimation, markers: AvatarMarkerMappings) {
  const out = {
    expressions: face.expressions.map((t) => ({ name: t.name, keys: t.keys.map((k) => ({ id: k.id, time: k.time, weight: k.weight, interpolation: { ...k.interpolation } })) })),
    gaze: face.gaze.map((k) => ({ id: k.id, time: k.time, target: gazeTargetSpec(k.target), interpolation: { ...k.interpolation } })),
  };
  return Object.keys(markers).length > 0 ? { ...out, markers: structuredClone(markers) } : out;
}
