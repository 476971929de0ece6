/**
 * The static model of the upper body: the joint tree (parent-first), rest offsets, degrees of
 * freedom with their axes and anatomical ranges, and the landmarks that signs and contacts use.
 * Nothing here changes with the pose; per-pose data lives in `Pose` and `FkData`.
 *
 * Conventions (three.js / glTF): world Y up, metres, the figure faces +Z, its left is +X.
 * The rest pose is a T-pose with every joint frame aligned with the world axes, so a joint's
 * rotation is its rotation relative to rest and world_j = world_parent · T(offset_j) · R(q_j).
 * Angles are radians in the library and degrees in JSON documents.
 */
import { BoneName, type Side } from "./boneNames.ts";
import { type ReadonlyVec3, type Vec3, cross3, dot3, normalize3, scale3, sub3, vec3 } from "./math/vec3.ts";
import { FieldError } from "./fieldError.ts";

/** One rotational degree of freedom: a rotation by its angle about a fixed axis of the joint's frame. */
export interface DofDef {
  readonly name: string;
  /** Unit axis in the joint's local frame; positive angles turn by the right-hand rule about it. */
  readonly axis: Vec3;
  /** Anatomical range in radians. */
  readonly min: number;
  readonly max: number;
}

/**
 * How a joint's angles make its rotation:
 * - `euler`: the product of the DOF rotations in their listed order, q = R(d0)·R(d1)·R(d2);
 * - `swingTwist` (the shoulder): d0 and d1 are the components of a swing rotation vector about
 *   their axes, d2 is a twist about its axis (the bone's long axis); q = swing · twist. Its only
 *   singularity is a swing of 180°, which for the T-pose reference means the upper arm pointing
 *   straight through the chest — a place the arm cannot go. Euler angles would put a gimbal lock
 *   at 90° from rest, where arms go all the time.
 */
export type RotationKind = "euler" | "swingTwist";

export type JointSide = Side | "center";

export interface JointDef {
  readonly index: number;
  readonly name: BoneName;
  /** Index of the parent joint, −1 for the root (hips). Parents always come before children. */
  readonly parent: number;
  /** Rest offset from the parent joint, in the parent's frame (for the root: its rest world position). */
  readonly offset: Vec3;
  readonly dofs: readonly DofDef[];
  readonly rotation: RotationKind;
  /** Index of this joint's first angle in `Pose.angles`. */
  readonly dofOffset: number;
  readonly side: JointSide;
  /** Index of the mirror-image joint (itself for centre joints). */
  readonly mirror: number;
}

export interface LandmarkDef {
  readonly index: number;
  readonly name: string;
  readonly joint: number;
  /** Offset in the joint's local frame. */
  readonly offset: Vec3;
  readonly side: JointSide;
  /** Index of the mirror-image landmark (itself for centre ones). */
  readonly mirror: number;
}

export interface BodyModel {
  readonly stature: number;
  readonly joints: readonly JointDef[];
  readonly landmarks: readonly LandmarkDef[];
  readonly dofCount: number;
  readonly jointIndex: Readonly<Record<BoneName, number>>;
  readonly landmarkIndex: ReadonlyMap<string, number>;
  /** For mirroring a pose: angle i of the mirrored pose = sign[i] · angle[index[i]]. */
  readonly dofMirrorIndex: Int32Array;
  readonly dofMirrorSign: Float64Array;
  /** Segment lengths in metres, for display and reach figures. */
  readonly lengths: { readonly upperArm: number; readonly forearm: number; readonly hand: number };
}

export interface BodyModelOptions {
  /** Standing height in metres; every length scales with it. Default 1.75. */
  readonly stature?: number;
}

export const DEFAULT_STATURE = 1.75;

const deg = Math.PI / 180;

interface JointSpec {
  name: BoneName;
  parent: BoneName | null;
  offset: ReadonlyVec3;
  dofs: { name: string; axis: ReadonlyVec3; min: number; max: number }[];
  rotation?: RotationKind;
}

/** A landmark given by its position in the world at rest, or directly in its joint's frame. */
type LandmarkSpec = { name: string; joint: BoneName } & ({ restWorld: ReadonlyVec3 } | { local: ReadonlyVec3 });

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
function rightAndCentre(H: number): { joints: JointSpec[]; landmarks: LandmarkSpec[] } {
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
  return { joints, landmarks: [...landmarks, ...handPoints] };
}

function mirrorName(name: string): string {
  if (name.startsWith("right")) return "left" + name.slice(5);
  if (name.startsWith("left")) return "right" + name.slice(4);
  return name;
}

function sideOf(name: string): JointSide {
  return name.startsWith("right") ? "right" : name.startsWith("left") ? "left" : "center";
}

/** Axis of the mirror-image DOF: a rotation about a reflects to one about −S·a (S = diag(−1, 1, 1)). */
function mirrorAxis(a: ReadonlyVec3): Vec3 {
  return vec3(a[0], -a[1], -a[2]);
}

