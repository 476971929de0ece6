/**
 * Landmarks measured on an avatar's mesh at rest, from the vertices grouped by the bone that moves
 * them most. Each measurement is made in the anatomical frame of its joint (`avatarModel.ts`),
 * where the avatar stands like the default figure (up +Y, facing +Z, its left +X), and places
 * the point on the drawn surface:
 * - face (head vertices): heights as fractions of chin → crown (the default figure's), the
 *   point's depth the front-most surface there; the eyes at the VRM eye bones where present;
 *   the top of the head the highest vertex;
 * - torso (spine, chest, upper-chest vertices): sternum, upper chest and navel at the default
 *   figure's heights between hips and neck, on the front-most surface;
 * - hands: fingertips at the far end of each distal segment's vertices along the bone (a rigid
 *   hand: of the hand's vertices in each finger's lane); pads on the palm side of the distal
 *   segment; knuckles on the back of the proximal segment; palm and back of the hand across the
 *   middle of the palm.
 * A landmark with too few vertices near it is not measured (the default figure's is used).
 * Ears: the head's lateral extreme at ear height (see `lateralPoint`).
 */
import type { BodyModel } from "./bodyModel.ts";
import type { BoneName } from "./boneNames.ts";
import { type Quat, rotateVec3, rotateVec3Inverse } from "./math/quat.ts";
import { type ReadonlyVec3, type Vec3, add3, distance3, normalize3, sub3, vec3 } from "./math/vec3.ts";

type Mesh = Partial<Record<BoneName, ArrayLike<number>>>;
const FINGERS = ["Index", "Middle", "Ring", "Little"] as const;
const SIDES = ["left", "right"] as const;

/** Fingertips and the top of the head, in world: the ends of the leaf bones, which give their directions. */
export function measureTips(bones: ReadonlyMap<BoneName, ReadonlyVec3>, mesh: Mesh): Map<string, Vec3> {
  const out = new Map<string, Vec3>();
  const head = mesh.head;
  if (head && head.length >= 3) {
    let top = -Infinity, sx = 0, sz = 0, count = 0;
    for (let i = 1; i < head.length; i += 3) top = Math.max(top, head[i]);
    const h = bones.get("head")!;
    const band = 0.02 * Math.max(top - h[1], 0.01);
    for (let i = 0; i < head.length; i += 3) {
      if (head[i + 1] < top - band) continue;
      sx += head[i];
      sz += head[i + 2];
      count++;
    }
    if (top > h[1]) out.set("topOfHead", vec3(sx / count, top, sz / count));
  }
  for (const side of SIDES) {
    for (const finger of ["Thumb", ...FINGERS] as const) {
      const chain = (finger === "Thumb" ? ["Metacarpal", "Proximal", "Distal"] : ["Proximal", "Intermediate", "Distal"]).map((p) => `${side}${finger}${p}` as BoneName);
      const present = chain.filter((b) => bones.has(b));
      if (present.length < 2) continue;
      const last = present[present.length - 1], before = present[present.length - 2];
      const end = bones.get(last)!, start = bones.get(before)!;
      const dir = normalize3(vec3(), sub3(vec3(), end, start));
      const pts = mesh[last];
      let reach = 0;
      if (pts) for (let i = 0; i < pts.length; i += 3) reach = Math.max(reach, (pts[i] - end[0]) * dir[0] + (pts[i + 1] - end[1]) * dir[1] + (pts[i + 2] - end[2]) * dir[2]);
      // Without vertices, a distal phalanx about 0.75 of the segment before it (a typical ratio).
      if (!(reach > 0)) reach = 0.75 * distance3(end, start);
      out.set(`${side}${finger}Tip`, vec3(end[0] + dir[0] * reach, end[1] + dir[1] * reach, end[2] + dir[2] * reach));
    }
    // A hand without finger bones: the middle fingertip is the far end of the hand along the forearm.
    const hand = bones.get(`${side}Hand`), elbow = bones.get(`${side}LowerArm`), pts = mesh[`${side}Hand`];
    if (hand && elbow && pts && !bones.has(`${side}MiddleProximal`)) {
      const dir = normalize3(vec3(), sub3(vec3(), hand, elbow));
      let reach = 0, best = -1;
      for (let i = 0; i < pts.length; i += 3) {
        const d = (pts[i] - hand[0]) * dir[0] + (pts[i + 1] - hand[1]) * dir[1] + (pts[i + 2] - hand[2]) * dir[2];
        if (d > reach) {
          reach = d;
          best = i;
        }
      }
      if (best >= 0) out.set(`${side}MiddleTip`, vec3(pts[best], pts[best + 1], pts[best + 2]));
    }
  }
  return out;
}

