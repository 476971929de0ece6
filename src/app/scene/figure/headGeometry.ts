/**
 * The default figure's head, built by code from the body model's face landmarks: a skull surface
 * fitted so that it passes through the top of the head, forehead, temples, cheeks and chin, with
 * eye sockets, a nose, a mouth opening (a dark recess the lips close over), lips, teeth, tongue,
 * eyelids, brows and ears. Every expression control moves the same vertices, so the head is built
 * once per face morph target with one control set and the target is the difference (see
 * `faceMorphs.ts`). All positions are rest-pose world metres; every vertex follows the head bone.
 */
import * as THREE from "three";
import type { RestFrame } from "./restFrame.ts";
import { type Rgb, type RingVertex, SkinBuilder, ellipsoid, mixRgb, rgb, smoothstep } from "./skinBuilder.ts";

export const faceControlNames = [
  "jaw",
  "press",
  "round",
  "wide",
  "smile",
  "frown",
  "teeth",
  "tongue",
  "puff",
  "cheekRaise",
  "browUp",
  "browDown",
  "browKnit",
  "browInnerUp",
  "closeL",
  "closeR",
  "wideL",
  "wideR",
  "squintL",
  "squintR",
  "lookV",
  "lookH",
] as const;
export type FaceControl = (typeof faceControlNames)[number];
export type FaceControls = Partial<Record<FaceControl, number>>;

export const SKIN = rgb(0xd9a784);
const HAIR = rgb(0x3b2a20);
const LIP = rgb(0xb0625a);
const MOUTH = rgb(0x3a1416);
const TEETH = rgb(0xeeeadf);
const TONGUE = rgb(0xc2666a);
const BROW = rgb(0x3a2a20);
const LASH = rgb(0x2a1e18);

/** Eyeball radius at 1.75 m. */
export const EYE_RADIUS = 0.0118;

function ring(centre: THREE.Vector3, axis: THREE.Vector3, u: THREE.Vector3, ru: number, rv: number, n: number): THREE.Vector3[] {
  const v = new THREE.Vector3().crossVectors(axis, u);
  return Array.from({ length: n }, (_, k) => {
    const a = (k / n) * Math.PI * 2;
    return centre.clone().addScaledVector(u, ru * Math.cos(a)).addScaledVector(v, rv * Math.sin(a));
  });
}

function solve(a: number[][], b: number[]): number[] {
  const n = b.length;
  const m = a.map((row, i) => [...row, b[i]]);
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(m[r][c]) > Math.abs(m[p][c])) p = r;
    [m[c], m[p]] = [m[p], m[c]];
    for (let r = 0; r < n; r++) {
      if (r === c) continue;
      const f = m[r][c] / m[c][c];
      for (let k = c; k <= n; k++) m[r][k] -= f * m[c][k];
    }
  }
  return m.map((row, i) => row[n] / row[i]);
}

/** Far intersection of the ray from `o` along unit `d` with an axis-aligned ellipsoid (0 if none). */
function rayEllipsoid(o: THREE.Vector3, d: THREE.Vector3, c: THREE.Vector3, r: THREE.Vector3): number {
  const ox = (o.x - c.x) / r.x, oy = (o.y - c.y) / r.y, oz = (o.z - c.z) / r.z;
  const dx = d.x / r.x, dy = d.y / r.y, dz = d.z / r.z;
  const a = dx * dx + dy * dy + dz * dz, b = 2 * (ox * dx + oy * dy + oz * dz), cc = ox * ox + oy * oy + oz * oz - 1;
  const disc = b * b - 4 * a * cc;
  if (disc < 0) return 0;
  return Math.max(0, (-b + Math.sqrt(disc)) / (2 * a));
}

interface Fit {
  d: THREE.Vector3;
  sigma: number;
  c: number;
}

/** The skull as a radial function about a centre, fitted through the face landmarks. */
export class HeadShape {
  readonly C: THREE.Vector3;
  readonly eyes: { left: THREE.Vector3; right: THREE.Vector3 };
  readonly eyeRadius: number;
  private readonly cranium: [THREE.Vector3, THREE.Vector3];
  private readonly jaw: [THREE.Vector3, THREE.Vector3];
  private readonly fits: Fit[] = [];
  private readonly hairFront: number;
  private readonly hairSide: number;
  private readonly hairBack: number;
  readonly s: number;
  /** The skull's control-independent part, filled by the first `buildHead`. */
  skullCache: ReturnType<typeof skullRest> | undefined;

