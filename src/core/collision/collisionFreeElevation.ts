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
 * or min(|g(a)|, |g(b)|) > 2·ρmax·sin((b − a)/4), provably contains no zero. Starting from 8
 * pieces of the circle: a piece whose ends differ in sign is refined to its zero (`refineZero`)
 * and what is left either side of the zero is searched like any piece; a piece of one sign that
 * cannot be excluded is halved (depth first, left to right), unless the curvature certificate of
 * `certified` shows it keeps its sign. The zeros (sorted) split the circle into runs of one sign:
 * the runs where g < 0 are removed from the circle. A pair whose (h, ρ) boxes about the axis are
 * apart is not searched (`pairApart`). What this can miss is a graze inside one piece narrower
 * than `ISOLATION_WIDTH` with both ends outside: a dip of g below zero by less than
 * ρmax·ISOLATION_WIDTH/2 (under 1e-10 m for any arm) — never a penetration anyone can see. The
 * culls skip only work: with them off (`collisionFreeCulling`) the result is the same bit for bit.
 */
import type { ArmChain } from "../armChain.ts";
import { type ArmIk, copyArmIk, createArmIk } from "../armIk.ts";
import { solveArm } from "../armSolver.ts";
import { shoulderFrame } from "../armGeometry.ts";
import type { BodyModel } from "../bodyModel.ts";
import { type FkData, updateJointPath } from "../forwardKinematics.ts";
import { type Quat, quat, rotateVec3 } from "../math/quat.ts";
import { type Vec3, vec3 } from "../math/vec3.ts";
import type { Pose } from "../pose.ts";
import { type ArcSet, createArcSet, intersectArc, intersectArcIn, setFullCircle } from "../limits/circleArcs.ts";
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

const TURN = 2 * Math.PI;
/** Below this width (radians) a piece with a sign change is taken to hold one zero. */
export const ISOLATION_WIDTH = 1e-7;
const START_PIECES = 8;

/**
 * The circles of the arm's capsule ends for the last `armCircles` call: for capsule end k
 * (0, 1: upper arm a, b; 2, 3: forearm a, b) O at [9k, 9k + 3), U at [9k + 3, …), V at [9k + 6, …).
 */
/** Most hand capsules one check takes (the palm and 15 finger bones, with room to spare). */
const MAX_HAND = 30;
const MAX_SEGMENTS = 2 + MAX_HAND;
const _circles = new Float64Array(18 * MAX_SEGMENTS);
const _rho = new Float64Array(2 * MAX_SEGMENTS);
const _armRadius = new Float64Array(MAX_SEGMENTS);
/** Arm segments of the current check: 2 (upper arm, forearm) and, with the hand, its capsules after them. */
let _segments = 2;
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
  _rho[k] = Math.sqrt(c[0] * c[0] + c[2] * c[2]);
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
  // Named, not arms[side]: a megamorphic keyed load (the frame loop passes many {left, right}
  // records through such sites) can miss V8's stub cache into the runtime, which allocates.
  const arm = chain.side === "left" ? collision.arms.left : collision.arms.right;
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
  {
    // axisAngleQuat(_elbow, _axis, γ) written out (γ passed to it would be boxed)
    const h = 0.5 * family.gamma;
    const sh = Math.sin(h);
    _elbow[0] = _axis[0] * sh;
    _elbow[1] = _axis[1] * sh;
    _elbow[2] = _axis[2] * sh;
    _elbow[3] = Math.cos(h);
  }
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

// The pair being searched: arm capsule ends (circle offsets o0 = 9·e0, o1 = 9·e1) and in `_pair`
// the body capsule's axis [0, 3) (first end), [3, 6) (second − first), [6] its squared length,
// [7] the sum of radii and [8] the bound ρmax of |dg/dδ|. The doubles live in a typed array (as
// every scalar handed between the functions below): a double in a module `let` or passed to or
// returned from a call V8 does not inline is boxed on the heap, and this search makes hundreds of
// such steps per request.
let _e0 = 0, _e1 = 0;
const _pair = new Float64Array(9);
/** [δ in, g(δ) out, dg/dδ out] of `clearance`: passed through an array so that V8 boxes nothing. */
const _g = new Float64Array(3);

/**
 * g(_g[0]) of the current pair, into _g[1]: axis distance minus the sum of radii (metres); and in
 * _g[2] σ, the rate of change at δ of the distance between the two closest points found (the
 * points held fixed on their segments while the arm turns; −ρmax where they coincide). The
 * segment distance is `segmentDistanceSquared` written out, with the body segment's terms that
 * do not depend on δ taken from `_pair`.
 */