export function createBodyModel(options: BodyModelOptions = {}): BodyModel {
  const stature = options.stature ?? DEFAULT_STATURE;
  if (!Number.isFinite(stature) || stature < 0.5 || stature > 2.5) {
    throw new FieldError("stature", `expected metres between 0.5 and 2.5, got ${String(stature)}`);
  }
  const spec = rightAndCentre(stature);

  // Order: centre chain, right side, left side (parents stay before children).
  const ordered: JointSpec[] = [];
  for (const j of spec.joints) ordered.push(j);
  for (const j of spec.joints) {
    if (sideOf(j.name) !== "right") continue;
    ordered.push({
      name: mirrorName(j.name) as BoneName,
      parent: (j.parent && mirrorName(j.parent)) as BoneName,
      offset: [-j.offset[0], j.offset[1], j.offset[2]],
      rotation: j.rotation ?? "euler",
      dofs: j.dofs.map((d) => ({ ...d, axis: mirrorAxis(d.axis) })),
    });
  }

  const jointIndex = {} as Record<BoneName, number>;
  const joints: JointDef[] = [];
  let dofOffset = 0;
  for (const j of ordered) {
    const parent = j.parent === null ? -1 : jointIndex[j.parent];
    if (parent === undefined) throw new Error(`model: parent ${String(j.parent)} of ${j.name} is not defined before it`);
    const index = joints.length;
    jointIndex[j.name] = index;
    joints.push({
      index,
      name: j.name,
      parent,
      offset: vec3(j.offset[0], j.offset[1], j.offset[2]),
      dofs: j.dofs.map((d) => ({ name: d.name, axis: normalize3(vec3(), d.axis), min: d.min, max: d.max })),
      rotation: j.rotation ?? "euler",
      dofOffset,
      side: sideOf(j.name),
      mirror: -1,
    });
    dofOffset += j.dofs.length;
  }
  for (const j of joints) (j as { mirror: number }).mirror = jointIndex[mirrorName(j.name) as BoneName];
  for (const name of Object.values(BoneName)) {
    if (jointIndex[name] === undefined) throw new Error(`model: bone ${name} is missing`);
  }

  // Rest world positions (all rest rotations are identity, so offsets simply add up).
  const restWorld = joints.map(() => vec3());
  for (const j of joints) {
    const p = j.parent < 0 ? vec3() : restWorld[j.parent];
    restWorld[j.index] = vec3(p[0] + j.offset[0], p[1] + j.offset[1], p[2] + j.offset[2]);
  }

  const landmarkSpecs: { name: string; joint: BoneName; local: Vec3 }[] = [];
  for (const l of spec.landmarks) {
    const jointIdx = jointIndex[l.joint];
    const local = "local" in l ? vec3(l.local[0], l.local[1], l.local[2]) : sub3(vec3(), l.restWorld, restWorld[jointIdx]);
    landmarkSpecs.push({ name: l.name, joint: l.joint, local });
    if (sideOf(l.name) === "right") {
      landmarkSpecs.push({ name: mirrorName(l.name), joint: mirrorName(l.joint) as BoneName, local: vec3(-local[0], local[1], local[2]) });
    }
  }
  const landmarkIndex = new Map<string, number>();
  const landmarks: LandmarkDef[] = landmarkSpecs.map((l, index) => {
    landmarkIndex.set(l.name, index);
    return { index, name: l.name, joint: jointIndex[l.joint], offset: l.local, side: sideOf(l.name), mirror: -1 };
  });
  for (const l of landmarks) (l as { mirror: number }).mirror = landmarkIndex.get(mirrorName(l.name))!;

  const dofMirrorIndex = new Int32Array(dofOffset);
  const dofMirrorSign = new Float64Array(dofOffset);
  for (const j of joints) {
    const m = joints[j.mirror];
    j.dofs.forEach((d, k) => {
      const md = m.dofs[k];
      const reflected = mirrorAxis(md.axis);
      // Paired joints were built with mirrored axes (sign +1); a centre joint's axis maps to ±itself.
      dofMirrorIndex[j.dofOffset + k] = m.dofOffset + k;
      dofMirrorSign[j.dofOffset + k] = dot3(reflected, d.axis) > 0 ? 1 : -1;
    });
  }

  return {
    stature,
    joints,
    landmarks,
    dofCount: dofOffset,
    jointIndex,
    landmarkIndex,
    dofMirrorIndex,
    dofMirrorSign,
    lengths: { upperArm: 0.186 * stature, forearm: 0.146 * stature, hand: 0.108 * stature },
  };
}

/** Names of a hand's landmarks (fingertips, pads, knuckles, thumb tip and pad, palm, back). */
export function handLandmarkNames(model: BodyModel, side: Side): string[] {
  return model.landmarks.filter((l) => l.side === side && isInHand(model, side, l.joint)).map((l) => l.name);
}

/** Whether joint `j` is the hand of `side` or one of its finger joints. */
export function isInHand(model: BodyModel, side: Side, j: number): boolean {
  const hand = model.jointIndex[side === "left" ? "leftHand" : "rightHand"];
  for (let k = j; k >= 0; k = model.joints[k].parent) if (k === hand) return true;
  return false;
}

