/**
 * BASELINE, not today's elbowroom: `feasibleElevationOutside` as it was before its speed-up in
 * session 4 (src/core/collision/collisionFreeElevation.ts at commit b5e4d04, imports rewritten to
 * reach src/): no curvature cull of inside pieces, the segment distance through
 * `segmentDistance.ts`, the pair's (h, ρ) boxes recomputed per pair. Benchmarked beside today's
 * code in the same run (collision.bench.ts), so the ratio holds under any load, and the oracle of
 * test/collisionFreeCulling.test.ts (today's intervals agree with it within 1e-12 rad). Goes, with
 * that test case, when the integrator has recorded both columns.
 */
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
import type { ArmChain } from "../../src/core/armChain.ts";
import { type ArmIk, copyArmIk, createArmIk } from "../../src/core/armIk.ts";
import { solveArm } from "../../src/core/armSolver.ts";
import { shoulderFrame } from "../../src/core/armGeometry.ts";
import type { BodyModel } from "../../src/core/bodyModel.ts";
import { type FkData, updateJointPath } from "../../src/core/forwardKinematics.ts";
import { type Quat, quat, rotateVec3 } from "../../src/core/math/quat.ts";
import { type Vec3, vec3 } from "../../src/core/math/vec3.ts";
import type { Pose } from "../../src/core/pose.ts";
import { type ArcSet, createArcSet, intersectArc, intersectArcIn, setFullCircle, wrapFrom } from "../../src/core/limits/circleArcs.ts";
import {
  type ElevationIntervals,
  type ShoulderFamily,
  arcsToElevationIntervals,
  createShoulderFamily,
  feasibleDeltaArcs,
} from "../../src/core/limits/feasibleElevation.ts";
import { type LimitModel, limitModelOf } from "../../src/core/limits/limitModel.ts";
import { type CollisionModel, collisionModelOf } from "../../src/core/collision/bodyCollisionModel.ts";
import { type CapsulePlacement, createCapsulePlacement, placeCapsule } from "../../src/core/collision/capsulePlacement.ts";
import { segmentDistanceSquared, segmentResult } from "../../src/core/collision/segmentDistance.ts";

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

// The pair being searched: arm capsule ends (circles e0, e1), the body capsule's ends, and in
// `_pair` the sum of radii [0] and the bound ρmax [1] of |dg/dδ|. The doubles live in a typed array
// (as every scalar handed between the functions below): a double in a module `let` or passed to
// or returned from a call V8 does not inline is boxed on the heap, and this search makes
// thousands of such steps per request.
let _e0 = 0, _e1 = 0;
const _pair = new Float64Array(2);
const _armSegment = new Float64Array(6);
const _bodySegment = new Float64Array(6);
/** [δ in, g(δ) out] of `clearance`: passed through an array so that V8 boxes nothing. */
const _g = new Float64Array(2);

/** g(_g[0]) of the current pair, into _g[1]: axis distance minus the sum of radii (metres). */
function clearance(): void {
  const delta = _g[0];
  const c = Math.cos(delta), s = Math.sin(delta);
  const C = _circles, A = _armSegment;
  const a = 9 * _e0, b = 9 * _e1;
  A[0] = C[a] + c * C[a + 3] + s * C[a + 6];
  A[1] = C[a + 1] + c * C[a + 4] + s * C[a + 7];
  A[2] = C[a + 2] + c * C[a + 5] + s * C[a + 8];
  A[3] = C[b] + c * C[b + 3] + s * C[b + 6];
  A[4] = C[b + 1] + c * C[b + 4] + s * C[b + 7];
  A[5] = C[b + 2] + c * C[b + 5] + s * C[b + 8];
  segmentDistanceSquared(A, 0, _bodySegment, 0);
  _g[1] = Math.sqrt(segmentResult[0]) - _pair[0];
}

function clearanceAt(delta: number): number {
  _g[0] = delta;
  clearance();
  return _g[1];
}

const STACK_DEPTH = 4 * 64;
const _stack = new Float64Array(STACK_DEPTH);
/** Sign changes of the current pair, in increasing δ: position and whether g goes below zero there. */
const _zeroAt = new Float64Array(64);
const _zeroEnters = new Uint8Array(64);
let _zeroCount = 0;
const _root = new Float64Array(4);

/**
 * The zero in [a, b] (g(a), g(b) of different signs) to machine precision, by the Illinois
 * variant of regula falsi (superlinear, and never leaves the bracket); into `_root[0]`.
 */
