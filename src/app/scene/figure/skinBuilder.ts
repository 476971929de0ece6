/**
 * A vertex pool for code-built skinned surfaces: positions, colours, up to four bone weights per
 * vertex and triangles tagged with the joint that owns them (for picking). Surfaces are added as
 * grids of rings (tubes, lofts, capsules); the pool becomes one set of shared buffer attributes,
 * and each owner joint gets its own index over them, so meshes of neighbouring joints share the
 * vertices on their border and join without a seam.
 */
import * as THREE from "three";

export type Rgb = readonly [number, number, number];
/** Bone index and weight pairs (weights need not sum to one; they are normalised). */
export type BoneWeights = readonly (readonly [number, number])[];

export interface RingVertex {
  readonly p: THREE.Vector3;
  readonly color: Rgb;
  readonly bones: BoneWeights;
}

export function rgb(hex: number): Rgb {
  const c = new THREE.Color(hex);
  return [c.r, c.g, c.b];
}

export function mixRgb(a: Rgb, b: Rgb, t: number): Rgb {
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
}

export function smoothstep(e0: number, e1: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - e0) / (e1 - e0)));
  return t * t * (3 - 2 * t);
}

export class SkinBuilder {
  readonly positions: number[] = [];
  readonly colors: number[] = [];
  readonly skinIndex: number[] = [];
  readonly skinWeight: number[] = [];
  readonly indices: number[] = [];
  /** Owner joint per triangle. */
  readonly owners: number[] = [];
  private count = 0;

  /** `positionsOnly`: record vertex positions alone (for morph targets of a known topology). */
  constructor(private readonly positionsOnly = false) {}

  get vertexCount(): number {
    return this.count;
  }

  vertex(v: RingVertex): number {
    const i = this.count++;
    this.positions.push(v.p.x, v.p.y, v.p.z);
    if (this.positionsOnly) return i;
    this.colors.push(v.color[0], v.color[1], v.color[2]);
    if (v.bones.length === 1) {
      this.skinIndex.push(v.bones[0][0], 0, 0, 0);
      this.skinWeight.push(1, 0, 0, 0);
      return i;
    }
    const bw = [...v.bones].filter((b) => b[1] > 1e-6).sort((a, b) => b[1] - a[1]).slice(0, 4);
    const sum = bw.reduce((s, b) => s + b[1], 0) || 1;
    for (let k = 0; k < 4; k++) {
      this.skinIndex.push(bw[k] ? bw[k][0] : 0);
      this.skinWeight.push(bw[k] ? bw[k][1] / sum : 0);
    }
    return i;
  }

  /** The bone with the largest weight at vertex `i`. */
  dominantBone(i: number): number {
    return this.skinIndex[i * 4];
  }

  tri(a: number, b: number, c: number, owner?: number): void {
    if (this.positionsOnly) return;
    if (owner === undefined) owner = this.dominantBone(a);
    this.indices.push(a, b, c);
    this.owners.push(owner);
  }

  /**
   * A grid of `rings` (each ring a closed loop of the same length, counter-clockwise seen from
   * the end the rings advance from, i.e. angle a at u·cos a + (axis × u)·sin a, so normals point outwards). `startPole`/`endPole` close the
   * ends with one vertex each. `owner` overrides the per-triangle dominant bone.
   */
  tube(rings: readonly (readonly RingVertex[])[], options: { startPole?: RingVertex; endPole?: RingVertex; owner?: number; open?: boolean } = {}): void {
    const n = rings[0].length;
    const ids = rings.map((ring) => ring.map((v) => this.vertex(v)));
    const cols = options.open ? n - 1 : n;
    for (let r = 0; r + 1 < ids.length; r++) {
      for (let c = 0; c < cols; c++) {
        const c1 = (c + 1) % n;
        const a = ids[r][c], b = ids[r][c1], d = ids[r + 1][c], e = ids[r + 1][c1];
        this.tri(a, b, d, options.owner);
        this.tri(b, e, d, options.owner);
      }
    }
    if (options.startPole) {
      const p = this.vertex(options.startPole);
      for (let c = 0; c < cols; c++) this.tri(p, ids[0][(c + 1) % n], ids[0][c], options.owner);
    }
    if (options.endPole) {
      const p = this.vertex(options.endPole);
      const last = ids[ids.length - 1];
      for (let c = 0; c < cols; c++) this.tri(p, last[c], last[(c + 1) % n], options.owner);
    }
  }

  /** Shared attributes (normals computed over the whole pool) and one index per owner joint. */
  build(): { attributes: Record<string, THREE.BufferAttribute>; indexByOwner: Map<number, number[]> } {
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.Float32BufferAttribute(this.positions, 3));
    g.setIndex(this.indices);
    g.computeVertexNormals();
    const attributes: Record<string, THREE.BufferAttribute> = {
      position: g.getAttribute("position") as THREE.BufferAttribute,
      normal: g.getAttribute("normal") as THREE.BufferAttribute,
      color: new THREE.Float32BufferAttribute(this.colors, 3),
      skinIndex: new THREE.Uint16BufferAttribute(this.skinIndex, 4),
      skinWeight: new THREE.Float32BufferAttribute(this.skinWeight, 4),
    };
    const indexByOwner = new Map<number, number[]>();
    for (let t = 0; t < this.owners.length; t++) {
      let list = indexByOwner.get(this.owners[t]);
      if (!list) indexByOwner.set(this.owners[t], (list = []));
      list.push(this.indices[3 * t], this.indices[3 * t + 1], this.indices[3 * t + 2]);
    }
    return { attributes, indexByOwner };
  }
}