function clearance(): void {
  const delta = _g[0];
  const c = Math.cos(delta), s = Math.sin(delta);
  const C = _circles, P = _pair;
  const a = 9 * _e0, b = 9 * _e1;
  const p0x = C[a] + c * C[a + 3] + s * C[a + 6];
  const p0y = C[a + 1] + c * C[a + 4] + s * C[a + 7];
  const p0z = C[a + 2] + c * C[a + 5] + s * C[a + 8];
  const d1x = C[b] + c * C[b + 3] + s * C[b + 6] - p0x;
  const d1y = C[b + 1] + c * C[b + 4] + s * C[b + 7] - p0y;
  const d1z = C[b + 2] + c * C[b + 5] + s * C[b + 8] - p0z;
  const d2x = P[3], d2y = P[4], d2z = P[5], e = P[6];
  const rx = p0x - P[0], ry = p0y - P[1], rz = p0z - P[2];
  const aa = d1x * d1x + d1y * d1y + d1z * d1z;
  const f = d2x * rx + d2y * ry + d2z * rz;
  const EPS = 1e-24;
  let u: number, t: number;
  if (aa <= EPS && e <= EPS) {
    u = 0;
    t = 0;
  } else if (aa <= EPS) {
    u = 0;
    t = f / e;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
  } else {
    const cc = d1x * rx + d1y * ry + d1z * rz;
    if (e <= EPS) {
      t = 0;
      u = -cc / aa;
      u = u < 0 ? 0 : u > 1 ? 1 : u;
    } else {
      const bb = d1x * d2x + d1y * d2y + d1z * d2z;
      const denom = aa * e - bb * bb;
      u = denom > EPS * aa * e ? (bb * f - cc * e) / denom : 0;
      u = u < 0 ? 0 : u > 1 ? 1 : u;
      t = (bb * u + f) / e;
      if (t < 0) {
        t = 0;
        u = -cc / aa;
        u = u < 0 ? 0 : u > 1 ? 1 : u;
      } else if (t > 1) {
        t = 1;
        u = (bb - cc) / aa;
        u = u < 0 ? 0 : u > 1 ? 1 : u;
      }
    }
  }
  const dx = rx + u * d1x - t * d2x, dy = ry + u * d1y - t * d2y, dz = rz + u * d1z - t * d2z;
  const dist = Math.sqrt(dx * dx + dy * dy + dz * dz);
  _g[1] = dist - P[7];
  if (dist > 0) {
    // Velocity of the arm point at u: (1 − u)·(−s·U₀ + c·V₀) + u·(−s·U₁ + c·V₁).
    const w = 1 - u;
    const vx = w * (c * C[a + 6] - s * C[a + 3]) + u * (c * C[b + 6] - s * C[b + 3]);
    const vy = w * (c * C[a + 7] - s * C[a + 4]) + u * (c * C[b + 7] - s * C[b + 4]);
    const vz = w * (c * C[a + 8] - s * C[a + 5]) + u * (c * C[b + 8] - s * C[b + 5]);
    _g[2] = (dx * vx + dy * vy + dz * vz) / dist;
  } else _g[2] = -P[8];
}

function clearanceAt(delta: number): number {
  _g[0] = delta;
  clearance();
  return _g[1];
}

/** Entries of the search stack: [a, g(a), σ(a), b, g(b), σ(b)]. */
const ENTRY = 6;
const STACK_DEPTH = ENTRY * 128;
const _stack = new Float64Array(STACK_DEPTH);
/** Sign changes of the current pair, in increasing δ: position and whether g goes below zero there. */
const _zeroAt = new Float64Array(64);
const _zeroEnters = new Uint8Array(64);
let _zeroCount = 0;
/** [a, g(a), σ(a), b, g(b), σ(b)] of `refineZero`: the bracket in, the final bracket out. */
const _root = new Float64Array(6);

/** Width (radians) to which a zero's bracket is narrowed. */
const ZERO_WIDTH = 1e-14;

/**
 * Narrows the bracket [a, b] = `_root` (g(a) < 0 and g(b) ≥ 0 or the reverse; g = 0 counts as
 * outside) to `ZERO_WIDTH`, never leaving it: each step goes to the zero of the cubic that
 * matches g and σ (g's derivative where the closest points are unique) at both ends, or to the
 * secant's point when that zero is not found inside, and is a halving when two steps in a row
 * have neither halved the bracket nor cut the smaller |g| at its ends to a quarter. Steps keep
 * ZERO_WIDTH/2 from the ends, so that a one-sided Newton run closes the bracket. The final
 * bracket, with g and σ at its ends, back into `_root`.
 */
function refineZero(): void {
  const R = _root;
  let a = R[0], ga = R[1], sa = R[2], b = R[3], gb = R[4], sb = R[5];
  let slow = 0;
  for (let i = 0; i < 100; i++) {
    const w = b - a;
    if (w <= ZERO_WIDTH) break;
    let x: number;
    if (slow >= 2) {
      x = 0.5 * (a + b);
      slow = 0;
    } else {
      // The zero of the cubic Hermite interpolant of g on [a, b] (g and σ at both ends), by
      // Newton steps on the cubic from the secant's point; the secant's point if that fails.
      const t0 = ga / (ga - gb);
      const c1 = w * sa, c2 = 3 * (gb - ga) - w * (2 * sa + sb), c3 = 2 * (ga - gb) + w * (sa + sb);
      let t = t0;
      for (let k = 0; k < 4; k++) {
        const dp = (3 * c3 * t + 2 * c2) * t + c1;
        t -= (((c3 * t + c2) * t + c1) * t + ga) / dp;
      }
      if (!(t > 0 && t < 1)) t = t0;
      x = a + t * w;
      if (Number.isNaN(x)) x = 0.5 * (a + b);
    }
    const guard = 0.5 * ZERO_WIDTH;
    if (x < a + guard) x = a + guard;
    else if (x > b - guard) x = b - guard;
    const before = Math.min(Math.abs(ga), Math.abs(gb));
    _g[0] = x;
    clearance();
    const gx = _g[1], sx = _g[2];
    if (gx < 0 === gb < 0) {
      b = x;
      gb = gx;
      sb = sx;
    } else {
      a = x;
      ga = gx;
      sa = sx;
    }
    slow = b - a <= 0.5 * w || Math.abs(gx) <= 0.25 * before ? 0 : slow + 1;
  }
  R[0] = a;
  R[1] = ga;
  R[2] = sa;
  R[3] = b;
  R[4] = gb;
  R[5] = sb;
}

