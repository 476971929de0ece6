/**
 * The default figure's body below the head, built by code from the body model: one loft for the
 * torso and neck (the neck flows into the shoulders, no seam), one loft per arm from the shoulder
 * ball through the elbow and wrist into the palm, and tapered capsules for the finger and thumb
 * phalanges (ball joints at the knuckles, nails on the back, lighter palm side with creases).
 * Cross-sections pass through the torso landmarks (sternum, upper chest, navel), and every
 * fingertip and thumb tip ends on its landmark. Positions are rest-pose world metres.
 */
import * as THREE from "three";
import type { RestFrame } from "./restFrame.ts";
import { type BoneWeights, type Rgb, type RingVertex, SkinBuilder, capsule, mixRgb, rgb, smoothstep } from "./skinBuilder.ts";
import { SKIN } from "./headGeometry.ts";

const SHIRT = rgb(0x2e3a4f);
const TROUSERS = rgb(0x4a5568);
const PALM = rgb(0xe9b89c);
const BACK = rgb(0xcf976f);
const CREASE = rgb(0xb07a62);
const NAIL = rgb(0xf3d2c8);

export interface BodyBones {
  /** Extra bones after the model's joints: a forearm twist bone per side, half the wrist's twist. */
  readonly twist: { readonly left: number; readonly right: number };
}

interface TorsoKey {
  y: number;
  a: number;
  bf: number;
  bb: number;
  n: number;
}

function lerpKeys(keys: TorsoKey[], y: number): TorsoKey {
  let i = 0;
  while (i + 2 < keys.length && y > keys[i + 1].y) i++;
  const k0 = keys[i], k1 = keys[i + 1];
  const t = Math.min(1, Math.max(0, (y - k0.y) / (k1.y - k0.y)));
  const l = (a: number, b: number) => a + (b - a) * t;
  return { y, a: l(k0.a, k1.a), bf: l(k0.bf, k1.bf), bb: l(k0.bb, k1.bb), n: l(k0.n, k1.n) };
}

/** Rows between keys at about `step` apart, every key height included exactly. */
function rowsThrough(heights: number[], step: number): number[] {
  const out: number[] = [heights[0]];
  for (let i = 0; i + 1 < heights.length; i++) {
    const n = Math.max(1, Math.round(Math.abs(heights[i + 1] - heights[i]) / step));
    for (let k = 1; k <= n; k++) out.push(heights[i] + ((heights[i + 1] - heights[i]) * k) / n);
  }
  return out;
}

function superellipse(theta: number, a: number, bf: number, bb: number, n: number): [number, number] {
  const s = Math.sin(theta), c = Math.cos(theta);
  const e = 2 / n;
  return [a * Math.sign(s) * Math.abs(s) ** e, (c >= 0 ? bf : bb) * Math.sign(c) * Math.abs(c) ** e];
}

export function buildBody(rest: RestFrame, bones: BodyBones): SkinBuilder {
  const b = new SkinBuilder();
  buildTorso(b, rest);
  for (const side of ["left", "right"] as const) {
    buildArm(b, rest, side, bones.twist[side]);
    buildHand(b, rest, side);
  }
  return b;
}

