/**
 * The face morph targets of the default figure's head mesh, by name: the VRM expression presets
 * and the non-manual shapes sign languages need. Each is a set of head-geometry controls
 * (`headGeometry.ts`); the target is the head built with them minus the neutral head.
 *
 * `lookUp/Down/Left/Right` move only the lids (they follow the gaze); the eyeballs themselves are
 * the separate `eyeLeft`/`eyeRight` objects, turned by `Figure.setGaze`. `neutral` is the
 * neutral face (an all-zero target), as in VRM.
 */
import type { FaceControls } from "./headGeometry.ts";

export const vrmExpressionNames = [
  "happy",
  "angry",
  "sad",
  "relaxed",
  "surprised",
  "aa",
  "ih",
  "ou",
  "ee",
  "oh",
  "blink",
  "blinkLeft",
  "blinkRight",
  "lookUp",
  "lookDown",
  "lookLeft",
  "lookRight",
  "neutral",
] as const;

export const nonmanualMorphNames = ["browRaise", "browLower", "browKnit", "eyeWide", "eyeSquint", "mouthOpen", "mouthPress", "mouthRound", "mouthTeeth", "tongueOut", "cheekPuff"] as const;

export type FaceMorphName = (typeof vrmExpressionNames)[number] | (typeof nonmanualMorphNames)[number];

export const faceMorphNames: readonly FaceMorphName[] = [...vrmExpressionNames, ...nonmanualMorphNames];

export const faceMorphs: Readonly<Record<FaceMorphName, FaceControls>> = {
  happy: { smile: 1, cheekRaise: 1, squintL: 0.45, squintR: 0.45, jaw: 0.08 },
  angry: { browDown: 1, browKnit: 1, press: 0.5, frown: 0.4, closeL: 0.12, closeR: 0.12 },
  sad: { browInnerUp: 1, frown: 1, closeL: 0.3, closeR: 0.3 },
  relaxed: { smile: 0.45, closeL: 0.35, closeR: 0.35 },
  surprised: { browUp: 1, wideL: 1, wideR: 1, jaw: 0.5 },
  aa: { jaw: 1 },
  ih: { jaw: 0.25, wide: 0.7 },
  ou: { round: 1, jaw: 0.2 },
  ee: { wide: 1, jaw: 0.12, teeth: 0.3 },
  oh: { round: 0.55, jaw: 0.55 },
  blink: { closeL: 1, closeR: 1 },
  blinkLeft: { closeL: 1 },
  blinkRight: { closeR: 1 },
  lookUp: { lookV: 1 },
  lookDown: { lookV: -1 },
  lookLeft: { lookH: 1 },
  lookRight: { lookH: -1 },
  neutral: {},
  browRaise: { browUp: 1 },
  browLower: { browDown: 1 },
  browKnit: { browKnit: 1 },
  eyeWide: { wideL: 1, wideR: 1 },
  eyeSquint: { squintL: 1, squintR: 1, cheekRaise: 0.4 },
  mouthOpen: { jaw: 0.7 },
  mouthPress: { press: 1 },
  mouthRound: { round: 1 },
  mouthTeeth: { teeth: 1 },
  tongueOut: { tongue: 1 },
  cheekPuff: { puff: 1, press: 0.3 },
};
