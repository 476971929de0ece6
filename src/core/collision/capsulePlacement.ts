/**
 * World placement of the collision capsules for a pose: each capsule's two ends through its
 * joint's world transform. `CapsulePlacement` is allocated once per collision model; placing
 * allocates nothing.
 */
import type { BodyModel } from "../bodyModel.ts";
import { type FkData, updateJointPath } from "../forwardKinematics.ts";
import type { Pose } from "../pose.ts";
import type { CollisionModel } from "./bodyCollisionModel.ts";

export interface CapsulePlacement {
  /** Capsule i's ends: a at [6i, 6i + 3), b at [6i + 3, 6i + 6). */
  readonly ends: Float64Array;
}

export function createCapsulePlacement(collision: CollisionModel): CapsulePlacement {
  return { ends: new Float64Array(6 * collision.capsules.length) };
}

/** World ends of every capsule from `data`'s world transforms (run FK, or `placeCapsulesFromPose`, first). */
export function placeCapsules(collision: CollisionModel, data: FkData, out: CapsulePlacement): CapsulePlacement {
  const caps = collision.capsules;
  for (let i = 0; i < caps.length; i++) placeCapsule(collision, i, data, out);
  return out;
}

/** One capsule's world ends from `data`. */
export function placeCapsule(collision: CollisionModel, i: number, data: FkData, out: CapsulePlacement): void {
  const c = collision.capsules[i];
  const q = data.worldRotation[c.joint], p = data.worldPosition[c.joint];
  const e = out.ends;
  rotateInto(e, 6 * i, q, c.a, p);
  rotateInto(e, 6 * i + 3, q, c.b, p);
}

/** Places the joints the capsules hang on (FK of that part of the tree) and then the capsules. */
export function placeCapsulesFromPose(model: BodyModel, collision: CollisionModel, pose: Pose, data: FkData, out: CapsulePlacement): CapsulePlacement {
  updateJointPath(model, pose, data, collision.joints);
  return placeCapsules(collision, data, out);
}

function rotateInto(out: Float64Array, o: number, q: ArrayLike<number>, v: ArrayLike<number>, p: ArrayLike<number>): void {
  const qx = q[0], qy = q[1], qz = q[2], qw = q[3];
  const vx = v[0], vy = v[1], vz = v[2];
  // t = 2·q⃗ × v; v' = v + w·t + q⃗ × t
  const tx = 2 * (qy * vz - qz * vy), ty = 2 * (qz * vx - qx * vz), tz = 2 * (qx * vy - qy * vx);
  out[o] = vx + qw * tx + (qy * tz - qz * ty) + p[0];
  out[o + 1] = vy + qw * ty + (qz * tx - qx * tz) + p[1];
  out[o + 2] = vz + qw * tz + (qx * ty - qy * tx) + p[2];
}
