/**
 * The target's path between two keys in `path` mode: a straight line, or a centripetal
 * Catmull-Rom spline (Barry–Goldman form, α = ½) through the keyed targets. Centripetal knots
 * give no cusps or self-intersections within a segment, even for uneven key spacing — the
 * property that makes hand paths look traced rather than wobbly. Both pass through their ends
 * exactly (s = 0 and s = 1 return the endpoints themselves). Allocation-free.
 */
import { type ReadonlyVec3, type Vec3, copy3 } from "../core/math/vec3.ts";

/** Below this two control points count as one (metres). */
const COINCIDENT = 1e-12;

export function linePoint(out: Vec3, a: ReadonlyVec3, b: ReadonlyVec3, s: number): Vec3 {
  _param[0] = s;
  return linePointAt(out, a, b, _param);
}

// The playback frame calls these every frame from functions too large for V8 to inline them
// into, and a double passed to such a call is boxed on the heap: the evaluator hands the segment
// parameter over in a Float64Array (`parameter[0]`) instead.
const _param = new Float64Array(1);

/** `linePoint` with s = `parameter[0]`. */
export function linePointAt(out: Vec3, a: ReadonlyVec3, b: ReadonlyVec3, parameter: Float64Array): Vec3 {
  const s = parameter[0];
  if (s <= 0) return copy3(out, a);
  if (s >= 1) return copy3(out, b);
  out[0] = a[0] + (b[0] - a[0]) * s;
  out[1] = a[1] + (b[1] - a[1]) * s;
  out[2] = a[2] + (b[2] - a[2]) * s;
  return out;
}

/** Euclidean distance. Not `Math.hypot`: on Node 20 each call of that allocates (~100 bytes), and this runs every frame. */
function distance(a: ReadonlyVec3, b: ReadonlyVec3): number {
  const x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  return Math.sqrt(x * x + y * y + z * z);
}

const _p0 = new Float64Array(3);
const _p3 = new Float64Array(3);

/** `2·a − b`: the stand-in for a missing or coincident outer control point. */
function reflect(out: Vec3, a: ReadonlyVec3, b: ReadonlyVec3): Vec3 {
  out[0] = 2 * a[0] - b[0];
  out[1] = 2 * a[1] - b[1];
  out[2] = 2 * a[2] - b[2];
  return out;
}

/**
 * The point at `s` ∈ [0, 1] of the segment p1 → p2, shaped by the neighbours p0 and p3 (pass null
 * at an end of the path: the reflection of the other end is used).
 */
export function catmullRomPoint(out: Vec3, p0: ReadonlyVec3 | null, p1: ReadonlyVec3, p2: ReadonlyVec3, p3: ReadonlyVec3 | null, s: number): Vec3 {
  _param[0] = s;
  return catmullRomPointAt(out, p0, p1, p2, p3, _param);
}

/** `catmullRomPoint` with s = `parameter[0]` (see `linePointAt`). */
export function catmullRomPointAt(out: Vec3, p0: ReadonlyVec3 | null, p1: ReadonlyVec3, p2: ReadonlyVec3, p3: ReadonlyVec3 | null, parameter: Float64Array): Vec3 {
  const s = parameter[0];
  if (s <= 0) return copy3(out, p1);
  if (s >= 1) return copy3(out, p2);
  const d12 = distance(p1, p2);
  if (d12 < COINCIDENT) return copy3(out, p1);
  const a = p0 === null || distance(p0, p1) < COINCIDENT ? reflect(_p0, p1, p2) : copy3(_p0, p0);
  const b = p3 === null || distance(p3, p2) < COINCIDENT ? reflect(_p3, p2, p1) : copy3(_p3, p3);
  const t1 = Math.sqrt(distance(a, p1));
  const t2 = t1 + Math.sqrt(d12);
  const t3 = t2 + Math.sqrt(distance(p2, b));
  const t = t1 + s * (t2 - t1);
  for (let i = 0; i < 3; i++) {
    const a1 = ((t1 - t) * a[i] + t * p1[i]) / t1;
    const a2 = ((t2 - t) * p1[i] + (t - t1) * p2[i]) / (t2 - t1);
    const a3 = ((t3 - t) * p2[i] + (t - t2) * b[i]) / (t3 - t2);
    const b1 = ((t2 - t) * a1 + t * a2) / t2;
    const b2 = ((t3 - t) * a2 + (t - t1) * a3) / (t3 - t1);
    out[i] = ((t2 - t) * b1 + (t - t1) * b2) / (t2 - t1);
  }
  return out;
}
