/**
 * A contact pins an arm's articulator to a point of the body: a landmark (the chin, the
 * sternum…) or any point given in the frame of a torso, neck or head joint — or, for an arm's
 * key, a point of the *other* hand (the dominant index on the base hand's palm, two hands
 * meeting). The point is recomputed through FK at every frame, so the contact holds exactly while
 * the torso, the head or the other hand move; the evaluator places the other arm first. Points on
 * the upper or lower arm are not offered, nor a contact on the arm's own hand.
 */
import type { BodyModel } from "../core/bodyModel.ts";
import { type BoneName, type Side, isBoneName } from "../core/boneNames.ts";
import { isInHand } from "../core/bodyModel.ts";
import { type FkData, updateJointPath } from "../core/forwardKinematics.ts";
import { rotateVec3 } from "../core/math/quat.ts";
import { type ReadonlyVec3, type Vec3, add3, vec3 } from "../core/math/vec3.ts";
import type { Pose } from "../core/pose.ts";
import { FieldError, assertFiniteVec3, quoteName } from "../core/fieldError.ts";

export interface Contact {
  /** The body joint the point is fixed to (a centre joint: spine to head). */
  readonly joint: number;
  /** The point in that joint's frame, metres. */
  readonly offset: Vec3;
  /** The landmark it came from, if any. */
  readonly landmark?: string;
  /** Joints from the root to `joint`, parent-first (what FK recomputes to place the point). */
  readonly path: Int32Array;
  /** Set when the point is on a hand: that hand's side (the other arm's). */
  readonly hand?: Side;
}

export type ContactSpec = { readonly landmark: string } | { readonly joint: BoneName | string; readonly offset: ReadonlyVec3 };

function pathTo(model: BodyModel, joint: number): Int32Array {
  const path: number[] = [];
  for (let j = joint; j >= 0; j = model.joints[j].parent) path.unshift(j);
  return Int32Array.from(path);
}

function otherSide(side: Side): Side {
  return side === "left" ? "right" : "left";
}

/** The side of the hand joint `j` is in, if it is in a hand. */
function handOf(model: BodyModel, j: number): Side | undefined {
  const side = model.joints[j].side;
  return side !== "center" && isInHand(model, side, j) ? side : undefined;
}

/**
 * Resolves a contact; throws a FieldError naming `field` for an unknown or unusable point.
 * Without `arm` only torso, neck and head points are allowed; with `arm` (the side of the arm
 * whose articulator the contact pins) also points of the other hand.
 */
export function createContact(model: BodyModel, spec: ContactSpec, field = "contact", arm?: Side): Contact {
  if (spec === null || typeof spec !== "object") throw new FieldError(field, "expected { landmark } or { joint, offset }");
  const allowedHand = arm === undefined ? undefined : otherSide(arm);
  const where = allowedHand ? `the torso, the head or the ${allowedHand} hand` : "the torso or head";
  if ("landmark" in spec) {
    const index = model.landmarkIndex.get(spec.landmark);
    if (index === undefined) throw new FieldError(`${field}.landmark`, `unknown landmark ${quoteName(spec.landmark)}`);
    const l = model.landmarks[index];
    const hand = handOf(model, l.joint);
    if (model.joints[l.joint].side !== "center" && (hand === undefined || hand !== allowedHand)) {
      throw new FieldError(`${field}.landmark`, `${quoteName(spec.landmark)} is not on ${where}`);
    }
    const out = { joint: l.joint, offset: vec3(l.offset[0], l.offset[1], l.offset[2]), landmark: spec.landmark, path: pathTo(model, l.joint) };
    return hand ? { ...out, hand } : out;
  }
  if (typeof spec.joint !== "string" || !isBoneName(spec.joint)) throw new FieldError(`${field}.joint`, `unknown joint ${quoteName(String(spec.joint))}`);
  const joint = model.jointIndex[spec.joint];
  const hand = handOf(model, joint);
  if (model.joints[joint].side !== "center" && (hand === undefined || hand !== allowedHand)) {
    throw new FieldError(`${field}.joint`, `${quoteName(spec.joint)} is not a joint of ${where}`);
  }
  const o = spec.offset;
  assertFiniteVec3(o, `${field}.offset`, "[x, y, z], three finite numbers in metres");
  const out = { joint, offset: vec3(o[0], o[1], o[2]), path: pathTo(model, joint) };
  return hand ? { ...out, hand } : out;
}

/** Whether two contacts name the same body point. */
export function sameContact(a: Contact, b: Contact): boolean {
  return a === b || (a.joint === b.joint && a.offset[0] === b.offset[0] && a.offset[1] === b.offset[1] && a.offset[2] === b.offset[2]);
}

/** The contact's world position for `pose` (places its joint path through FK in `data`). */
export function contactPoint(model: BodyModel, pose: Pose, data: FkData, contact: Contact, out: Vec3): Vec3 {
  updateJointPath(model, pose, data, contact.path);
  rotateVec3(out, data.worldRotation[contact.joint], contact.offset);
  return add3(out, out, data.worldPosition[contact.joint]);
}
