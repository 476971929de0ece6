/**
 * A contact pins an arm's articulator to a point of the body: a landmark (the chin, the
 * sternum…) or any point given in the frame of a torso, neck or head joint. The point is
 * recomputed through FK at every frame, so the contact holds exactly while the torso or head
 * move. Points on the arms are not offered: they would make one arm's solve depend on the other's.
 */
import type { BodyModel } from "../core/bodyModel.ts";
import { type BoneName, isBoneName } from "../core/boneNames.ts";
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
}

export type ContactSpec = { readonly landmark: string } | { readonly joint: BoneName | string; readonly offset: ReadonlyVec3 };

function pathTo(model: BodyModel, joint: number): Int32Array {
  const path: number[] = [];
  for (let j = joint; j >= 0; j = model.joints[j].parent) path.unshift(j);
  return Int32Array.from(path);
}

/** Resolves a contact; throws a RangeError naming `field` for an unknown or non-body point. */
export function createContact(model: BodyModel, spec: ContactSpec, field = "contact"): Contact {
  if (spec === null || typeof spec !== "object") throw new FieldError(field, "expected { landmark } or { joint, offset }");
  if ("landmark" in spec) {
    const index = model.landmarkIndex.get(spec.landmark);
    if (index === undefined) throw new FieldError(`${field}.landmark`, `unknown landmark ${quoteName(spec.landmark)}`);
    const l = model.landmarks[index];
    if (model.joints[l.joint].side !== "center") throw new FieldError(`${field}.landmark`, `${quoteName(spec.landmark)} is not on the torso or head`);
    return { joint: l.joint, offset: vec3(l.offset[0], l.offset[1], l.offset[2]), landmark: spec.landmark, path: pathTo(model, l.joint) };
  }
  if (typeof spec.joint !== "string" || !isBoneName(spec.joint)) throw new FieldError(`${field}.joint`, `unknown joint ${quoteName(String(spec.joint))}`);
  const joint = model.jointIndex[spec.joint];
  if (model.joints[joint].side !== "center") throw new FieldError(`${field}.joint`, `${quoteName(spec.joint)} is not a torso, neck or head joint`);
  const o = spec.offset;
  assertFiniteVec3(o, `${field}.offset`, "[x, y, z], three finite numbers in metres");
  return { joint, offset: vec3(o[0], o[1], o[2]), path: pathTo(model, joint) };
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
