// FROZEN ORACLE — do not edit. A verbatim copy of src/core/articulator.ts at commit 7aaf815 (before the
// issue 17 optimisation), imports redirected: test/armOracle.test.ts checks that the live solver and
// recovery agree with it within 1e-12. Delete this folder once issue 17's rewrite has landed.
/**
 * The articulator: the point of the hand that IK puts on the target — a fingertip, the thumb pad,
 * a knuckle, the palm, or any point given in the frame of the hand or one of its finger joints.
 * Fingers are posed by FK and held while the arm is solved, so for one solve the articulator is
 * a fixed point of the hand frame.
 */
import type { BodyModel } from "../../src/core/bodyModel.ts";
import { isInHand } from "../../src/core/bodyModel.ts";
import { type BoneName, type Side, isBoneName } from "../../src/core/boneNames.ts";
import { type FkData, localRotation } from "./forwardKinematics.ts";
import { rotateVec3 } from "./math/quat.ts";
import { type ReadonlyVec3, type Vec3, add3, copy3, vec3 } from "./math/vec3.ts";
import type { Pose } from "../../src/core/pose.ts";
import { FieldError, assertFiniteVec3, quoteName } from "../../src/core/fieldError.ts";

export interface Articulator {
  /** The joint the point is fixed to: the hand or one of its finger joints. */
  readonly joint: number;
  /** The point in that joint's local frame, metres. */
  readonly offset: Vec3;
  /** The landmark it came from, if any (for display). */
  readonly landmark?: string;
}

export type ArticulatorSpec = string | { readonly joint: BoneName | string; readonly offset: ReadonlyVec3 };

/**
 * Resolves a landmark name of `side`'s hand, or a point in one of its joints' frames.
 * Throws a RangeError naming `field` when the landmark or joint is unknown or not on that hand.
 */
export function createArticulator(model: BodyModel, side: Side, spec: ArticulatorSpec, field = "articulator"): Articulator {
  if (typeof spec === "string") {
    const index = model.landmarkIndex.get(spec);
    if (index === undefined) throw new FieldError(field, `unknown landmark ${quoteName(spec)}`);
    const l = model.landmarks[index];
    if (!isInHand(model, side, l.joint)) throw new FieldError(field, `landmark ${quoteName(spec)} is not on the ${side} hand`);
    return { joint: l.joint, offset: vec3(l.offset[0], l.offset[1], l.offset[2]), landmark: spec };
  }
  if (spec === null || typeof spec !== "object") throw new FieldError(field, "expected a landmark name or { joint, offset }");
  if (typeof spec.joint !== "string" || !isBoneName(spec.joint)) throw new FieldError(`${field}.joint`, `unknown joint ${quoteName(String(spec.joint))}`);
  const joint = model.jointIndex[spec.joint];
  if (!isInHand(model, side, joint)) throw new FieldError(`${field}.joint`, `${quoteName(spec.joint)} is not the ${side} hand or one of its fingers`);
  const o = spec.offset;
  assertFiniteVec3(o, `${field}.offset`, "[x, y, z], three finite numbers in metres");
  return { joint, offset: vec3(o[0], o[1], o[2]) };
}

const _p = vec3();

/** The articulator's position in the frame of the hand `hand`, with the fingers as posed. */
export function articulatorInHand(model: BodyModel, pose: Pose, data: FkData, articulator: Articulator, hand: number, out: Vec3): Vec3 {
  copy3(_p, articulator.offset);
  for (let j = articulator.joint; j !== hand; j = model.joints[j].parent) {
    rotateVec3(_p, localRotation(model, pose, data, j), _p);
    add3(_p, _p, model.joints[j].offset);
  }
  return copy3(out, _p);
}
