/**
 * The distance between two line segments in space — the one primitive of the capsule collision
 * model (two capsules intersect exactly when the distance of their axes is below the sum of their
 * radii). Allocation-free: the segments are read from arrays and the result written to
 * `segmentResult`, because V8 boxes doubles passed to or returned from calls it does not inline.
 */

/** [squared distance, s on the first segment, t on the second] of the last call. */
export const segmentResult = new Float64Array(3);

/**
 * Squared distance between segments p[po..po+3] → p[po+3..po+6] and q[qo..qo+3] → q[qo+3..qo+6],
 * into `segmentResult[0]` (closest-point parameters in [1], [2]). Exact up to rounding;
 * degenerate (point) and parallel segments are fine.
 *
 * The clamps to [0, 1] are written out: a small helper called on a rarely taken branch is not
 * inlined by V8, and the double it returns is then boxed (16 bytes per call, measured).
 *
 * Minimises |r + s·d1 − t·d2|² (r = p0 − q0) over the unit square: the unconstrained minimum of
 * the quadratic, s clamped, the best t for it, and if that t leaves [0, 1] it is clamped and the
 * best s for it taken — for a convex quadratic this lands on the minimum of the square.
 */
export function segmentDistanceSquared(p: ArrayLike<number>, po: number, q: ArrayLike<number>, qo: number): void {
  const p0x = p[po], p0y = p[po + 1], p0z = p[po + 2];
  const q0x = q[qo], q0y = q[qo + 1], q0z = q[qo + 2];
  const d1x = p[po + 3] - p0x, d1y = p[po + 4] - p0y, d1z = p[po + 5] - p0z;
  const d2x = q[qo + 3] - q0x, d2y = q[qo + 4] - q0y, d2z = q[qo + 5] - q0z;
  const rx = p0x - q0x, ry = p0y - q0y, rz = p0z - q0z;
  const a = d1x * d1x + d1y * d1y + d1z * d1z;
  const e = d2x * d2x + d2y * d2y + d2z * d2z;
  const f = d2x * rx + d2y * ry + d2z * rz;
  const EPS = 1e-24;
  let s: number, t: number;
  if (a <= EPS && e <= EPS) {
    s = 0;
    t = 0;
  } else if (a <= EPS) {
    s = 0;
    t = f / e;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
  } else {
    const c = d1x * rx + d1y * ry + d1z * rz;
    if (e <= EPS) {
      t = 0;
      s = -c / a;
      s = s < 0 ? 0 : s > 1 ? 1 : s;
    } else {
      const b = d1x * d2x + d1y * d2y + d1z * d2z;
      const denom = a * e - b * b; // ≥ 0; zero for parallel segments
      s = denom > EPS * a * e ? (b * f - c * e) / denom : 0;
      s = s < 0 ? 0 : s > 1 ? 1 : s;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = -c / a;
        s = s < 0 ? 0 : s > 1 ? 1 : s;
      } else if (t > 1) {
        t = 1;
        s = (b - c) / a;
        s = s < 0 ? 0 : s > 1 ? 1 : s;
      }
    }
  }
  const dx = rx + s * d1x - t * d2x, dy = ry + s * d1y - t * d2y, dz = rz + s * d1z - t * d2z;
  segmentResult[0] = dx * dx + dy * dy + dz * dz;
  segmentResult[1] = s;
  segmentResult[2] = t;
}
