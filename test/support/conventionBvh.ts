/**
 * BVH fixtures in the naming and structure of common conventions, written from a known motion
 * (no downloaded files). The source character is the model itself standing in the convention's
 * rest pose Pr (an I-, A- or T-pose, a leaning spine, twisted upper arms): each source joint
 * stands where a model joint (or a point between two) is at Pr, and follows a model bone b with
 * the world rotation W_b(P(t))·W_b(Pr)⁻¹, so at every frame its bones point where the model's
 * point in pose P(t) — the answer an import must reproduce. On top of that each convention adds
 * its own joints: twist joints that carry part of a bone's rotation (DAZ `lShldrTwist`, CMU
 * `lwrist`), leaf twist bones (Unreal), metacarpals and carpals, legs, a root above the hips
 * with 3 or 6 channels, and a rotation order drawn per joint.
 */
import { Euler, Quaternion } from "three";
import {
  type BodyModel,
  type BoneName,
  type Pose,
  type Side,
  axisAngleQuat,
  createFkData,
  createPose,
  forwardKinematics,
  multiplyConjQuat,
  multiplyQuat,
  multiplyQuatConj,
  normalize3,
  quat,
  sub3,
  vec3,
} from "../../src/core/index.ts";
import type { MotionClip } from "../../src/formats/bvh/motionClip.ts";

/** Where a source joint stands at rest: a model joint or landmark, a point between two, or one plus metres. */
type Place = string | { readonly from: string; readonly to: string; readonly t: number } | { readonly at: string; readonly plus: readonly [number, number, number] };

interface SourceJointSpec {
  readonly name: string;
  readonly parent: string | null;
  readonly at: Place;
  /** The model bone it follows; null: fixed to its parent. */
  readonly follows: BoneName | null;
  /** A twist about its own rest bone (toward `toward`) by `sign` × the model angle `dof` ("leftUpperArm.twist"). */
  readonly twist?: { readonly dof: string; readonly toward: Place; readonly sign: 1 | -1 };
  readonly end?: Place;
}

export interface Convention {
  readonly name: string;
  /** File units per metre. */
  readonly unit: number;
  /** Rest pose of the file: model angles in degrees, "joint.dof" (both sides given by `side.`). */
  readonly rest: Readonly<Record<string, number>>;
  readonly joints: readonly SourceJointSpec[];
  /** Root channels: 6, or 3 rotations, or 3 positions (then the next joint rotates). */
  readonly root: "6" | "3rot" | "3pos";
  /** Per side, source points (joint names, or `name/end` for its End Site) of shoulder, elbow, wrist, hand start, hand end. */
  readonly measure: Readonly<Record<Side, readonly [string, string, string, string, string]>>;
}

const S = (side: Side, left: string, right: string) => (side === "left" ? left : right);

function legs(hips: string, names: (side: Side) => [string, string, string]): SourceJointSpec[] {
  return (["left", "right"] as const).flatMap((side) => {
    const x = side === "left" ? 0.09 : -0.09;
    const [a, b, c] = names(side);
    return [
      { name: a, parent: hips, at: { at: "hips", plus: [x, -0.05, 0] }, follows: "hips" },
      { name: b, parent: a, at: { at: "hips", plus: [x, -0.48, 0] }, follows: "hips" },
      { name: c, parent: b, at: { at: "hips", plus: [x, -0.9, 0] }, follows: "hips", end: { at: "hips", plus: [x, -0.9, 0.15] } },
    ] satisfies SourceJointSpec[];
  });
}

/** Five fingers of three joints each below `hand`, with names from `name(finger, k)` (k from 1). */
function fingers(side: Side, hand: string, name: (finger: string, k: number) => string, opts: { metacarpal?: (finger: string) => string | null } = {}): SourceJointSpec[] {
  const out: SourceJointSpec[] = [];
  for (const finger of ["Thumb", "Index", "Middle", "Ring", "Little"]) {
    const parts = finger === "Thumb" ? ["Metacarpal", "Proximal", "Distal"] : ["Proximal", "Intermediate", "Distal"];
    let parent = hand;
    const meta = finger === "Thumb" ? null : opts.metacarpal?.(finger);
    if (meta) {
      out.push({ name: meta, parent, at: { from: `${side}Hand`, to: `${side}${finger}Proximal`, t: 0.4 }, follows: `${side}Hand` });
      parent = meta;
    }
    parts.forEach((part, k) => {
      const bone = `${side}${finger}${part}` as BoneName;
      const n = name(finger, k + 1);
      out.push({ name: n, parent, at: bone, follows: bone, ...(k === 2 ? { end: `${side}${finger}Tip` } : {}) });
      parent = n;
    });
  }
  return out;
}

