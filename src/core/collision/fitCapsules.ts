/**
 * Fitting the collision capsules to a mesh, returned as `CollisionOverrides` for
 * `createCollisionModel` / `setCollisionOverrides`, with the fit before and after
 * (`measureCapsuleFit`: share inside, gap, overshoot).
 *
 * Which vertices count for a capsule: those of its joint (the vertices that joint's bone moves
 * most) within `reach` × the landmark-built radius of its axis — farther ones are legs and a skirt
 * under the hips, hair, a sleeve — and, for the torso, no farther sideways than the landmark-built
 * capsule's end, which is set so that the hanging arm clears it (what lies beyond is shoulder and
 * arm), and no lower than the hips joint (below are the seat and the legs, which the model does
 * not have).
 *
 * **Criterion: the least overshoot that covers the share `percentile` (default 95 %) of the
 * counted vertices**, per capsule or, where several capsules model one round-less shape, per
 * union. For a capsule with a given axis the least radius covering a share is that percentile of
 * the vertices' distances from the axis, and a thinner capsule stands out of the skin less, so:
 *
 * - *a single capsule* (neck, upper arm, forearm, each finger bone; the torso, head and palm too
 *   with `shapes: false`): its axis stays the landmark-built one (joint → next joint) and its radius
 *   is the percentile of the counted vertices' distances from it;
 * - *the torso* (its four horizontal capsules, shaped): a flattish torso is not round in section,
 *   so each capsule's axis is put through the middle of its slice — height and depth the middle of
 *   the central `percentile` of its vertices' heights and depths — with radius half that depth plus
 *   an inflation s (one for the four), and lateral ends inset by the radius from the landmark-built
 *   outer extreme (what clears the hanging arm). s ≥ 0 is the least (bisection, to 0.1 mm) for
 *   which the union of the four covers the share of all the torso's counted vertices; it fills
 *   the grooves between the capsules. A capsule as deep as the torso is also that tall, so the top
 *   and bottom ones stand out above the shoulders' line and below the hips: their axes are moved
 *   inwards by k × what would stop that (k = 0, ⅛, …, 1, each with its own least s), and the k
 *   whose fit has the least overshoot (`measureCapsuleFit`) is taken.
 * - *the head* (shaped): a head is narrower than it is deep or tall, so it becomes two capsules of
 *   one radius, half the head's width (the central `percentile` of its vertices' sideways
 *   positions) plus s: `head`, vertical through the middle of its depth, and `face` (added beside
 *   it), front to back through the middle of its height, their ends inset by the half width from
 *   the extremes (the central `percentile` of the vertices' heights and depths); s the least for
 *   which their union covers the share of the head's counted vertices. The inflation thickens the
 *   cross where a narrow head is deep and tall at once (its diagonals).
 *
 * - *the palm* (shaped): a hand is flat, so it becomes three capsules side by side along it (wrist
 *   → knuckles): `<side>Palm` in the middle and `<side>PalmRadial` / `<side>PalmUlnar` added beside
 *   it towards the index and the little finger, radius half the palm's thickness plus s, the outer
 *   axes that radius in from its edges (the central `percentile` across and through it); s the
 *   least for which the three cover the share of the palm's counted vertices.
 *
 * The searches are monotone: with the outer extent fixed, a capsule with a larger radius contains
 * the thinner one. A part whose counted vertices are too few (under 8) is left as it is.
 */
import { FieldError } from "../fieldError.ts";
import type { CollisionCapsule, CollisionModel, CollisionOverrides, CollisionPart, CapsuleOverride } from "./bodyCollisionModel.ts";
import { type CapsuleMeasure, type CapsuleShape, type RestFrames, axisDistance, measureCapsuleFit, toLocal, unionCoverage, worldEnds } from "./capsuleFitMeasure.ts";