function buildTorso(b: SkinBuilder, rest: RestFrame): void {
  const J = (n: string) => rest.joint(n);
  const hips = J("hips"), spine = J("spine"), chest = J("chest"), upper = J("upperChest"), neck = J("neck"), head = J("head");
  const arm = J("leftUpperArm");
  const S = (neck.y - hips.y) / 0.525, W = Math.abs(arm.x) / 0.20125, s = rest.s;
  const sternum = rest.landmark("sternum"), uc = rest.landmark("leftUpperChest"), navel = rest.landmark("navel");
  const ucA = 0.172 * W, ucN = 3.0;
  const ucBf = uc.z / Math.pow(1 - (Math.abs(uc.x) / ucA) ** ucN, 1 / ucN);
  const keys: TorsoKey[] = [
    { y: hips.y - 0.085 * S, a: 0.125 * W, bf: 0.065 * S, bb: 0.075 * S, n: 2.2 },
    { y: hips.y - 0.05 * S, a: 0.165 * W, bf: 0.095 * S, bb: 0.112 * S, n: 2.4 },
    { y: hips.y, a: 0.17 * W, bf: 0.1 * S, bb: 0.105 * S, n: 2.4 },
    { y: hips.y + 0.07 * S, a: 0.152 * W, bf: 0.1 * S, bb: 0.09 * S, n: 2.3 },
    { y: navel.y, a: 0.138 * W, bf: navel.z, bb: 0.085 * S, n: 2.3 },
    { y: chest.y, a: 0.148 * W, bf: 0.105 * S, bb: 0.09 * S, n: 2.5 },
    { y: sternum.y, a: 0.165 * W, bf: sternum.z, bb: 0.095 * S, n: 3.0 },
    { y: uc.y, a: ucA, bf: ucBf, bb: 0.095 * S, n: ucN },
    { y: arm.y - 0.04 * S, a: 0.185 * W, bf: 0.095 * S, bb: 0.088 * S, n: 2.6 },
    { y: arm.y, a: 0.19 * W, bf: 0.072 * S, bb: 0.072 * S, n: 2.4 },
    { y: arm.y + 0.025 * S, a: 0.16 * W, bf: 0.056 * S, bb: 0.062 * S, n: 2.3 },
    { y: neck.y - 0.007 * S, a: 0.1 * W, bf: 0.05 * S, bb: 0.056 * S, n: 2.2 },
    { y: neck.y + 0.008 * S, a: 0.063 * s, bf: 0.05 * s, bb: 0.05 * s, n: 2.0 },
    { y: neck.y + 0.04 * S, a: 0.053 * s, bf: 0.05 * s, bb: 0.05 * s, n: 2.0 },
    { y: head.y + 0.02 * s, a: 0.05 * s, bf: 0.05 * s, bb: 0.05 * s, n: 2.0 },
    { y: head.y + 0.05 * s, a: 0.04 * s, bf: 0.04 * s, bb: 0.04 * s, n: 2.0 },
  ];
  keys.sort((p, q) => p.y - q.y);
  const ys = rowsThrough(
    keys.map((k) => k.y),
    0.012 * S,
  );
  const chain = [
    [rest.index("hips"), hips.y],
    [rest.index("spine"), spine.y],
    [rest.index("chest"), chest.y],
    [rest.index("upperChest"), upper.y],
    [rest.index("neck"), neck.y],
    [rest.index("head"), head.y + 0.012 * s],
  ] as const;
  const spineWeights = (y: number): [number, number][] => {
    const h = 0.035 * S;
    for (let i = 1; i < chain.length; i++) {
      const [bone, yj] = chain[i];
      if (y < yj - h) return [[chain[i - 1][0], 1]];
      if (y < yj + h) {
        const f = smoothstep(yj - h, yj + h, y);
        return [
          [chain[i - 1][0], 1 - f],
          [bone, f],
        ];
      }
    }
    return [[chain[chain.length - 1][0], 1]];
  };
  const shoulders = { left: rest.index("leftShoulder"), right: rest.index("rightShoulder") };
  const cols = 56;
  const neckTop = head.y + 0.05 * s;
  const rings: RingVertex[][] = ys.map((y) => {
    const k = lerpKeys(keys, y);
    const cz = y <= neck.y ? 0 : THREE.MathUtils.lerp(neck.z, head.z + 0.005 * s, Math.min(1, (y - neck.y) / (head.y - neck.y)));
    const base = spineWeights(y);
    return Array.from({ length: cols }, (_, c) => {
      const theta = (c / cols) * Math.PI * 2;
      const [x, z] = superellipse(theta, k.a, k.bf, k.bb, k.n);
      const ws = smoothstep(0.09 * W, 0.15 * W, Math.abs(x)) * smoothstep(upper.y + 0.03 * S, upper.y + 0.08 * S, y);
      const bonesHere: [number, number][] = base.map(([i, w]) => [i, w * (1 - ws)]);
      if (ws > 0) bonesHere.push([x > 0 ? shoulders.left : shoulders.right, ws]);
      const neckline = neck.y - 0.012 * S + 0.012 * S * (1 - Math.cos(theta)) * 0.5;
      let color: Rgb = y < hips.y + 0.02 * S ? TROUSERS : SHIRT;
      color = mixRgb(color, SKIN, smoothstep(neckline - 0.003 * S, neckline + 0.003 * S, y));
      return { p: new THREE.Vector3(x, y, z + cz), color, bones: bonesHere };
    });
  });
  b.tube(rings, {
    startPole: { p: new THREE.Vector3(0, ys[0] - 0.01 * S, 0), color: TROUSERS, bones: [[chain[0][0], 1]] },
    endPole: { p: new THREE.Vector3(0, neckTop + 0.008 * s, head.z), color: SKIN, bones: [[chain[chain.length - 1][0], 1]] },
  });
}

