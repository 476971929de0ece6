/**
 * Humanoid bones of a glTF without a VRM extension, found by name and, where names are
 * ambiguous, by the hierarchy. Names: Mixamo (`mixamorig:LeftArm`), Ready Player Me (Mixamo's
 * without the prefix), Unreal (`upperarm_l`), VRM's own (`leftUpperArm`), VRoid's exported
 * (`J_Bip_L_UpperArm`), and the motion-capture spellings `boneForBvhName` knows.
 *
 * Where the arm's names do not make a chain, the hierarchy decides it: a hand's parent is the lower arm, its parent the upper arm, and
 * the bone above that (if it is not a spine bone) the collar. So a Biovision-style `LeftShoulder`
 * under a `LeftCollar` becomes the upper arm, and Mixamo's `LeftShoulder` (the clavicle, with
 * `LeftArm` below it) stays the collar. Spine bones with unknown names between the hips and the
 * neck are numbered up from the hips (spine, chest, upperChest).
 */
import type { Object3D } from "three";
import { type BoneName, type Side, isBoneName } from "../../core/index.ts";
import { boneForBvhName } from "../bvh/bvhNames.ts";

/** Names VRoid Studio's glTF exports use: J_Bip_C_Hips, J_Bip_L_UpperArm, J_Bip_R_Index1, … */
function vroidBone(name: string): BoneName | undefined {
  const m = /^J_Bip_([CLR])_(\w+?)(\d)?$/.exec(name);
  if (!m) return undefined;
  const side = m[1] === "L" ? "left" : m[1] === "R" ? "right" : "";
  const part = m[2], k = m[3] ? Number(m[3]) : 0;
  const finger = /^(Thumb|Index|Middle|Ring|Little)$/.exec(part);
  if (finger && side && k >= 1 && k <= 3) {
    const parts = part === "Thumb" ? ["Metacarpal", "Proximal", "Distal"] : ["Proximal", "Intermediate", "Distal"];
    return `${side}${part}${parts[k - 1]}` as BoneName;
  }
  const candidate = side ? `${side}${part}` : part.charAt(0).toLowerCase() + part.slice(1);
  return isBoneName(candidate) ? candidate : undefined;
}

export function boneForNodeName(name: string): BoneName | undefined {
  return vroidBone(name) ?? boneForBvhName(name);
}

const CENTRE: readonly BoneName[] = ["hips", "spine", "chest", "upperChest", "neck", "head"];

/** Finds the model's bones under `root` by name and hierarchy; the first node of a name wins. */
export function findHumanoidBones(root: Object3D): Partial<Record<BoneName, Object3D>> {
  const bones: Partial<Record<BoneName, Object3D>> = {};
  root.traverse((node) => {
    const bone = boneForNodeName(node.name);
    if (bone !== undefined && bones[bone] === undefined) bones[bone] = node;
  });
  const isCentre = (node: Object3D | null) => node !== null && CENTRE.some((b) => bones[b] === node);
  for (const side of ["left", "right"] as Side[]) {
    const hand = bones[`${side}Hand`];
    if (!hand) continue;
    const named = [bones[`${side}Shoulder`], bones[`${side}UpperArm`], bones[`${side}LowerArm`], hand];
    if (named[1] && named[2] && above(named[2], hand) && above(named[1], named[2]) && (!named[0] || above(named[0], named[1]))) continue;
    const lower = hand.parent, upper = lower?.parent ?? null, collar = upper?.parent ?? null;
    if (!lower || !upper || isCentre(lower) || isCentre(upper)) continue;
    bones[`${side}LowerArm`] = lower;
    bones[`${side}UpperArm`] = upper;
    if (collar && !isCentre(collar)) bones[`${side}Shoulder`] = collar;
    else delete bones[`${side}Shoulder`];
  }
  // Spine bones without a known name: the ancestors of the neck (or head) below it, up from the hips.
  const top = bones.neck ?? bones.head;
  if (bones.hips && top) {
    const between: Object3D[] = [];
    for (let n = top.parent; n && n !== bones.hips; n = n.parent) between.unshift(n);
    if (between.length > 0 && !between.some((n) => n === bones.spine || n === bones.chest || n === bones.upperChest)) {
      (["spine", "chest", "upperChest"] as const).forEach((b, k) => {
        if (between[k]) bones[b] = between[k];
      });
    }
  }
  return bones;
}

/** Whether `a` is a proper ancestor of `b`. */
function above(a: Object3D, b: Object3D): boolean {
  for (let n = b.parent; n; n = n.parent) if (n === a) return true;
  return false;
}