export interface FitCapsulesOptions {
  /** Share of the counted vertices the fitted capsules cover, (0, 1]; default 0.95. */
  readonly percentile?: number;
  /** Vertices farther than this × the landmark-built radius from the axis are not counted; default 2. */
  readonly reach?: number;
  /** Parts whose capsules are fitted; default all. */
  readonly parts?: readonly CollisionPart[];
  /** Shape the torso, head and palms (axes and ends from the vertices, a face capsule, two beside each palm); false: radii only. Default true. */
  readonly shapes?: boolean;
}

export interface CapsuleFit {
  readonly name: string;
  readonly part: CollisionPart;
  /** Vertices counted. */
  readonly vertices: number;
  /** Metres: the landmark-built radius (NaN for an added capsule) and the fitted one. */
  readonly radius: number;
  readonly fittedRadius: number;
  /** Share inside its group's union, gap and overshoot (mm), landmark-built (NaN for an added capsule). */
  readonly inside: number;
  readonly gap: number;
  readonly overshoot: number;
  /** The same, fitted. */
  readonly fittedInside: number;
  readonly fittedGap: number;
  readonly fittedOvershoot: number;
}

export interface CapsulesFit {
  readonly overrides: CollisionOverrides;
  /** One row per fitted capsule (a capsule whose joint has too few counted vertices is left as it is). */
  readonly fit: readonly CapsuleFit[];
}

const MIN_RADIUS = 1e-3;
/** The palm's added capsules: beside the index knuckle and beside the little finger's. */
export const PALM_EDGES = ["Radial", "Ulnar"] as const;
const MIN_VERTICES = 8;

/**
 * The counted vertices of each capsule of the landmark-built `collision` (see the module comment),
 * world xyz at rest, by capsule name; `face` gets the head's. `lateralLimit: false` keeps the
 * torso's vertices beyond its ends: the skin its overshoot is measured against.
 */
export function countedVertices(collision: CollisionModel, frames: RestFrames, vertices: readonly (ArrayLike<number> | undefined)[], reach = 2, lateralLimit = true): Map<string, Float64Array> {
  const ends = worldEnds(collision.capsules, frames);
  const local = new Float64Array(3);
  const out = new Map<string, Float64Array>();
  const pelvis = collision.capsules.find((c) => c.name === "pelvis");
  for (const c of collision.capsules) {
    const pts = vertices[c.joint];
    if (!pts) continue;
    const limit = reach * c.radius;
    const lateral = 0.5 * Math.abs(c.b[0] - c.a[0]) + c.radius;
    const centre = 0.5 * (c.a[0] + c.b[0]);
    const kept: number[] = [];
    for (let i = 0; i + 2 < pts.length; i += 3) {
      const x = pts[i], y = pts[i + 1], z = pts[i + 2];
      if (axisDistance(ends, 6 * c.index, x, y, z) > limit) continue;
      if (c.part === "torso") {
        toLocal(frames, c.joint, x, y, z, local);
        if (lateralLimit && Math.abs(local[0] - centre) > lateral) continue;
        if (pelvis) {
          toLocal(frames, pelvis.joint, x, y, z, local);
          if (local[1] < 0) continue;
        }
      }
      kept.push(x, y, z);
    }
    if (kept.length > 0) out.set(c.name, Float64Array.from(kept));
  }
  const head = out.get("head");
  if (head) out.set("face", head);
  for (const side of ["left", "right"] as const) {
    const palm = out.get(`${side}Palm`);
    if (palm) for (const edge of PALM_EDGES) out.set(`${side}Palm${edge}`, palm);
  }
  return out;
}

/**
 * Fits `collision`'s capsules (landmark-built) to `vertices`: per joint index, rest world
 * positions of the skin vertices that joint moves most (flat xyz), with the joints placed by `frames`.
 */