function refineZero(): void {
  let a = _root[0], ga = _root[1], b = _root[2], gb = _root[3];
  let side = 0;
  for (let i = 0; i < 80; i++) {
    let x = (a * gb - b * ga) / (gb - ga);
    if (!(x > a && x < b)) x = 0.5 * (a + b);
    if (x <= a || x >= b) break;
    _g[0] = x;
    clearance();
    const gx = _g[1];
    if (gx === 0) {
      a = b = x;
      break;
    }
    if (gx < 0 === gb < 0) {
      b = x;
      gb = gx;
      if (side === -1) ga *= 0.5;
      side = -1;
    } else {
      a = x;
      ga = gx;
      if (side === 1) gb *= 0.5;
      side = 1;
    }
    if (b - a <= 1e-15) break;
  }
  _root[0] = 0.5 * (a + b);
}

/** [from, length] of the arc `isolateZeros` searches. */
const _arc = new Float64Array(2);

/**
 * Finds every sign change of g on the arc [from, from + length] = `_arc` (see the file comment),
 * in increasing order, with L = `_pair[1]`. Returns whether g(from) < 0.
 */
function isolateZeros(): boolean {
  const L = _pair[1], from = _arc[0], length = _arc[1];
  _zeroCount = 0;
  const pieces = Math.max(1, Math.min(START_PIECES, Math.ceil((START_PIECES * length) / TURN)));
  const step = length / pieces;
  const end = from + length;
  _g[0] = from;
  clearance();
  const g0 = _g[1];
  let top = 0;
  // The pieces are pushed right to left, so that the stack hands them out left to right.
  let gRight = g0; // on the whole circle g(π) = g(−π)
  if (length < TURN) {
    _g[0] = end;
    clearance();
    gRight = _g[1];
  }
  for (let piece = pieces - 1; piece >= 0; piece--) {
    const a = from + piece * step;
    const b = piece === pieces - 1 ? end : a + step;
    let ga = g0;
    if (piece > 0) {
      _g[0] = a;
      clearance();
      ga = _g[1];
    }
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
        _root[0] = a;
        _root[1] = gA;
        _root[2] = b;
        _root[3] = gB;
        refineZero();
        _zeroAt[_zeroCount] = _root[0];
        _zeroEnters[_zeroCount++] = belowB ? 1 : 0;
      }
      continue;
    }
    if (top + 8 > STACK_DEPTH) continue; // cannot happen: depth ≤ log2(2π/START_PIECES/ISOLATION_WIDTH) + 1
    const m = 0.5 * (a + b);
    _g[0] = m;
    clearance();
    const gm = _g[1];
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

/** Makes (arm segment, body capsule) the current pair: its ends, `_pair` = [sum of radii, ρmax]. */
function selectPair(collision: CollisionModel, ends: Float64Array, armSegment: number, body: number): void {
  _e0 = 2 * armSegment;
  _e1 = 2 * armSegment + 1;
  _pair[0] = _armRadius[armSegment] + collision.capsules[body].radius;
  const o = 6 * body;
  for (let k = 0; k < 6; k++) _bodySegment[k] = ends[o + k];
  _pair[1] = Math.max(_rho[_e0], _rho[_e1]);
}