/** A group's vertices in joint j's frame at rest (origin at the joint). */
function inFrame(pts: ArrayLike<number> | undefined, origin: ReadonlyVec3, frame: Quat): Float64Array {
  if (!pts) return new Float64Array(0);
  const out = new Float64Array(pts.length);
  const v = vec3();
  for (let i = 0; i < pts.length; i += 3) {
    v[0] = pts[i] - origin[0];
    v[1] = pts[i + 1] - origin[1];
    v[2] = pts[i + 2] - origin[2];
    rotateVec3Inverse(v, frame, v);
    out[i] = v[0];
    out[i + 1] = v[1];
    out[i + 2] = v[2];
  }
  return out;
}

function concat(...groups: (ArrayLike<number> | undefined)[]): Float64Array {
  const total = groups.reduce((s, g) => s + (g ? g.length : 0), 0);
  const out = new Float64Array(total);
  let at = 0;
  for (const g of groups) if (g) for (let i = 0; i < g.length; i++) out[at++] = g[i];
  return out;
}

/**
 * The extreme of coordinate `axis` (max, or min with sign −1) over the points within `window`
 * (half-widths per coordinate, null: any) of `centre`; NaN if fewer than `atLeast` points qualify.
 */
function extreme(pts: Float64Array, centre: ReadonlyVec3, window: readonly (number | null)[], axis: number, sign: 1 | -1, atLeast = 1): number {
  // A coarse mesh may have no vertex in the window: widen it, up to 8 times.
  for (let grow = 1; grow <= 8; grow *= 2) {
    const found = extremeIn(pts, centre, window.map((w) => (w === null ? null : w * grow)), axis, sign, atLeast);
    if (Number.isFinite(found)) return found;
  }
  return Number.NaN;
}

function extremeIn(pts: Float64Array, centre: ReadonlyVec3, window: readonly (number | null)[], axis: number, sign: 1 | -1, atLeast: number): number {
  let best = -Infinity, count = 0;
  for (let i = 0; i < pts.length; i += 3) {
    let inside = true;
    for (let c = 0; c < 3 && inside; c++) {
      const w = window[c];
      if (w !== null && Math.abs(pts[i + c] - centre[c]) > w) inside = false;
    }
    if (!inside) continue;
    count++;
    best = Math.max(best, sign * pts[i + axis]);
  }
  return count >= atLeast ? sign * best : Number.NaN;
}

/**
 * The point of `pts` furthest to side `sign` (x) within `dy` of height `y` and `dz` of depth `z`
 * (the window doubling up to 8 times on a coarse mesh); null if none lies on that side.
 */
function lateralPoint(pts: Float64Array, sign: 1 | -1, cx: number, y: number, dy: number, z: number, dz: number): Vec3 | null {
  for (let grow = 1; grow <= 8; grow *= 2) {
    let best = -Infinity, at = -1;
    for (let i = 0; i < pts.length; i += 3) {
      if (Math.abs(pts[i + 1] - y) > dy * grow || Math.abs(pts[i + 2] - z) > dz * grow) continue;
      const side = sign * (pts[i] - cx);
      if (side > 0 && side > best) {
        best = side;
        at = i;
      }
    }
    if (at >= 0) return vec3(pts[at], pts[at + 1], pts[at + 2]);
  }
  return null;
}

