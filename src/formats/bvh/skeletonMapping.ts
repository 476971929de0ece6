/**
 * Which source joint drives which model bone, decided by names *and* by the hierarchy.
 *
 * Names alone are ambiguous across conventions: Mixamo's `LeftShoulder` is the clavicle, the
 * Biovision/MotionBuilder `LeftShoulder` (below `LeftCollar`) is the upper arm; CMU's `lwrist`
 * is a forearm-twist joint above `lhand`, Biovision's `LeftWrist` is the hand; Biped numbers
 * fingers from 0 (`Finger0` is the thumb), Rokoko from 1. So the structure decides and a name is
 * a hint:
 *
 * - **Hand**: on each side, the deepest hand-named joint (`hand`, `wrist`) above all that
 *   side's finger-named joints; without one, the joint where those fingers meet.
 * - **Arm chain**: the joints from the trunk (the ancestors of the head and of the other hand)
 *   down to the hand. Walking up from the hand, twist joints (`twist`, `roll`) and further
 *   hand-named joints are skipped; the next joints are the elbow (lowerArm), the upper arm and
 *   the collar (shoulder); any above them pass through. A twist joint below a mapped joint is
 *   that segment's: its world rotation (which carries the twist) drives the model bone.
 * - **Head and neck**: the head-named joint (else the end of the longest chain going up from the
 *   arm branch); the neck is the arm-branch joint if it is neck-named (3ds Max Biped hangs the
 *   clavicles off the neck), else the first joint above it toward the head.
 * - **Spine**: hips = the hips-named trunk joint (else the root). The joints from there to the
 *   arm branch map by name when there are at most three and their names rise in order
 *   (spine < chest < upperChest); otherwise by position: the first is the spine, the arm branch
 *   the upper chest, the middle one the chest (Xsens L5/L3/T12/T8, Rokoko Spine1…4, DAZ
 *   abdomenLower…chestUpper, UE5 spine_01…05).
 * - **Fingers**: each finger-named joint below the hand is one of the five (thumb, index,
 *   middle, ring, little; `Finger0…4`/`Finger1…5` by where the numbering starts, Xsens
 *   First…Fifth, CMU `fingers` = the middle), and a finger's joints map by depth: metacarpals of
 *   the four fingers are skipped, then proximal, intermediate, distal; the thumb's first three
 *   are metacarpal, proximal, distal.
 *
 * Each mapped bone carries the rule that placed it (`"name"` when the structure and the name
 * agree, `"structure"` when the structure decided, `"root"` for hips taken as the file's root).
 * Every input here is already bounded by the parser (joint count, name length).
 */
import { type BodyModel, BoneName, type Side } from "../../core/index.ts";
import { boneForBvhName, normaliseBvhName } from "./bvhNames.ts";

/** The hierarchy a mapping needs: names and parents (parents come before children). */
export interface SourceJoint {
  readonly name: string;
  readonly parent: number;
}

export type MappingRule = "name" | "structure" | "root";

export interface BoneMapping {
  /** The source joint that stands at the bone (its rest position). */
  readonly joint: string;
  /** The source joint whose world rotation drives the bone (a twist joint below `joint`, or `joint`). */
  readonly rotation: string;
  readonly rule: MappingRule;
  /** One line on why, e.g. "2nd joint above the hand; its name says leftShoulder". */
  readonly why: string;
}

export interface SkeletonMapping {
  /** Model joint index → source joint at it, −1 for none. */
  readonly positionOf: Int32Array;
  /** Model joint index → source joint whose world rotation drives it, −1 for none. */
  readonly rotationOf: Int32Array;
  readonly bones: Readonly<Partial<Record<BoneName, BoneMapping>>>;
  /** Source joints that drive nothing, in file order, each with why. */
  readonly ignored: readonly { readonly joint: string; readonly why: string }[];
}

type Finger = "Thumb" | "Index" | "Middle" | "Ring" | "Little";
const FINGERS: readonly Finger[] = ["Thumb", "Index", "Middle", "Ring", "Little"];
const FINGER_WORDS: Readonly<Record<string, Finger>> = {
  thumb: "Thumb", index: "Index", middle: "Middle", mid: "Middle", ring: "Ring", pinky: "Little", little: "Little",
  first: "Thumb", second: "Index", third: "Middle", fourth: "Ring", fifth: "Little",
};
const FINGER_RE = /^(left|right|l|r)(?:hand)?(thumb|index|middle|mid|ring|pinky|little|first|second|third|fourth|fifth|fingers|finger(\d))(.*)$/;
const METACARPAL_RE = /^(metacarpal|meta|mc|cmc|carpal|0)$/;

