/** Small vector helpers for the e2e assertions (plain arrays, as the dev hook returns them). */
export type V3 = [number, number, number];

export function dist(a: readonly number[], b: readonly number[]): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/** Where the ray origin + s·dir meets the plane through `p` with normal `n`. */
export function rayPlane(origin: V3, dir: V3, p: V3, n: V3): V3 {
  const denom = dir[0] * n[0] + dir[1] * n[1] + dir[2] * n[2];
  const s = ((p[0] - origin[0]) * n[0] + (p[1] - origin[1]) * n[1] + (p[2] - origin[2]) * n[2]) / denom;
  return [origin[0] + s * dir[0], origin[1] + s * dir[1], origin[2] + s * dir[2]];
}
