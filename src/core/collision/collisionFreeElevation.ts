/**
 * The elevations at which one arm's upper arm and forearm stay outside the torso, neck and head,
 * for a given target, articulator and wrist — found by exact root finding, not by sampling.
 *
 * For a fixed solve everything below the shoulder turns rigidly about the line shoulder → target
 * as the elevation changes: q(δ) = P·R_y(δ)·Q (`feasibleElevation.ts`), so every point of the
 * upper arm and the forearm runs on a circle about that line, p(δ) = O + cos δ·U + sin δ·V with
 * |U| = |V| = ρ (its distance from the line) and U ⊥ V. For one arm capsule against one body
 * capsule let g(δ) = (distance of their axes) − (sum of radii); the arm enters the body where
 * g < 0. g is continuous and, because every point of the arm segment moves at most
 * 2·ρmax·sin(|Δδ|/2) ≤ ρmax·|Δδ| (ρmax: the larger ρ of the segment's two ends), it obeys
 *
 *   |g(δ₁) − g(δ₀)| ≤ ρmax·|δ₁ − δ₀|  and  ≤ 2·ρmax·sin(|δ₁ − δ₀|/2).
 *
 * So an interval [a, b] whose end values have one sign and satisfy |g(a)| + |g(b)| > ρmax·(b − a),
 * or min(|g(a)|, |g(b)|) > 2·ρmax·sin((b − a)/4), provably contains no zero. Starting from 16
 * pieces of the circle, pieces that cannot be excluded are halved (depth first, left to right);
 * a piece whose ends differ in sign and that has shrunk below `ISOLATION_WIDTH` holds the zero,
 * which is then bisected to machine precision. The zeros split the circle into runs of one sign:
 * the runs where g < 0 are removed from the circle. What this can miss is a graze inside one
 * piece narrower than `ISOLATION_WIDTH` with both ends outside: a dip of g below zero by less than
 * ρmax·ISOLATION_WIDTH/2 (under 1e-10 m for any arm) — never a penetration anyone can see.
 */
import type { ArmChain } from "../armChain.ts";
import type { ArmIk } from "../armIk.ts";
import { shoulderFrame } from "../armGeometry.ts";
import type { BodyModel } from "../bodyModel.ts";
import { type FkData, updateJointPath } from "../forwardKinematics.ts";
import { type Quat, axisAngleQuat, quat, rotateVec3 } from "../math/quat.ts";
import { type Vec3, vec3 } from "../math/vec3.ts";
import type { Pose } from "../pose.ts";
import { type ArcSet, createArcSet, intersectArc, setFullCircle } from "../limits/circleArcs.ts";
import {
  type ElevationIntervals,
  type ShoulderFamily,
  arcsToElevationIntervals,
  createShoulderFamily,
  feasibleDeltaArcs,
} from "../limits/feasibleElevation.ts";
import { type LimitModel, limitModelOf } from "../limits/limitModel.ts";
import { type CollisionModel, collisionModelOf } from "./bodyCollisionModel.ts";
import { type CapsulePlacement, createCapsulePlacement, placeCapsule } from "./capsulePlacement.ts";
import { segmentDistanceSquared } from "./segmentDistance.ts";

const TURN = 2 * Math.PI;
/** Below this width (radians) a piece with a sign change is taken to hold one zero. */
export const ISOLATION_WIDTH = 1e-9;
const START_PIECES = 16;

/**
 * The circles of the arm's capsule ends for the last `armCircles` call: for capsule end k
 * (0, 1: upper arm a, b; 2, 3: forearm a, b) O at [9k, 9k + 3), U at [9k + 3, …), V at [9k + 6, …).
 */
const _circles = new Float64Array(36);
const _rho = new Float64Array(4);
const _armRadius = new Float64Array(2);
const _elbow: Quat = quat();
const _p: Vec3 = vec3();
const _c: Vec3 = vec3();
const _w: Vec3 = vec3();
const _axis: Vec3 = vec3();
const _shoulder: Vec3 = vec3();

/** v (right-arm form, canonical child coordinates) → world direction: P, the mirror, the collar. */
function toWorld(chain: ArmChain, P: Quat, collar: Quat, v: Vec3, out: Float64Array, o: number): void {
  rotateVec3(_w, P, v);
  if (chain.mirrored) _w[0] = -_w[0];
  rotateVec3(_w, collar, _w);
  out[o] = _w[0];
  out[o + 1] = _w[1];
  out[o + 2] = _w[2];
}