/** The arm from the shoulder ball to the knuckle line: sleeve to the wrist, then the palm. */
function buildArm(b: SkinBuilder, rest: RestFrame, side: "left" | "right", twist: number): void {
  const s = rest.s;
  const ua = rest.joint(`${side}UpperArm`), la = rest.joint(`${side}LowerArm`), hand = rest.joint(`${side}Hand`);
  const iUA = rest.index(`${side}UpperArm`), iLA = rest.index(`${side}LowerArm`), iH = rest.index(`${side}Hand`);
  const idx = rest.joint(`${side}IndexProximal`), lit = rest.joint(`${side}LittleProximal`), mid = rest.joint(`${side}MiddleProximal`);
  const sg = Math.sign(la.x - ua.x) || 1;
  const dE = Math.abs(la.x - ua.x), dW = Math.abs(hand.x - ua.x), dK = Math.abs(mid.x - ua.x);
  const kz = (idx.z + lit.z) / 2 - hand.z, kw = Math.abs(idx.z - lit.z) / 2 + 0.012 * s;
  // d along the arm, radius across y (thickness) and z, centre offsets, superellipse exponent.
  const keys: [number, number, number, number, number, number][] = [
    [0, 0.047, 0.047, 0, 0, 2],
    [0.07, 0.046, 0.048, 0, 0, 2],
    [0.16, 0.041, 0.042, 0, 0, 2],
    [dE / s - 0.02, 0.036, 0.038, 0, 0, 2],
    [dE / s + 0.04, 0.039, 0.041, 0, 0, 2],
    [dE / s + 0.12, 0.032, 0.034, 0, 0, 2],
    [dW / s - 0.03, 0.021, 0.027, 0, 0, 2],
    [dW / s, 0.0175, 0.028, 0, 0, 2.2],
    [dW / s + 0.025, 0.0165, 0.031, -0.001, 0.4, 2.6],
    [dW / s + 0.055, 0.0155, 0.036, -0.0015, 0.8, 2.8],
    [dK / s - 0.004, 0.014, kw / s, 0, 1, 3],
  ];
  const at = (d: number) => {
    const ds = d / s;
    let i = 0;
    while (i + 2 < keys.length && ds > keys[i + 1][0]) i++;
    const k0 = keys[i], k1 = keys[i + 1];
    const t = Math.min(1, Math.max(0, (ds - k0[0]) / (k1[0] - k0[0])));
    const l = (j: number) => k0[j] + (k1[j] - k0[j]) * t;
    return { ry: l(1) * s, rz: l(2) * s, cy: l(3) * s, cz: l(4), n: l(5) };
  };
  const weights = (d: number): BoneWeights => {
    const h = 0.03 * s, mid2 = (dE + dW) / 2;
    if (d < dE - h) return [[iUA, 1]];
    if (d < dE + h) {
      const f = smoothstep(dE - h, dE + h, d);
      return [
        [iUA, 1 - f],
        [iLA, f],
      ];
    }
    if (d < mid2) {
      const f = (d - dE - h) / (mid2 - dE - h);
      return [
        [iLA, 1 - f],
        [twist, f],
      ];
    }
    if (d < dW + 0.005 * s) {
      const f = smoothstep(mid2, dW + 0.005 * s, d);
      return [
        [twist, 1 - f],
        [iH, f],
      ];
    }
    return [[iH, 1]];
  };
  const ds: number[] = [];
  const r0 = at(0).ry;
  for (let i = 1; i <= 6; i++) ds.push(-r0 * Math.cos((i / 6) * (Math.PI / 2)));
  const armRows = rowsThrough([0, dE, dW - 0.03 * s], 0.012 * s);
  ds.push(...armRows.slice(1, -1));
  ds.push(...rowsThrough([dW - 0.03 * s, dK - 0.004 * s], 0.0032 * s));
  const cols = 28;
  const X = new THREE.Vector3(sg, 0, 0), U = new THREE.Vector3(0, 1, 0), V = new THREE.Vector3().crossVectors(X, U);
  const creases = [dW + 0.006 * s, dK - 0.016 * s];
  const ring = (d: number, ry: number, rz: number, cy: number, cz: number, n: number): RingVertex[] => {
    const centre = new THREE.Vector3(ua.x + sg * d, ua.y + cy, ua.z + cz * kz);
    const w = weights(d);
    return Array.from({ length: cols }, (_, c) => {
      const a = (c / cols) * Math.PI * 2;
      const [sn, cs] = superellipse(a, 1, 1, 1, n);
      const p = centre.clone().addScaledVector(U, ry * cs).addScaledVector(V, rz * sn);
      let color: Rgb = d < dW - 0.035 * s ? SHIRT : SKIN;
      if (d >= dW - 0.035 * s) {
        const palm = smoothstep(-0.25, 0.25, -Math.cos(a));
        color = mixRgb(BACK, PALM, palm);
        if (palm > 0.5) for (const cr of creases) if (Math.abs(d - cr) < 0.0018 * s) color = CREASE;
      }
      return { p, color, bones: w };
    });
  };
  const rings = ds.map((d) => {
    if (d < 0) {
      const r = Math.sqrt(Math.max(0, r0 * r0 - d * d));
      return ring(d, r, r, 0, 0, 2);
    }
    const k = at(d);
    return ring(d, k.ry, k.rz, k.cy, k.cz, k.n);
  });
  // Close the palm at the knuckle line with a rounded end.
  const end = at(dK - 0.004 * s);
  for (let i = 1; i <= 4; i++) {
    const f = Math.sin((i / 5) * (Math.PI / 2));
    rings.push(ring(dK - 0.004 * s + f * 0.009 * s, end.ry * Math.sqrt(1 - f * f), end.rz * Math.sqrt(1 - f * f * 0.6), 0, 1, 3));
  }
  b.tube(rings, {
    startPole: { p: new THREE.Vector3(ua.x - sg * r0, ua.y, ua.z), color: SHIRT, bones: [[iUA, 1]] },
    endPole: { p: new THREE.Vector3(ua.x + sg * (dK + 0.006 * s), ua.y, ua.z + kz), color: BACK, bones: [[iH, 1]] },
  });
}