/** An orthonormal frame about `axis` with `up` (made perpendicular) as its first side vector. */
export function frameAbout(axis: THREE.Vector3, up: THREE.Vector3): { u: THREE.Vector3; v: THREE.Vector3 } {
  const u = up.clone().addScaledVector(axis, -up.dot(axis)).normalize();
  const v = new THREE.Vector3().crossVectors(axis, u).normalize();
  return { u, v };
}

export interface CapsuleSpec {
  readonly start: THREE.Vector3;
  /** Unit axis. */
  readonly axis: THREE.Vector3;
  /** Distance along the axis to the end sphere's centre. */
  readonly length: number;
  readonly r0: number;
  readonly r1: number;
  /** Side direction for the ring frame (dorsal side for fingers). */
  readonly up: THREE.Vector3;
  readonly bones: BoneWeights;
  /** Colour at ring angle `a` (0 = `up` side) and axial position `t` ∈ [−r0, length + r1]. */
  readonly color: (a: number, t: number) => Rgb;
  /** Optional outward displacement (metres) at ring angle `a` and axial position `t`. */
  readonly bump?: (a: number, t: number) => number;
  readonly segments?: number;
  readonly bodyRows?: number;
  readonly capRows?: number;
}

/** A tapered capsule: a sphere of radius r0 at `start`, one of r1 at `length` along the axis, a cone between. */
export function capsule(b: SkinBuilder, c: CapsuleSpec): void {
  const seg = c.segments ?? 14, capRows = c.capRows ?? 5, bodyRows = c.bodyRows ?? 6;
  const { u, v } = frameAbout(c.axis, c.up);
  const rows: { t: number; r: number }[] = [];
  for (let i = 1; i <= capRows; i++) {
    const a = Math.PI / 2 - (i / capRows) * (Math.PI / 2);
    rows.push({ t: -c.r0 * Math.sin(a), r: c.r0 * Math.cos(a) });
  }
  for (let i = 1; i < bodyRows; i++) {
    const f = i / bodyRows;
    rows.push({ t: f * c.length, r: c.r0 + (c.r1 - c.r0) * f });
  }
  for (let i = 0; i < capRows; i++) {
    const a = (i / capRows) * (Math.PI / 2);
    rows.push({ t: c.length + c.r1 * Math.sin(a), r: c.r1 * Math.cos(a) });
  }
  const point = (t: number, r: number, a: number) =>
    c.start.clone().addScaledVector(c.axis, t).addScaledVector(u, r * Math.cos(a)).addScaledVector(v, r * Math.sin(a));
  const rings = rows.map(({ t, r }) =>
    Array.from({ length: seg }, (_, k) => {
      const a = (k / seg) * Math.PI * 2;
      const d = c.bump ? c.bump(a, t) : 0;
      return { p: point(t, r + d, a), color: c.color(a, t), bones: c.bones };
    }),
  );
  b.tube(rings, {
    startPole: { p: point(-c.r0, 0, 0), color: c.color(0, -c.r0), bones: c.bones },
    endPole: { p: point(c.length + c.r1, 0, 0), color: c.color(0, c.length + c.r1), bones: c.bones },
  });
}

/** An ellipsoid (radii along `axes`), optionally with a colour per unit-sphere direction. */
export function ellipsoid(
  b: SkinBuilder,
  centre: THREE.Vector3,
  axes: readonly [THREE.Vector3, THREE.Vector3, THREE.Vector3],
  radii: readonly [number, number, number],
  bones: BoneWeights,
  color: (d: THREE.Vector3) => Rgb,
  seg = 16,
  rows = 10,
  owner?: number,
): void {
  const pt = (d: THREE.Vector3) =>
    centre.clone().addScaledVector(axes[0], d.x * radii[0]).addScaledVector(axes[1], d.y * radii[1]).addScaledVector(axes[2], d.z * radii[2]);
  const rings: RingVertex[][] = [];
  for (let i = 1; i < rows; i++) {
    const phi = -Math.PI / 2 + (i / rows) * Math.PI;
    rings.push(
      Array.from({ length: seg }, (_, k) => {
        const th = (k / seg) * Math.PI * 2;
        const d = new THREE.Vector3(Math.cos(phi) * Math.sin(th), Math.sin(phi), Math.cos(phi) * Math.cos(th));
        return { p: pt(d), color: color(d), bones };
      }),
    );
  }
  const down = new THREE.Vector3(0, -1, 0), up = new THREE.Vector3(0, 1, 0);
  b.tube(rings, { startPole: { p: pt(down), color: color(down), bones }, endPole: { p: pt(up), color: color(up), bones }, owner });
}