/** Culling switches, for the tests that show each cull changes nothing (both on in use). */
export const collisionFreeCulling = {
  /** Skip a pair whose (h, ρ) bounds about the axis keep it apart (`pairApart`). */
  pairs: true,
  /** Skip a piece whose curvature bound keeps it inside, or outside (`certified`). */
  curvature: true,
};

/** [g(a), σ(a), g(b), σ(b), width] of `certified`. */
const _piece = new Float64Array(5);

/**
 * Whether g keeps the sign of its ends on the whole piece [a, b] (both ends inside, or both
 * outside), from a bound on its curvature; `inside` tells which. Held at the closest points found
 * at any δ₀, the distance of the arm point from the body point is F(δ) = |x(δ)|, x moving on a
 * circle of radius ρ ≤ ρmax (|x'| = |x''| = ρ), so F'' = (|x'|² − (x̂·x')²)/|x| + x̂·x'' ≤ ρ²/|x| + ρ.
 * F ≥ g + (sum of radii) everywhere (g is the smallest such distance), and g ≥ (g(a) + g(b) − ρmax·w)/2
 * on the piece (the Lipschitz bound), so over the piece F'' ≤ K = ρmax + ρmax²/Dmin with Dmin that
 * bound plus the sum of radii. And g ≤ F − (sum of radii), with equality at δ₀. Hence:
 * - inside (g(a), g(b) < 0): from a, g(a + τ) ≤ g(a) + σ(a)·τ + K·τ²/2 (F'(a) = σ(a)), negative for
 *   τ < τa, the parabola's root; the same from b leftwards; the piece stays inside when τa + τb > w.
 * - outside (g(a), g(b) ≥ 0, not both 0): were g ≤ 0 somewhere inside the piece, its minimum would
 *   be at an inner point y, where F (at y's closest points) has a minimum too, F'(y) = 0; so
 *   g(a) ≤ g(y) + K·(y − a)²/2 ≤ K·(y − a)²/2, and the same for b: √(2g(a)/K) + √(2g(b)/K) ≤ w.
 *   The piece stays outside when that sum exceeds w.
 * Both with a margin of 1e-9 (relative) for rounding.
 */
function certified(inside: boolean): boolean {
  const L = _pair[8], R = _pair[7];
  const ga = _piece[0], sa = _piece[1], gb = _piece[2], sb = _piece[3], w = _piece[4];
  const low = Math.min(ga, gb, 0.5 * (ga + gb - L * w));
  const dMin = R + low;
  if (!(dMin > 0)) return false;
  const K = L + (L * L) / dMin;
  if (!inside) return (Math.sqrt((2 * ga) / K) + Math.sqrt((2 * gb) / K)) * (1 - 1e-9) > w;
  // The positive roots of g + σ·τ + K·τ²/2 = 0 (g < 0), each in the form without cancellation.
  const Da = Math.sqrt(sa * sa - 2 * K * ga), Db = Math.sqrt(sb * sb - 2 * K * gb);
  const ta = sa <= 0 ? (Da - sa) / K : (-2 * ga) / (sa + Da);
  const tb = sb >= 0 ? (Db + sb) / K : (-2 * gb) / (Db - sb);
  return (ta + tb) * (1 - 1e-9) > w;
}

/** [from, length] of the arc `isolateZeros` searches. */
const _arc = new Float64Array(2);

/**
 * Finds every sign change of g on the arc [from, from + length] = `_arc` (see the file comment),
 * in increasing order, with L = `_pair[8]`. Returns whether g(from) < 0.
 */
