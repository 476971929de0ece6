// Where a contact puts its articulator now that contacts land on the skin (the evaluator's
// default): `contactTarget` at the played pose, with FK data of its own.
import type { Articulator, BodyModel, Pose } from "../../src/core/index.ts";
import { createFkData } from "../../src/core/index.ts";
import { type Contact, createContact } from "../../src/animation/index.ts";
import { contactTarget } from "../../src/animation/skinContact.ts";

/** The articulator's skin target for `contact` at `pose` (world, metres). */
export function skinGoal(model: BodyModel, pose: Pose, contact: Contact, articulator: Articulator): Float64Array {
  return contactTarget(model, pose, createFkData(model), contact, articulator, new Float64Array(3));
}

/** The same for a contact on the body landmark `landmark` (a point of the torso, neck or head). */
export function skinGoalOn(model: BodyModel, pose: Pose, landmark: string, articulator: Articulator): Float64Array {
  return skinGoal(model, pose, createContact(model, { landmark }), articulator);
}
