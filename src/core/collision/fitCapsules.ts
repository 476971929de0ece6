/**
 * Fitting the collision capsules to a mesh: each capsule's radius from the skin vertices of the
 * joint it hangs on (the vertices that joint's bone moves most), so that the capsule covers a
 * stated share of them. The capsules keep their axes (the landmark-built ends) and their
 * topology; only the radius changes, returned as `CollisionOverrides` for `createCollisionModel`
 * / `setCollisionOverrides`, with the fit before and after.
 *
 * Which vertices count: those of the capsule's joint within `reach` × the landmark-built radius of
 * its axis. Farther ones belong to what the capsule does not model — the legs and a skirt under the
 * hips, hair on the head, a sleeve — and would otherwise blow the radius up. The radius is then the
 * `percentile` of the counted vertices' distances from the axis segment: that share of them lies
 * inside the capsule, the rest outside by at most the reported gap.
 *
 * Measures (mm, per capsule, over the counted vertices): *gap* — the farthest a vertex lies outside
 * the capsule (the capsule too thin there); *overshoot* — the farthest the capsule's surface stands
 * out of the skin, as seen from the vertex nearest its axis (the capsule too thick there).
 */
import { FieldError } from "../fieldError.ts";
import type { ReadonlyVec3 } from "../math/vec3.ts";
import type { CollisionModel, CollisionOverrides, CollisionPart } from "./bodyCollisionModel.ts";

export interface FitCapsulesOptions {
  /** Share of the counted vertices the fitted capsule covers, (0, 1]; default 0.95. */
  readonly percentile?: number;
  /** Vertices farther than this × the landmark-built radius from the axis are not counted; default 2. */
  readonly reach?: number;
  /** Parts whose capsules are fitted; default all. */
  readonly parts?: readonly CollisionPart[];
}

export interface CapsuleFit {
  readonly name: string;
  readonly part: CollisionPart;
  /** Vertices counted. */
  readonly vertices: number;
  /** Metres: the landmark-built radius and the fitted one. */
  readonly radius: number;
  readonly fittedRadius: number;
  /** mm, landmark-built capsule: farthest vertex outside, deepest overshoot. */
  readonly gap: number;
  readonly overshoot: number;
  /** mm, fitted capsule. */
  readonly fittedGap: number;
  readonly fittedOvershoot: number;
}

export interface CapsulesFit {
  readonly overrides: CollisionOverrides;
  /** One row per fitted capsule (a capsule whose joint has no counted vertex is left as it is). */
  readonly fit: readonly CapsuleFit[];
}

/** World transforms of the joints in the mesh's rest (FK of the rest pose). */
export interface RestFrames {
  readonly worldPosition: readonly ReadonlyVec3[];
  /** Quaternions [x, y, z, w]. */
  readonly worldRotation: readonly ArrayLike<number>[];
}

const MIN_RADIUS = 1e-3;

/**
 * Fits the radii of `collision`'s capsules to `vertices`: per joint index, rest world positions
 * of the skin vertices that joint moves most (flat xyz), with the joints placed by `frames`.
 */
export function fitCapsules(collision: CollisionModel, frames: RestFrames, vertices: readonly (ArrayLike<number> | undefined)[], options: FitCapsulesOptions = {}): CapsulesFit {
  const percentile = options.percentile ?? 0.95;
  const reach = options.reach ?? 2;
  if (!(percentile > 0 && percentile <= 1)) throw new FieldError("percentile", `expected a share in (0, 1], got ${percentile}`);
  if (!(reach > 0 && Number.isFinite(reach))) throw new FieldError("reach", `expected a positive factor, got ${reach}`);
  const overrides: Record<string, { radius: number }> = {};
  const fit: CapsuleFit[] = [];
  for (const c of collision.capsules) {
    if (options.parts && !options.parts.includes(c.part)) continue;
    const pts = vertices[c.joint];
    if (!pts || pts.length < 3) continue;
    const p = frames.worldPosition[c.joint], q = frames.worldRotation[c.joint];
    const limit = reach * c.radius;
    const d: number[] = [];
    for (let i = 0; i + 2 < pts.length; i += 3) {
      const e = distanceToAxis(pts[i] - p[0], pts[i + 1] - p[1], pts[i + 2] - p[2], q, c.a, c.b);
      if (e <= limit) d.push(e);
    }
    if (d.length === 0) continue;
    d.sort((x, y) => x - y);
    const fitted = Math.max(MIN_RADIUS, d[Math.min(d.length - 1, Math.ceil(percentile * d.length) - 1)]);
    const near = d[0], far = d[d.length - 1];
    overrides[c.name] = { radius: fitted };
    fit.push({
      name: c.name,
      part: c.part,
      vertices: d.length,
      radius: c.radius,
      fittedRadius: fitted,
      gap: 1000 * Math.max(0, far - c.radius),
      overshoot: 1000 * Math.max(0, c.radius - near),
      fittedGap: 1000 * Math.max(0, far - fitted),
      fittedOvershoot: 1000 * Math.max(0, fitted - near),
    });
  }
  return { overrides, fit };
}

/** Distance of world offset (x, y, z) from the joint, turned into the joint's frame, to segment a–b. */
function distanceToAxis(x: number, y: number, z: number, q: ArrayLike<number>, a: ReadonlyVec3, b: ReadonlyVec3): number {
  // v = q⁻¹ · (x, y, z): with t = 2·(−q⃗) × v, v' = v + w·t + (−q⃗) × t.
  const qx = -q[0], qy = -q[1], qz = -q[2], qw = q[3];
  const tx = 2 * (qy * z - qz * y), ty = 2 * (qz * x - qx * z), tz = 2 * (qx * y - qy * x);
  const vx = x + qw * tx + (qy * tz - qz * ty);
  const vy = y + qw * ty + (qz * tx - qx * tz);
  const vz = z + qw * tz + (qx * ty - qy * tx);
  const ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  const wx = vx - a[0], wy = vy - a[1], wz = vz - a[2];
  const uu = ux * ux + uy * uy + uz * uz;
  const s = uu > 0 ? Math.min(1, Math.max(0, (wx * ux + wy * uy + wz * uz) / uu)) : 0;
  return Math.hypot(wx - s * ux, wy - s * uy, wz - s * uz);
}
