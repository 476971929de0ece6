/**
 * The articulator: the point of the hand that IK puts on the target — a fingertip, the thumb pad,
 * a knuckle, the palm, or any point given in the frame of the hand or one of its finger joints.
 * Fingers are posed by FK and held while the arm is solved, so for one solve the articulator is
 * a fixed point of the hand frame.
 */
import type { BodyModel } from "./bodyModel.ts";
import { isInHand } from "./bodyModel.ts";
import { type BoneName, type Side, isBoneName } from "./boneNames.ts";
import { type FkData, updateLocalRotation } from "./forwardKinematics.ts";
import { type ReadonlyVec3, type Vec3, vec3 } from "./math/vec3.ts";
import type { Pose } from "./pose.ts";
import { FieldError, assertFiniteVec3, quoteName } from "./fieldError.ts";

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

/**
 * The articulator's position in the frame of the hand `hand`, with the fingers as posed: each
 * finger joint's local rotation (FK's memo, brought up to date) and offset, over FK's flat arrays
 * (rotateVec3 then add3 per joint, the same operations written out).
 */
export function articulatorInHand(model: BodyModel, pose: Pose, data: FkData, articulator: Articulator, hand: number, out: Vec3): Vec3 {
  const { parent, offset } = data.layout;
  const L = data.localFlat, o = articulator.offset;
  let px = o[0], py = o[1], pz = o[2];
  for (let j = articulator.joint; j !== hand; j = parent[j]) {
    updateLocalRotation(model, pose, data, j);
    const j4 = 4 * j, j3 = 3 * j;
    const qx = L[j4], qy = L[j4 + 1], qz = L[j4 + 2], qw = L[j4 + 3];
    const tx = 2 * (qy * pz - qz * py), ty = 2 * (qz * px - qx * pz), tz = 2 * (qx * py - qy * px);
    const rx = px + qw * tx + (qy * tz - qz * ty);
    const ry = py + qw * ty + (qz * tx - qx * tz);
    const rz = pz + qw * tz + (qx * ty - qy * tx);
    px = rx + offset[j3];
    py = ry + offset[j3 + 1];
    pz = rz + offset[j3 + 2];
  }
  out[0] = px;
  out[1] = py;
  out[2] = pz;
  return out;
}
