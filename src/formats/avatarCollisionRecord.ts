/**
 * The OPTIONAL field `collision` of a project's avatar record: the avatar's collision capsules as
 * its model uses them (fitted to the mesh by `readAvatar`), so a project opened without the file
 * collides, touches the skin and avoids the body exactly as on the avatar. Every capsule, in the
 * collision model's order, by name: the joint it hangs on, its ends in that joint's frame
 * (metres), its radius; a capsule the fit added beside a built one names it in `like`.
 *
 *   "collision": { "chest": { "joint": "upperChest", "a": [-0.08, 0.1, 0.02], "b": [0.08, 0.1, 0.02], "radius": 0.11 }, …,
 *                  "face": { "like": "head", "joint": "head", "a": […], "b": […], "radius": 0.05 }, … }
 *
 * Read back, these are the model's collision overrides (`setCollisionOverrides`): every capsule
 * given whole, so `collisionModelOf(model)` is bit for bit the avatar's (JSON numbers round-trip
 * doubles exactly); a built capsule left out of a hand-edited record keeps its landmark-built
 * shape. A record without the field (older projects, or an avatar read with
 * `fitCollision: false`) keeps the landmark-built capsules.
 */
import { z } from "zod";
import type { BodyModel, BoneName } from "../core/index.ts";
import { boneNames } from "../core/index.ts";
import { type CapsuleOverride, type CollisionOverrides, collisionModelOf, collisionOverridesOf, createCollisionModel } from "../core/collision/index.ts";
import { quoteName } from "../core/fieldError.ts";
import { DocumentError, suggestName } from "./documentError.ts";
import { closedObject, finiteNumber, point3 } from "./jsonValues.ts";

/** Capsules a record may hold (the model builds 42, an avatar's fit adds 5). */
export const MAX_RECORD_CAPSULES = 64;
/** Radii a recorded capsule may have, metres (the fit's least is 1 mm). */
export const RECORD_RADIUS = { min: 1e-4, max: 1 } as const;

const radiusText = `expected a radius from ${RECORD_RADIUS.min} to ${RECORD_RADIUS.max} m`;
const CAPSULE_NAME = /^[A-Za-z][A-Za-z0-9]{0,63}$/;

export interface RecordedCapsule {
  readonly like?: string;
  readonly joint: BoneName;
  readonly a: readonly number[];
  readonly b: readonly number[];
  readonly radius: number;
}

export type CollisionRecord = Readonly<Record<string, RecordedCapsule>>;

const capsuleSchema = closedObject(
  {
    like: z.string({ error: "expected the name of the built capsule this one is added beside" }).regex(CAPSULE_NAME, { error: "expected a capsule name" }).optional(),
    joint: z.enum(boneNames as [BoneName, ...BoneName[]], { error: "expected a joint name of the model" }),
    a: point3("[x, y, z] in metres, in the joint's frame"),
    b: point3("[x, y, z] in metres, in the joint's frame"),
    radius: finiteNumber("the radius in metres").min(RECORD_RADIUS.min, { error: radiusText }).max(RECORD_RADIUS.max, { error: radiusText }),
  },
  `a capsule { "like"?, "joint", "a", "b", "radius" }`,
);

export const collisionRecordSchema = z
  .record(z.string().regex(CAPSULE_NAME), capsuleSchema, {
    error: (issue) =>
      issue.code === "invalid_key"
        ? `expected a capsule name (a letter, then letters and digits, at most 64), got ${quoteName(String(issue.input).slice(0, 80))}`
        : "expected { capsule: { joint, a, b, radius } } (the avatar's collision capsules)",
  })
  .refine((r) => Object.keys(r).length <= MAX_RECORD_CAPSULES, { error: `expected at most ${MAX_RECORD_CAPSULES} capsules` });

/**
 * The capsules `model` collides with, for its record — only when they are fitted (overrides set,
 * as `readAvatar` does), else undefined: the landmark-built ones are rebuilt from the measurements.
 * Undefined too if they would not pass the schema (the record then opens on the built capsules
 * rather than not at all).
 */
export function collisionRecordOf(model: BodyModel): CollisionRecord | undefined {
  const overrides = collisionOverridesOf(model);
  if (!overrides) return undefined;
  const built = new Set(createCollisionModel(model, null).capsules.map((c) => c.name));
  const record: Record<string, RecordedCapsule> = {};
  for (const c of collisionModelOf(model).capsules) {
    const like = built.has(c.name) ? undefined : overrides[c.name]?.like;
    record[c.name] = { ...(like !== undefined ? { like } : {}), joint: model.joints[c.joint].name as BoneName, a: Array.from(c.a), b: Array.from(c.b), radius: c.radius };
  }
  return collisionRecordSchema.safeParse(record).success ? record : undefined;
}

/**
 * The recorded capsules as `model`'s collision overrides; a DocumentError at `path.<capsule>…`
 * for a capsule the model does not have (without `like`), a `like` that is not a built capsule,
 * or a joint that is not the one the capsule hangs on.
 */
export function collisionOverridesFromRecord(model: BodyModel, record: CollisionRecord, path: string): CollisionOverrides {
  const built = createCollisionModel(model, null).capsules;
  const byName = new Map(built.map((c) => [c.name, c]));
  const names = built.map((c) => c.name);
  const overrides: Record<string, CapsuleOverride> = {};
  for (const [name, capsule] of Object.entries(record)) {
    const at = `${path}.${name}`;
    const own = byName.get(name);
    if (own && capsule.like !== undefined) throw new DocumentError(`${at}.like`, `"${name}" is a built capsule of the model; only an added capsule names the one it is beside`);
    const base = own ?? (capsule.like !== undefined ? byName.get(capsule.like) : undefined);
    if (!base) {
      if (capsule.like !== undefined) throw new DocumentError(`${at}.like`, `"${capsule.like}" is not a built capsule of the model${suggestName(capsule.like, names)}`);
      throw new DocumentError(at, `not a capsule of the model${suggestName(name, names)}; a capsule added beside one gives "like"`);
    }
    const joint = model.joints[base.joint].name;
    if (capsule.joint !== joint) throw new DocumentError(`${at}.joint`, `expected "${joint}", the joint capsule "${name}" hangs on, got "${capsule.joint}"`);
    overrides[name] = { ...(capsule.like !== undefined ? { like: capsule.like } : {}), a: capsule.a, b: capsule.b, radius: capsule.radius };
  }
  return overrides;
}