const FINGER_RADIUS: Record<string, number> = { Index: 0.0088, Middle: 0.009, Ring: 0.0084, Little: 0.0075 };

function buildHand(b: SkinBuilder, rest: RestFrame, side: "left" | "right"): void {
  const s = rest.s;
  const dorsalOf = (padName: string) => {
    const joint = rest.model.landmarks[rest.model.landmarkIndex.get(padName)!].joint;
    const child = rest.model.joints.find((j) => j.parent === joint);
    const tipName = padName.replace("Pad", "Tip");
    const axis = (child ? rest.joints[child.index] : rest.landmark(tipName)).clone().sub(rest.joints[joint]).normalize();
    const pad = rest.landmarkLocal(padName);
    return pad.addScaledVector(axis, -pad.dot(axis)).normalize().negate();
  };
  const phalanx = (joint: string, end: THREE.Vector3, r0: number, r1: number, up: THREE.Vector3, tip: boolean, nail: boolean) => {
    const start = rest.joint(joint);
    const axis = end.clone().sub(start);
    const len = axis.length();
    axis.normalize();
    const length = tip ? len - r1 : len;
    capsule(b, {
      start,
      axis,
      length,
      r0,
      r1,
      up,
      bones: [[rest.index(joint), 1]],
      segments: 16,
      bodyRows: 7,
      color: (a, t) => {
        const palm = smoothstep(-0.3, 0.3, -Math.cos(a));
        let c = mixRgb(BACK, PALM, palm);
        if (palm > 0.6 && Math.abs(t - 0.12 * length) < 0.0014 * s) c = CREASE;
        if (nail && Math.cos(a) > 0.55 && t > 0.3 * length) c = NAIL;
        return c;
      },
      bump: (a, t) => (nail && Math.cos(a) > 0.5 && t > 0.3 * length ? 0.0005 * s : t < 0 ? 0.0009 * s * Math.max(0, Math.cos(a)) : 0),
    });
  };
  for (const f of ["Index", "Middle", "Ring", "Little"]) {
    const r = FINGER_RADIUS[f] * s;
    const up = dorsalOf(`${side}${f}Pad`);
    const P = `${side}${f}Proximal`, I = `${side}${f}Intermediate`, D = `${side}${f}Distal`;
    phalanx(P, rest.joint(I), 1.06 * r, 0.94 * r, up, false, false);
    phalanx(I, rest.joint(D), 0.94 * r, 0.88 * r, up, false, false);
    phalanx(D, rest.landmark(`${side}${f}Tip`), 0.88 * r, 0.84 * r, up, true, true);
  }
  const up = dorsalOf(`${side}ThumbPad`);
  phalanx(`${side}ThumbMetacarpal`, rest.joint(`${side}ThumbProximal`), 0.0145 * s, 0.0118 * s, up, false, false);
  phalanx(`${side}ThumbProximal`, rest.joint(`${side}ThumbDistal`), 0.0116 * s, 0.0106 * s, up, false, false);
  phalanx(`${side}ThumbDistal`, rest.landmark(`${side}ThumbTip`), 0.0106 * s, 0.0095 * s, up, true, true);
}
