/**
 * The distance between two line segments in space — the one primitive of the capsule collision
 * model (two capsules intersect exactly when the distance of their axes is below the sum of their
 * radii). Allocation-free; the closest points' parameters are left in `closestSegmentParameters`.
 */

/** Parameters s (on the first segment) and t (on the second) of the last call's closest points. */
export const closestSegmentParameters = new Float64Array(2);

function clamp01(x: number): number {
  return x < 0 ? 0 : x > 1 ? 1 : x;
}

/**
 * Squared distance between segments p0 + s·(p1 − p0) and q0 + t·(q1 − q0), s, t ∈ [0, 1],
 * given as scalar coordinates. Exact up to rounding; degenerate (point) segments are fine.
 *
 * Minimises |r + s·d1 − t·d2|² (r = p0 − q0): for fixed s the best t is clamp((r·d2 + s·d1·d2)/|d2|²);
 * the unconstrained minimum of the quadratic is taken, clamped, and re-solved on the boundary edge
 * it leaves the square through — the minimum of a convex quadratic on a square lies where its
 * clamped partial minimisers agree.
 */
export function segmentDistanceSquared(
  p0x: number, p0y: number, p0z: number, p1x: number, p1y: number, p1z: number,
  q0x: number, q0y: number, q0z: number, q1x: number, q1y: number, q1z: number,
): number {
  const d1x = p1x - p0x, d1y = p1y - p0y, d1z = p1z - p0z;
  const d2x = q1x - q0x, d2y = q1y - q0y, d2z = q1z - q0z;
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
    t = clamp01(f / e);
  } else {
    const c = d1x * rx + d1y * ry + d1z * rz;
    if (e <= EPS) {
      t = 0;
      s = clamp01(-c / a);
    } else {
      const b = d1x * d2x + d1y * d2y + d1z * d2z;
      const denom = a * e - b * b; // ≥ 0; zero for parallel segments
      s = denom > EPS * a * e ? clamp01((b * f - c * e) / denom) : 0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = clamp01(-c / a);
      } else if (t > 1) {
        t = 1;
        s = clamp01((b - c) / a);
      }
    }
  }
  closestSegmentParameters[0] = s;
  closestSegmentParameters[1] = t;
  const dx = rx + s * d1x - t * d2x, dy = ry + s * d1y - t * d2y, dz = rz + s * d1z - t * d2z;
  return dx * dx + dy * dy + dz * dz;
}
