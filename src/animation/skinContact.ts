/**
 * Where an articulator goes for a contact so that it touches the skin rather than sinking in: the
 * contact point moved off the surface it lies on — the torso, neck or head, or for a contact on the
 * other hand that hand's capsules — by the articulator's skin offset in the direction of the
 * contact (`skinContactTarget` in core/collision). Used by keying, playback, retargeting and the
 * app's snapping for every contact (unless `skinContacts: false`).
 */
import type { Articulator } from "../core/articulator.ts";
import type { BodyModel } from "../core/bodyModel.ts";
import type { FkData } from "../core/forwardKinematics.ts";
import type { Vec3 } from "../core/math/vec3.ts";
import type { Pose } from "../core/pose.ts";
import { collisionModelOf } from "../core/collision/bodyCollisionModel.ts";
import { skinContactTarget } from "../core/collision/skinContact.ts";
import { type Contact, contactPoint } from "./contact.ts";

/**
 * The articulator's target for `contact` at this pose (world, metres), into `out`. The hand's
 * orientation (which decides how much of the fingertip faces the body) is the pose's.
 */
export function contactTarget(model: BodyModel, pose: Pose, data: FkData, contact: Contact, articulator: Articulator, out: Vec3): Vec3 {
  contactPoint(model, pose, data, contact, out);
  const side = model.joints[articulator.joint].side === "left" ? "left" : "right";
  return skinContactTarget(model, pose, data, collisionModelOf(model), out, side, articulator, out, contact.hand ?? "body");
}
