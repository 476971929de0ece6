/**
 * The default figure's proportions, degrees of freedom, ranges and landmarks — the one data
 * source `createBodyModel` builds from (`buildBodyModel`). Lengths are fractions of the stature
 * (adult anthropometry; the fingers from Buryanov & Kotiuk 2010). Only the centre and the right
 * side are written; the builder mirrors the left side from them.
 *
 * An avatar's model (`avatarModel.ts`) takes its DOFs, axes and ranges from here too and only its
 * offsets and landmarks from the avatar, so an angle or a limit means the same on every figure.
 */
import type { BoneName } from "./boneNames.ts";
import type { BodySpec, JointSpec, LandmarkSpec } from "./bodySpec.ts";
import { type ReadonlyVec3, cross3, normalize3, scale3, sub3, vec3 } from "./math/vec3.ts";

export const DEFAULT_STATURE = 1.75;

const deg = Math.PI / 180;

function dof(name: string, axis: ReadonlyVec3, minDeg: number, maxDeg: number) {
  return { name, axis, min: minDeg * deg, max: maxDeg * deg };
}

const X = [1, 0, 0] as const;
const Y = [0, 1, 0] as const;
const Z = [0, 0, 1] as const;
const negZ = [0, 0, -1] as const;
const negY = [0, -1, 0] as const;

/** The spine, neck and head: flexion forward, lateral bend to the left, twist to the left. */
function centreDofs(flex: [number, number], lateral: number, twist: number) {
  return [dof("flexion", X, flex[0], flex[1]), dof("lateralBend", negZ, -lateral, lateral), dof("twist", Y, -twist, twist)];
}

// Finger data in millimetres (Buryanov & Kotiuk 2010): proximal, middle, distal phalanx lengths,
// the knuckle's retreat from the middle finger's, and its position across the palm (towards the
// thumb positive). Retreats and spacing are typical adult values.
const FINGERS = {
  Index: { phalanges: [39.8, 22.4, 15.8], retreat: 3, across: 24, spread: [-15, 20] },
  Middle: { phalanges: [44.6, 26.3, 17.4], retreat: 0, across: 4, spread: [-15, 15] },
  Ring: { phalanges: [41.4, 25.7, 17.3], retreat: 7, across: -15, spread: [-15, 20] },
  Little: { phalanges: [32.7, 18.1, 16.0], retreat: 14, across: -32, spread: [-15, 35] },
} as const;
const THUMB = { metacarpal: 46.2, proximal: 31.6, distal: 21.7 } as const;

/**
 * The right side and the centre, written out; the left side is their mirror image. Right-side
 * axes are chosen so that positive angles are the anatomical positive direction (flexion,
 * elevation, protraction, internal rotation, pronation, radial deviation, abduction from the
 * middle finger); the left side's axes are mirrored so that the same angles give the mirrored pose.
 */
