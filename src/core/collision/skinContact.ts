/**
 * Contacts on the skin. A body landmark is a point of the skin, and an articulator is a point of
 * the hand that may lie inside the hand's flesh (a fingertip landmark is the bone's end, on the
 * finger's axis). For the articulator to touch the body instead of sinking in, its target is moved
 * off the body's surface, along the surface's normal, by the articulator's skin offset in that
 * direction:
 *
 *   target = s + n · δ(−n),  s: the landmark (or, if the landmark lies inside the collision model,
 *                             the nearest point of the surface of the capsule it is deepest in),
 *                          n: that capsule's outward normal there,
 *                          δ(u): how far the articulator lies behind its finger's skin facing u
 *                             (`capsuleSkinOffset`).
 *
 * δ(u) is the distance from the articulator to the plane that touches its skin shape K with
 * outward normal u (K's support plane): with the articulator at s + n·δ(−n) that plane is the
 * body's tangent plane at s, so K touches the body's tangent plane at s and, both being convex,
 * lies outside the body capsule. K is the hand capsule that carries the articulator (segment a–b,
 * radius r), except that on a finger's last bone the end b is drawn in by r: the drawn fingertip
 * ends on the tip landmark (figure/bodyGeometry.ts shortens the last phalanx by its tip radius),
 * while the collision capsule's cap reaches a radius past it. In closed form
 *
 *   δ(u) = clamp(r + max(u·(a − p), u·(b′ − p)), 0, r),   b′ = b − min(r, |b − a|)·(b − a)/|b − a|,
 *
 * p the articulator. A fingertip gets r·(1 − max(0, cos θ)), θ the angle between the finger's axis
 * and u: 0 end-on, r across (pad or side touching). A pad on its pad side gets its depth under the
 * skin (≈ 1.6 mm). The clamp: an articulator outside K is its own skin (0); more than r (the nail or
 * the far end of the finger facing the body: not a contact of this articulator) is capped at r so
 * that δ stays bounded. δ is continuous in u (a support function, min/max of continuous terms).
 */
import type { Articulator } from "../articulator.ts";
import type { BodyModel } from "../bodyModel.ts";
import { type FkData, updateJointPath } from "../forwardKinematics.ts";
import type { ReadonlyVec3, Vec3 } from "../math/vec3.ts";
import type { Pose } from "../pose.ts";
import type { Side } from "../boneNames.ts";
import { rotateVec3Inverse } from "../math/quat.ts";
import type { CollisionModel } from "./bodyCollisionModel.ts";
import { type CapsulePlacement, createCapsulePlacement, placeCapsule } from "./capsulePlacement.ts";
import { segmentDistanceSquared, segmentResult } from "./segmentDistance.ts";

const _segment = new Float64Array(6);
const _point = new Float64Array(6);
const _normal = new Float64Array(3);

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

/**
 * The articulator's skin offset δ(u) (metres, in [0, r]; see the file comment): how far the point
 * `p` lies behind the skin shape of the capsule a–b of radius `radius` facing the unit direction
 * `u` (from the articulator toward the body), all in one frame. `fingerEnd`: the capsule is a
 * finger's last bone, its end `b` the fingertip (the skin ends there, not a radius past it).
 * Never NaN: a non-finite `u` gives the isotropic depth's bound, `radius`.
 */
export function capsuleSkinOffset(a: ReadonlyVec3, b: ReadonlyVec3, radius: number, fingerEnd: boolean, p: ReadonlyVec3, u: ReadonlyVec3): number {
  let bx = b[0], by = b[1], bz = b[2];
  if (fingerEnd) {
    const dx = bx - a[0], dy = by - a[1], dz = bz - a[2];
    const length = Math.sqrt(dx * dx + dy * dy + dz * dz);
    if (length > 0) {
      const k = Math.min(radius, length) / length;
      bx -= k * dx;
      by -= k * dy;
      bz -= k * dz;
    }
  }
  const ua = u[0] * (a[0] - p[0]) + u[1] * (a[1] - p[1]) + u[2] * (a[2] - p[2]);
  const ub = u[0] * (bx - p[0]) + u[1] * (by - p[1]) + u[2] * (bz - p[2]);
  const s = radius + Math.max(ua, ub);
  if (!Number.isFinite(s)) return radius;
  return s <= 0 ? 0 : s < radius ? s : radius;
}

