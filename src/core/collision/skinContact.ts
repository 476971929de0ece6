/**
 * Contacts on the skin. A body landmark is a point of the skin, and an articulator is a point of
 * the hand that may lie inside the hand's flesh (a fingertip landmark is the bone's end). For the
 * articulator to touch the body instead of sinking in, its target is moved off the body's
 * surface, along the surface's normal, by the articulator's skin radius:
 *
 *   target = s + n · r,   s: the landmark (or, if the landmark lies inside the collision model, the
 *                          nearest point of the surface of the capsule it is deepest in),
 *                         n: that capsule's outward normal there,
 *                         r: how deep the articulator sits inside its own hand capsules.
 *
 * Then the articulator's capsule touches the body capsule at s (their depth is 0).
 */
import type { Articulator } from "../articulator.ts";
import type { BodyModel } from "../bodyModel.ts";
import { type FkData, updateJointPath } from "../forwardKinematics.ts";
import type { ReadonlyVec3, Vec3 } from "../math/vec3.ts";
import type { Pose } from "../pose.ts";
import type { Side } from "../boneNames.ts";
import type { CollisionModel } from "./bodyCollisionModel.ts";
import { type CapsulePlacement, createCapsulePlacement, placeCapsule } from "./capsulePlacement.ts";
import { segmentDistanceSquared, segmentResult } from "./segmentDistance.ts";

const _segment = new Float64Array(6);
const _point = new Float64Array(6);

/** The depth found by `deepestHandCapsule` (metres; −Infinity when the joint has no hand capsule). */
const _depth = new Float64Array(1);

/**
 * Of the hand capsules of the articulator's joint, the one it lies deepest in (or, outside all of
 * them, the nearest), its depth in `_depth[0]`; −1 if the joint has none. Allocation-free: the
 * playback evaluator asks at every contact frame.
 */
function deepestHandCapsule(collision: CollisionModel, side: Side, articulator: Articulator): number {
  const hand = collision.arms[side].hand;
  let best = -1, bestDepth = -Infinity;
  const o = articulator.offset;
  for (let k = 0; k < 3; k++) _point[k] = _point[k + 3] = o[k];
  for (let i = 0; i < hand.length; i++) {
    const c = collision.capsules[hand[i]];
    if (c.joint !== articulator.joint) continue;
    for (let k = 0; k < 3; k++) {
      _segment[k] = c.a[k];
      _segment[k + 3] = c.b[k];
    }
    segmentDistanceSquared(_segment, 0, _point, 0);
    const depth = c.radius - Math.sqrt(segmentResult[0]);
    if (depth > bestDepth) {
      bestDepth = depth;
      best = hand[i];
    }
  }
  _depth[0] = bestDepth;
  return best;
}

/**
 * How far the articulator lies inside the hand capsules of its own joint (metres, 0 if outside
 * all of them): the fingertip landmark at a bone's end gives the finger's radius, a pad or the
 * palm landmark (already on the skin) little or nothing.
 */
export function articulatorSkinRadius(collision: CollisionModel, side: Side, articulator: Articulator): number {
  deepestHandCapsule(collision, side, articulator);
  return Math.max(0, _depth[0]);
}

/**
 * The hand capsule that carries the articulator (of its joint, the one it lies deepest in, or, if
 * outside all of them, the nearest): what rests on the body at a contact. −1 if its joint has none.
 */
export function articulatorCapsule(collision: CollisionModel, side: Side, articulator: Articulator): number {
  return deepestHandCapsule(collision, side, articulator);
}

const placements = new WeakMap<CollisionModel, CapsulePlacement>();

/**
 * The target that puts an articulator of skin radius `skin` on the body at the world point
 * `point` (see the file comment), into `out`. Places the torso, neck and head through FK in
 * `data`. Allocation-free after the first call per collision model.
 */
export function skinContactTarget(
  model: BodyModel,
  pose: Pose,
  data: FkData,
  collision: CollisionModel,
  point: ReadonlyVec3,
  skin: number,
  out: Vec3,
): Vec3 {
  let placement = placements.get(collision);
  if (!placement) {
    placement = createCapsulePlacement(collision);
    placements.set(collision, placement);
  }
  updateJointPath(model, pose, data, collision.bodyJoints);
  for (let k = 0; k < 3; k++) _point[k] = _point[k + 3] = point[k];
  let best = -1, bestSigned = Infinity, bestT = 0;
  const body = collision.body;
  for (let i = 0; i < body.length; i++) {
    placeCapsule(collision, body[i], data, placement);
    segmentDistanceSquared(placement.ends, 6 * body[i], _point, 0);
    const signed = Math.sqrt(segmentResult[0]) - collision.capsules[body[i]].radius;
    if (signed < bestSigned) {
      bestSigned = signed;
      best = body[i];
      bestT = segmentResult[1];
    }
  }
  const e = placement.ends, o = 6 * best;
  const cx = e[o] + bestT * (e[o + 3] - e[o]), cy = e[o + 1] + bestT * (e[o + 4] - e[o + 1]), cz = e[o + 2] + bestT * (e[o + 5] - e[o + 2]);
  let nx = point[0] - cx, ny = point[1] - cy, nz = point[2] - cz;
  const d = Math.sqrt(nx * nx + ny * ny + nz * nz);
  if (d < 1e-12) {
    // On the axis itself (never for a landmark): no normal to speak of; leave the point as it is.
    out[0] = point[0];
    out[1] = point[1];
    out[2] = point[2];
    return out;
  }
  nx /= d;
  ny /= d;
  nz /= d;
  const surface = bestSigned < 0 ? collision.capsules[best].radius : d; // pushed out to the surface if inside
  out[0] = cx + nx * (surface + skin);
  out[1] = cy + ny * (surface + skin);
  out[2] = cz + nz * (surface + skin);
  return out;
}
