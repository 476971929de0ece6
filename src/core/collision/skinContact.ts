/**
 * Contacts on the skin. A body landmark is a point of the skin, and an articulator is a point of
 * the hand that may lie inside the hand's flesh (a pad landmark lies a little under the finger
 * capsule's surface, a knuckle or an arbitrary point anywhere). For the articulator's skin to touch
 * the body instead of sinking in, its target is moved off the surface, along the surface's normal,
 * by the articulator's skin offset in the direction of the contact:
 *
 *   target = s + n · δ(−n),  s: the landmark (or, if the landmark lies inside the collision model,
 *                             the nearest point of the surface of the capsule it is deepest in),
 *                          n: that capsule's outward normal there,
 *                          δ(u): how far the articulator lies behind the skin of its hand capsule
 *                             facing u (`capsuleSkinOffset`).
 *
 * δ(u) is the distance from the articulator p to the plane that touches its capsule (segment a–b,
 * radius r) with outward normal u — the capsule's support plane:
 *
 *   δ(u) = clamp(r + max(u·(a − p), u·(b − p)), 0, r).
 *
 * With the articulator at s + n·δ(−n) that plane is the body's tangent plane at s: the finger
 * capsule touches it and, both capsules being convex, lies outside the body capsule. A fingertip
 * landmark is the apex of its finger's last capsule (the collision model ends that cap on the
 * landmark), so δ = r·(1 − cos θ) for θ ≤ 90° between the finger's axis and u: 0 end-on (the tip is
 * the skin there), r across (pad or side touching), continuous and smooth in between. The clamp: an
 * articulator outside its capsule is its own skin (0); more than r — the nail or the far end of the
 * finger facing the body, not a contact of this articulator — is capped at r so that δ stays
 * bounded. δ is continuous in u (the support function is Lipschitz, with constant max(|a − p|, |b − p|)).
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
  const hand = (side === "left" ? collision.arms.left : collision.arms.right).hand; // named, not [side]: a megamorphic keyed load can miss into the runtime, which allocates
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
 * all of them): the least of its skin offsets over all directions. A pad ≈ 1.6 mm; a fingertip
 * (the apex of its finger's cap) or the palm landmark (already on the skin) 0.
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
 * `u` (from the articulator toward the body), all in one frame. Never NaN: a non-finite `u`
 * gives the bound, `radius`.
 */
export function capsuleSkinOffset(a: ReadonlyVec3, b: ReadonlyVec3, radius: number, p: ReadonlyVec3, u: ReadonlyVec3): number {
  _radius[0] = radius;
  skinOffsetInto(a, b, p, u);
  return _offset[0];
}

// The playback frame reaches the skin offset at every contact frame through calls V8 does not
// inline (the callers are large), and doubles crossing such calls are boxed on the heap: the
// radius goes in and the offset comes out through these arrays, so the frame allocates nothing.
const _radius = new Float64Array(1);
const _offset = new Float64Array(1);

/** `capsuleSkinOffset` with the radius read from `_radius[0]`, written to `_offset[0]`. */
function skinOffsetInto(a: ReadonlyVec3, b: ReadonlyVec3, p: ReadonlyVec3, u: ReadonlyVec3): void {
  const radius = _radius[0];
  const ua = u[0] * (a[0] - p[0]) + u[1] * (a[1] - p[1]) + u[2] * (a[2] - p[2]);
  const ub = u[0] * (b[0] - p[0]) + u[1] * (b[1] - p[1]) + u[2] * (b[2] - p[2]);
  const s = radius + Math.max(ua, ub);
  if (!Number.isFinite(s)) _offset[0] = radius > 0 && radius < Infinity ? radius : 0;
  else _offset[0] = s <= 0 ? 0 : s < radius ? s : radius;
}

const _u = new Float64Array(3);

/**
 * The articulator's skin offset for a contact whose body surface has the outward world normal
 * `normal` (unit): `capsuleSkinOffset` of the hand capsule that carries it, toward −normal, in that
 * capsule's joint frame. Reads the joint's world rotation from `data` (place the hand first).
 * 0 when its joint has no hand capsule.
 */
export function articulatorSkinOffset(data: FkData, collision: CollisionModel, side: Side, articulator: Articulator, normal: ReadonlyVec3): number {
  articulatorSkinOffsetInto(data, collision, side, articulator, normal);
  return _offset[0];
}

/** `articulatorSkinOffset`, written to `_offset[0]` (see `_offset`). */
function articulatorSkinOffsetInto(data: FkData, collision: CollisionModel, side: Side, articulator: Articulator, normal: ReadonlyVec3): void {
  const i = deepestHandCapsule(collision, side, articulator);
  if (i < 0) {
    _offset[0] = 0;
    return;
  }
  const c = collision.capsules[i];
  _u[0] = -normal[0];
  _u[1] = -normal[1];
  _u[2] = -normal[2];
  rotateVec3Inverse(_u, data.worldRotation[c.joint], _u);
  _radius[0] = c.radius;
  skinOffsetInto(c.a, c.b, articulator.offset, _u);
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
  const onArm = on === "body" ? null : on === "left" ? collision.arms.left : collision.arms.right;
  updateJointPath(model, pose, data, onArm === null ? collision.bodyJoints : onArm.joints);
  const surfaces = onArm === null ? collision.body : onArm.hand;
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
  updateJointPath(model, pose, data, (side === "left" ? collision.arms.left : collision.arms.right).joints);
  articulatorSkinOffsetInto(data, collision, side, articulator, _normal);
  const skin = _offset[0];
  // A body point inside the model is pushed out to the capsule's surface; a point of the other hand
  // is the skin itself (the palm capsule is round in section, up to 2 cm off a flat palm): only its
  // normal comes from the capsule.
  const surface = on === "body" && bestSigned < 0 ? collision.capsules[best].radius : d;
  out[0] = cx + nx * (surface + skin);
  out[1] = cy + ny * (surface + skin);
  out[2] = cz + nz * (surface + skin);
  return out;
}