function isolateZeros(): boolean {
  const L = _pair[8], from = _arc[0], length = _arc[1];
  const cullCurvature = collisionFreeCulling.curvature;
  _zeroCount = 0;
  const pieces = Math.max(1, Math.min(START_PIECES, Math.ceil((START_PIECES * length) / TURN)));
  const step = length / pieces;
  const end = from + length;
  _g[0] = from;
  clearance();
  const g0 = _g[1], s0 = _g[2];
  let top = 0;
  // The pieces are pushed right to left, so that the stack hands them out left to right.
  let gRight = g0, sRight = s0; // on the whole circle g(π) = g(−π)
  if (length < TURN) {
    _g[0] = end;
    clearance();
    gRight = _g[1];
    sRight = _g[2];
  }
  const S = _stack;
  for (let piece = pieces - 1; piece >= 0; piece--) {
    const a = from + piece * step;
    const b = piece === pieces - 1 ? end : a + step;
    let ga = g0, sa = s0;
    if (piece > 0) {
      _g[0] = a;
      clearance();
      ga = _g[1];
      sa = _g[2];
    }
    S[top] = a;
    S[top + 1] = ga;
    S[top + 2] = sa;
    S[top + 3] = b;
    S[top + 4] = gRight;
    S[top + 5] = sRight;
    top += ENTRY;
    gRight = ga;
    sRight = sa;
  }
  while (top > 0) {
    top -= ENTRY;
    const a = S[top], gA = S[top + 1], sA = S[top + 2], b = S[top + 3], gB = S[top + 4], sB = S[top + 5];
    const w = b - a;
    const belowA = gA < 0, belowB = gB < 0;
    if (belowA === belowB) {
      const ma = Math.abs(gA), mb = Math.abs(gB);
      if (ma + mb > L * w || Math.min(ma, mb) > 2 * L * Math.sin(0.25 * w)) continue;
      if (w <= ISOLATION_WIDTH) continue; // a graze shallower than L·w/2: see the file comment
      if (cullCurvature) {
        _piece[0] = gA;
        _piece[1] = sA;
        _piece[2] = gB;
        _piece[3] = sB;
        _piece[4] = w;
        if (certified(belowA)) continue;
      }
    } else {
      // A sign change: its zero to machine precision, then what is left on either side of it is searched as any piece.
      _root[0] = a;
      _root[1] = gA;
      _root[2] = sA;
      _root[3] = b;
      _root[4] = gB;
      _root[5] = sB;
      refineZero();
      if (_zeroCount < _zeroAt.length) {
        _zeroAt[_zeroCount] = 0.5 * (_root[0] + _root[3]);
        _zeroEnters[_zeroCount++] = belowB ? 1 : 0;
      }
      if (top + 2 * ENTRY > STACK_DEPTH) continue; // cannot happen: see below
      if (_root[3] < b) {
        for (let k = 0; k < 3; k++) S[top + k] = _root[3 + k];
        S[top + 3] = b;
        S[top + 4] = gB;
        S[top + 5] = sB;
        top += ENTRY;
      }
      if (_root[0] > a) {
        S[top] = a;
        S[top + 1] = gA;
        S[top + 2] = sA;
        for (let k = 0; k < 3; k++) S[top + 3 + k] = _root[k];
        top += ENTRY;
      }
      continue;
    }
    // Depth: each halving leaves at most one entry behind, each zero one more; ≤ log2(2π/START_PIECES/ISOLATION_WIDTH) + 1 + zeros.
    if (top + 2 * ENTRY > STACK_DEPTH) continue;
    const m = 0.5 * (a + b);
    _g[0] = m;
    clearance();
    const gm = _g[1], sm = _g[2];
    S[top] = m;
    S[top + 1] = gm;
    S[top + 2] = sm;
    S[top + 3] = b;
    S[top + 4] = gB;
    S[top + 5] = sB;
    S[top + 6] = a;
    S[top + 7] = gA;
    S[top + 8] = sA;
    S[top + 9] = m;
    S[top + 10] = gm;
    S[top + 11] = sm;
    top += 2 * ENTRY;
  }
  // Zeros are found out of order (a zero before the pieces on either side of it): sort them.
  for (let i = 1; i < _zeroCount; i++) {
    const x = _zeroAt[i], e = _zeroEnters[i];
    let j = i - 1;
    while (j >= 0 && _zeroAt[j] > x) {
      _zeroAt[j + 1] = _zeroAt[j];
      _zeroEnters[j + 1] = _zeroEnters[j];
      j--;
    }
    _zeroAt[j + 1] = x;
    _zeroEnters[j + 1] = e;
  }
  return g0 < 0;
}

/** [a, b] of the run `removeRun` removes. */
const _run = new Float64Array(2);

/** Removes [a, b] = `_run` from `free` (b − a < 2π). */
function removeRun(free: ArcSet): void {
  const a = _run[0], b = _run[1];
  if (b - a >= TURN) free.count = 0;
  else {
    _run[0] = b; // the complement [b, b + 2π − (b − a)], in intersectArcIn's [start, length] form
    _run[1] = TURN - (b - a);
    intersectArcIn(free, _run);
  }
}

/** Edges of a run cut off by the end of the searched arc go this far past it, so that no sliver of it stays free. */
const EDGE = 1e-12;
const _searchStart = new Float64Array(16);
const _searchLength = new Float64Array(16);

/**
 * Removes from `free` the runs of δ where the current pair's g < 0, searching only where `free`
 * still has room (what earlier pairs removed is not searched again).
 */