/** Arms of collar, upper arm, forearm, hand hanging from `chest`, plus what `extra` adds per side. */
function arms(chest: string, n: (side: Side) => { collar: string; upper: string; fore: string; hand: string }, extra: (side: Side) => SourceJointSpec[], handEnd?: boolean): SourceJointSpec[] {
  return (["left", "right"] as const).flatMap((side) => {
    const x = n(side);
    return [
      { name: x.collar, parent: chest, at: `${side}Shoulder`, follows: `${side}Shoulder` },
      { name: x.upper, parent: x.collar, at: `${side}UpperArm`, follows: `${side}UpperArm` },
      { name: x.fore, parent: x.upper, at: `${side}LowerArm`, follows: `${side}LowerArm` },
      { name: x.hand, parent: x.fore, at: `${side}Hand`, follows: `${side}Hand`, ...(handEnd ? { end: `${side}MiddleProximal` } : {}) },
      ...extra(side),
    ] satisfies SourceJointSpec[];
  });
}

function measureOf(n: (side: Side) => { upper: string; fore: string; hand: string }, end: (side: Side) => string): Convention["measure"] {
  const m = (side: Side) => {
    const x = n(side);
    return [x.upper, x.fore, x.hand, x.hand, end(side)] as const;
  };
  return { left: m("left"), right: m("right") };
}

const spineChain = (names: string[], bones: BoneName[], parent: string): SourceJointSpec[] =>
  names.map((name, i) => ({ name, parent: i === 0 ? parent : names[i - 1], at: bones[i], follows: bones[i] }));

const biovisionNames = (side: Side) => ({ collar: S(side, "LeftCollar", "RightCollar"), upper: S(side, "LeftShoulder", "RightShoulder"), fore: S(side, "LeftElbow", "RightElbow"), hand: S(side, "LeftWrist", "RightWrist") });
const mixamoNames = (p: string) => (side: Side) => ({ collar: `${p}${S(side, "Left", "Right")}Shoulder`, upper: `${p}${S(side, "Left", "Right")}Arm`, fore: `${p}${S(side, "Left", "Right")}ForeArm`, hand: `${p}${S(side, "Left", "Right")}Hand` });
const mixamoFinger = (p: string, side: Side) => (finger: string, k: number) => `${p}${S(side, "Left", "Right")}Hand${finger === "Little" ? "Pinky" : finger}${k}`;

const I_POSE = { "side.UpperArm.swingUp": -82, "side.UpperArm.swingForward": 4, "side.LowerArm.flexion": 8, "side.Hand.twist": 60 };
const A_POSE = { "side.UpperArm.swingUp": -40, "side.LowerArm.flexion": 5 };