/** Circle of one arm point given in right-arm form as c = Q·p (the shoulder's child frame). */
function circleOf(chain: ArmChain, P: Quat, collar: Quat, c: Vec3, k: number): void {
  const o = 9 * k;
  _p[0] = 0;
  _p[1] = c[1];
  _p[2] = 0;
  toWorld(chain, P, collar, _p, _circles, o);
  _circles[o] += _shoulder[0];
  _circles[o + 1] += _shoulder[1];
  _circles[o + 2] += _shoulder[2];
  _p[0] = c[0];
  _p[1] = 0;
  _p[2] = c[2];
  toWorld(chain, P, collar, _p, _circles, o + 3);
  _p[0] = c[2];
  _p[1] = 0;
  _p[2] = -c[0];
  toWorld(chain, P, collar, _p, _circles, o + 6);
  _rho[k] = Math.hypot(c[0], c[2]);
}

/** A point of an arm joint's frame in the right arm's form (the left arm's are reflected). */
function rightForm(chain: ArmChain, v: ArrayLike<number>, out: Vec3): Vec3 {
  out[0] = chain.mirrored ? -v[0] : v[0];
  out[1] = v[1];
  out[2] = v[2];
  return out;
}

/**
 * Fills the circles of the upper arm's and forearm's capsule ends for the solve described by
 * `family` (after `feasibleDeltaArcs` on the same request). Places the collar through FK in `data`.
 */
function armCircles(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, family: ShoulderFamily, collision: CollisionModel): void {
  const collar = shoulderFrame(model, chain, pose, data, _shoulder);
  const arm = collision.arms[chain.side];
  const upper = collision.capsules[arm.upperArm], fore = collision.capsules[arm.forearm];
  _armRadius[0] = upper.radius;
  _armRadius[1] = fore.radius;
  rotateVec3(_c, family.Q, rightForm(chain, upper.a, _p));
  circleOf(chain, family.P, collar, _c, 0);
  rotateVec3(_c, family.Q, rightForm(chain, upper.b, _p));
  circleOf(chain, family.P, collar, _c, 1);
  // Forearm points: through the elbow offset and the elbow's flexion γ.
  const elbow = model.joints[chain.elbow];
  rightForm(chain, elbow.dofs[0].axis, _axis);
  if (chain.mirrored) {
    // An axis is a pseudo-vector: the reflected joint's axis is −S·a.
    _axis[0] = -_axis[0];
    _axis[1] = -_axis[1];
    _axis[2] = -_axis[2];
  }
  axisAngleQuat(_elbow, _axis, family.gamma);
  for (let k = 0; k < 2; k++) {
    rightForm(chain, k === 0 ? fore.a : fore.b, _p);
    rotateVec3(_c, _elbow, _p);
    rightForm(chain, elbow.offset, _p);
    _c[0] += _p[0];
    _c[1] += _p[1];
    _c[2] += _p[2];
    rotateVec3(_c, family.Q, _c);
    circleOf(chain, family.P, collar, _c, 2 + k);
  }
}

// The pair being searched: arm segment (circle ends e0, e1), body segment, sum of radii.
let _e0 = 0, _e1 = 0, _sumRadii = 0;
let _b0x = 0, _b0y = 0, _b0z = 0, _b1x = 0, _b1y = 0, _b1z = 0;

/** g(δ) of the current pair: axis distance minus the sum of radii (metres). */
function clearance(delta: number): number {
  const c = Math.cos(delta), s = Math.sin(delta);
  const C = _circles;
  const a = 9 * _e0, b = 9 * _e1;
  return (
    Math.sqrt(
      segmentDistanceSquared(
        C[a] + c * C[a + 3] + s * C[a + 6], C[a + 1] + c * C[a + 4] + s * C[a + 7], C[a + 2] + c * C[a + 5] + s * C[a + 8],
        C[b] + c * C[b + 3] + s * C[b + 6], C[b + 1] + c * C[b + 4] + s * C[b + 7], C[b + 2] + c * C[b + 5] + s * C[b + 8],
        _b0x, _b0y, _b0z, _b1x, _b1y, _b1z,
      ),
    ) - _sumRadii
  );
}

const STACK_DEPTH = 4 * 80;
const _stack = new Float64Array(STACK_DEPTH);
/** Sign changes of the current pair, in increasing δ: position and whether g goes below zero there. */
const _zeroAt = new Float64Array(64);
const _zeroEnters = new Uint8Array(64);
let _zeroCount = 0;