function removeInside(free: ArcSet): void {
  const arcs = free.count;
  for (let k = 0; k < arcs; k++) {
    _searchStart[k] = free.start[k];
    _searchLength[k] = free.length[k];
  }
  for (let k = 0; k < arcs; k++) {
    const from = _searchStart[k], length = _searchLength[k];
    _arc[0] = from;
    _arc[1] = length;
    const startsInside = isolateZeros();
    if (length >= TURN) {
      // The whole circle: runs below zero wrap round.
      if (_zeroCount === 0) {
        if (startsInside) free.count = 0;
        continue;
      }
      for (let z = 0; z < _zeroCount; z++) {
        if (!_zeroEnters[z]) continue;
        let to = Number.NaN;
        for (let j = z + 1; j < _zeroCount && Number.isNaN(to); j++) if (!_zeroEnters[j]) to = _zeroAt[j];
        for (let j = 0; j < z && Number.isNaN(to); j++) if (!_zeroEnters[j]) to = _zeroAt[j] + TURN;
        if (!Number.isNaN(to)) {
          _run[0] = _zeroAt[z];
          _run[1] = to;
          removeRun(free);
        }
      }
      continue;
    }
    let runStart = startsInside ? from - EDGE : Number.NaN;
    for (let z = 0; z < _zeroCount; z++) {
      if (_zeroEnters[z]) runStart = _zeroAt[z];
      else if (!Number.isNaN(runStart)) {
        _run[0] = runStart;
        _run[1] = _zeroAt[z];
        removeRun(free);
        runStart = Number.NaN;
      }
    }
    if (!Number.isNaN(runStart)) {
      _run[0] = runStart;
      _run[1] = from + length + EDGE;
      removeRun(free);
    }
  }
  // Drop what the cuts leave of zero length.
  let n = 0;
  for (let k = 0; k < free.count; k++) {
    if (free.length[k] <= EDGE) continue;
    free.start[n] = free.start[k];
    free.length[n++] = free.length[k];
  }
  free.count = n;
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

/** Makes (arm segment, body capsule) the current pair: its ends and `_pair` (see `clearance`). */
function selectPair(collision: CollisionModel, ends: Float64Array, armSegment: number, body: number): void {
  _e0 = 2 * armSegment;
  _e1 = 2 * armSegment + 1;
  const o = 6 * body, P = _pair;
  P[0] = ends[o];
  P[1] = ends[o + 1];
  P[2] = ends[o + 2];
  const x = ends[o + 3] - P[0], y = ends[o + 4] - P[1], z = ends[o + 5] - P[2];
  P[3] = x;
  P[4] = y;
  P[5] = z;
  P[6] = x * x + y * y + z * z;
  P[7] = _armRadius[armSegment] + collision.capsules[body].radius;
  P[8] = Math.max(_rho[_e0], _rho[_e1]);
}

// The rotation axis (unit, world) and the arm ends' axial coordinates, for the pre-test.
const _n = vec3();
const _h = new Float64Array(2 * MAX_SEGMENTS);
const _perp = new Float64Array(6);
let _axisKnown = false;

/** The axis of the circles and each arm end's coordinate along it (from the shoulder). */
function axisOfCircles(): void {
  let best = 0, k = -1;
  for (let i = 0; i < 4; i++) {
    if (_rho[i] > best) {
      best = _rho[i];
      k = i;
    }
  }
  _axisKnown = k >= 0 && best > 1e-9;
  if (!_axisKnown) return;
  const C = _circles, o = 9 * k;
  const ux = C[o + 3], uy = C[o + 4], uz = C[o + 5], vx = C[o + 6], vy = C[o + 7], vz = C[o + 8];
  const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const len = Math.sqrt(nx * nx + ny * ny + nz * nz);
  _n[0] = nx / len;
  _n[1] = ny / len;
  _n[2] = nz / len;
  for (let i = 0; i < 4; i++) {
    const p = 9 * i;
    _h[i] = (C[p] - _shoulder[0]) * _n[0] + (C[p + 1] - _shoulder[1]) * _n[1] + (C[p + 2] - _shoulder[2]) * _n[2];
  }
}

/**
 * The hand's capsules as further arm segments: their ends, placed in the world by FK of the solve
 * at δ₀ (in `placement`), turn rigidly about the same axis as the upper arm and forearm, so
 * p(δ) = S + h·n + cos(δ − δ₀)·p⊥ + sin(δ − δ₀)·(n × p⊥) — in the O + cos δ·U + sin δ·V form with
 * U = cos δ₀·p⊥ − sin δ₀·(n × p⊥), V = sin δ₀·p⊥ + cos δ₀·(n × p⊥). `excused`: a capsule left out
 * (the one resting on a contact), −1 for none. δ₀ in `_delta0[0]` (a double passed to a call V8 does
 * not inline is boxed: 16 bytes a request, measured).
 */
const _delta0 = new Float64Array(1);
function handCircles(collision: CollisionModel, placement: CapsulePlacement, hand: Int32Array, excused: number): void {
  _segments = 2;
  if (!_axisKnown) return;
  const delta0 = _delta0[0];
  const c0 = Math.cos(delta0), s0 = Math.sin(delta0);
  const C = _circles, e = placement.ends;
  const nx = _n[0], ny = _n[1], nz = _n[2];
  for (let i = 0; i < hand.length && _segments < MAX_SEGMENTS; i++) {
    const cap = hand[i];
    if (cap === excused) continue;
    const seg = _segments++;
    _armRadius[seg] = collision.capsules[cap].radius;
    for (let end = 0; end < 2; end++) {
      const k = 2 * seg + end, o = 9 * k, q = 6 * cap + 3 * end;
      const rx = e[q] - _shoulder[0], ry = e[q + 1] - _shoulder[1], rz = e[q + 2] - _shoulder[2];
      const h = rx * nx + ry * ny + rz * nz;
      const px = rx - h * nx, py = ry - h * ny, pz = rz - h * nz;
      const wx = ny * pz - nz * py, wy = nz * px - nx * pz, wz = nx * py - ny * px;
      C[o] = _shoulder[0] + h * nx;
      C[o + 1] = _shoulder[1] + h * ny;
      C[o + 2] = _shoulder[2] + h * nz;
      C[o + 3] = c0 * px - s0 * wx;
      C[o + 4] = c0 * py - s0 * wy;
      C[o + 5] = c0 * pz - s0 * wz;
      C[o + 6] = s0 * px + c0 * wx;
      C[o + 7] = s0 * py + c0 * wy;
      C[o + 8] = s0 * pz + c0 * wz;
      _rho[k] = Math.sqrt(px * px + py * py + pz * pz);
      _h[k] = h;
    }
  }
}

/** Most body capsules one check takes. */
const MAX_BODY = 64;
/** Parts each segment's (h, ρ) box is also split into, for a tighter broad phase. */
const PARTS = 4;
/** Values per box set: the whole segment's box and its PARTS parts', each [hMin, hMax, ρMin, ρMax]. */
const BOXES = 4 * (1 + PARTS);
/** (h, ρ) boxes about the axis of arm segment k at BOXES·k; of body capsule i (its index in `collision.body`) at BOXES·i. */
const _segmentBox = new Float64Array(BOXES * MAX_SEGMENTS);
const _bodyBox = new Float64Array(BOXES * MAX_BODY);
const _bodyRadius = new Float64Array(MAX_BODY);
/** [h0, h1] of `boxesOf`. */
const _hh = new Float64Array(2);

/**
 * The (h, ρ) boxes of a segment whose ends have axial coordinates `_hh` and perpendicular
 * vectors (from the axis) at P[i..i+3] and P[j..j+3], into out[o..o+BOXES): h is linear along the
 * segment and ρ² = |(1 − s)·u + s·v|² a convex quadratic in s, so over [s₀, s₁] ρ lies between
 * its value at the clamped vertex and the larger of its ends'.
 */
function boxesOf(P: Float64Array, i: number, j: number, out: Float64Array, o: number): void {
  const ux = P[i], uy = P[i + 1], uz = P[i + 2], vx = P[j], vy = P[j + 1], vz = P[j + 2];
  const A = ux * ux + uy * uy + uz * uz, B = ux * vx + uy * vy + uz * vz, C = vx * vx + vy * vy + vz * vz;
  // ρ²(s) = A − 2(A − B)·s + (A − 2B + C)·s²
  const c1 = -2 * (A - B), c2 = A - 2 * B + C;
  const vertex = c2 > 0 ? -c1 / (2 * c2) : 0;
  const h0 = _hh[0], dh = _hh[1] - h0;
  for (let part = -1; part < PARTS; part++) {
    const s0 = part < 0 ? 0 : part / PARTS, s1 = part < 0 ? 1 : (part + 1) / PARTS;
    const ha = h0 + s0 * dh, hb = h0 + s1 * dh;
    const qa = A + (c1 + c2 * s0) * s0, qb = A + (c1 + c2 * s1) * s1;
    const sv = vertex < s0 ? s0 : vertex > s1 ? s1 : vertex;
    const qv = A + (c1 + c2 * sv) * sv;
    const k = o + 4 * (part + 1);
    out[k] = Math.min(ha, hb);
    out[k + 1] = Math.max(ha, hb);
    out[k + 2] = Math.sqrt(Math.max(0, Math.min(qv, qa, qb)));
    out[k + 3] = Math.sqrt(Math.max(0, qa, qb));
  }
}

/** Arm segment k's (h, ρ) boxes, from its end circles (after `armCircles`/`handCircles`). */
function segmentBox(k: number): void {
  const e0 = 2 * k, e1 = e0 + 1;
  _hh[0] = _h[e0];
  _hh[1] = _h[e1];
  boxesOf(_circles, 9 * e0 + 3, 9 * e1 + 3, _segmentBox, BOXES * k);
}

/** Body capsule `cap`'s (h, ρ) boxes about the axis and its radius, into slot i. */
function bodyBox(collision: CollisionModel, ends: Float64Array, cap: number, i: number): void {
  const nx = _n[0], ny = _n[1], nz = _n[2];
  for (let e = 0; e < 2; e++) {
    const o = 3 * e, q = 6 * cap + o;
    const x = ends[q] - _shoulder[0], y = ends[q + 1] - _shoulder[1], z = ends[q + 2] - _shoulder[2];
    const h = x * nx + y * ny + z * nz;
    _hh[e] = h;
    _perp[o] = x - h * nx;
    _perp[o + 1] = y - h * ny;
    _perp[o + 2] = z - h * nz;
  }
  boxesOf(_perp, 0, 3, _bodyBox, BOXES * i);
  _bodyRadius[i] = collision.capsules[cap].radius;
}

/** The squared sum of radii `boxesApart` compares with (a double passed to a call V8 does not inline is boxed). */
const _r2 = new Float64Array(1);

/** Whether the (h, ρ) boxes at A[a..] and B[b..] are farther apart than the sum of radii (squared: `_r2[0]`). */
function boxesApart(A: Float64Array, a: number, B: Float64Array, b: number): boolean {
  const r2 = _r2[0];
  // The gaps between [lo1, hi1] and [lo2, hi2]: max(0, lo1 − hi2, lo2 − hi1), written out.
  const dh = Math.max(0, A[a] - B[b + 1], B[b] - A[a + 1]);
  const dr = Math.max(0, A[a + 2] - B[b + 3], B[b + 2] - A[a + 3]);
  return dh * dh + dr * dr > r2;
}

/**
 * Whether arm segment k and body capsule slot i can never meet, whatever δ: in cylindrical
 * coordinates about the axis (h along it, ρ from it) |p − q|² ≥ (h_p − h_q)² + (ρ_p − ρ_q)², so
 * the gap between (h, ρ) boxes holding the two segments bounds their distance from below — the
 * whole segments' boxes, or else every pair of their parts' boxes.
 */
function pairApart(k: number, i: number): boolean {
  const A = _segmentBox, B = _bodyBox, a = BOXES * k, b = BOXES * i;
  const sumRadii = _armRadius[k] + _bodyRadius[i];
  _r2[0] = sumRadii * sumRadii;
  if (boxesApart(A, a, B, b)) return true;
  for (let p = 1; p <= PARTS; p++) {
    for (let q = 1; q <= PARTS; q++) if (!boxesApart(A, a + 4 * p, B, b + 4 * q)) return false;
  }
  return true;
}

let _lastCollision: CollisionModel | null = null;

/** The hand in a collision-free check: the request it is placed by, and the capsule resting on a contact. */
export interface HandCheck {
  /** The solve (target, articulator, wrist, mode); its elevation is where the hand is placed by FK, δ₀ = −elevation. */
  readonly ik: ArmIk;
  /** A hand capsule left out of the check (the one that carries a contact's articulator), −1 for none. */
  readonly excused: number;
}

const _handIk = { left: createArmIk("left", { joint: 0, offset: vec3() }), right: createArmIk("right", { joint: 0, offset: vec3() }) };
const _savedAngles = new Float64Array(16);

/**
 * Places the hand's capsules (in `placement`) by FK of the solve of `ik` at its own elevation;
 * the pose's angles are restored afterwards (FK scratch in `data` keeps the solved arm).
 */
function placeHand(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, ik: ArmIk, collision: CollisionModel, placement: CapsulePlacement): boolean {
  const scratch = chain.side === "left" ? _handIk.left : _handIk.right; // named: keyed loads here go megamorphic (see the arm record above)
  copyArmIk(scratch, ik);
  const joints = model.joints;
  let n = 0;
  for (let k = 0; k < 3; k++) {
    const j = k === 0 ? chain.shoulder : k === 1 ? chain.elbow : chain.wrist;
    const o = joints[j].dofOffset;
    for (let d = 0; d < joints[j].dofs.length; d++) _savedAngles[n++] = pose.angles[o + d];
  }
  // Out of reach too: the solve is the same family (γ at its bound), turning about the same line.
  solveArm(model, chain, pose, data, scratch);
  const arm = chain.side === "left" ? collision.arms.left : collision.arms.right;
  updateJointPath(model, pose, data, arm.joints);
  for (let i = 0; i < arm.hand.length; i++) placeCapsule(collision, arm.hand[i], data, placement);
  n = 0;
  for (let k = 0; k < 3; k++) {
    const j = k === 0 ? chain.shoulder : k === 1 ? chain.elbow : chain.wrist;
    const o = joints[j].dofOffset;
    for (let d = 0; d < joints[j].dofs.length; d++) pose.angles[o + d] = _savedAngles[n++];
  }
  return true;
}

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
  hand?: HandCheck | null,
): ArcSet {
  updateJointPath(model, pose, data, collision.bodyJoints);
  const placement = placementOf(collision);
  const body = collision.body;
  for (let i = 0; i < body.length; i++) placeCapsule(collision, body[i], data, placement);
  armCircles(model, chain, pose, data, family, collision);
  axisOfCircles();
  _lastCollision = collision;
  setFullCircle(out);
  _segments = 2;
  if (hand && placeHand(model, chain, pose, data, hand.ik, collision, placement)) {
    _delta0[0] = -hand.ik.elevation;
    handCircles(collision, placement, (chain.side === "left" ? collision.arms.left : collision.arms.right).hand, hand.excused);
  }
  const cullPairs = collisionFreeCulling.pairs && _axisKnown && body.length <= MAX_BODY;
  if (cullPairs) {
    for (let segment = 0; segment < _segments; segment++) segmentBox(segment);
    for (let i = 0; i < body.length; i++) bodyBox(collision, placement.ends, body[i], i);
  }
  for (let segment = 0; segment < _segments; segment++) {
    for (let i = 0; i < body.length; i++) {
      if (cullPairs && pairApart(segment, i)) continue;
      selectPair(collision, placement.ends, segment, body[i]);
      removeInside(out);
      if (out.count === 0) return out;
    }
  }
  return out;
}

