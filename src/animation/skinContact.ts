/**
 * Where an articulator goes for a contact so that it touches the skin rather than sinking in: the
 * contact point moved off the surface it lies on — the torso, neck or head, or for a contact on the
 * other hand that hand's capsules — by the articulator's skin offset in the direction of the
 * contact (`skinContactTarget` in core/collision). Used by keying, playback, retargeting and the
 * app's snapping for every contact (unless `skinContacts: false`).
 */
import type { ArmIk } from "../core/armIk.ts";
import type { Articulator } from "../core/articulator.ts";
import type { BodyModel } from "../core/bodyModel.ts";
import type { FkData } from "../core/forwardKinematics.ts";
import { type Vec3, distance3, vec3 } from "../core/math/vec3.ts";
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

/** At most this many solves onto a skin target while it moves with the hand's orientation. */
const SKIN_STEPS = 8;
/** The skin target has settled when a solve moves it by no more than this (m). */
export const SKIN_TOLERANCE = 1e-13;
const _next = vec3();

/**
 * The skin target turns with the hand (a fingertip end-on needs no stand-off, across it a radius)
 * and a solve turns the hand: after the caller's first solve onto `ik.target`, the target is taken
 * again at the pose reached (`skinTarget`) and solved again (`solve`) until it moves by no more than
 * SKIN_TOLERANCE — at most SKIN_STEPS solves in all, none after a solve that does not reach.
 * Keying, retargeting and the app's snapping (playback's own loop also re-chooses the elevation).
 */
export function settleOnSkin(ik: ArmIk, skinTarget: (out: Vec3) => void, solve: () => void): void {
  for (let step = 1; step < SKIN_STEPS && ik.status === "ok"; step++) {
    skinTarget(_next);
    if (distance3(_next, ik.target) <= SKIN_TOLERANCE) break;
    ik.target.set(_next);
    solve();
  }
}