interface NameHint {
  readonly bone: BoneName | undefined;
  readonly twist: boolean;
  /** Finger identity from the name: a word, or a number whose base the structure decides. */
  readonly finger?: { readonly side: Side; readonly word?: Finger; readonly number?: number; readonly tail: string };
}

function sideOf(prefix: string): Side {
  return prefix.startsWith("l") ? "left" : "right";
}

/** What a joint's name says: its bone by name, whether it is a twist joint, its finger. */
export function nameHint(name: string): NameHint {
  const n = normaliseBvhName(name);
  const bone = boneForBvhName(name);
  const twist = /twist|roll/.test(n);
  const m = FINGER_RE.exec(n);
  if (m) {
    const side = sideOf(m[1]);
    if (m[2] === "fingers") return { bone, twist, finger: { side, word: "Middle", tail: m[4] } };
    if (m[3] !== undefined) return { bone, twist, finger: { side, number: Number(m[3]), tail: m[4] } };
    return { bone, twist, finger: { side, word: FINGER_WORDS[m[2]], tail: m[4] } };
  }
  // VRM names (leftIndexProximal) by their bone.
  const side = bone !== undefined && /^(left|right)/.test(bone) ? (bone.startsWith("left") ? "left" : "right") : undefined;
  const fingerBone = bone !== undefined ? /^(left|right)(Thumb|Index|Middle|Ring|Little)/.exec(bone) : null;
  if (side && fingerBone) return { bone, twist, finger: { side, word: fingerBone[2] as Finger, tail: "" } };
  return { bone, twist };
}

const ordinal = (k: number) => `${k}${k === 1 ? "st" : k === 2 ? "nd" : k === 3 ? "rd" : "th"}`;