export function fitCapsules(collision: CollisionModel, frames: RestFrames, vertices: readonly (ArrayLike<number> | undefined)[], options: FitCapsulesOptions = {}): CapsulesFit {
  const percentile = options.percentile ?? 0.95;
  const reach = options.reach ?? 2;
  const shapes = options.shapes ?? true;
  if (!(percentile > 0 && percentile <= 1)) throw new FieldError("percentile", `expected a share in (0, 1], got ${percentile}`);
  if (!(reach > 0 && Number.isFinite(reach))) throw new FieldError("reach", `expected a positive factor, got ${reach}`);
  const fitted = (part: CollisionPart) => !options.parts || options.parts.includes(part);
  const counted = countedVertices(collision, frames, vertices, reach);
  const skin = countedVertices(collision, frames, vertices, reach, false);
  const overrides: Record<string, CapsuleOverride> = {};
  const shaped = (part: CollisionPart) => shapes && (part === "torso" || part === "head" || part === "hand");

  // Single capsules: the radius is the percentile of the distances from the landmark-built axis.
  const ends = worldEnds(collision.capsules, frames);
  for (const c of collision.capsules) {
    if (!fitted(c.part) || shaped(c.part)) continue;
    const pts = counted.get(c.name);
    if (!pts || pts.length < 3 * MIN_VERTICES) continue;
    if (c.part === "finger" && c.name.endsWith("Distal")) {
      overrides[c.name] = fitFingertip(c, frames, pts, percentile);
      continue;
    }
    const d: number[] = [];
    for (let i = 0; i + 2 < pts.length; i += 3) d.push(axisDistance(ends, 6 * c.index, pts[i], pts[i + 1], pts[i + 2]));
    overrides[c.name] = { radius: shareOf(d, percentile) };
  }
  if (shapes && fitted("torso")) Object.assign(overrides, fitTorso(collision, frames, counted, skin, percentile));
  if (shapes && fitted("head")) Object.assign(overrides, fitHead(collision, frames, counted, percentile));
  if (shapes && fitted("hand")) for (const side of ["left", "right"] as const) Object.assign(overrides, fitPalm(collision, frames, counted, side, percentile));

  // The fit, before and after.
  const after = applyOverrides(collision.capsules, overrides);
  const before = measureCapsuleFit(collision.capsules, frames, counted, skin);
  const now = measureCapsuleFit(after, frames, counted, skin);
  const fit: CapsuleFit[] = [];
  for (const r of now) {
    if (!overrides[r.name]) continue;
    const b = before.find((x) => x.name === r.name);
    const c = collision.capsules.find((x) => x.name === r.name);
    fit.push({
      name: r.name,
      part: r.part,
      vertices: r.vertices,
      radius: c ? c.radius : Number.NaN,
      fittedRadius: after.find((x) => x.name === r.name)!.radius,
      inside: b ? b.inside : Number.NaN,
      gap: b ? b.gap : Number.NaN,
      overshoot: b ? b.overshoot : Number.NaN,
      fittedInside: r.inside,
      fittedGap: r.gap,
      fittedOvershoot: r.overshoot,
    });
  }
  return { overrides, fit };
}

/** The capsules with `overrides` applied (added ones after), as `createCollisionModel` builds them. */
export function applyOverrides(capsules: readonly CapsuleShape[], overrides: CollisionOverrides): CapsuleShape[] {
  const out: CapsuleShape[] = capsules.map((c) => {
    const f = overrides[c.name];
    return f ? { ...c, a: f.a ?? c.a, b: f.b ?? c.b, radius: f.radius ?? c.radius } : c;
  });
  for (const [name, f] of Object.entries(overrides)) {
    const base = f.like ? capsules.find((c) => c.name === f.like) : undefined;
    if (!base || !f.a || !f.b || f.radius === undefined || capsules.some((c) => c.name === name)) continue;
    out.push({ name, part: base.part, side: base.side, joint: base.joint, a: f.a, b: f.b, radius: f.radius });
  }
  return out;
}

/** The central `share` of the values: [low, high] (quantiles (1 − share)/2 and (1 + share)/2). */
function central(values: number[], share: number): [number, number] {
  values.sort((x, y) => x - y);
  const q = (f: number) => values[Math.min(values.length - 1, Math.max(0, Math.round(f * (values.length - 1))))];
  return [q((1 - share) / 2), q((1 + share) / 2)];
}

