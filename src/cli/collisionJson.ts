/**
 * The collision parts of the `fk`, `solve` and `sample` responses: which capsules of the body's
 * collision model intersect which, and by how much (millimetres), deepest first.
 */
import type { BodyModel, FkData, Pose } from "../core/index.ts";
import { type Penetration, penetrations } from "../core/collision/index.ts";

/**
 * `[{ a, b, depth }]`, depth in millimetres; empty when nothing enters anything. `resting`: hand
 * capsules on a contact (a sampled frame's `resting`), not reported against the body.
 */
export function penetrationsJson(model: BodyModel, pose: Pose, fk: FkData, resting?: readonly number[]): Penetration[] {
  return penetrations(model, pose, fk, undefined, resting);
}