  constructor(readonly rest: RestFrame) {
    const s = (this.s = rest.s);
    const L = (n: string) => rest.landmark(n);
    const top = L("topOfHead"), eyeR = L("rightEye"), eyeL = L("leftEye"), mouth = L("mouth"), temple = L("leftTemple");
    this.eyeRadius = EYE_RADIUS * s;
    this.eyes = { left: eyeL.clone().add(new THREE.Vector3(0, 0, -this.eyeRadius)), right: eyeR.clone().add(new THREE.Vector3(0, 0, -this.eyeRadius)) };
    const eyeY = (eyeR.y + eyeL.y) / 2;
    this.C = new THREE.Vector3(0, eyeY - 0.002 * s, top.z + 0.012 * s);
    const cc = this.C.clone().add(new THREE.Vector3(0, 0.008 * s, -0.012 * s));
    this.cranium = [cc, new THREE.Vector3(Math.abs(temple.x) + 0.006 * s, top.y - cc.y, 0.1 * s)];
    this.jaw = [new THREE.Vector3(0, mouth.y - 0.004 * s, this.C.z + 0.008 * s), new THREE.Vector3(0.056 * s, 0.06 * s, 0.074 * s)];
    const dirY = (p: THREE.Vector3) => p.clone().sub(this.C).normalize().y;
    this.hairFront = dirY(L("forehead")) + 0.12;
    this.hairSide = dirY(eyeL) + 0.2;
    this.hairBack = dirY(mouth) + 0.05;

    const targets: [THREE.Vector3, number][] = [
      [top, 0.5],
      [L("forehead"), 0.32],
      [L("leftTemple"), 0.28],
      [L("rightTemple"), 0.28],
      [L("leftCheek"), 0.24],
      [L("rightCheek"), 0.24],
      [L("chin"), 0.22],
      [mouth.clone().add(new THREE.Vector3(0, 0, -0.008 * s)), 0.2],
      [this.eyes.left.clone().add(new THREE.Vector3(0, 0, 0.5 * this.eyeRadius)), 0.11],
      [this.eyes.right.clone().add(new THREE.Vector3(0, 0, 0.5 * this.eyeRadius)), 0.11],
    ];
    const dirs = targets.map(([p]) => p.clone().sub(this.C).normalize());
    const A = dirs.map((dj) => targets.map(([, sig], k) => Math.exp((-2 * (1 - dj.dot(dirs[k]))) / (sig * sig))));
    const rhs = targets.map(([p], j) => p.distanceTo(this.C) - this.base(dirs[j]));
    const c = solve(A, rhs);
    targets.forEach(([, sigma], k) => this.fits.push({ d: dirs[k], sigma, c: c[k] }));
  }

  /** 0 on bare skin, 1 on hair, from the direction alone. */
  hair(d: THREE.Vector3): number {
    const h = d.z > 0 ? THREE.MathUtils.lerp(this.hairSide, this.hairFront, smoothstep(0, 0.6, d.z)) : THREE.MathUtils.lerp(this.hairSide, this.hairBack, smoothstep(0, -0.7, d.z));
    return smoothstep(h - 0.04, h + 0.04, d.y);
  }

  private base(d: THREE.Vector3): number {
    const a = rayEllipsoid(this.C, d, this.cranium[0], this.cranium[1]);
    const b = rayEllipsoid(this.C, d, this.jaw[0], this.jaw[1]);
    const k = 0.006 * this.s, m = Math.max(a, b);
    return m + k * Math.log(Math.exp((a - m) / k) + Math.exp((b - m) / k)) + 0.004 * this.s * this.hair(d);
  }

  radius(d: THREE.Vector3): number {
    let r = this.base(d);
    for (const f of this.fits) r += f.c * Math.exp((-2 * (1 - d.dot(f.d))) / (f.sigma * f.sigma));
    return r;
  }

