/**
 * Penetration report for a pose: which capsules of the collision model intersect which, and by
 * how much. The depth of two intersecting capsules is r₁ + r₂ − (distance of their axes): the
 * least distance one has to move for them to touch only. Pairs checked: every arm capsule
 * (upper arm, forearm, palm, finger bones) against the torso, neck and head, and the two arms
 * against each other (`CollisionModel.pairs`); a hand's own bones and an arm's own joints are not.
 */
import type { BodyModel } from "../bodyModel.ts";
import type { FkData } from "../forwardKinematics.ts";
import type { Pose } from "../pose.ts";
import { type CollisionModel, collisionModelOf } from "./bodyCollisionModel.ts";
import { type CapsulePlacement, createCapsulePlacement, placeCapsulesFromPose } from "./capsulePlacement.ts";
import { segmentDistanceSquared, segmentResult } from "./segmentDistance.ts";

/** Depths up to this (metres) count as touching, not entering: a contact placed on the skin rests exactly there. */
export const PENETRATION_TOLERANCE = 1e-6;

export interface PenetrationList {
  count: number;
  /** Capsule indices of pair k. */
  readonly first: Int32Array;
  readonly second: Int32Array;
  /** Metres. */
  readonly depth: Float64Array;
}

export function createPenetrationList(collision: CollisionModel): PenetrationList {
  const n = collision.pairs.length / 2;
  return { count: 0, first: new Int32Array(n), second: new Int32Array(n), depth: new Float64Array(n) };
}

/** Depth (metres, negative: the clearance) of capsules i and j as placed. */
export function capsuleDepth(collision: CollisionModel, placement: CapsulePlacement, i: number, j: number): number {
  segmentDistanceSquared(placement.ends, 6 * i, placement.ends, 6 * j);
  return collision.capsules[i].radius + collision.capsules[j].radius - Math.sqrt(segmentResult[0]);
}

let _bounds = new Float64Array(0);

/** Each capsule's bounding sphere (centre, radius) into `_bounds`: a pair whose spheres are apart cannot touch. */
function boundCapsules(collision: CollisionModel, placement: CapsulePlacement): void {
  const n = collision.capsules.length;
  if (_bounds.length < 4 * n) _bounds = new Float64Array(4 * n);
  const e = placement.ends;
  for (let i = 0; i < n; i++) {
    const o = 6 * i;
    const dx = e[o + 3] - e[o], dy = e[o + 4] - e[o + 1], dz = e[o + 5] - e[o + 2];
    _bounds[4 * i] = e[o] + 0.5 * dx;
    _bounds[4 * i + 1] = e[o + 1] + 0.5 * dy;
    _bounds[4 * i + 2] = e[o + 2] + 0.5 * dz;
    _bounds[4 * i + 3] = 0.5 * Math.sqrt(dx * dx + dy * dy + dz * dz) + collision.capsules[i].radius;
  }
}

function spheresApart(i: number, j: number): boolean {
  const b = _bounds;
  const dx = b[4 * i] - b[4 * j], dy = b[4 * i + 1] - b[4 * j + 1], dz = b[4 * i + 2] - b[4 * j + 2];
  const r = b[4 * i + 3] + b[4 * j + 3];
  return dx * dx + dy * dy + dz * dz > r * r;
}

/** Whether capsule i is one of `resting` (capsules on a contact, checked against the other arm only). */
function rests(resting: ArrayLike<number> | undefined, i: number): boolean {
  if (!resting) return false;
  for (let k = 0; k < resting.length; k++) if (resting[k] === i) return true;
  return false;
}

/**
 * Every checked pair deeper than `PENETRATION_TOLERANCE`, from placed capsules. `resting`: hand
 * capsules that rest on a contact — a fingertip on the lips is not a penetration — so their pairs
 * with the torso, neck and head are left out (the rest of the hand is checked). Allocation-free
 * after the first call.
 */
export function findPenetrations(collision: CollisionModel, placement: CapsulePlacement, out: PenetrationList, resting?: ArrayLike<number>): PenetrationList {
  const pairs = collision.pairs;
  const caps = collision.capsules;
  out.count = 0;
  boundCapsules(collision, placement);
  for (let k = 0; k < pairs.length; k += 2) {
    if (spheresApart(pairs[k], pairs[k + 1])) continue;
    if (caps[pairs[k + 1]].side === "center" && rests(resting, pairs[k])) continue;
    const depth = capsuleDepth(collision, placement, pairs[k], pairs[k + 1]);
    if (depth > PENETRATION_TOLERANCE) {
      out.first[out.count] = pairs[k];
      out.second[out.count] = pairs[k + 1];
      out.depth[out.count++] = depth;
    }
  }
  return out;
}

export interface Penetration {
  /** Capsule names, the arm's first. */
  readonly a: string;
  readonly b: string;
  /** Millimetres. */
  readonly depth: number;
}

const placements = new WeakMap<CollisionModel, { placement: CapsulePlacement; list: PenetrationList }>();

/**
 * The penetrations of `pose` (places the capsules' joints through FK in `data`), deepest first,
 * depth in millimetres — the report the CLI and the app show. `resting`: capsules on a contact
 * (`findPenetrations`). Allocates its result.
 */
export function penetrations(model: BodyModel, pose: Pose, data: FkData, collision: CollisionModel = collisionModelOf(model), resting?: ArrayLike<number>): Penetration[] {
  let s = placements.get(collision);
  if (!s) {
    s = { placement: createCapsulePlacement(collision), list: createPenetrationList(collision) };
    placements.set(collision, s);
  }
  placeCapsulesFromPose(model, collision, pose, data, s.placement);
  findPenetrations(collision, s.placement, s.list, resting);
  const out: Penetration[] = [];
  for (let k = 0; k < s.list.count; k++) {
    out.push({ a: collision.capsules[s.list.first[k]].name, b: collision.capsules[s.list.second[k]].name, depth: s.list.depth[k] * 1000 });
  }
  return out.sort((x, y) => y.depth - x.depth);
}

/** The deepest penetration of placed capsules, metres (0 when none). */
export function deepestPenetration(collision: CollisionModel, placement: CapsulePlacement): number {
  const pairs = collision.pairs;
  let worst = 0;
  for (let k = 0; k < pairs.length; k += 2) worst = Math.max(worst, capsuleDepth(collision, placement, pairs[k], pairs[k + 1]));
  return worst;
}
