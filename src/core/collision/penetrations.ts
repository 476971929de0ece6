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

/** Every checked pair deeper than `PENETRATION_TOLERANCE`, from placed capsules. Allocation-free. */
export function findPenetrations(collision: CollisionModel, placement: CapsulePlacement, out: PenetrationList): PenetrationList {
  const pairs = collision.pairs;
  out.count = 0;
  for (let k = 0; k < pairs.length; k += 2) {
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
 * depth in millimetres — the report the CLI and the app show. Allocates its result.
 */
export function penetrations(model: BodyModel, pose: Pose, data: FkData, collision: CollisionModel = collisionModelOf(model)): Penetration[] {
  let s = placements.get(collision);
  if (!s) {
    s = { placement: createCapsulePlacement(collision), list: createPenetrationList(collision) };
    placements.set(collision, s);
  }
  placeCapsulesFromPose(model, collision, pose, data, s.placement);
  findPenetrations(collision, s.placement, s.list);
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