/**
 * How deep (metres, 0 when outside) the upper arm and forearm of the last `collisionFreeDeltaArcs`
 * request are in the torso, neck or head at δ — the deepest of the pairs.
 */
export function armBodyDepthAt(delta: number): number {
  _depthIo[0] = delta;
  armBodyDepthInto(_depthIo);
  return _depthIo[1];
}

/** [δ] in, the depth at δ out at [1] (armBodyDepthInto; see leastPenetratingDelta). */
const _depthIo = new Float64Array(2);

/** `armBodyDepthAt` with δ in io[0] and the depth written to io[1], for the search's hot loop. */
function armBodyDepthInto(io: Float64Array): void {
  const collision = _lastCollision;
  if (!collision) {
    io[1] = 0;
    return;
  }
  const delta = io[0];
  const placement = placementOf(collision);
  let worst = 0;
  for (let segment = 0; segment < _segments; segment++) {
    for (let i = 0; i < collision.body.length; i++) {
      selectPair(collision, placement.ends, segment, collision.body[i]);
      _g[0] = delta; // clearanceAt(δ), written out: δ and g would cross the call boxed
      clearance();
      worst = Math.max(worst, -_g[1]);
    }
  }
  io[1] = worst;
}

/** Arm segments of the last `collisionFreeDeltaArcs` request (2, and the hand's capsules after them). */
export function lastArmSegmentCount(): number {
  return _segments;
}