export function mapSkeleton(model: BodyModel, joints: readonly SourceJoint[]): SkeletonMapping {
  const n = joints.length;
  const children: number[][] = joints.map(() => []);
  joints.forEach((j, s) => {
    if (j.parent >= 0) children[j.parent].push(s);
  });
  const depth = new Int32Array(n);
  joints.forEach((j, s) => {
    depth[s] = j.parent < 0 ? 0 : depth[j.parent] + 1;
  });
  const isAncestor = (a: number, s: number): boolean => {
    for (let k = joints[s].parent; k >= 0; k = joints[k].parent) if (k === a) return true;
    return false;
  };
  const ancestorsInclusive = (s: number): number[] => {
    const out: number[] = [];
    for (let k = s; k >= 0; k = joints[k].parent) out.push(k);
    return out;
  };
  const hints = joints.map((j) => nameHint(j.name));

  const positionOf = new Int32Array(model.joints.length).fill(-1);
  const rotationOf = new Int32Array(model.joints.length).fill(-1);
  const bones: Partial<Record<BoneName, BoneMapping>> = {};
  const why = new Map<number, string>();
  const assign = (bone: BoneName, s: number, structural: string, rotation = s): void => {
    const b = model.jointIndex[bone];
    if (positionOf[b] >= 0) return;
    why.delete(rotation);
    positionOf[b] = s;
    rotationOf[b] = rotation;
    const named = hints[s].bone;
    const rule: MappingRule = named === bone ? "name" : "structure";
    const note = named === bone || named === undefined ? structural : `${structural}; its name says ${named}`;
    bones[bone] = { joint: joints[s].name, rotation: joints[rotation].name, rule, why: note };
    void why;
  };

  // Hands: the deepest hand-named joint above all of that side's fingers.
  const hand: Partial<Record<Side, number>> = {};
  for (const side of ["left", "right"] as const) {
    const fingers = hints.flatMap((h, s) => (h.finger?.side === side ? [s] : []));
    const named = hints.flatMap((h, s) => (h.bone === `${side}Hand` && !h.finger ? [s] : []));
    const aboveAll = named.filter((s) => fingers.every((f) => isAncestor(s, f)));
    const pool = aboveAll.length > 0 ? aboveAll : named;
    if (pool.length > 0) {
      hand[side] = pool.reduce((a, b) => (depth[b] > depth[a] ? b : a));
    } else if (fingers.length > 0) {
      // Where the fingers meet: their deepest common ancestor.
      const common = fingers.map((f) => new Set(ancestorsInclusive(joints[f].parent))).reduce((a, b) => new Set([...a].filter((x) => b.has(x))));
      if (common.size > 0) hand[side] = [...common].reduce((a, b) => (depth[b] > depth[a] ? b : a));
    }
  }

  // The trunk: ancestors of the head and of the hands' meeting point.
  const headNamed = hints.findIndex((h) => h.bone === "head");
  const trunk = new Set<number>();
  if (headNamed >= 0) ancestorsInclusive(headNamed).forEach((s) => trunk.add(s));
  if (hand.left !== undefined && hand.right !== undefined) {
    const l = new Set(ancestorsInclusive(hand.left));
    for (const s of ancestorsInclusive(hand.right)) if (l.has(s)) trunk.add(s);
  }
  if (trunk.size === 0) hints.forEach((h, s) => (s === 0 || ["hips", "spine", "chest", "upperChest", "neck"].includes(h.bone ?? "")) && trunk.add(s));

  // Arm chains: trunk → hand; walking up from the hand, skip twist and further hand-named joints.
  let armBranch = -1;
  for (const side of ["left", "right"] as const) {
    const h = hand[side];
    if (h === undefined) continue;
    const chain: number[] = [];
    for (let k = joints[h].parent; k >= 0 && !trunk.has(k); k = joints[k].parent) chain.unshift(k);
    const top = chain.length > 0 ? joints[chain[0]].parent : joints[h].parent;
    if (top >= 0 && (armBranch < 0 || depth[top] > depth[armBranch])) armBranch = top;
    // Hand-named joints right above the hand (CMU's lwrist above lhand) are the same segment:
    // the topmost is where the forearm ends, the hand's own joint turns it.
    let wrist = h;
    for (let c = chain.length - 1; c >= 0 && hints[chain[c]].bone === `${side}Hand` && !hints[chain[c]].twist; c--) wrist = chain[c];
    assign(`${side}Hand`, wrist, hints[h].bone === `${side}Hand` ? `the hand: ${wrist === h ? "" : `from ${joints[wrist].name}, turned by `}the deepest hand-named joint above the fingers` : "the hand: where the fingers meet", h);
    const roles: BoneName[] = [`${side}LowerArm`, `${side}UpperArm`, `${side}Shoulder`];
    let role = 0;
    for (let c = chain.length - 1; c >= 0; c--) {
      const s = chain[c];
      if (hints[s].twist) {
        why.set(s, "twist joint: its rotation passes on");
        continue;
      }
      if (hints[s].bone === `${side}Hand`) {
        if (s !== wrist) why.set(s, `hand-named joint above the hand ${joints[h].name}: its rotation passes on`);
        continue;
      }
      // The twist joints right below the upper arm or collar belong to its segment: the deepest
      // one's world rotation carries the twist, which turns the next segment. (A forearm twist
      // only turns the hand, which takes it at the wrist: the elbow keeps its bend joint.)
      let rotation = s;
      for (let i = c + 1; role > 0 && i < chain.length && hints[chain[i]].twist; i++) rotation = chain[i];
      if (role < roles.length) assign(roles[role], s, `${ordinal(role + 1)} joint above the hand (not counting twist joints)`, rotation);
      else why.set(s, "above the collar in the arm chain: its rotation passes on");
      role++;
    }
  }

  // Head, neck, spine.
  let head = headNamed >= 0 && (armBranch < 0 || isAncestor(armBranch, headNamed)) ? headNamed : -1;
  if (head < 0 && armBranch >= 0) {
    // The end of the longest chain going up from the arm branch that is not an arm.
    const arms = new Set([hand.left, hand.right].filter((h): h is number => h !== undefined).flatMap((h) => ancestorsInclusive(h)));
    let best = -1;
    const visit = (s: number) => {
      if (arms.has(s) && s !== armBranch) return;
      if (s !== armBranch && (best < 0 || depth[s] > depth[best])) best = s;
      children[s].forEach(visit);
    };
    visit(armBranch);
    head = best;
  }
  if (head >= 0) assign("head", head, hints[head].bone === "head" ? "the head" : "end of the longest chain above the arm branch");
  let spineTop = armBranch;
  if (armBranch >= 0 && hints[armBranch].bone === "neck") {
    assign("neck", armBranch, "the arm branch, named as the neck");
    spineTop = joints[armBranch].parent;
  } else if (head >= 0 && armBranch >= 0) {
    const up: number[] = [];
    for (let k = joints[head].parent; k >= 0 && k !== armBranch; k = joints[k].parent) up.unshift(k);
    if (up.length > 0) assign("neck", up[0], "first joint above the arm branch toward the head");
  }

  const hipsNamed = hints.findIndex((h, s) => h.bone === "hips" && (spineTop < 0 || s === spineTop || isAncestor(s, spineTop)));
  const hips = hipsNamed >= 0 ? hipsNamed : 0;
  const hb = model.jointIndex.hips;
  positionOf[hb] = hips;
  rotationOf[hb] = hips;
  bones.hips = hipsNamed >= 0
    ? { joint: joints[hips].name, rotation: joints[hips].name, rule: "name", why: "hips-named joint of the trunk" }
    : { joint: joints[hips].name, rotation: joints[hips].name, rule: "root", why: "nothing is named hips: the file's root" };

  if (spineTop >= 0 && spineTop !== hips && isAncestor(hips, spineTop)) {
    const path: number[] = [];
    for (let k = spineTop; k !== hips; k = joints[k].parent) path.unshift(k);
    const spineBones: BoneName[] = [BoneName.spine, BoneName.chest, BoneName.upperChest];
    const order = path.map((s) => spineBones.indexOf(hints[s].bone as BoneName));
    const byName = path.length <= 3 && order.every((o, i) => o >= 0 && (i === 0 || o > order[i - 1]));
    if (byName) path.forEach((s, i) => assign(spineBones[order[i]], s, `${ordinal(i + 1)} of ${path.length} joints from the hips to the arm branch`));
    else {
      const k = path.length;
      const picks: [BoneName, number][] = k === 1 ? [["chest", 0]] : k === 2 ? [["spine", 0], ["chest", 1]] : [["spine", 0], ["chest", Math.floor(k / 2)], ["upperChest", k - 1]];
      for (const [bone, i] of picks) assign(bone, path[i], `${ordinal(i + 1)} of ${k} joints from the hips to the arm branch`);
    }
  }

  // Fingers.
  for (const side of ["left", "right"] as const) {
    const h = hand[side];
    if (h === undefined) continue;
    const below = hints.flatMap((hint, s) => (hint.finger?.side === side && isAncestor(h, s) ? [s] : []));
    const zeroBased = below.some((s) => hints[s].finger!.number === 0);
    const groups = new Map<Finger, number[]>();
    for (const s of below) {
      const f = hints[s].finger!;
      const finger = f.word ?? FINGERS[f.number! - (zeroBased ? 0 : 1)];
      if (finger === undefined) continue;
      const list = groups.get(finger) ?? [];
      list.push(s);
      groups.set(finger, list);
    }
    for (const [finger, list] of groups) {
      list.sort((a, b) => depth[a] - depth[b]);
      const kept = finger === "Thumb" ? list : list.filter((s) => !METACARPAL_RE.test(phalanxTail(hints[s].finger!)));
      const parts = finger === "Thumb" ? ["Metacarpal", "Proximal", "Distal"] : ["Proximal", "Intermediate", "Distal"];
      const numbering = hints[list[0]].finger!.number !== undefined ? `; numbered from ${zeroBased ? 0 : 1} as Finger0 is ${zeroBased ? "" : "not "}in the file` : "";
      kept.forEach((s, i) => {
        if (i < parts.length) assign(`${side}${finger}${parts[i]}` as BoneName, s, `${finger.toLowerCase()}, ${ordinal(i + 1)} joint from the hand${numbering}`);
        else why.set(s, `beyond the ${finger.toLowerCase()}'s three joints`);
      });
      list.filter((s) => !kept.includes(s)).forEach((s) => why.set(s, `${finger.toLowerCase()} metacarpal: its rotation passes on`));
    }
  }

  // Each mapped joint must lie below the one its model parent maps to.
  for (const joint of model.joints) {
    const s = positionOf[joint.index];
    if (s < 0 || joint.parent < 0) continue;
    let a = joint.parent;
    while (a >= 0 && positionOf[a] < 0) a = model.joints[a].parent;
    if (a >= 0 && !isAncestor(positionOf[a], s)) {
      why.set(s, `not below ${joints[positionOf[a]].name}, which ${model.joints[a].name} maps to`);
      positionOf[joint.index] = -1;
      rotationOf[joint.index] = -1;
      delete bones[joint.name];
    }
  }

  const used = new Set<number>();
  positionOf.forEach((s) => s >= 0 && used.add(s));
  rotationOf.forEach((s) => s >= 0 && used.add(s));
  const ignored = joints.flatMap((j, s) => (used.has(s) ? [] : [{ joint: j.name, why: why.get(s) ?? (trunk.has(s) ? "trunk joint the model lacks: its rotation passes on" : "not part of the upper body the model has") }]));
  return { positionOf, rotationOf, bones, ignored };
}

/** The part of a finger name after the finger that says which joint it is (digits or a word). */
function phalanxTail(f: NonNullable<NameHint["finger"]>): string {
  return f.tail.replace(/^0(?=\d)/, "").replace(/^[\s_]+/, "");
}