/** The zero in [a, b] (g(a), g(b) of different signs), bisected until the halves no longer differ. */
function bisectZero(a: number, ga: number, b: number): number {
  const below = ga < 0;
  for (let i = 0; i < 64; i++) {
    const m = 0.5 * (a + b);
    if (m <= a || m >= b) break;
    if (clearance(m) < 0 === below) a = m;
    else b = m;
  }
  return 0.5 * (a + b);
}

/** Finds every sign change of g on [−π, π) (see the file comment). Returns g(−π) < 0. */
function isolateZeros(L: number): boolean {
  _zeroCount = 0;
  const step = TURN / START_PIECES;
  const g0 = clearance(-Math.PI);
  let top = 0;
  // The pieces are pushed right to left, so that the stack hands them out left to right.
  let gRight = g0; // g(π) = g(−π)
  for (let piece = START_PIECES - 1; piece >= 0; piece--) {
    const a = -Math.PI + piece * step;
    const b = piece === START_PIECES - 1 ? Math.PI : a + step;
    const ga = piece === 0 ? g0 : clearance(a);
    _stack[top++] = a;
    _stack[top++] = ga;
    _stack[top++] = b;
    _stack[top++] = gRight;
    gRight = ga;
  }
  while (top > 0) {
    const gB = _stack[--top], b = _stack[--top], gA = _stack[--top], a = _stack[--top];
    const w = b - a;
    const belowA = gA < 0, belowB = gB < 0;
    if (belowA === belowB) {
      const ma = Math.abs(gA), mb = Math.abs(gB);
      if (ma + mb > L * w || Math.min(ma, mb) > 2 * L * Math.sin(0.25 * w)) continue;
      if (w <= ISOLATION_WIDTH) continue; // a graze shallower than L·w/2: see the file comment
    } else if (w <= ISOLATION_WIDTH) {
      if (_zeroCount < _zeroAt.length) {
        _zeroAt[_zeroCount] = bisectZero(a, gA, b);
        _zeroEnters[_zeroCount++] = belowB ? 1 : 0;
      }
      continue;
    }
    if (top + 8 > STACK_DEPTH) continue; // cannot happen: depth ≤ log2(2π/16/ISOLATION_WIDTH) + 1 ≈ 30
    const m = 0.5 * (a + b);
    const gm = clearance(m);
    _stack[top++] = m;
    _stack[top++] = gm;
    _stack[top++] = b;
    _stack[top++] = gB;
    _stack[top++] = a;
    _stack[top++] = gA;
    _stack[top++] = m;
    _stack[top++] = gm;
  }
  return g0 < 0;
}

/** Removes from `free` the runs of δ where the current pair's g < 0. Returns false if g < 0 everywhere. */
function removeInside(free: ArcSet, L: number): boolean {
  const startsInside = isolateZeros(L);
  if (_zeroCount === 0) {
    if (startsInside) free.count = 0;
    return !startsInside;
  }
  // Runs below zero go from an entering zero to the next leaving one (wrapping round the circle).
  for (let k = 0; k < _zeroCount; k++) {
    if (!_zeroEnters[k]) continue;
    const from = _zeroAt[k];
    let to = Number.NaN;
    for (let j = k + 1; j < _zeroCount; j++) {
      if (!_zeroEnters[j]) {
        to = _zeroAt[j];
        break;
      }
    }
    if (Number.isNaN(to)) {
      for (let j = 0; j < k; j++) {
        if (!_zeroEnters[j]) {
          to = _zeroAt[j] + TURN;
          break;
        }
      }
    }
    if (Number.isNaN(to)) to = from + TURN; // never leaves: cannot happen on a circle, kept safe
    // Keep the complement of [from, to]: [to, from + 2π].
    intersectArc(free, to, TURN - (to - from));
  }
  return free.count > 0;
}

const _placement = new WeakMap<CollisionModel, CapsulePlacement>();

function placementOf(collision: CollisionModel): CapsulePlacement {
  let p = _placement.get(collision);
  if (!p) {
    p = createCapsulePlacement(collision);
    _placement.set(collision, p);
  }
  return p;
}

