/**
 * Handshape presets (ASL handshapes as described in docs/anatomy.md), as finger and thumb angles
 * in degrees. Plain data plus one writer into a pose, so the app and the animation layer share
 * them. Finger joints follow Johnson & Liddell's scale per joint [MCP, PIP, DIP]: extended ≈ 0,
 * intermediate ≈ (45, 50, 60), fully flexed ≈ (80, 90, 75).
 */
import type { BodyModel } from "../core/bodyModel.ts";
import type { Side } from "../core/boneNames.ts";
import { dofIndex } from "../core/pose.ts";

export const handFingers = ["Index", "Middle", "Ring", "Little"] as const;
export type HandFinger = (typeof handFingers)[number];

/** One finger in degrees: spread away from the middle finger, then MCP, PIP, DIP flexion. */
export interface FingerShape {
  readonly spread: number;
  readonly mcp: number;
  readonly pip: number;
  readonly dip: number;
}

/** The thumb in degrees: carpometacarpal flexion, abduction, opposition, then MCP and IP flexion. */
export interface ThumbShape {
  readonly flexion: number;
  readonly abduction: number;
  readonly opposition: number;
  readonly mcp: number;
  readonly ip: number;
}

export interface Handshape {
  readonly name: string;
  readonly description: string;
  readonly fingers: Readonly<Record<HandFinger, FingerShape>>;
  readonly thumb: ThumbShape;
}

const finger = (mcp: number, pip: number, dip: number, spread = 0): FingerShape => ({ spread, mcp, pip, dip });
const FIST = finger(85, 95, 60);
const STRAIGHT = finger(0, 0, 0);
const thumb = (flexion: number, abduction: number, opposition: number, mcp: number, ip: number): ThumbShape => ({
  flexion,
  abduction,
  opposition,
  mcp,
  ip,
});
const THUMB_OUT = thumb(-25, 40, 0, 0, 0);
const THUMB_OVER_FINGERS = thumb(45, 15, 40, 40, 30);

function shape(name: string, description: string, f: [FingerShape, FingerShape, FingerShape, FingerShape], t: ThumbShape): Handshape {
  return { name, description, fingers: { Index: f[0], Middle: f[1], Ring: f[2], Little: f[3] }, thumb: t };
}

export const handshapes: readonly Handshape[] = [
  shape("5", "all fingers extended and spread, thumb extended", [finger(0, 0, 0, 12), STRAIGHT, finger(0, 0, 0, 10), finger(0, 0, 0, 22)], THUMB_OUT),
  shape("B", "fingers extended together, thumb across the palm", [STRAIGHT, STRAIGHT, STRAIGHT, STRAIGHT], thumb(35, 5, 25, 20, 10)),
  shape("A", "fist, thumb alongside the index", [FIST, FIST, FIST, FIST], thumb(0, -5, 10, 10, 10)),
  shape("S", "fist, thumb across the fingers", [FIST, FIST, FIST, FIST], THUMB_OVER_FINGERS),
  shape("1", "index extended, others closed", [STRAIGHT, FIST, FIST, FIST], THUMB_OVER_FINGERS),
  shape("I", "little finger extended, others closed, thumb over them", [FIST, FIST, FIST, finger(0, 0, 0, 5)], THUMB_OVER_FINGERS),
  shape("L", "index and thumb extended at a right angle", [STRAIGHT, FIST, FIST, FIST], thumb(-35, 45, 0, 0, 0)),
  shape("Y", "thumb and little finger extended", [FIST, FIST, FIST, finger(0, 0, 0, 25)], THUMB_OUT),
  shape("C", "fingers and thumb curved as if holding a cup", [finger(35, 40, 30), finger(35, 40, 30), finger(35, 40, 30), finger(35, 40, 30)], thumb(10, 40, 30, 15, 15)),
  // O, flat O and F: thumb angles fitted so that the thumb's distal phalanx touches the index and
  // middle (F: the index) distal phalanges of the default figure (surface gap ≤ 1 mm; test/handshapes.test.ts).
  shape("O", "fingertips curved to meet the thumb tip", [finger(55, 60, 45), finger(55, 60, 45), finger(58, 60, 45), finger(62, 60, 45)], thumb(27, 0, 39, 47, 43)),
  shape("flat O", "fingers straight at PIP/DIP, bent at MCP, tips meeting the thumb", [finger(86, 5, 5), finger(76, 5, 5), finger(78, 5, 5), finger(72, 5, 5)], thumb(37, 18, 11, 11, 9)),
  shape("F", "index tip on the thumb tip in a circle, the other fingers extended and spread", [finger(54, 35, 59), finger(0, 0, 0), finger(0, 0, 0, 8), finger(0, 0, 0, 16)], thumb(21, 17, 21, 7, 18)),
];

export function findHandshape(name: string): Handshape {
  const s = handshapes.find((h) => h.name === name);
  if (!s) throw new RangeError(`handshape: unknown "${name}" (known: ${handshapes.map((h) => h.name).join(", ")})`);
  return s;
}

const deg = Math.PI / 180;

/** Writes a handshape's finger and thumb angles (radians) for `side` into `angles`. */
export function writeHandshape(model: BodyModel, side: Side, shapeDef: Handshape, angles: Float64Array): void {
  for (const f of handFingers) {
    const s = shapeDef.fingers[f];
    angles[dofIndex(model, `${side}${f}Proximal`, "spread")] = s.spread * deg;
    angles[dofIndex(model, `${side}${f}Proximal`, "flexion")] = s.mcp * deg;
    angles[dofIndex(model, `${side}${f}Intermediate`, "flexion")] = s.pip * deg;
    angles[dofIndex(model, `${side}${f}Distal`, "flexion")] = s.dip * deg;
  }
  const t = shapeDef.thumb;
  angles[dofIndex(model, `${side}ThumbMetacarpal`, "flexion")] = t.flexion * deg;
  angles[dofIndex(model, `${side}ThumbMetacarpal`, "abduction")] = t.abduction * deg;
  angles[dofIndex(model, `${side}ThumbMetacarpal`, "opposition")] = t.opposition * deg;
  angles[dofIndex(model, `${side}ThumbProximal`, "flexion")] = t.mcp * deg;
  angles[dofIndex(model, `${side}ThumbDistal`, "flexion")] = t.ip * deg;
}