function bounds(pts: Float64Array): { min: Vec3; max: Vec3 } {
  const min = vec3(Infinity, Infinity, Infinity), max = vec3(-Infinity, -Infinity, -Infinity);
  for (let i = 0; i < pts.length; i += 3) {
    for (let c = 0; c < 3; c++) {
      min[c] = Math.min(min[c], pts[i + c]);
      max[c] = Math.max(max[c], pts[i + c]);
    }
  }
  return { min, max };
}

// Face heights as fractions of chin → crown on the default figure (chin 0.87 H, crown 1.0 H).
const FACE = { mouth: 0.192, nose: 0.369, eye: 0.508, forehead: 0.731, cheek: 0.269, temple: 0.577, ear: 0.451 } as const;
// Lateral positions as fractions of the head's half width.
const FACE_X = { eye: 0.42, cheek: 0.66, temple: 0.92 } as const;
const MIN_VERTICES = 12;

/**
 * World positions of the landmarks measured on the mesh (and of those given in `points` under a
 * landmark's name), given each joint's rest position `P` and anatomical frame `Q`.
 */
export function measureLandmarks(
  model: BodyModel,
  P: readonly Vec3[],
  Q: readonly Quat[],
  has: readonly boolean[],
  mesh: Mesh,
  points: ReadonlyMap<string, ReadonlyVec3>,
  surface: ArrayLike<number> | undefined,
): Map<string, Vec3> {
  const out = new Map<string, Vec3>();
  const J = (name: BoneName) => model.jointIndex[name];
  const toWorld = (joint: number, local: ReadonlyVec3): Vec3 => add3(vec3(), P[joint], rotateVec3(vec3(), Q[joint], local));
  const put = (name: string, joint: number, local: ReadonlyVec3) => {
    if (model.landmarkIndex.has(name) && Number.isFinite(local[0]) && Number.isFinite(local[1]) && Number.isFinite(local[2])) out.set(name, toWorld(joint, local));
  };

  // Face, in the head's frame.
  const h = J("head");
  const head = inFrame(mesh.head, P[h], Q[h]);
  if (head.length / 3 >= MIN_VERTICES) {
    const { min, max } = bounds(head);
    const top = points.get("topOfHead");
    const crown = top ? rotateVec3Inverse(vec3(), Q[h], sub3(vec3(), top, P[h]))[1] : max[1];
    const cx = 0.5 * (min[0] + max[0]), half = 0.5 * (max[0] - min[0]);
    const chinY = min[1], height = crown - chinY;
    // The chin: the front-most point of the lowest tenth of the head.
    const chinAt = frontmostPoint(head, cx, 0.15 * half, chinY, chinY + 0.12 * height);
    if (chinAt) put("chin", h, [cx, chinAt[1], chinAt[2]]);
    // The front surface at (x, y) of the head's frame: where a ray from in front first meets a
    // triangle, or (no triangles) the front-most vertex near there.
    const forward = rotateVec3(vec3(), Q[h], [0, 0, 1]);
    const front = (x: number, y: number) => {
      const hit = surface ? frontOf(surface, toWorld(h, [x, y, max[2] + 1]), forward) : null;
      if (hit) return rotateVec3Inverse(vec3(), Q[h], sub3(vec3(), hit, P[h]))[2];
      return extreme(head, [x, y, 0], [0.12 * half, 0.05 * height, null], 2, 1);
    };
    for (const name of ["mouth", "nose", "forehead"] as const) {
      const y = chinY + FACE[name] * height;
      put(name, h, [cx, y, front(cx, y)]);
    }
    for (const side of SIDES) {
      const s = side === "left" ? 1 : -1; // the avatar's left is +x in the anatomical frame
      const ball = points.get(`${side}EyeBall`);
      let ex = cx + s * FACE_X.eye * half, ey = chinY + FACE.eye * height;
      if (ball) {
        const local = rotateVec3Inverse(vec3(), Q[h], sub3(vec3(), ball, P[h]));
        ex = local[0];
        ey = local[1];
      }
      put(`${side}Eye`, h, [ex, ey, front(ex, ey)]);
      const cheekX = cx + s * FACE_X.cheek * half, cheekY = chinY + FACE.cheek * height;
      put(`${side}Cheek`, h, [cheekX, cheekY, front(cheekX, cheekY)]);
      const templeX = cx + s * FACE_X.temple * half, templeY = chinY + FACE.temple * height;
      put(`${side}Temple`, h, [templeX, templeY, front(templeX, templeY)]);
      // The ear: the head's lateral extreme at the default figure's ear height, within the middle
      // half of the head's depth (hair weighted to the head counts as head, as everywhere here).
      const ear = lateralPoint(head, s, cx, chinY + FACE.ear * height, 0.04 * height, 0.5 * (min[2] + max[2]), 0.25 * (max[2] - min[2]));
      if (ear) put(`${side}Ear`, h, ear);
    }
    if (top) out.set("topOfHead", vec3(top[0], top[1], top[2]));
  }

  // Torso, in the world at rest (the avatar stands upright there), each point expressed on its joint.
  const torso = concat(mesh.spine, mesh.chest, mesh.upperChest, mesh.hips);
  if (torso.length / 3 >= MIN_VERTICES) {
    const hips = P[J("hips")], neck = has[J("neck")] ? P[J("neck")] : P[h];
    const lx = P[J("leftUpperArm")][0], rx = P[J("rightUpperArm")][0];
    const cx = 0.5 * (lx + rx), span = neck[1] - hips[1];
    const at = (name: string, fx: number, fy: number) => {
      const x = cx + fx * (rx - cx), y = hips[1] + fy * span;
      const hit = surface ? frontOf(surface, vec3(x, y, 10), vec3(0, 0, 1)) : null;
      const z = hit ? hit[2] : extreme(torso, [x, y, 0], [0.06 * Math.abs(rx - cx) + 0.01, 0.03 * span + 0.005, null], 2, 1);
      if (Number.isFinite(z)) out.set(name, vec3(x, y, z));
    };
    // Default figure: hips 0.53 H, neck 0.83 H; sternum 0.74 H, upper chest 0.76 H, navel 0.60 H.
    at("sternum", 0, 0.7);
    at("rightUpperChest", 0.45, 0.767);
    at("leftUpperChest", 0.45 * (lx - cx) / (rx - cx), 0.767);
    at("navel", 0, 0.233);
  }

  // Hands, in the frames of their joints.
  const s = model.stature / 1.75;
  for (const side of SIDES) {
    const handJ = J(`${side}Hand`);
    const along = side === "right" ? -1 : 1; // distal direction along the hand's x
    const hand = inFrame(mesh[`${side}Hand`], P[handJ], Q[handJ]);
    const fingersPresent = has[J(`${side}MiddleProximal`)];
    for (const finger of ["Thumb", ...FINGERS] as const) {
      const name = `${side}${finger}Tip`;
      const given = points.get(name);
      const distal = J(`${side}${finger}Distal`);
      if (given) out.set(name, vec3(given[0], given[1], given[2]));
      else if (!fingersPresent && hand.length / 3 >= MIN_VERTICES && finger !== "Thumb") {
        // A rigid hand: the far end of the hand's vertices in this finger's lane (across the palm).
        const lane = rotateVec3Inverse(vec3(), Q[handJ], sub3(vec3(), toWorld(distal, vec3()), P[handJ]))[2];
        const x = extreme(hand, [0, 0, lane], [null, null, 0.008 * s], 0, along === 1 ? 1 : -1, 3);
        if (Number.isFinite(x)) out.set(name, toWorld(handJ, [x, 0, lane]));
      }
      const tip = out.get(name);
      if (!tip || !has[distal]) continue;
      // The pad: 0.6 of the way to the tip, on the palm side (−y) of the distal segment's surface.
      const t = rotateVec3Inverse(vec3(), Q[distal], sub3(vec3(), tip, P[distal]));
      const pts = inFrame(mesh[`${side}${finger}Distal`], P[distal], Q[distal]);
      const c = [0.6 * t[0], 0.6 * t[1], 0.6 * t[2]] as const;
      const len = Math.hypot(t[0], t[1], t[2]);
      if (finger === "Thumb") continue; // its pad faces across the palm: the default's, scaled, below
      const y = extreme(pts, c, [0.2 * len, null, 0.3 * len], 1, -1, 3);
      if (Number.isFinite(y)) put(`${side}${finger}Pad`, distal, [c[0], y, c[2]]);
    }
    for (const finger of FINGERS) {
      const prox = J(`${side}${finger}Proximal`);
      if (!has[prox]) continue;
      const pts = inFrame(mesh[`${side}${finger}Proximal`], P[prox], Q[prox]);
      const y = extreme(pts, [0, 0, 0], [0.01 * s, null, 0.01 * s], 1, 1, 3);
      if (Number.isFinite(y)) put(`${side}${finger}Knuckle`, prox, [0, y, 0]);
    }
    if (hand.length / 3 >= MIN_VERTICES) {
      const knuckle = fingersPresent ? rotateVec3Inverse(vec3(), Q[handJ], sub3(vec3(), P[J(`${side}MiddleProximal`)], P[handJ]))[0] : along * 0.07 * s;
      const x = 0.5 * knuckle;
      const win = [Math.abs(0.2 * knuckle), null, 0.015 * s] as const;
      const palm = extreme(hand, [x, 0, 0], win, 1, -1, 3), back = extreme(hand, [x, 0, 0], win, 1, 1, 3);
      if (Number.isFinite(palm)) put(`${side}Palm`, handJ, [x, palm, 0]);
      if (Number.isFinite(back)) put(`${side}HandBack`, handJ, [x, back, 0]);
    }
  }
  for (const [name, p] of points) if (model.landmarkIndex.has(name) && !out.has(name)) out.set(name, vec3(p[0], p[1], p[2]));
  return out;
}

