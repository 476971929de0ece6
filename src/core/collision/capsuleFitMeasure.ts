/**
 * How well a set of collision capsules fits a mesh, per capsule (what `fitCapsules` reports and
 * docs/collision.md states). Everything in the mesh's rest, in world coordinates (metres in,
 * millimetres out). A capsule belongs to a *group*: the torso's capsules form one (`torso`), the
 * head's one (`head`: the head and, when fitted, the face capsule), a palm's one (`hand`: the palm
 * and, when fitted, the two beside it); every other capsule is a group
 * of its own. A group's *skin* is the union of its capsules' counted vertices (`countedVertices`;
 * for the torso also those beyond its lateral ends, which are not counted for coverage).
 *
 * - *inside*: the share of the capsule's counted vertices inside the union of its group's capsules.
 * - *gap* (mm): the farthest a counted vertex lies outside that union (the model too thin there).
 * - *overshoot* (mm): the farthest the capsule's surface stands out of its group's skin, seen from
 *   its axis: the group's skin vertices binned by their direction from the nearest point of the
 *   axis (8 slots along it, 12° about it, 12° over the end caps); per bin, the capsule's radius
 *   less the farthest vertex's distance, and the largest of those over the bins that hold a vertex.
 *   The outermost vertex per direction is the outer skin, so inner surfaces (a box's end faces,
 *   eyes, teeth) do not count as skin.
 */
import type { ReadonlyVec3 } from "../math/vec3.ts";
import type { CollisionPart } from "./bodyCollisionModel.ts";
import type { JointSide } from "../bodyModel.ts";

/** A capsule to measure: ends in its joint's frame (a `CollisionCapsule` is one). */
export interface CapsuleShape {
  readonly name: string;
  readonly part: CollisionPart;
  readonly side: JointSide;
  readonly joint: number;
  readonly a: ReadonlyVec3;
  readonly b: ReadonlyVec3;
  readonly radius: number;
}

/** World transforms of the joints in the mesh's rest (FK of the rest pose). */
export interface RestFrames {
  readonly worldPosition: readonly ReadonlyVec3[];
  /** Quaternions [x, y, z, w]. */
  readonly worldRotation: readonly ArrayLike<number>[];
}

export interface CapsuleMeasure {
  readonly name: string;
  readonly part: CollisionPart;
  /** Counted vertices. */
  readonly vertices: number;
  /** Share of them inside the group's union, [0, 1]. */
  readonly inside: number;
  /** mm. */
  readonly gap: number;
  readonly overshoot: number;
}

/** A capsule's measuring group: `torso`, `head`, `hand` (the palm's capsules; per side), or its own name. */
export function capsuleGroup(c: { readonly name: string; readonly part: CollisionPart }): string {
  return c.part === "torso" || c.part === "head" || c.part === "hand" ? c.part : c.name;
}

/** World point of joint-frame point v: p + q·v. */
export function toWorld(frames: RestFrames, joint: number, v: ArrayLike<number>, out: Float64Array | number[], o = 0): void {
  const q = frames.worldRotation[joint], p = frames.worldPosition[joint];
  rotate(q[0], q[1], q[2], q[3], v[0], v[1], v[2], out, o);
  out[o] += p[0];
  out[o + 1] += p[1];
  out[o + 2] += p[2];
}

/** Joint-frame point of world point (x, y, z): q⁻¹·(w − p). */
export function toLocal(frames: RestFrames, joint: number, x: number, y: number, z: number, out: Float64Array | number[], o = 0): void {
  const q = frames.worldRotation[joint], p = frames.worldPosition[joint];
  rotate(-q[0], -q[1], -q[2], q[3], x - p[0], y - p[1], z - p[2], out, o);
}

function rotate(qx: number, qy: number, qz: number, qw: number, vx: number, vy: number, vz: number, out: Float64Array | number[], o: number): void {
  // t = 2·q⃗ × v; v' = v + w·t + q⃗ × t
  const tx = 2 * (qy * vz - qz * vy), ty = 2 * (qz * vx - qx * vz), tz = 2 * (qx * vy - qy * vx);
  out[o] = vx + qw * tx + (qy * tz - qz * ty);
  out[o + 1] = vy + qw * ty + (qz * tx - qx * tz);
  out[o + 2] = vz + qw * tz + (qx * ty - qy * tx);
}

/** World ends of each capsule, [ax, ay, az, bx, by, bz] per capsule. */
export function worldEnds(capsules: readonly CapsuleShape[], frames: RestFrames): Float64Array {
  const ends = new Float64Array(6 * capsules.length);
  capsules.forEach((c, i) => {
    toWorld(frames, c.joint, c.a, ends, 6 * i);
    toWorld(frames, c.joint, c.b, ends, 6 * i + 3);
  });
  return ends;
}

/** Distance of (x, y, z) from segment [o, o + 3) – [o + 3, o + 6) of `ends`, and the clamped parameter in `t[0]`. */
export function axisDistance(ends: ArrayLike<number>, o: number, x: number, y: number, z: number, t?: Float64Array): number {
  const ax = ends[o], ay = ends[o + 1], az = ends[o + 2];
  const ux = ends[o + 3] - ax, uy = ends[o + 4] - ay, uz = ends[o + 5] - az;
  const wx = x - ax, wy = y - ay, wz = z - az;
  const uu = ux * ux + uy * uy + uz * uz;
  const raw = uu > 0 ? (wx * ux + wy * uy + wz * uz) / uu : 0;
  if (t) t[0] = raw;
  const s = Math.min(1, Math.max(0, raw));
  return Math.hypot(wx - s * ux, wy - s * uy, wz - s * uz);
}