/** The least radius (at least MIN_RADIUS) covering `share` of the distances `d` (sorted in place). */
function shareOf(d: number[], share: number): number {
  d.sort((x, y) => x - y);
  return Math.max(MIN_RADIUS, d[Math.min(d.length - 1, Math.ceil(share * d.length) - 1)]);
}

/**
 * A finger's last bone: its cap ends on the fingertip landmark (the segment stops a radius short
 * of it, as `createCollisionModel` draws it in), so that a fingertip meeting the body end-on has
 * its skin on the landmark (the skin contacts' offset is then 0). The radius is the share of the
 * vertices' distances from the whole bone, base to landmark (the finger's section), and the end is
 * written into the override so the model uses this segment as it stands. A round cap ending on the
 * landmark cannot cover a flat end face's corners (the test avatars' box fingers): those vertices
 * are left out, and the fit table states the distal capsules' share.
 */
function fitFingertip(c: CollisionCapsule, frames: RestFrames, pts: ArrayLike<number>, share: number): CapsuleOverride {
  const local = localPoints(frames, c.joint, pts);
  const ux = c.b[0] - c.a[0], uy = c.b[1] - c.a[1], uz = c.b[2] - c.a[2];
  const drawn = Math.sqrt(ux * ux + uy * uy + uz * uz);
  const d0 = drawn > 0 ? 1 / drawn : 0;
  const dx = ux * d0, dy = uy * d0, dz = uz * d0;
  // The built capsule is drawn in by its own radius: the landmark is that far on.
  const tip = [c.b[0] + c.radius * dx, c.b[1] + c.radius * dy, c.b[2] + c.radius * dz];
  const ends = new Float64Array([c.a[0], c.a[1], c.a[2], tip[0], tip[1], tip[2]]);
  const d: number[] = [];
  for (let i = 0; i + 2 < local.length; i += 3) d.push(axisDistance(ends, 0, local[i], local[i + 1], local[i + 2]));
  const r = shareOf(d, share);
  const back = Math.min(r, drawn + c.radius);
  return { radius: r, b: [tip[0] - back * dx, tip[1] - back * dy, tip[2] - back * dz] };
}

/** Joint-frame coordinates of world points. */
function localPoints(frames: RestFrames, joint: number, pts: ArrayLike<number>): Float64Array {
  const out = new Float64Array(pts.length);
  for (let i = 0; i + 2 < pts.length; i += 3) toLocal(frames, joint, pts[i], pts[i + 1], pts[i + 2], out, i);
  return out;
}

const axis = (pts: Float64Array, k: number) => {
  const v: number[] = [];
  for (let i = k; i < pts.length; i += 3) v.push(pts[i]);
  return v;
};

/** Least s in [0, hi] (to 0.1 mm) for which `covers(s)`; `hi` if none. */
function leastInflation(hi: number, covers: (s: number) => boolean): number {
  if (covers(0)) return 0;
  if (!covers(hi)) return hi;
  let lo = 0;
  while (hi - lo > 1e-4) {
    const mid = 0.5 * (lo + hi);
    if (covers(mid)) hi = mid;
    else lo = mid;
  }
  return hi;
}