/** The front-most point (largest z) among points with |x − cx| ≤ w and y in [y0, y1]. */
function frontmostPoint(pts: Float64Array, cx: number, w: number, y0: number, y1: number): Vec3 | null {
  let best = -1;
  for (let i = 0; i < pts.length; i += 3) {
    if (Math.abs(pts[i] - cx) > w || pts[i + 1] < y0 || pts[i + 1] > y1) continue;
    if (best < 0 || pts[i + 2] > pts[best + 2]) best = i;
  }
  return best < 0 ? null : vec3(pts[best], pts[best + 1], pts[best + 2]);
}

/**
 * Where a ray from `from` along −`forward` first meets a triangle of `surface` (flat, 9 numbers a
 * triangle), or null (Möller–Trumbore, both faces).
 */
export function frontOf(surface: ArrayLike<number>, from: ReadonlyVec3, forward: ReadonlyVec3): Vec3 | null {
  const dx = -forward[0], dy = -forward[1], dz = -forward[2];
  let best = Infinity;
  for (let i = 0; i + 8 < surface.length; i += 9) {
    const ax = surface[i], ay = surface[i + 1], az = surface[i + 2];
    const e1x = surface[i + 3] - ax, e1y = surface[i + 4] - ay, e1z = surface[i + 5] - az;
    const e2x = surface[i + 6] - ax, e2y = surface[i + 7] - ay, e2z = surface[i + 8] - az;
    const px = dy * e2z - dz * e2y, py = dz * e2x - dx * e2z, pz = dx * e2y - dy * e2x;
    const det = e1x * px + e1y * py + e1z * pz;
    if (Math.abs(det) < 1e-18) continue;
    const inv = 1 / det;
    const tx = from[0] - ax, ty = from[1] - ay, tz = from[2] - az;
    const u = (tx * px + ty * py + tz * pz) * inv;
    if (u < 0 || u > 1) continue;
    const qx = ty * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - ty * e1x;
    const v = (dx * qx + dy * qy + dz * qz) * inv;
    if (v < 0 || u + v > 1) continue;
    const t = (e2x * qx + e2y * qy + e2z * qz) * inv;
    if (t > 0 && t < best) best = t;
  }
  return best < Infinity ? vec3(from[0] + dx * best, from[1] + dy * best, from[2] + dz * best) : null;
}