/** Smallest norm of (1 − s)·u + s·v over s ∈ [0, 1], u and v at a[i..i+3] and b[j..j+3], into `_minNorm[0]`. */
const _minNorm = new Float64Array(1);
function segmentMinNorm(a: Float64Array, i: number, b: Float64Array, j: number): void {
  const ux = a[i], uy = a[i + 1], uz = a[i + 2];
  const dx = b[j] - ux, dy = b[j + 1] - uy, dz = b[j + 2] - uz;
  const dd = dx * dx + dy * dy + dz * dz;
  let s = dd > 0 ? -(ux * dx + uy * dy + uz * dz) / dd : 0;
  s = s < 0 ? 0 : s > 1 ? 1 : s;
  const x = ux + s * dx, y = uy + s * dy, z = uz + s * dz;
  _minNorm[0] = Math.sqrt(x * x + y * y + z * z);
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
 * (the one resting on a contact), −1 for none.
 */
function handCircles(collision: CollisionModel, placement: CapsulePlacement, hand: Int32Array, excused: number, delta0: number): void {
  _segments = 2;
  if (!_axisKnown) return;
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

/**
 * Whether the current pair can never meet, whatever δ: in cylindrical coordinates about the axis
 * (h along it, ρ from it) |p − q|² ≥ (h_p − h_q)² + (ρ_p − ρ_q)², and along a segment h is
 * linear and ρ lies between the smallest distance of the segment from the axis and the larger of
 * its ends'. So the gap between the two (h, ρ) boxes bounds the distance from below.
 */
function pairApart(): boolean {
  if (!_axisKnown) return false;
  const C = _circles, B = _bodySegment;
  const h0 = _h[_e0], h1 = _h[_e1];
  segmentMinNorm(C, 9 * _e0 + 3, C, 9 * _e1 + 3);
  const rMin = _minNorm[0];
  const rMax = Math.max(_rho[_e0], _rho[_e1]);
  let qh0 = 0, qh1 = 0;
  for (let e = 0; e < 2; e++) {
    const o = 3 * e;
    const x = B[o] - _shoulder[0], y = B[o + 1] - _shoulder[1], z = B[o + 2] - _shoulder[2];
    const h = x * _n[0] + y * _n[1] + z * _n[2];
    if (e === 0) qh0 = h;
    else qh1 = h;
    _perp[o] = x - h * _n[0];
    _perp[o + 1] = y - h * _n[1];
    _perp[o + 2] = z - h * _n[2];
  }
  segmentMinNorm(_perp, 0, _perp, 3);
  const qMin = _minNorm[0];
  // The ends' own norms (segmentMinNorm of a point with itself).
  const q0 = Math.sqrt(_perp[0] * _perp[0] + _perp[1] * _perp[1] + _perp[2] * _perp[2]);
  const q1 = Math.sqrt(_perp[3] * _perp[3] + _perp[4] * _perp[4] + _perp[5] * _perp[5]);
  const qMax = Math.max(q0, q1);
  // The gaps between [lo1, hi1] and [lo2, hi2]: max(0, lo1 − hi2, lo2 − hi1), written out.
  const dh = Math.max(0, Math.min(h0, h1) - Math.max(qh0, qh1), Math.min(qh0, qh1) - Math.max(h0, h1));
  const dr = Math.max(0, rMin - qMax, qMin - rMax);
  const sumRadii = _pair[0];
  return dh * dh + dr * dr > sumRadii * sumRadii;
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
  const scratch = _handIk[chain.side];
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
  const arm = collision.arms[chain.side];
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
  if (hand && placeHand(model, chain, pose, data, hand.ik, collision, placement)) handCircles(collision, placement, collision.arms[chain.side].hand, hand.excused, -hand.ik.elevation);
  for (let segment = 0; segment < _segments; segment++) {
    for (let i = 0; i < body.length; i++) {
      selectPair(collision, placement.ends, segment, body[i]);
      if (pairApart()) continue;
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
  const collision = _lastCollision;
  if (!collision) return 0;
  const placement = placementOf(collision);
  let worst = 0;
  for (let segment = 0; segment < _segments; segment++) {
    for (let i = 0; i < collision.body.length; i++) {
      selectPair(collision, placement.ends, segment, collision.body[i]);
      worst = Math.max(worst, -clearanceAt(delta));
    }
  }
  return worst;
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
 * The δ within `arcs` where the upper arm and forearm of the last `collisionFreeDeltaArcs` request
 * go least deep into the body, and that depth (metres), into `out` [δ, depth]. A search, not an
 * exact answer (used only when no elevation is free): 48 points over the arcs (their ends and the
 * request among them), then golden-section refinement around the best to 1e-9 rad. Ties go to
 * the point nearest the request.
 */
export function leastPenetratingDelta(arcs: ArcSet, requested: number, out: Float64Array): Float64Array {
  let total = 0;
  for (let k = 0; k < arcs.count; k++) total += arcs.length[k];
  let best = requested, bestDepth = Infinity, bestStep = 0, bestLo = requested, bestHi = requested;
  const consider = (x: number, lo: number, hi: number, step: number) => {
    const d = armBodyDepthAt(x);
    if (d < bestDepth - 1e-15 || (d <= bestDepth + 1e-15 && Math.abs(x - requested) < Math.abs(best - requested))) {
      best = x;
      bestDepth = d;
      bestStep = step;
      bestLo = lo;
      bestHi = hi;
    }
  };
  for (let k = 0; k < arcs.count; k++) {
    const from = arcs.start[k], length = arcs.length[k];
    const n = Math.max(2, Math.ceil((SEARCH_POINTS * length) / Math.max(total, 1e-12)));
    const step = length / (n - 1);
    for (let i = 0; i < n; i++) consider(from + i * step, from, from + length, step);
    const r = from + wrapFrom(requested, from);
    if (r <= from + length) consider(r, from, from + length, step);
  }
  // Golden section on [best − step, best + step] within its arc.
  let a = Math.max(bestLo, best - bestStep), b = Math.min(bestHi, best + bestStep);
  let x1 = b - GOLDEN * (b - a), x2 = a + GOLDEN * (b - a);
  let f1 = armBodyDepthAt(x1), f2 = armBodyDepthAt(x2);
  for (let i = 0; i < 60 && b - a > 1e-9; i++) {
    if (f1 <= f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - GOLDEN * (b - a);
      f1 = armBodyDepthAt(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + GOLDEN * (b - a);
      f2 = armBodyDepthAt(x2);
    }
  }
  const x = 0.5 * (a + b);
  const fx = armBodyDepthAt(x);
  if (fx < bestDepth) {
    best = x;
    bestDepth = fx;
  }
  out[0] = best;
  out[1] = bestDepth;

  return out;
}