export const conventions: readonly Convention[] = [
  {
    name: "Biovision/MotionBuilder",
    unit: 100,
    rest: I_POSE,
    root: "6",
    joints: [
      { name: "Hips", parent: null, at: "hips", follows: "hips" },
      ...legs("Hips", (s) => [S(s, "LeftHip", "RightHip"), S(s, "LeftKnee", "RightKnee"), S(s, "LeftAnkle", "RightAnkle")]),
      { name: "Chest", parent: "Hips", at: "chest", follows: "upperChest" },
      { name: "Neck", parent: "Chest", at: "neck", follows: "neck" },
      { name: "Head", parent: "Neck", at: "head", follows: "head", end: "topOfHead" },
      ...arms("Chest", biovisionNames, () => [], true),
    ],
    measure: measureOf(biovisionNames, (s) => `${S(s, "LeftWrist", "RightWrist")}/end`),
  },
  (() => {
    const n = (side: Side) => ({ collar: `${side[0]}clavicle`, upper: `${side[0]}humerus`, fore: `${side[0]}radius`, hand: `${side[0]}hand` });
    // CMU: T-pose whose lower back leans back 5.4°; the arms' rest frames are square to the world
    // (the lean taken back out of them), so the file's elbow hinge is where a plain swing puts it.
    return {
      name: "CMU (ASF-derived)",
      unit: 1 / 0.0254 / 0.45,
      rest: { "spine.flexion": -5.4, "side.UpperArm.twist": 5.4 },
      root: "6",
      joints: [
        { name: "root", parent: null, at: "hips", follows: "hips" },
        ...legs("root", (s) => [`${s[0]}hipjoint`, `${s[0]}femur`, `${s[0]}tibia`]),
        ...spineChain(["lowerback", "upperback", "thorax"], ["spine", "chest", "upperChest"], "root"),
        { name: "lowerneck", parent: "thorax", at: "neck", follows: "neck" },
        { name: "upperneck", parent: "lowerneck", at: { from: "neck", to: "head", t: 0.5 }, follows: "neck" },
        { name: "head", parent: "upperneck", at: "head", follows: "head", end: "topOfHead" },
        ...(["left", "right"] as const).flatMap((side): SourceJointSpec[] => {
          const x = n(side), c = side[0];
          return [
            { name: x.collar, parent: "thorax", at: `${side}Shoulder`, follows: `${side}Shoulder` },
            { name: x.upper, parent: x.collar, at: `${side}UpperArm`, follows: `${side}UpperArm` },
            { name: x.fore, parent: x.upper, at: `${side}LowerArm`, follows: `${side}LowerArm` },
            { name: `${c}wrist`, parent: x.fore, at: `${side}Hand`, follows: `${side}LowerArm`, twist: { dof: `${side}Hand.twist`, toward: `${side}MiddleProximal`, sign: 1 } },
            { name: x.hand, parent: `${c}wrist`, at: { from: `${side}Hand`, to: `${side}MiddleProximal`, t: 0.3 }, follows: `${side}Hand` },
            { name: `${c}fingers`, parent: x.hand, at: `${side}MiddleProximal`, follows: `${side}MiddleProximal`, end: `${side}MiddleTip` },
            { name: `${c}thumb`, parent: x.hand, at: `${side}ThumbProximal`, follows: `${side}ThumbProximal`, end: `${side}ThumbTip` },
          ];
        }),
      ],
      measure: { left: ["lhumerus", "lradius", "lwrist", "lhand", "lfingers"], right: ["rhumerus", "rradius", "rwrist", "rhand", "rfingers"] },
    } satisfies Convention;
  })(),
  (() => {
    const n = (side: Side) => ({ collar: `${side[0]}Collar`, upper: `${side[0]}Shldr`, fore: `${side[0]}ForeArm`, hand: `${side[0]}Hand` });
    return {
      name: "Poser",
      unit: 1 / 2.62,
      rest: {},
      root: "6",
      joints: [
        { name: "hip", parent: null, at: "hips", follows: "hips" },
        ...legs("hip", (s) => [`${s[0]}Thigh`, `${s[0]}Shin`, `${s[0]}Foot`]),
        ...spineChain(["abdomen", "chest"], ["spine", "upperChest"], "hip"),
        { name: "neck", parent: "chest", at: "neck", follows: "neck" },
        { name: "head", parent: "neck", at: "head", follows: "head", end: "topOfHead" },
        ...arms("chest", n, (side) => fingers(side, `${side[0]}Hand`, (f, k) => `${side[0]}${f === "Little" ? "Pinky" : f === "Middle" ? "Mid" : f}${k}`)),
      ],
      measure: measureOf(n, (s) => `${s[0]}Mid1`),
    } satisfies Convention;
  })(),
  (() => {
    // DAZ Genesis: bend and twist joints along the upper arm and forearm, carpals in the palm.
    const P = (side: Side) => side[0];
    return {
      name: "DAZ Genesis",
      unit: 100,
      rest: { "side.UpperArm.swingUp": -45, "side.UpperArm.twist": 20 },
      root: "6",
      joints: [
        { name: "hip", parent: null, at: "hips", follows: "hips" },
        { name: "pelvis", parent: "hip", at: "hips", follows: "hips" },
        ...legs("pelvis", (s) => [`${s[0]}ThighBend`, `${s[0]}Shin`, `${s[0]}Foot`]),
        { name: "abdomenLower", parent: "hip", at: "spine", follows: "spine" },
        { name: "abdomenUpper", parent: "abdomenLower", at: { from: "spine", to: "chest", t: 0.5 }, follows: "spine" },
        { name: "chestLower", parent: "abdomenUpper", at: "chest", follows: "chest" },
        { name: "chestUpper", parent: "chestLower", at: "upperChest", follows: "upperChest" },
        { name: "neckLower", parent: "chestUpper", at: "neck", follows: "neck" },
        { name: "neckUpper", parent: "neckLower", at: { from: "neck", to: "head", t: 0.5 }, follows: "neck" },
        { name: "head", parent: "neckUpper", at: "head", follows: "head", end: "topOfHead" },
        ...(["left", "right"] as const).flatMap((side): SourceJointSpec[] => {
          const c = P(side);
          return [
            { name: `${c}Collar`, parent: "chestUpper", at: `${side}Shoulder`, follows: `${side}Shoulder` },
            { name: `${c}ShldrBend`, parent: `${c}Collar`, at: `${side}UpperArm`, follows: `${side}UpperArm`, twist: { dof: `${side}UpperArm.twist`, toward: `${side}LowerArm`, sign: -1 } },
            { name: `${c}ShldrTwist`, parent: `${c}ShldrBend`, at: { from: `${side}UpperArm`, to: `${side}LowerArm`, t: 0.5 }, follows: `${side}UpperArm` },
            { name: `${c}ForearmBend`, parent: `${c}ShldrTwist`, at: `${side}LowerArm`, follows: `${side}LowerArm` },
            { name: `${c}ForearmTwist`, parent: `${c}ForearmBend`, at: { from: `${side}LowerArm`, to: `${side}Hand`, t: 0.5 }, follows: `${side}LowerArm`, twist: { dof: `${side}Hand.twist`, toward: `${side}Hand`, sign: 1 } },
            { name: `${c}Hand`, parent: `${c}ForearmTwist`, at: `${side}Hand`, follows: `${side}Hand` },
            { name: `${c}Carpal1`, parent: `${c}Hand`, at: { from: `${side}Hand`, to: `${side}IndexProximal`, t: 0.3 }, follows: `${side}Hand` },
            { name: `${c}Carpal2`, parent: `${c}Hand`, at: { from: `${side}Hand`, to: `${side}RingProximal`, t: 0.3 }, follows: `${side}Hand` },
            ...fingers(side, `${c}Hand`, (f, k) => `${c}${f === "Little" ? "Pinky" : f === "Middle" ? "Mid" : f}${k}`).map((j) =>
              /Index1|Mid1/.test(j.name) ? { ...j, parent: `${c}Carpal1` } : /Ring1|Pinky1/.test(j.name) ? { ...j, parent: `${c}Carpal2` } : j,
            ),
          ];
        }),
      ],
      measure: { left: ["lShldrBend", "lForearmBend", "lHand", "lHand", "lMid1"], right: ["rShldrBend", "rForearmBend", "rHand", "rHand", "rMid1"] },
    } satisfies Convention;
  })(),
  (() => {
    const n = (side: Side) => ({ collar: `Bip01 ${S(side, "L", "R")} Clavicle`, upper: `Bip01 ${S(side, "L", "R")} UpperArm`, fore: `Bip01 ${S(side, "L", "R")} Forearm`, hand: `Bip01 ${S(side, "L", "R")} Hand` });
    const finger = (side: Side) => (f: string, k: number) => `Bip01 ${S(side, "L", "R")} Finger${["Thumb", "Index", "Middle", "Ring", "Little"].indexOf(f)}${k === 1 ? "" : k - 1}`;
    return {
      name: "3ds Max Biped",
      unit: 1 / 0.0254,
      rest: {},
      root: "6",
      joints: [
        { name: "Bip01", parent: null, at: "hips", follows: "hips" },
        { name: "Bip01 Pelvis", parent: "Bip01", at: "hips", follows: "hips" },
        ...legs("Bip01 Pelvis", (s) => [`Bip01 ${S(s, "L", "R")} Thigh`, `Bip01 ${S(s, "L", "R")} Calf`, `Bip01 ${S(s, "L", "R")} Foot`]),
        ...spineChain(["Bip01 Spine", "Bip01 Spine1", "Bip01 Spine2", "Bip01 Neck"], ["spine", "chest", "upperChest", "neck"], "Bip01 Pelvis"),
        { name: "Bip01 Head", parent: "Bip01 Neck", at: "head", follows: "head", end: "topOfHead" },
        ...arms("Bip01 Neck", n, (side) => fingers(side, n(side).hand, finger(side))),
      ],
      measure: measureOf(n, (s) => `Bip01 ${S(s, "L", "R")} Finger2`),
    } satisfies Convention;
  })(),
  ...(["mixamorig:", ""] as const).map((p): Convention => ({
    name: p ? "Mixamo (mixamorig:)" : "Mixamo (no prefix)",
    unit: 100,
    rest: p ? A_POSE : {},
    root: "6",
    joints: [
      { name: `${p}Hips`, parent: null, at: "hips", follows: "hips" },
      ...legs(`${p}Hips`, (s) => [`${p}${S(s, "Left", "Right")}UpLeg`, `${p}${S(s, "Left", "Right")}Leg`, `${p}${S(s, "Left", "Right")}Foot`]),
      ...spineChain([`${p}Spine`, `${p}Spine1`, `${p}Spine2`, `${p}Neck`, `${p}Head`], ["spine", "chest", "upperChest", "neck", "head"], `${p}Hips`),
      ...arms(`${p}Spine2`, mixamoNames(p), (side) => fingers(side, mixamoNames(p)(side).hand, mixamoFinger(p, side))),
    ],
    measure: measureOf(mixamoNames(p), (s) => mixamoFinger(p, s)("Middle", 1)),
  })),
  (() => {
    const n = (side: Side) => ({ collar: `${S(side, "Left", "Right")}Shoulder`, upper: `${S(side, "Left", "Right")}Arm`, fore: `${S(side, "Left", "Right")}ForeArm`, hand: `${S(side, "Left", "Right")}Hand` });
    const parts = ["Metacarpal", "Proximal", "Medial", "Distal"];
    const finger = (side: Side) => (f: string, k: number) => `${S(side, "Left", "Right")}Finger${["Thumb", "Index", "Middle", "Ring", "Little"].indexOf(f) + 1}${f === "Thumb" ? ["Metacarpal", "Proximal", "Distal"][k - 1] : parts[k]}`;
    return {
      name: "Rokoko",
      unit: 100,
      rest: {},
      root: "6",
      joints: [
        { name: "Hips", parent: null, at: "hips", follows: "hips" },
        ...legs("Hips", (s) => [`${S(s, "Left", "Right")}Thigh`, `${S(s, "Left", "Right")}Shin`, `${S(s, "Left", "Right")}Foot`]),
        { name: "Spine1", parent: "Hips", at: "spine", follows: "spine" },
        { name: "Spine2", parent: "Spine1", at: { from: "spine", to: "chest", t: 0.5 }, follows: "spine" },
        { name: "Spine3", parent: "Spine2", at: "chest", follows: "chest" },
        { name: "Spine4", parent: "Spine3", at: "upperChest", follows: "upperChest" },
        { name: "Neck", parent: "Spine4", at: "neck", follows: "neck" },
        { name: "Head", parent: "Neck", at: "head", follows: "head", end: "topOfHead" },
        ...arms("Spine4", n, (side) => fingers(side, n(side).hand, finger(side), { metacarpal: (f) => finger(side)(f, 0) })),
      ],
      measure: measureOf(n, (s) => `${S(s, "Left", "Right")}Finger3Proximal`),
    } satisfies Convention;
  })(),
  (() => {
    const n = (side: Side) => ({ collar: `${S(side, "Left", "Right")}Shoulder`, upper: `${S(side, "Left", "Right")}UpperArm`, fore: `${S(side, "Left", "Right")}ForeArm`, hand: `${S(side, "Left", "Right")}Hand` });
    const ord = ["First", "Second", "Third", "Fourth", "Fifth"];
    const finger = (side: Side) => (f: string, k: number) => `${S(side, "Left", "Right")}${ord[["Thumb", "Index", "Middle", "Ring", "Little"].indexOf(f)]}${f === "Thumb" ? ["MC", "PP", "DP"][k - 1] : ["MC", "PP", "MP", "DP"][k]}`;
    return {
      name: "Xsens MVN",
      unit: 100,
      rest: I_POSE,
      root: "3rot",
      joints: [
        { name: "Pelvis", parent: null, at: "hips", follows: "hips" },
        ...legs("Pelvis", (s) => [`${S(s, "Left", "Right")}UpperLeg`, `${S(s, "Left", "Right")}LowerLeg`, `${S(s, "Left", "Right")}Foot`]),
        { name: "L5", parent: "Pelvis", at: "spine", follows: "spine" },
        { name: "L3", parent: "L5", at: { from: "spine", to: "chest", t: 0.5 }, follows: "spine" },
        { name: "T12", parent: "L3", at: "chest", follows: "chest" },
        { name: "T8", parent: "T12", at: "upperChest", follows: "upperChest" },
        { name: "Neck", parent: "T8", at: "neck", follows: "neck" },
        { name: "Head", parent: "Neck", at: "head", follows: "head", end: "topOfHead" },
        ...arms("T8", n, (side) => fingers(side, n(side).hand, finger(side), { metacarpal: (f) => finger(side)(f, 0) })),
      ],
      measure: measureOf(n, (s) => `${S(s, "Left", "Right")}ThirdPP`),
    } satisfies Convention;
  })(),
  (() => {
    const n = (side: Side) => ({ collar: `clavicle_${side[0]}`, upper: `upperarm_${side[0]}`, fore: `lowerarm_${side[0]}`, hand: `hand_${side[0]}` });
    const finger = (side: Side) => (f: string, k: number) => `${f === "Little" ? "pinky" : f.toLowerCase()}_0${k}_${side[0]}`;
    return {
      name: "Unreal",
      unit: 100,
      // An A-pose whose upper arms are also turned 25° about themselves at rest.
      rest: { ...A_POSE, "side.UpperArm.twist": -25 },
      root: "3pos",
      joints: [
        { name: "root", parent: null, at: { at: "hips", plus: [0, -0.95, 0] }, follows: null },
        { name: "pelvis", parent: "root", at: "hips", follows: "hips" },
        ...legs("pelvis", (s) => [`thigh_${s[0]}`, `calf_${s[0]}`, `foot_${s[0]}`]),
        ...spineChain(["spine_01", "spine_02", "spine_03", "neck_01", "head"], ["spine", "chest", "upperChest", "neck", "head"], "pelvis"),
        ...arms("spine_03", n, (side) => [
          { name: `upperarm_twist_01_${side[0]}`, parent: `upperarm_${side[0]}`, at: { from: `${side}UpperArm`, to: `${side}LowerArm`, t: 0.5 }, follows: `${side}UpperArm`, twist: { dof: `${side}UpperArm.twist`, toward: `${side}LowerArm`, sign: -1 }, end: `${side}LowerArm` },
          { name: `lowerarm_twist_01_${side[0]}`, parent: `lowerarm_${side[0]}`, at: { from: `${side}LowerArm`, to: `${side}Hand`, t: 0.6 }, follows: `${side}LowerArm`, end: `${side}Hand` },
          ...fingers(side, `hand_${side[0]}`, finger(side)),
        ]),
      ],
      measure: measureOf(n, (s) => `middle_01_${s[0]}`),
    } satisfies Convention;
  })(),
];