function fitTorso(collision: CollisionModel, frames: RestFrames, counted: ReadonlyMap<string, Float64Array>, skin: ReadonlyMap<string, Float64Array>, share: number): Record<string, CapsuleOverride> {
  const torso = collision.capsules.filter((c) => c.part === "torso" && (counted.get(c.name)?.length ?? 0) >= 3 * MIN_VERTICES);
  if (torso.length === 0) return {};
  const slices = torso.map((c) => {
    const pts = localPoints(frames, c.joint, counted.get(c.name)!);
    const centre = 0.5 * (c.a[0] + c.b[0]);
    const [y0, y1] = central(axis(pts, 1), share);
    const [z0, z1] = central(axis(pts, 2), share);
    const outer = 0.5 * Math.abs(c.b[0] - c.a[0]) + c.radius;
    const half = Math.max(MIN_RADIUS, 0.5 * (z1 - z0));
    return { c, centre, y0, y1, y: 0.5 * (y0 + y1), z: 0.5 * (z0 + z1), half, outer, height: frames.worldPosition[c.joint][1] + 0.5 * (y0 + y1) };
  });
  const top = slices.reduce((m, t) => (t.height > m.height ? t : m));
  const bottom = slices.reduce((m, t) => (t.height < m.height ? t : m));
  // k: how far the top (bottom) capsule's axis is moved from its slice's middle towards where a
  // capsule of half the depth would not stand out above (below) the slice, 0..1.
  const shapeAt = (k: number, s: number): Record<string, CapsuleOverride> => {
    const o: Record<string, CapsuleOverride> = {};
    for (const t of slices) {
      const r = t.half + s;
      const e = Math.max(0, t.outer - r);
      let y = t.y;
      if (slices.length > 1 && t === top) y += k * Math.min(0, t.y1 - t.half - t.y);
      if (slices.length > 1 && t === bottom) y += k * Math.max(0, t.y0 + t.half - t.y);
      o[t.c.name] = { radius: r, a: [t.centre - e, y, t.z], b: [t.centre + e, y, t.z] };
    }
    return o;
  };
  const all: number[] = [];
  for (const t of slices) for (const v of counted.get(t.c.name)!) all.push(v);
  const members = torso.map((c) => c.index);
  let best: Record<string, CapsuleOverride> | null = null, bestOvershoot = Infinity;
  for (let k = 0; k <= 1 + 1e-9; k += 0.125) {
    const covers = (s: number) => {
      const caps = applyOverrides(collision.capsules, shapeAt(k, s));
      return unionCoverage(all, caps, worldEnds(caps, frames), members) >= share;
    };
    const s = leastInflation(0.3, covers);
    if (k > 0 && !covers(s)) continue;
    const shape = shapeAt(k, s);
    const caps = applyOverrides(collision.capsules, shape).filter((c) => c.part === "torso");
    const overshoot = Math.max(...measureCapsuleFit(caps, frames, counted, skin).map((r) => r.overshoot));
    if (overshoot < bestOvershoot - 1e-9) {
      best = shape;
      bestOvershoot = overshoot;
    }
  }
  return best ?? {};
}

function fitHead(collision: CollisionModel, frames: RestFrames, counted: ReadonlyMap<string, Float64Array>, share: number): Record<string, CapsuleOverride> {
  const head = collision.capsules.find((c) => c.name === "head");
  const world = counted.get("head");
  if (!head || !world || world.length < 3 * MIN_VERTICES) return {};
  const pts = localPoints(frames, head.joint, world);
  const [x0, x1] = central(axis(pts, 0), share);
  const [y0, y1] = central(axis(pts, 1), share);
  const [z0, z1] = central(axis(pts, 2), share);
  const xc = 0.5 * (x0 + x1), yc = 0.5 * (y0 + y1), zc = 0.5 * (z0 + z1);
  const width = Math.max(MIN_RADIUS, 0.5 * (x1 - x0));
  const inset = (lo: number, hi: number, r: number): [number, number] => (hi - lo > 2 * r ? [lo + r, hi - r] : [0.5 * (lo + hi), 0.5 * (lo + hi)]);
  // The ends are set for the radius of half the width; the inflation only thickens (so the search is monotone).
  const [ya, yb] = inset(y0, y1, width);
  const [za, zb] = inset(z0, z1, width);
  const shapeAt = (s: number): Record<string, CapsuleOverride> => {
    const r = width + s;
    return { head: { radius: r, a: [xc, ya, zc], b: [xc, yb, zc] }, face: { like: "head", radius: r, a: [xc, yc, za], b: [xc, yc, zb] } };
  };
  const covers = (s: number) => {
    const caps = applyOverrides(collision.capsules, shapeAt(s));
    return unionCoverage(world, caps, worldEnds(caps, frames), [head.index, caps.length - 1]) >= share;
  };
  return shapeAt(leastInflation(0.2, covers));
}