export function defaultBodySpec(H: number = DEFAULT_STATURE): BodySpec {
  const s = H / DEFAULT_STATURE; // scale for values measured in metres on a 1.75 m adult
  const mm = s / 1000;
  const hipY = 0.53 * H;
  const spineStep = 0.075 * H;
  const upperArm = 0.186 * H;
  const forearm = 0.146 * H;
  const hand = 0.108 * H;

  const joints: JointSpec[] = [
    { name: "hips", parent: null, offset: [0, hipY, 0], dofs: [] },
    { name: "spine", parent: "hips", offset: [0, spineStep, 0], dofs: centreDofs([-10, 20], 7, 15) },
    { name: "chest", parent: "spine", offset: [0, spineStep, 0], dofs: centreDofs([-10, 20], 7, 15) },
    { name: "upperChest", parent: "chest", offset: [0, spineStep, 0], dofs: centreDofs([-10, 20], 7, 15) },
    { name: "neck", parent: "upperChest", offset: [0, spineStep, 0], dofs: centreDofs([-32, 32], 25, 40) },
    { name: "head", parent: "neck", offset: [0, 0.05 * H, 0.01 * H], dofs: centreDofs([-31, 32], 24, 40) },
    {
      name: "rightShoulder",
      parent: "upperChest",
      offset: [-0.012 * H, 0.04 * H, 0.03 * H],
      dofs: [dof("elevation", negZ, -10, 45), dof("protraction", Y, -25, 25), dof("twist", X, -20, 20)],
    },
    {
      // Slider ranges of the swing components: every corner of the box stays under a 180° swing,
      // so any value a slider can set is the canonical angles of its rotation (the solve writes
      // those) and a slider never jumps after an IK edit. The anatomical limit is issue 6's cone.
      name: "rightUpperArm",
      parent: "rightShoulder",
      offset: [-0.103 * H, 0.005 * H, -0.035 * H],
      rotation: "swingTwist",
      dofs: [dof("swingForward", Y, -90, 140), dof("swingUp", negZ, -100, 100), dof("twist", X, -90, 70)],
    },
    { name: "rightLowerArm", parent: "rightUpperArm", offset: [-upperArm, 0, 0], dofs: [dof("flexion", Y, 0, 150)] },
    {
      name: "rightHand",
      parent: "rightLowerArm",
      offset: [-forearm, 0, 0],
      dofs: [dof("twist", X, -80, 80), dof("flexion", Z, -70, 80), dof("deviation", Y, -30, 20)],
    },
  ];

  // Thumb: from the carpometacarpal joint its bones run distally, towards the thumb side and
  // slightly palmwards. Flexion swings it across the palm, abduction lifts it off the palm.
  const thumbDir = normalize3(vec3(), [-0.75, -0.25, 0.6]);
  const flexAxis = normalize3(vec3(), cross3(vec3(), thumbDir, negZ));
  const abductAxis = normalize3(vec3(), cross3(vec3(), thumbDir, negY));
  const along = (len: number) => scale3(vec3(), thumbDir, len * mm);
  joints.push(
    {
      name: "rightThumbMetacarpal",
      parent: "rightHand",
      offset: [-30 * mm, -12 * mm, 20 * mm],
      dofs: [dof("flexion", flexAxis, -40, 50), dof("abduction", abductAxis, -10, 45), dof("opposition", thumbDir, -10, 45)],
    },
    { name: "rightThumbProximal", parent: "rightThumbMetacarpal", offset: along(THUMB.metacarpal), dofs: [dof("flexion", flexAxis, -10, 55)] },
    { name: "rightThumbDistal", parent: "rightThumbProximal", offset: along(THUMB.proximal), dofs: [dof("flexion", flexAxis, -15, 80)] },
  );

  const middleKnuckle = hand - (FINGERS.Middle.phalanges[0] + FINGERS.Middle.phalanges[1] + FINGERS.Middle.phalanges[2]) * mm;
  for (const finger of ["Index", "Middle", "Ring", "Little"] as const) {
    const f = FINGERS[finger];
    const spreadAxis = f.across >= 0 ? Y : negY;
    const prox = `right${finger}Proximal` as BoneName;
    const inter = `right${finger}Intermediate` as BoneName;
    const dist = `right${finger}Distal` as BoneName;
    joints.push(
      {
        name: prox,
        parent: "rightHand",
        offset: [-(middleKnuckle - f.retreat * mm), 0, f.across * mm],
        dofs: [dof("spread", spreadAxis, f.spread[0], f.spread[1]), dof("flexion", Z, -45, 90)],
      },
      { name: inter, parent: prox, offset: [-f.phalanges[0] * mm, 0, 0], dofs: [dof("flexion", Z, 0, 100)] },
      { name: dist, parent: inter, offset: [-f.phalanges[1] * mm, 0, 0], dofs: [dof("flexion", Z, 0, 80)] },
    );
  }

  // Landmarks, placed in the world at rest (metres on a 1.75 m adult, heights as fractions of H).
  const head = (x: number, yH: number, z: number): [number, number, number] => [x * s, yH * H, z * s];
  const landmarks: LandmarkSpec[] = [
    { name: "chin", joint: "head", restWorld: head(0, 0.87, 0.085) },
    { name: "mouth", joint: "head", restWorld: head(0, 0.895, 0.1) },
    { name: "nose", joint: "head", restWorld: head(0, 0.918, 0.118) },
    { name: "forehead", joint: "head", restWorld: head(0, 0.965, 0.098) },
    { name: "topOfHead", joint: "head", restWorld: head(0, 1.0, 0.0) },
    { name: "rightTemple", joint: "head", restWorld: head(-0.07, 0.945, 0.055) },
    { name: "rightCheek", joint: "head", restWorld: head(-0.052, 0.905, 0.085) },
    { name: "rightEye", joint: "head", restWorld: head(-0.032, 0.936, 0.092) },
    { name: "sternum", joint: "upperChest", restWorld: head(0, 0.74, 0.11) },
    { name: "rightUpperChest", joint: "upperChest", restWorld: head(-0.09, 0.76, 0.105) },
    { name: "navel", joint: "spine", restWorld: head(0, 0.6, 0.11) },
  ];

  // Hand landmarks in the hand's frame at rest, turned into world positions by the builder.
  const handPoints: LandmarkSpec[] = [
    { name: "rightPalm", joint: "rightHand", local: [-0.055 * s, -0.015 * s, 0.0] },
    { name: "rightHandBack", joint: "rightHand", local: [-0.055 * s, 0.015 * s, 0.0] },
    { name: "rightThumbTip", joint: "rightThumbDistal", local: along(THUMB.distal) },
    { name: "rightThumbPad", joint: "rightThumbDistal", local: sub3(vec3(), along(THUMB.distal * 0.6), scale3(vec3(), abductAxis, 0.008 * s)) },
  ];
  for (const finger of ["Index", "Middle", "Ring", "Little"] as const) {
    const f = FINGERS[finger];
    handPoints.push(
      { name: `right${finger}Tip`, joint: `right${finger}Distal` as BoneName, local: [-f.phalanges[2] * mm, 0, 0] },
      { name: `right${finger}Pad`, joint: `right${finger}Distal` as BoneName, local: [-f.phalanges[2] * 0.6 * mm, -0.007 * s, 0] },
      { name: `right${finger}Knuckle`, joint: `right${finger}Proximal` as BoneName, local: [0, 0.01 * s, 0] },
    );
  }
  // The ears (last, so the older landmarks keep their indices): the outer surface of the drawn ear,
  // the head's lateral extreme a little below the eyes.
  const ears: LandmarkSpec[] = [{ name: "rightEar", joint: "head", restWorld: head(-0.0855, 0.9286, -0.0092) }];
  return { stature: H, joints, landmarks: [...landmarks, ...handPoints, ...ears], lengths: { upperArm, forearm, hand }, mirror: true };
}