const ORDERS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"] as const;

/** The rest pose of a convention as a model pose. */
export function restPose(model: BodyModel, convention: Convention): Pose {
  const pose = createPose(model);
  for (const [key, degrees] of Object.entries(convention.rest)) {
    const parts = key.split(".");
    const joints = parts[0] === "side" ? [`left${parts[1]}`, `right${parts[1]}`] : [parts[0]];
    const dof = parts[parts.length - 1];
    for (const name of joints) {
      const j = model.joints[model.jointIndex[name as BoneName]];
      const k = j.dofs.findIndex((d) => d.name === dof);
      if (k < 0) throw new Error(`no dof ${key}`);
      pose.angles[j.dofOffset + k] = (degrees * Math.PI) / 180;
    }
  }
  return pose;
}

/**
 * The convention's BVH of `clip` (model poses), with a rotation order per joint drawn from
 * `seed`. Six decimals of degrees and of file units.
 */
export function conventionBvh(model: BodyModel, convention: Convention, clip: MotionClip, seed: number): string {
  const fkData = createFkData(model);
  const snapshot = (pose: Pose) => {
    const fk = forwardKinematics(model, pose, fkData);
    return { rot: fk.worldRotation.map((q) => q.slice()), joints: fk.worldPosition.map((p) => p.slice()), landmarks: fk.landmarkPosition.map((p) => p.slice()) };
  };
  const rest = snapshot(restPose(model, convention));
  const frames = clip.frames.map(snapshot);
  const point = (snap: ReturnType<typeof snapshot>, name: string): Float64Array => {
    const j = model.jointIndex[name as BoneName];
    if (j !== undefined) return snap.joints[j];
    const l = model.landmarkIndex.get(name);
    if (l === undefined) throw new Error(`no joint or landmark ${name}`);
    return snap.landmarks[l];
  };
  const place = (p: Place): Float64Array => {
    if (typeof p === "string") return point(rest, p);
    if ("from" in p) {
      const a = point(rest, p.from), b = point(rest, p.to);
      return vec3(a[0] + p.t * (b[0] - a[0]), a[1] + p.t * (b[1] - a[1]), a[2] + p.t * (b[2] - a[2]));
    }
    const a = point(rest, p.at);
    return vec3(a[0] + p.plus[0], a[1] + p.plus[1], a[2] + p.plus[2]);
  };
  const joints = convention.joints;
  const index = new Map(joints.map((j, i) => [j.name, i]));
  const restPos = joints.map((j) => place(j.at));
  let state = seed >>> 0;
  const random = () => {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    return state / 2 ** 32;
  };
  const orders = joints.map(() => ORDERS[Math.floor(random() * ORDERS.length)]);
  const angleOf = (pose: Pose, key: string) => {
    const [joint, dof] = key.split(".");
    const j = model.joints[model.jointIndex[joint as BoneName]];
    return pose.angles[j.dofOffset + j.dofs.findIndex((d) => d.name === dof)];
  };
  // World rotation of every source joint at a frame.
  const worlds = (f: number): Float64Array[] => {
    const out: Float64Array[] = [];
    joints.forEach((j, i) => {
      const parent = j.parent === null ? -1 : index.get(j.parent)!;
      const w = quat();
      if (j.follows === null) w.set(parent < 0 ? [0, 0, 0, 1] : out[parent]);
      else {
        const b = model.jointIndex[j.follows];
        multiplyQuatConj(w, frames[f].rot[b], rest.rot[b]);
      }
      if (j.twist) {
        const axis = normalize3(vec3(), sub3(vec3(), place(j.twist.toward), restPos[i]));
        multiplyQuat(w, w, axisAngleQuat(quat(), axis, j.twist.sign * angleOf(clip.frames[f], j.twist.dof)));
      }
      out.push(w);
    });
    return out;
  };

  const u = convention.unit;
  const fmt = (v: number) => v.toFixed(6);
  const lines = ["HIERARCHY"];
  const channelsOf = (i: number): string[] => {
    const rot = orders[i].split("").map((a) => `${a}rotation`);
    if (i !== 0) return rot;
    if (convention.root === "6") return ["Xposition", "Yposition", "Zposition", ...rot];
    if (convention.root === "3pos") return ["Xposition", "Yposition", "Zposition"];
    return rot;
  };
  const write = (i: number, depth: number) => {
    const j = joints[i];
    const pad = "\t".repeat(depth);
    const parent = j.parent === null ? -1 : index.get(j.parent)!;
    const offset = parent < 0 ? [0, 0, 0] : [0, 1, 2].map((k) => (restPos[i][k] - restPos[parent][k]) * u);
    const channels = channelsOf(i);
    lines.push(`${pad}${parent < 0 ? "ROOT" : "JOINT"} ${j.name}`, `${pad}{`, `${pad}\tOFFSET ${offset.map(fmt).join(" ")}`, `${pad}\tCHANNELS ${channels.length} ${channels.join(" ")}`);
    joints.forEach((c, k) => c.parent === j.name && write(k, depth + 1));
    if (j.end !== undefined) {
      const e = place(j.end);
      lines.push(`${pad}\tEnd Site`, `${pad}\t{`, `${pad}\t\tOFFSET ${[0, 1, 2].map((k) => fmt((e[k] - restPos[i][k]) * u)).join(" ")}`, `${pad}\t}`);
    }
    lines.push(`${pad}}`);
  };
  write(0, 0);
  lines.push("MOTION", `Frames: ${clip.frames.length}`, `Frame Time: ${fmt(1 / clip.fps)}`);
  const euler = new Euler(), q3 = new Quaternion();
  const local = quat();
  const hips = model.jointIndex.hips;
  for (let f = 0; f < clip.frames.length; f++) {
    const w = worlds(f);
    const row: string[] = [];
    const visit = (i: number) => {
      const j = joints[i];
      const parent = j.parent === null ? -1 : index.get(j.parent)!;
      const channels = channelsOf(i);
      if (channels[0] === "Xposition") {
        // The root moves with the hips: its rest position plus the hips' displacement.
        const p = frames[f].joints[hips];
        row.push(...[0, 1, 2].map((k) => fmt((restPos[i][k] + p[k] - rest.joints[hips][k]) * u)));
      }
      if (channels.length > 3 || !channels[0].endsWith("position")) {
        if (parent < 0) local.set(w[i]);
        else multiplyConjQuat(local, w[parent], w[i]);
        q3.set(local[0], local[1], local[2], local[3]);
        euler.setFromQuaternion(q3, orders[i]);
        const byAxis = { X: euler.x, Y: euler.y, Z: euler.z } as const;
        for (const a of orders[i]) row.push(fmt((byAxis[a as "X" | "Y" | "Z"] * 180) / Math.PI));
      }
      joints.forEach((c, k) => c.parent === j.name && visit(k));
    };
    visit(0);
    lines.push(row.join(" "));
  }
  return `${lines.join("\n")}\n`;
}

/**
 * A smooth motion of `frames` frames: from pose A to pose B (drawn with `seed`, angles within a
 * third of each joint's range around its middle) by a raised cosine, with a slow sway of the
 * hips' position on top — what a capture of one movement looks like.
 */
export function smoothClip(model: BodyModel, seed: number, frames: number, fps = 30): MotionClip {
  let state = seed >>> 0;
  const random = () => {
    state = (Math.imul(state, 1664525) + 1013904223) >>> 0;
    return state / 2 ** 32;
  };
  const draw = () =>
    model.joints.flatMap((j) => j.dofs.map((d) => ((d.min + d.max) / 2 + ((random() - 0.5) * (d.max - d.min)) / 3) * 1));
  const a = draw(), b = draw();
  const out: Pose[] = [];
  for (let f = 0; f < frames; f++) {
    const s = 0.5 - 0.5 * Math.cos((Math.PI * f) / Math.max(1, frames - 1));
    const pose = createPose(model);
    for (let i = 0; i < a.length; i++) pose.angles[i] = a[i] + s * (b[i] - a[i]);
    pose.rootPosition.set([0.02 * Math.sin(f / 9), 0.95, 0.01 * f / frames]);
    out.push(pose);
  }
  return { fps, frames: out };
}