/** Share of the points (world xyz, flat) within the union of capsules `members` (indices into `capsules` / `ends`). */
export function unionCoverage(points: ArrayLike<number>, capsules: readonly CapsuleShape[], ends: ArrayLike<number>, members: readonly number[]): number {
  const n = Math.floor(points.length / 3);
  if (n === 0) return 1;
  let inside = 0;
  for (let i = 0; i < n; i++) if (outside(points, i, capsules, ends, members) <= 1e-9) inside++;
  return inside / n;
}

/** How far point i lies outside the union (negative: inside). */
function outside(points: ArrayLike<number>, i: number, capsules: readonly CapsuleShape[], ends: ArrayLike<number>, members: readonly number[]): number {
  let best = Infinity;
  for (const m of members) best = Math.min(best, axisDistance(ends, 6 * m, points[3 * i], points[3 * i + 1], points[3 * i + 2]) - capsules[m].radius);
  return best;
}

const SLOTS = 8;
const BIN = (12 * Math.PI) / 180;

/** The fit of each capsule (that has counted vertices) to the mesh, per the module comment. */
export function measureCapsuleFit(capsules: readonly CapsuleShape[], frames: RestFrames, counted: ReadonlyMap<string, ArrayLike<number>>, skinOf: ReadonlyMap<string, ArrayLike<number>> = counted): CapsuleMeasure[] {
  const ends = worldEnds(capsules, frames);
  const members = new Map<string, number[]>();
  capsules.forEach((c, i) => {
    const g = capsuleGroup(c) + "/" + c.side;
    members.set(g, [...(members.get(g) ?? []), i]);
  });
  const skins = new Map<string, number[]>();
  for (const [g, list] of members) {
    const skin: number[] = [];
    const seen = new Set<ArrayLike<number>>();
    for (const i of list) {
      const pts = skinOf.get(capsules[i].name);
      if (!pts || seen.has(pts)) continue;
      seen.add(pts);
      for (let k = 0; k < pts.length; k++) skin.push(pts[k]);
    }
    skins.set(g, skin);
  }
  const rows: CapsuleMeasure[] = [];
  const t = new Float64Array(1);
  capsules.forEach((c, ci) => {
    const pts = counted.get(c.name);
    if (!pts || pts.length < 3) return;
    const g = capsuleGroup(c) + "/" + c.side;
    const list = members.get(g)!;
    const n = Math.floor(pts.length / 3);
    let inside = 0, gap = 0;
    for (let i = 0; i < n; i++) {
      const d = outside(pts, i, capsules, ends, list);
      if (d <= 1e-9) inside++;
      gap = Math.max(gap, d);
    }
    // Overshoot: the outermost skin vertex per direction bin about the axis.
    const o = 6 * ci;
    const ax = ends[o], ay = ends[o + 1], az = ends[o + 2];
    let ux = ends[o + 3] - ax, uy = ends[o + 4] - ay, uz = ends[o + 5] - az;
    const len = Math.hypot(ux, uy, uz);
    if (len > 1e-12) {
      ux /= len;
      uy /= len;
      uz /= len;
    } else {
      ux = 0;
      uy = 1;
      uz = 0;
    }
    // e1, e2: a basis across the axis.
    let e1x = -uy, e1y = ux, e1z = 0;
    if (Math.abs(uz) > 0.9) {
      e1x = 0;
      e1y = -uz;
      e1z = uy;
    }
    const l1 = Math.hypot(e1x, e1y, e1z);
    e1x /= l1;
    e1y /= l1;
    e1z /= l1;
    const e2x = uy * e1z - uz * e1y, e2y = uz * e1x - ux * e1z, e2z = ux * e1y - uy * e1x;
    const far = new Map<number, number>();
    const skin = skins.get(g)!;
    for (let i = 0; i + 2 < skin.length; i += 3) {
      const x = skin[i], y = skin[i + 1], z = skin[i + 2];
      const d = axisDistance(ends, o, x, y, z, t);
      const s = Math.min(1, Math.max(0, t[0]));
      const px = ax + s * len * ux, py = ay + s * len * uy, pz = az + s * len * uz;
      const wx = x - px, wy = y - py, wz = z - pz;
      const along = wx * ux + wy * uy + wz * uz;
      const c1 = wx * e1x + wy * e1y + wz * e1z, c2 = wx * e2x + wy * e2y + wz * e2z;
      const azimuth = Math.floor((Math.atan2(c2, c1) + Math.PI) / BIN);
      // A capsule shrunk to a sphere has caps only (split by the side of the default axis).
      const slot = len <= 1e-12 ? (along < 0 ? -1 : SLOTS) : t[0] < 0 ? -1 : t[0] > 1 ? SLOTS : Math.min(SLOTS - 1, Math.floor(t[0] * SLOTS));
      const polar = slot === -1 || slot === SLOTS ? Math.floor(Math.atan2(Math.abs(along), Math.hypot(c1, c2)) / BIN) : 0;
      const key = ((slot + 1) * 64 + polar) * 64 + azimuth;
      far.set(key, Math.max(far.get(key) ?? 0, d));
    }
    let overshoot = 0;
    for (const d of far.values()) overshoot = Math.max(overshoot, c.radius - d);
    rows.push({ name: c.name, part: c.part, vertices: n, inside: inside / n, gap: 1000 * gap, overshoot: 1000 * overshoot });
  });
  return rows;
}