function selectPair(collision: CollisionModel, ends: Float64Array, armSegment: number, body: number): number {
  _e0 = 2 * armSegment;
  _e1 = 2 * armSegment + 1;
  _sumRadii = _armRadius[armSegment] + collision.capsules[body].radius;
  const o = 6 * body;
  _b0x = ends[o];
  _b0y = ends[o + 1];
  _b0z = ends[o + 2];
  _b1x = ends[o + 3];
  _b1y = ends[o + 4];
  _b1z = ends[o + 5];
  return Math.max(_rho[_e0], _rho[_e1]);
}

let _lastCollision: CollisionModel | null = null;

/**
 * The δ arcs (internal elevation, −ik.elevation) at which the upper arm and the forearm of the
 * solve described by `family` stay outside every torso, neck and head capsule, written to `out`.
 * `family` must come from `feasibleDeltaArcs` on the same request. Places the torso, neck, head
 * and collar through FK in `data`. Allocation-free.
 */
export function collisionFreeDeltaArcs(
  model: BodyModel,
  chain: ArmChain,
  pose: Pose,
  data: FkData,
  family: ShoulderFamily,
  collision: CollisionModel,
  out: ArcSet,
): ArcSet {
  updateJointPath(model, pose, data, collision.bodyJoints);
  const placement = placementOf(collision);
  const body = collision.body;
  for (let i = 0; i < body.length; i++) placeCapsule(collision, body[i], data, placement);
  armCircles(model, chain, pose, data, family, collision);
  _lastCollision = collision;
  setFullCircle(out);
  for (let segment = 0; segment < 2; segment++) {
    for (let i = 0; i < body.length; i++) {
      const L = selectPair(collision, placement.ends, segment, body[i]);
      if (!removeInside(out, L)) {
        out.count = 0;
        return out;
      }
    }
  }
  return out;
}

/**
 * How deep (metres, 0 when outside) the upper arm and forearm of the last `collisionFreeDeltaArcs`
 * request are in the torso, neck or head at δ — the deepest of the pairs.
 */
export function armBodyDepthAt(delta: number): number {
  const collision = _lastCollision;
  if (!collision) return 0;
  const placement = placementOf(collision);
  let worst = 0;
  for (let segment = 0; segment < 2; segment++) {
    for (let i = 0; i < collision.body.length; i++) {
      selectPair(collision, placement.ends, segment, collision.body[i]);
      worst = Math.max(worst, -clearance(delta));
    }
  }
  return worst;
}

const _family = createShoulderFamily();
const _limitArcs = createArcSet();
const _free = createArcSet();
const _both = createArcSet();
const _copy = createArcSet();

/** out = a ∩ b (arc sets). `out` may not alias `a` or `b`. */
export function intersectArcSets(a: ArcSet, b: ArcSet, out: ArcSet): ArcSet {
  out.count = 0;
  for (let k = 0; k < b.count; k++) {
    _copy.count = a.count;
    for (let i = 0; i < a.count; i++) {
      _copy.start[i] = a.start[i];
      _copy.length[i] = a.length[i];
    }
    intersectArc(_copy, b.start[k], b.length[k]);
    for (let i = 0; i < _copy.count && out.count < out.start.length; i++) {
      out.start[out.count] = _copy.start[i];
      out.length[out.count++] = _copy.length[i];
    }
  }
  return out;
}

export interface OutsideElevationOptions {
  /** Intersect with the joint-limit intervals (default true). */
  readonly limits?: boolean;
  readonly limitModel?: LimitModel;
  readonly collisionModel?: CollisionModel;
}

/**
 * The elevations (user convention, radians, sorted within [−π, π]) of the solve of `ik` at which
 * its upper arm and forearm stay outside the torso, neck and head — intersected with the exact
 * joint-limit intervals of `feasibleElevation` unless `limits: false`. Leaves `ik` and the pose's
 * angles untouched (FK scratch in `data` changes). Allocation-free.
 */
export function feasibleElevationOutside(
  model: BodyModel,
  chain: ArmChain,
  pose: Pose,
  data: FkData,
  ik: ArmIk,
  out: ElevationIntervals,
  options: OutsideElevationOptions = {},
): ElevationIntervals {
  const limits = options.limitModel ?? limitModelOf(model);
  const collision = options.collisionModel ?? collisionModelOf(model);
  feasibleDeltaArcs(model, chain, pose, data, ik, limits, _family, _limitArcs);
  collisionFreeDeltaArcs(model, chain, pose, data, _family, collision, _free);
  if (options.limits === false) return arcsToElevationIntervals(_free, out);
  return arcsToElevationIntervals(intersectArcSets(_free, _limitArcs, _both), out);
}