/** g at δ for arm segment `segment` and body capsule `body` (an index into `collision.body`) of the last request (metres; for tests). */
export function pairClearanceAt(segment: number, body: number, delta: number): number {
  const collision = _lastCollision;
  if (!collision) return Number.NaN;
  selectPair(collision, placementOf(collision).ends, segment, collision.body[body]);
  return clearanceAt(delta);
}

/**
 * What the curvature certificate of the search says of the piece [a, b] for that pair of the last
 * request (for tests): 1 proven outside, −1 proven inside, 0 neither (or ends of different signs).
 */
export function pieceCertified(segment: number, body: number, a: number, b: number): number {
  const collision = _lastCollision;
  if (!collision) return 0;
  selectPair(collision, placementOf(collision).ends, segment, collision.body[body]);
  _g[0] = a;
  clearance();
  _piece[0] = _g[1];
  _piece[1] = _g[2];
  _g[0] = b;
  clearance();
  _piece[2] = _g[1];
  _piece[3] = _g[2];
  _piece[4] = b - a;
  const inside = _piece[0] < 0;
  if (inside !== _piece[2] < 0) return 0;
  return certified(inside) ? (inside ? -1 : 1) : 0;
}

const _family = createShoulderFamily();
const _limitArcs = createArcSet();
const _free = createArcSet();
const _both = createArcSet();
const _copy = createArcSet();
const _outsideHand: { ik: ArmIk; excused: number } = { ik: _handIk.right, excused: -1 };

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
  /**
   * Keep the hand's capsules (palm, finger bones) outside the torso, neck and head too, all but
   * this one (a capsule index: the one resting on a contact; −1 for none). Default: only the
   * upper arm and forearm.
   */
  readonly hand?: { readonly excused: number };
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
  let hand: HandCheck | null = null;
  if (options.hand) {
    _outsideHand.ik = ik;
    _outsideHand.excused = options.hand.excused;
    hand = _outsideHand;
  }
  collisionFreeDeltaArcs(model, chain, pose, data, _family, collision, _free, hand);
  if (options.limits === false) return arcsToElevationIntervals(_free, out);
  return arcsToElevationIntervals(intersectArcSets(_free, _limitArcs, _both), out);
}

