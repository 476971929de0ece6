/**
 * Where an articulator goes for a contact so that it touches the body's skin rather than sinking
 * in: the contact point moved off the body surface by the articulator's skin radius
 * (`skinContactTarget` in core/collision). Used by keying and by the evaluator for every contact.
 */
import type { Articulator } from "../core/articulator.ts";
import type { BodyModel } from "../core/bodyModel.ts";
import type { FkData } from "../core/forwardKinematics.ts";
import type { Vec3 } from "../core/math/vec3.ts";
import type { Pose } from "../core/pose.ts";
import { collisionModelOf } from "../core/collision/bodyCollisionModel.ts";
import { articulatorSkinRadius, skinContactTarget } from "../core/collision/skinContact.ts";
import { type Contact, contactPoint } from "./contact.ts";

/** The articulator's target for `contact` at this pose (world, metres), into `out`. */
export function contactTarget(model: BodyModel, pose: Pose, data: FkData, contact: Contact, articulator: Articulator, out: Vec3): Vec3 {
  contactPoint(model, pose, data, contact, out);
  const collision = collisionModelOf(model);
  const side = model.joints[articulator.joint].side === "left" ? "left" : "right";
  return skinContactTarget(model, pose, data, collision, out, articulatorSkinRadius(collision, side, articulator), out);
}