  point(d: THREE.Vector3): THREE.Vector3 {
    return this.C.clone().addScaledVector(d, this.radius(d));
  }

  /** The skull point in front of (x, y). */
  front(x: number, y: number): THREE.Vector3 {
    let p = this.point(new THREE.Vector3(x, y - this.C.y, 0.09 * this.s).normalize());
    for (let i = 0; i < 4; i++) p = this.point(new THREE.Vector3(x - this.C.x, y - this.C.y, p.z - this.C.z).normalize());
    return p;
  }
}

interface SkullVertex {
  p: THREE.Vector3;
  color: Rgb;
  /** Outward horizontal direction, cheek puff and raise weights, jaw weight. */
  out: THREE.Vector3;
  puff: number;
  raise: number;
  jaw: number;
}

function skullRest(
  shape: HeadShape,
  noseBump: (x: number, y: number) => number,
  mouthRecess: (x: number, y: number) => number,
  hinge: THREE.Vector3,
  thetaM: number,
): { rings: SkullVertex[][]; bottom: SkullVertex; top: SkullVertex } {
  const s = shape.s, C = shape.C;
  const M = shape.rest.landmark("mouth"), nose = shape.rest.landmark("nose");
  const vertex = (d: THREE.Vector3): SkullVertex => {
    const p = shape.point(d);
    const front = smoothstep(0.3, 0.7, d.z);
    p.z += noseBump(p.x, p.y) * front;
    const e = mouthRecess(p.x, p.y);
    let color: Rgb = mixRgb(SKIN, HAIR, shape.hair(d));
    const nostril = Math.exp(-(((Math.abs(p.x) - 0.0062 * s) / (0.0028 * s)) ** 2) - ((p.y - nose.y + 0.0085 * s) / (0.0022 * s)) ** 2) * front;
    color = mixRgb(color, rgb(0x5a3028), 0.8 * nostril);
    if (e < 1 && d.z > 0.4) {
      p.z -= 0.012 * s * Math.sqrt(1 - e);
      color = mixRgb(SKIN, MOUTH, smoothstep(0.95, 0.6, e));
    }
    let puff = 0, raise = 0;
    for (const side of [-1, 1]) {
      puff += Math.exp(-(((p.x - side * 0.042 * s) ** 2 + (p.y - M.y - 0.004 * s) ** 2) / (0.02 * s) ** 2)) * smoothstep(0, 0.3, d.z);
      raise += Math.exp(-(((p.x - side * 0.036 * s) ** 2 + (p.y - M.y - 0.02 * s) ** 2) / (0.016 * s) ** 2)) * smoothstep(0, 0.3, d.z);
    }
    const theta = Math.atan2(p.y - hinge.y, p.z - hinge.z);
    const delta = 0.03 + 0.3 * (p.x / (0.07 * s)) ** 2;
    const jaw = smoothstep(thetaM + delta, thetaM - delta, theta) * smoothstep(hinge.z - 0.02 * s, hinge.z + 0.02 * s, p.z);
    return { p, color, out: new THREE.Vector3(p.x, 0, p.z - C.z).normalize(), puff, raise, jaw };
  };
  const rows = 96, cols = 120;
  const rings: SkullVertex[][] = [];
  for (let i = 1; i < rows; i++) {
    const phi = -Math.PI / 2 + (i / rows) * Math.PI;
    const ringI: SkullVertex[] = [];
    for (let c = 0; c < cols; c++) {
      const t = -Math.PI + (c / cols) * Math.PI * 2;
      const lam = t - 0.55 * Math.sin(t); // denser at the face (t = 0), sparser at the back
      ringI.push(vertex(new THREE.Vector3(Math.cos(phi) * Math.sin(lam), Math.sin(phi), Math.cos(phi) * Math.cos(lam))));
    }
    rings.push(ringI);
  }
  return { rings, bottom: vertex(new THREE.Vector3(0, -1, 0)), top: vertex(new THREE.Vector3(0, 1, 0)) };
}