const GOLDEN = 0.5 * (Math.sqrt(5) - 1);
const SEARCH_POINTS = 48;


/**
 * The search state of `leastPenetratingDelta`: [0] the best δ so far, [1] its depth, [2] the step
 * of the points around it, [3] and [4] its arc's ends, [5] the request. In an array, not in the
 * `let`s of a closure: a closure is allocated at each call, each double stored in a variable it
 * captures is boxed, and so is each double crossing a call V8 does not inline (this runs at every
 * frame of a playback with avoidance that has no free elevation, ~170 depth evaluations).
 */
const _lp = new Float64Array(6);
/** The candidate `considerPoint` weighs: [δ, its arc's start, its arc's end, step]. */
const _candidate = new Float64Array(4);

/** Takes the candidate δ as the best if it goes less deep (ties: nearer the request). */
function considerPoint(): void {
  const x = _candidate[0];
  _depthIo[0] = x;
  armBodyDepthInto(_depthIo);
  const d = _depthIo[1], best = _lp[0], bestDepth = _lp[1], requested = _lp[5];
  if (d < bestDepth - 1e-15 || (d <= bestDepth + 1e-15 && Math.abs(x - requested) < Math.abs(best - requested))) {
    _lp[0] = x;
    _lp[1] = d;
    _lp[2] = _candidate[3];
    _lp[3] = _candidate[1];
    _lp[4] = _candidate[2];
  }
}

/**
 * The δ within `arcs` where the upper arm and forearm of the last `collisionFreeDeltaArcs` request
 * go least deep into the body, and that depth (metres): `out` holds [requested δ] on entry and
 * [δ, depth] on return (the request read from the array: a double passed to this call, which V8
 * does not inline into its callers, would be boxed). A search, not an exact answer (used only
 * when no elevation is free): 48 points over the arcs (their ends and the request among them),
 * then golden-section refinement around the best to 1e-9 rad. Ties go to the point nearest the
 * request. Allocation-free.
 */
export function leastPenetratingDelta(arcs: ArcSet, out: Float64Array): Float64Array {
  const requested = out[0];
  let total = 0;
  for (let k = 0; k < arcs.count; k++) total += arcs.length[k];
  _lp[0] = requested;
  _lp[1] = Infinity;
  _lp[2] = 0;
  _lp[3] = requested;
  _lp[4] = requested;
  _lp[5] = requested;
  for (let k = 0; k < arcs.count; k++) {
    const from = arcs.start[k], length = arcs.length[k];
    const n = Math.max(2, Math.ceil((SEARCH_POINTS * length) / Math.max(total, 1e-12)));
    const step = length / (n - 1);
    _candidate[1] = from;
    _candidate[2] = from + length;
    _candidate[3] = step;
    for (let i = 0; i < n; i++) {
      _candidate[0] = from + i * step;
      considerPoint();
    }
    const w = (requested - from) % TURN; // wrapFrom(requested, from), written out
    const r = from + (w < 0 ? w + TURN : w);
    if (r <= from + length) {
      _candidate[0] = r;
      considerPoint();
    }
  }
  // Golden section on [best − step, best + step] within its arc.
  const best = _lp[0], bestStep = _lp[2];
  let a = Math.max(_lp[3], best - bestStep), b = Math.min(_lp[4], best + bestStep);
  let x1 = b - GOLDEN * (b - a), x2 = a + GOLDEN * (b - a);
  _depthIo[0] = x1;
  armBodyDepthInto(_depthIo);
  let f1 = _depthIo[1];
  _depthIo[0] = x2;
  armBodyDepthInto(_depthIo);
  let f2 = _depthIo[1];
  for (let i = 0; i < 60 && b - a > 1e-9; i++) {
    if (f1 <= f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - GOLDEN * (b - a);
      _depthIo[0] = x1;
      armBodyDepthInto(_depthIo);
      f1 = _depthIo[1];
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + GOLDEN * (b - a);
      _depthIo[0] = x2;
      armBodyDepthInto(_depthIo);
      f2 = _depthIo[1];
    }
  }
  const x = 0.5 * (a + b);
  _depthIo[0] = x;
  armBodyDepthInto(_depthIo);
  const fx = _depthIo[1];
  if (fx < _lp[1]) {
    out[0] = x;
    out[1] = fx;
  } else {
    out[0] = _lp[0];
    out[1] = _lp[1];
  }
  return out;
}