/** Whether joint `j` has no child: a finger's last bone (its capsule ends at the fingertip). */
function isLastBone(model: BodyModel, j: number): boolean {
  const joints = model.joints;
  for (let i = 0; i < joints.length; i++) if (joints[i].parent === j) return false;
  return true;
}

const _u = new Float64Array(3);

/**
 * The articulator's skin offset for a contact whose body surface has the outward world normal
 * `normal` (unit): `capsuleSkinOffset` of the hand capsule that carries it, toward −normal, in that
 * capsule's joint frame. Reads the joint's world rotation from `data` (place the hand first).
 * 0 when its joint has no hand capsule.
 */
export function articulatorSkinOffset(model: BodyModel, data: FkData, collision: CollisionModel, side: Side, articulator: Articulator, normal: ReadonlyVec3): number {
  const i = deepestHandCapsule(collision, side, articulator);
  if (i < 0) return 0;
  const c = collision.capsules[i];
  _u[0] = -normal[0];
  _u[1] = -normal[1];
  _u[2] = -normal[2];
  rotateVec3Inverse(_u, data.worldRotation[c.joint], _u);
  return capsuleSkinOffset(c.a, c.b, c.radius, c.part === "finger" && isLastBone(model, c.joint), articulator.offset, _u);
}

const placements = new WeakMap<CollisionModel, CapsulePlacement>();

/**
 * The target that puts the skin of `side`'s articulator on the skin at the world point `point`
 * (see the file comment), into `out`. `on`: whose skin the point is on — the body (torso, neck,
 * head: "body") or the other hand (its side; the point is moved off that hand's capsules). Places
 * those capsules and the articulator's hand through FK in `data`; the hand's orientation is the
 * pose's (the seed the arm is solved from). Allocation-free after the first call per collision model.
 */
export function skinContactTarget(
  model: BodyModel,
  pose: Pose,
  data: FkData,
  collision: CollisionModel,
  point: ReadonlyVec3,
  side: Side,
  articulator: Articulator,
  out: Vec3,
  on: "body" | Side = "body",
): Vec3 {
  let placement = placements.get(collision);
  if (!placement) {
    placement = createCapsulePlacement(collision);
    placements.set(collision, placement);
  }
  updateJointPath(model, pose, data, on === "body" ? collision.bodyJoints : collision.arms[on].joints);
  const surfaces = on === "body" ? collision.body : collision.arms[on].hand;
  for (let k = 0; k < 3; k++) _point[k] = _point[k + 3] = point[k];
  let best = -1, bestSigned = Infinity, bestT = 0;
  for (let i = 0; i < surfaces.length; i++) {
    placeCapsule(collision, surfaces[i], data, placement);
    segmentDistanceSquared(placement.ends, 6 * surfaces[i], _point, 0);
    const signed = Math.sqrt(segmentResult[0]) - collision.capsules[surfaces[i]].radius;
    if (signed < bestSigned) {
      bestSigned = signed;
      best = surfaces[i];
      bestT = segmentResult[1];
    }
  }
  if (best < 0) {
    out[0] = point[0];
    out[1] = point[1];
    out[2] = point[2];
    return out;
  }
  const e = placement.ends, o = 6 * best;
  const cx = e[o] + bestT * (e[o + 3] - e[o]), cy = e[o + 1] + bestT * (e[o + 4] - e[o + 1]), cz = e[o + 2] + bestT * (e[o + 5] - e[o + 2]);
  let nx = point[0] - cx, ny = point[1] - cy, nz = point[2] - cz;
  const d = Math.sqrt(nx * nx + ny * ny + nz * nz);
  if (!(d >= 1e-12)) {
    // On the axis itself (never for a landmark): no normal to speak of; leave the point as it is.
    out[0] = point[0];
    out[1] = point[1];
    out[2] = point[2];
    return out;
  }
  nx /= d;
  ny /= d;
  nz /= d;
  _normal[0] = nx;
  _normal[1] = ny;
  _normal[2] = nz;
  updateJointPath(model, pose, data, collision.arms[side].joints);
  const skin = articulatorSkinOffset(model, data, collision, side, articulator, _normal);
  const surface = bestSigned < 0 ? collision.capsules[best].radius : d; // pushed out to the surface if inside
  out[0] = cx + nx * (surface + skin);
  out[1] = cy + ny * (surface + skin);
  out[2] = cz + nz * (surface + skin);
  return out;
}
