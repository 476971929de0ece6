/**
 * A project's record of its avatar (the OPTIONAL project field `avatar`): the file's name, the
 * SHA-256 of its bytes, and the measured model (`AvatarMeasurements`: offsets, landmarks, the
 * bones it lacks). With it a project opens without the file: its model is rebuilt from the
 * record — the avatar's proportions, shown on the default figure — and `avatarRecordStatus` says
 * so; with the file (same hash) the app shows the avatar itself.
 *
 *   "avatar": { "file": "alice.vrm", "sha256": "…64 hex…", "stature": 1.62,
 *               "offsets": { "hips": [0, 0.86, 0], … }, "landmarks": { "chin": [0, -0.02, 0.09], … },
 *               "missing": ["upperChest"], "lengths": { "upperArm": 0.29, "forearm": 0.23, "hand": 0.18 },
 *               "collision": { "chest": { "joint": "upperChest", "a": […], "b": […], "radius": 0.11 }, … } }
 *
 * `collision` (OPTIONAL, avatarCollisionRecord.ts): the capsules fitted to the avatar's mesh, so
 * the rebuilt model collides and touches the skin as the avatar does; without it (older projects)
 * the rebuilt model has the landmark-built capsules.
 */
import { z } from "zod";
import { type AvatarMeasurements, type BodyModel, type BoneName, avatarMeasurements, boneNames, modelFromAvatarMeasurements } from "../core/index.ts";
import { setCollisionOverrides } from "../core/collision/index.ts";
import { type CollisionRecord, collisionOverridesFromRecord, collisionRecordOf, collisionRecordSchema } from "./avatarCollisionRecord.ts";
import { DocumentError } from "./documentError.ts";
import { closedObject, finiteNumber, point3 } from "./jsonValues.ts";

export interface AvatarRecord extends AvatarMeasurements {
  readonly file: string;
  readonly sha256: string;
  /** The avatar's fitted collision capsules (OPTIONAL). */
  readonly collision?: CollisionRecord;
}

const MAX_NAME = 255;
const MAX_ENTRIES = 200;

const pointMap = (what: string) =>
  z
    .record(z.string().max(64, { error: "expected a name of at most 64 characters" }), point3("[x, y, z] in metres"), { error: `expected ${what}` })
    .refine((r) => Object.keys(r).length <= MAX_ENTRIES, { error: `expected at most ${MAX_ENTRIES} entries` });

export const avatarRecordSchema = closedObject(
  {
    file: z.string({ error: "expected the avatar's file name" }).min(1).max(MAX_NAME, { error: `expected a file name of at most ${MAX_NAME} characters` }),
    sha256: z.string({ error: "expected the SHA-256 of the file, 64 hex digits" }).regex(/^[0-9a-f]{64}$/, { error: "expected 64 lower-case hex digits" }),
    stature: finiteNumber("the stature in metres").min(0.5, { error: "expected a stature from 0.5 to 2.5 m" }).max(2.5, { error: "expected a stature from 0.5 to 2.5 m" }),
    offsets: pointMap("{ joint: [x, y, z] } offsets in metres"),
    landmarks: pointMap("{ landmark: [x, y, z] } offsets in metres"),
    missing: z.array(z.enum(boneNames as [BoneName, ...BoneName[]], { error: "expected a bone name of the model" }), { error: "expected the bones the avatar lacks" }).max(boneNames.length),
    lengths: closedObject({ upperArm: finiteNumber("metres"), forearm: finiteNumber("metres"), hand: finiteNumber("metres") }, `lengths { "upperArm", "forearm", "hand" }`),
    collision: collisionRecordSchema.optional(),
  },
  `an avatar record { "file", "sha256", "stature", "offsets", "landmarks", "missing", "lengths", "collision"? }`,
);

/** The hex SHA-256 of a file's bytes (Web Crypto: Node 20 and browsers). */
export async function sha256Hex(bytes: Uint8Array | ArrayBuffer): Promise<string> {
  const data = bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes);
  const digest = await globalThis.crypto.subtle.digest("SHA-256", data as Uint8Array<ArrayBuffer>);
  return Array.from(new Uint8Array(digest), (b) => b.toString(16).padStart(2, "0")).join("");
}

/** The record of an avatar's model for a project, with the fitted capsules the model collides with (if fitted). */
export function avatarRecord(file: string, sha256: string, model: BodyModel, missing: readonly BoneName[]): AvatarRecord {
  const collision = collisionRecordOf(model);
  return { file, sha256, ...avatarMeasurements(model, missing), ...(collision ? { collision } : {}) };
}

/**
 * The model a record describes, colliding with the recorded capsules if it has them; a
 * DocumentError at `path` if the record does not make one.
 */
export function modelFromAvatarRecord(record: AvatarRecord, path = "avatar"): BodyModel {
  const model = measuredModel(record, path);
  if (record.collision) setCollisionOverrides(model, collisionOverridesFromRecord(model, record.collision, `${path}.collision`));
  return model;
}

function measuredModel(record: AvatarRecord, path: string): BodyModel {
  try {
    return modelFromAvatarMeasurements(record);
  } catch (e) {
    if (e instanceof RangeError || e instanceof TypeError) {
      const colon = e.message.indexOf(": ");
      throw new DocumentError(`${path}.${e.message.slice(0, colon)}`, e.message.slice(colon + 2));
    }
    throw e;
  }
}

/**
 * One line for the user about a project's avatar: shown, or not loaded (and so the recorded
 * proportions on the default figure), or a different file than the one recorded.
 */
export function avatarRecordStatus(record: AvatarRecord, loaded: { readonly name: string; readonly sha256: string } | null): string {
  if (loaded && loaded.sha256 === record.sha256) return `avatar ${record.file}`;
  if (loaded) return `avatar ${loaded.name} is not the recorded ${record.file} (its content differs): showing the recorded proportions on the default figure`;
  return `avatar ${record.file} is not loaded: showing its recorded proportions (${record.stature.toFixed(2)} m) on the default figure; open the file to see the avatar`;
}