/** Builds the head's vertex pool for one set of expression controls (same topology for any). */
export function buildHead(shape: HeadShape, headBone: number, controls: FaceControls, positionsOnly = false): SkinBuilder {
  const k = (n: FaceControl) => controls[n] ?? 0;
  const rest = shape.rest;
  const s = shape.s, C = shape.C;
  const bones = [[headBone, 1]] as const;
  const b = new SkinBuilder(positionsOnly);
  const M = rest.landmark("mouth"), nose = rest.landmark("nose");
  const eyeY = (shape.eyes.left.y + shape.eyes.right.y) / 2;

  // Jaw: a rotation about a hinge in front of the ears; the lower face follows it.
  const hinge = new THREE.Vector3(0, eyeY - 0.035 * s, C.z - 0.045 * s);
  const alpha = 0.28 * k("jaw") + 0.07 * k("teeth") + 0.1 * k("tongue");
  const thetaM = Math.atan2(M.y - hinge.y, M.z - hinge.z);
  const jawTurn = (p: THREE.Vector3, w: number) => {
    if (w <= 0 || alpha === 0) return p;
    const y = p.y - hinge.y, z = p.z - hinge.z, a = alpha * w;
    return new THREE.Vector3(p.x, hinge.y + y * Math.cos(a) - z * Math.sin(a), hinge.z + y * Math.sin(a) + z * Math.cos(a));
  };

  // Nose: a ridge along the midline from the bridge to the tip, with the alae beside the tip.
  const noseBase = shape.front(0, nose.y);
  const A = nose.z - noseBase.z;
  const yBridge = eyeY + 0.004 * s, yTip = nose.y, yUnder = nose.y - 0.011 * s;
  const noseBump = (x: number, y: number) => {
    let h = 0, w = 0.011 * s;
    if (y >= yTip && y <= yBridge + 0.012 * s) {
      const f = Math.min(1, (yBridge - y) / (yBridge - yTip));
      h = A * (0.22 + 0.78 * Math.pow(Math.max(0, f), 1.4)) * (y > yBridge ? smoothstep(yBridge + 0.012 * s, yBridge, y) : 1);
      w = (0.0055 + 0.0055 * Math.max(0, f)) * s;
    } else if (y < yTip && y > yUnder) {
      h = A * Math.pow(1 - (yTip - y) / (yTip - yUnder), 0.6);
      w = 0.0085 * s;
    }
    let out = h * Math.exp(-((x / w) ** 2));
    for (const side of [-1, 1]) out += 0.22 * A * Math.exp(-(((x - side * 0.0105 * s) / (0.005 * s)) ** 2) - ((y - (yTip - 0.006 * s)) / (0.0055 * s)) ** 2);
    return out;
  };

  // Lips.
  const hw0 = 0.025 * s;
  const mouthRecess = (x: number, y: number) => (x / (hw0 * 0.95)) ** 2 + ((y - M.y) / (0.0065 * s)) ** 2;

  // The skull: its rest shape, colours and region weights do not depend on the controls (cached).
  const skull = (shape.skullCache ??= skullRest(shape, noseBump, mouthRecess, hinge, thetaM));
  const puff = k("puff"), raise = k("cheekRaise") + 0.5 * k("smile");
  const skullPoint = (v: SkullVertex): RingVertex => {
    let p = v.p.clone();
    if (puff !== 0 || raise !== 0) {
      p.addScaledVector(v.out, 0.01 * s * puff * v.puff + 0.002 * s * raise * v.raise);
      p.y += 0.003 * s * raise * v.raise;
    }
    p = jawTurn(p, v.jaw);
    return { p, color: v.color, bones };
  };
  b.tube(
    skull.rings.map((r) => r.map(skullPoint)),
    { startPole: skullPoint(skull.bottom), endPole: skullPoint(skull.top) },
  );

  // Lips, teeth, tongue.
  const width = 1 + 0.15 * k("wide") + 0.08 * k("smile") - 0.35 * k("round") + 0.05 * k("teeth");
  const hw = hw0 * width;
  const X = new THREE.Vector3(1, 0, 0), Z = new THREE.Vector3(0, 0, 1);
  const N = 24;
  for (const upper of [true, false]) {
    const lipRings: RingVertex[][] = [];
    let first: THREE.Vector3 | null = null, last: THREE.Vector3 | null = null;
    for (let i = 1; i < N; i++) {
      const xi = -1 + (2 * i) / N;
      const prof = Math.sqrt(1 - xi * xi);
      const thick = prof * (1 - 0.5 * k("press")) * (1 + 0.25 * k("round")) * (1 - 0.25 * k("teeth"));
      const rv = (upper ? 0.0042 : 0.005) * s * thick + 0.0006 * s;
      const dep = 0.0055 * s * Math.pow(prof, 0.7) * (1 + 0.2 * k("round")) + 0.001 * s;
      const z = M.z - 0.0022 * s - 0.012 * s * xi * xi + 0.006 * s * k("round") * prof - 0.002 * s * k("press") + 0.002 * s * k("puff") - 0.004 * s * (k("smile") + 0.5 * k("wide")) * xi * xi;
      const corner = (0.005 * k("smile") - 0.004 * k("frown")) * s * xi * xi;
      const gap = (0.004 * k("round") + 0.007 * k("teeth")) * s * prof;
      const y = upper ? M.y + gap / 2 + rv + corner : M.y - gap / 2 - rv + corner;
      let c = new THREE.Vector3(hw * xi, y, z);
      c = jawTurn(c, upper ? 0.25 * xi ** 4 : 1 - 0.5 * xi * xi);
      const pts = ring(c, X, Z, dep, rv, 12);
      lipRings.push(pts.map((p) => ({ p, color: LIP, bones })));
      if (i === 1) first = c;
      last = c;
    }
    b.tube(lipRings, { startPole: { p: first!.clone().add(new THREE.Vector3(-0.0015 * s, 0, 0)), color: LIP, bones }, endPole: { p: last!.clone().add(new THREE.Vector3(0.0015 * s, 0, 0)), color: LIP, bones } });
  }
  for (const upper of [true, false]) {
    const tr: RingVertex[][] = [];
    for (let i = 0; i <= 16; i++) {
      const xi = -1 + (2 * i) / 16;
      const c = jawTurn(new THREE.Vector3(0.8 * hw0 * xi, M.y + (upper ? 0.0045 : -0.0045) * s, M.z - 0.01 * s - 0.014 * s * xi * xi), upper ? 0 : 1);
      tr.push(ring(c, X, Z, 0.0016 * s, 0.0045 * s, 8).map((p) => ({ p, color: TEETH, bones })));
    }
    b.tube(tr, { startPole: { p: tr[0][0].p.clone().setX(tr[0][0].p.x - 0.001 * s), color: TEETH, bones }, endPole: { p: tr[16][0].p.clone().setX(tr[16][0].p.x + 0.001 * s), color: TEETH, bones } });
  }
  {
    const centre = jawTurn(new THREE.Vector3(0, M.y - 0.007 * s + 0.003 * s * k("tongue"), M.z - 0.03 * s + 0.022 * s * k("tongue")), 1);
    ellipsoid(b, centre, [X, new THREE.Vector3(0, 1, 0), Z], [0.016 * s, 0.0055 * s, 0.022 * s], bones, () => TONGUE, 16, 10);
  }

  // Eyelids: shells about each eyeball; the upper lid's edge comes down to meet the lower's to close.
  const rE = shape.eyeRadius;
  for (const side of ["left", "right"] as const) {
    const Ec = shape.eyes[side];
    const L = side === "left";
    const close = k(L ? "closeL" : "closeR"), wide = k(L ? "wideL" : "wideR"), squint = k(L ? "squintL" : "squintR");
    const v = k("lookV"), h = k("lookH");
    const eU0 = 0.36 + 0.28 * wide - 0.12 * squint + 0.18 * Math.max(v, 0) + 0.3 * Math.min(v, 0);
    const eL0 = -0.46 - 0.08 * wide + 0.3 * squint + 0.06 * Math.max(v, 0) + 0.05 * Math.min(v, 0);
    const eC = -0.06, azC = 1.0, shift = 0.3 * h;
    const lower = (az: number) => {
      const f = Math.min(1, ((az - shift) / azC) ** 2);
      return eL0 + (eC - eL0) * f;
    };
    const upperEdge = (az: number) => {
      const f = Math.min(1, ((az - shift) / azC) ** 2);
      const open = eU0 + (eC - eU0) * f;
      return open + (lower(az) - 0.04 - open) * close;
    };
    const nAz = 26, nT = 9;
    for (const upper of [true, false]) {
      const r = rE * (upper ? 1.12 : 1.1);
      const lr: RingVertex[][] = [];
      for (let t = 0; t <= nT; t++) {
        const f = t / nT;
        const row: RingVertex[] = [];
        for (let i = 0; i <= nAz; i++) {
          const az = (upper ? 1 : -1) * (-azC - 0.4 + ((2 * azC + 0.8) * i) / nAz);
          const edge = upper ? upperEdge(az) : lower(az);
          const e = upper ? edge + f * (1.25 - edge) : edge - f * (1.2 + edge);
          const sphere = Ec.clone().add(new THREE.Vector3(Math.cos(e) * Math.sin(az), Math.sin(e), Math.cos(e) * Math.cos(az)).multiplyScalar(r));
          // Away from its edge the lid runs into the skull surface, so it reads as a lid, not a ball.
          const onSkull = shape.point(sphere.clone().sub(C).normalize());
          onSkull.addScaledVector(onSkull.clone().sub(C).normalize(), -0.0008 * s);
          const p = sphere.lerp(onSkull, upper ? smoothstep(0.7, 1.25, e) : smoothstep(-0.75, -1.2, e));
          const color = upper && f < 0.12 ? LASH : mixRgb(SKIN, rgb(0xc08a70), upper ? 0.25 : 0.1);
          row.push({ p, color, bones });
        }
        lr.push(row);
      }
      b.tube(lr, { open: true });
    }

    // Brow: an arc over the eye, lying on the skull.
    const sign = Math.sign(Ec.x);
    const br: RingVertex[][] = [];
    const nB = 18;
    for (let i = 0; i <= nB; i++) {
      const t = i / nB;
      const inner = 1 - t;
      let x = Ec.x * (0.28 + 1.3 * t) - sign * 0.004 * s * k("browKnit") * inner;
      const y =
        eyeY +
        0.019 * s +
        0.004 * s * Math.sin(Math.PI * t) -
        0.003 * s * t +
        0.007 * s * k("browUp") -
        0.0045 * s * k("browDown") -
        0.003 * s * k("browKnit") * inner +
        0.006 * s * k("browInnerUp") * inner * inner;
      x = Math.abs(x) < 0.002 * s ? sign * 0.002 * s : x;
      const p = shape.front(x, y);
      const out = p.clone().sub(C).normalize();
      const centre = p.clone().addScaledVector(out, 0.0012 * s + 0.0015 * s * k("browDown"));
      const axis = new THREE.Vector3(sign, 0, 0);
      const hgt = 0.0032 * s * (1 - 0.55 * t) + 0.0006 * s;
      br.push(ring(centre, axis, out, 0.0014 * s, hgt, 8).map((q) => ({ p: q, color: BROW, bones })));
    }
    b.tube(br, { startPole: { p: br[0][0].p.clone(), color: BROW, bones }, endPole: { p: br[nB][0].p.clone(), color: BROW, bones } });

    // Ear.
    const dSide = new THREE.Vector3(sign, (eyeY - 0.012 * s - C.y) / (0.08 * s), -0.12).normalize();
    const onSkull = shape.point(dSide);
    const n = new THREE.Vector3(sign, 0, 0.28).normalize();
    const up = new THREE.Vector3(0, 1, -0.18).normalize();
    const third = new THREE.Vector3().crossVectors(n, up).normalize();
    const centre = onSkull.clone().addScaledVector(n, 0.003 * s).add(new THREE.Vector3(0, 0, -0.006 * s));
    ellipsoid(b, centre, [n, up, third], [0.0065 * s, 0.031 * s, 0.018 * s], bones, (d) => (d.x > 0.3 && Math.abs(d.y) < 0.65 && Math.abs(d.z) < 0.6 ? mixRgb(SKIN, rgb(0x9c6a52), 0.5) : SKIN), 18, 12);
  }
  return b;
}
