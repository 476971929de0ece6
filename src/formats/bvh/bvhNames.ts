/**
 * Joint names in BVH files. Export writes the Mixamo convention without its `mixamorig:` prefix
 * (Hips, Spine, Spine1, Spine2, Neck, Head, LeftShoulder, LeftArm, LeftForeArm, LeftHand,
 * LeftHandThumb1…3, LeftHandIndex1…3, …): Blender, MotionBuilder, Maya's HumanIK, Unity and
 * most retargeting tools map it automatically. Import also accepts the model's own VRM names and
 * the spellings of CMU, Poser/DAZ, 3ds Max Biped and Unreal exports (aliases below). A name is
 * only a hint: `skeletonMapping.ts` decides by the hierarchy where a name is ambiguous.
 */
import { BoneName, type Side } from "../../core/index.ts";

const FINGER_BVH = { Thumb: "Thumb", Index: "Index", Middle: "Middle", Ring: "Ring", Little: "Pinky" } as const;

function sideNames(side: Side): [BoneName, string][] {
  const S = side === "left" ? "Left" : "Right";
  const v = (suffix: string) => `${side}${suffix}` as BoneName;
  const out: [BoneName, string][] = [
    [v("Shoulder"), `${S}Shoulder`],
    [v("UpperArm"), `${S}Arm`],
    [v("LowerArm"), `${S}ForeArm`],
    [v("Hand"), `${S}Hand`],
    [v("ThumbMetacarpal"), `${S}HandThumb1`],
    [v("ThumbProximal"), `${S}HandThumb2`],
    [v("ThumbDistal"), `${S}HandThumb3`],
  ];
  for (const finger of ["Index", "Middle", "Ring", "Little"] as const) {
    const b = FINGER_BVH[finger];
    out.push([v(`${finger}Proximal`), `${S}Hand${b}1`], [v(`${finger}Intermediate`), `${S}Hand${b}2`], [v(`${finger}Distal`), `${S}Hand${b}3`]);
  }
  return out;
}

/** VRM bone name → the name export writes. */
export const bvhExportName: Readonly<Record<BoneName, string>> = Object.fromEntries([
  [BoneName.hips, "Hips"],
  [BoneName.spine, "Spine"],
  [BoneName.chest, "Spine1"],
  [BoneName.upperChest, "Spine2"],
  [BoneName.neck, "Neck"],
  [BoneName.head, "Head"],
  ...sideNames("left"),
  ...sideNames("right"),
]) as Record<BoneName, string>;

/** Other spellings seen in motion-capture sets, already normalised by `normaliseBvhName`. */
function aliases(): [string, BoneName][] {
  const out: [string, BoneName][] = [
    ["pelvis", "hips"],
    ["hip", "hips"],
    ["spine01", "spine"],
    ["spine02", "chest"],
    ["spine03", "upperChest"],
    ["lowerback", "spine"],
    ["chest", "chest"],
    ["upperchest", "upperChest"],
    ["chest2", "upperChest"],
    ["neck01", "neck"],
    // CMU (ASF-derived), Poser/DAZ
    ["upperback", "chest"],
    ["thorax", "upperChest"],
    ["lowerneck", "neck"],
    ["abdomen", "spine"],
  ];
  for (const side of ["left", "right"] as const) {
    const L = side === "left" ? "l" : "r";
    const v = (suffix: string) => `${side}${suffix}` as BoneName;
    for (const prefix of [side, L]) {
      out.push(
        [`${prefix}clavicle`, v("Shoulder")],
        [`${prefix}collar`, v("Shoulder")],
        [`${prefix}upperarm`, v("UpperArm")],
        [`${prefix}uparm`, v("UpperArm")],
        [`${prefix}shldr`, v("UpperArm")],
        [`${prefix}shldrbend`, v("UpperArm")],
        [`${prefix}lowarm`, v("LowerArm")],
        [`${prefix}forearmbend`, v("LowerArm")],
        [`${prefix}humerus`, v("UpperArm")],
        [`${prefix}lowerarm`, v("LowerArm")],
        [`${prefix}forearm`, v("LowerArm")],
        [`${prefix}elbow`, v("LowerArm")],
        [`${prefix}radius`, v("LowerArm")],
        [`${prefix}wrist`, v("Hand")],
        [`${prefix}hand`, v("Hand")],
        [`${prefix}thumb`, v("ThumbMetacarpal")],
      );
      for (const finger of ["Thumb", "Index", "Middle", "Ring", "Little"] as const) {
        const names = finger === "Little" ? ["pinky", "little"] : finger === "Middle" ? ["middle", "mid"] : [finger.toLowerCase()];
        const parts = finger === "Thumb" ? ["Metacarpal", "Proximal", "Distal"] : ["Proximal", "Intermediate", "Distal"];
        for (const n of names) {
          parts.forEach((part, k) => {
            out.push([`${prefix}${n}${k + 1}`, v(`${finger}${part}`)], [`${prefix}hand${n}${k + 1}`, v(`${finger}${part}`)]);
            out.push([`${prefix}${n}0${k + 1}`, v(`${finger}${part}`)]);
          });
        }
      }
    }
  }
  return out;
}

/**
 * A name reduced to what identifies the joint: namespace prefixes (`mixamorig:`, `Bip01 `) and
 * separators dropped, lower case, `_l`/`.L` suffixes turned into a side prefix.
 */
export function normaliseBvhName(name: string): string {
  let n = name.replace(/^.*[:|]/, "").replace(/^(bip0?1|bip|def|mixamorig)[\s_.-]*/i, "");
  const suffix = /[\s_.-]([lr])$/i.exec(n);
  if (suffix) n = suffix[1] + n.slice(0, -2);
  return n.replace(/[\s_.-]/g, "").toLowerCase();
}

const lookup = new Map<string, BoneName>();
for (const [bone, name] of Object.entries(bvhExportName)) lookup.set(normaliseBvhName(name), bone as BoneName);
for (const bone of Object.values(BoneName)) lookup.set(normaliseBvhName(bone), bone);
for (const [alias, bone] of aliases()) if (!lookup.has(alias)) lookup.set(alias, bone);

/** The model's bone a BVH joint name stands for, or undefined. */
export function boneForBvhName(name: string): BoneName | undefined {
  return lookup.get(normaliseBvhName(name));
}