function fitPalm(collision: CollisionModel, frames: RestFrames, counted: ReadonlyMap<string, Float64Array>, side: "left" | "right", share: number): Record<string, CapsuleOverride> {
  const palm = collision.capsules.find((c) => c.name === `${side}Palm`);
  const index = collision.capsules.find((c) => c.name === `${side}IndexProximal`);
  const little = collision.capsules.find((c) => c.name === `${side}LittleProximal`);
  const world = counted.get(`${side}Palm`);
  if (!palm || !index || !little || !world || world.length < 3 * MIN_VERTICES) return {};
  const ends = worldEnds([palm], frames);
  const a = [ends[0], ends[1], ends[2]];
  const u = [ends[3] - a[0], ends[4] - a[1], ends[5] - a[2]];
  const ul = Math.hypot(u[0], u[1], u[2]);
  if (!(ul > 0)) return {};
  for (let k = 0; k < 3; k++) u[k] /= ul;
  // Across the palm: index knuckle → little knuckle, square to the axis; n through the palm.
  const pi = frames.worldPosition[index.joint], pl = frames.worldPosition[little.joint];
  const d = [pl[0] - pi[0], pl[1] - pi[1], pl[2] - pi[2]];
  const du = d[0] * u[0] + d[1] * u[1] + d[2] * u[2];
  const w = [d[0] - du * u[0], d[1] - du * u[1], d[2] - du * u[2]];
  const wl = Math.hypot(w[0], w[1], w[2]);
  if (!(wl > 0)) return {};
  for (let k = 0; k < 3; k++) w[k] /= wl;
  const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
  const across: number[] = [], through: number[] = [];
  for (let i = 0; i + 2 < world.length; i += 3) {
    const x = world[i] - a[0], y = world[i + 1] - a[1], z = world[i + 2] - a[2];
    across.push(x * w[0] + y * w[1] + z * w[2]);
    through.push(x * n[0] + y * n[1] + z * n[2]);
  }
  const [w0, w1] = central(across, share);
  const [n0, n1] = central(through, share);
  const half = Math.max(MIN_RADIUS, 0.5 * (n1 - n0));
  // Three capsules side by side along the hand; the outer ones' axes half the thickness in from the edges.
  const wc = 0.5 * (w0 + w1), nc = 0.5 * (n0 + n1);
  const spread = Math.max(0, 0.5 * (w1 - w0) - half);
  const end = (p: number[], off: number) => {
    const out = new Float64Array(3);
    toLocal(frames, palm.joint, p[0] + (wc + off) * w[0] + nc * n[0], p[1] + (wc + off) * w[1] + nc * n[1], p[2] + (wc + off) * w[2] + nc * n[2], out);
    return [out[0], out[1], out[2]] as const;
  };
  const b = [ends[3], ends[4], ends[5]];
  const shapeAt = (s: number): Record<string, CapsuleOverride> => {
    const r = half + s;
    return {
      [palm.name]: { radius: r, a: end(a, 0), b: end(b, 0) },
      [`${palm.name}${PALM_EDGES[0]}`]: { like: palm.name, radius: r, a: end(a, -spread), b: end(b, -spread) },
      [`${palm.name}${PALM_EDGES[1]}`]: { like: palm.name, radius: r, a: end(a, spread), b: end(b, spread) },
    };
  };
  const covers = (s: number) => {
    const caps = applyOverrides(collision.capsules, shapeAt(s));
    const members = caps.map((c, i) => (c.name.startsWith(palm.name) ? i : -1)).filter((i) => i >= 0);
    return unionCoverage(world, caps, worldEnds(caps, frames), members) >= share;
  };
  return shapeAt(leastInflation(0.1, covers));
}

/**
 * The fit of `capsules` (any model: built with or without overrides) to the mesh, over the
 * vertices counted for the landmark-built `landmark` (so that two fits are measured alike).
 */
export function measureCollisionFit(landmark: CollisionModel, capsules: readonly CapsuleShape[], frames: RestFrames, vertices: readonly (ArrayLike<number> | undefined)[], reach = 2): CapsuleMeasure[] {
  return measureCapsuleFit(capsules, frames, countedVertices(landmark, frames, vertices, reach), countedVertices(landmark, frames, vertices, reach, false));
}
