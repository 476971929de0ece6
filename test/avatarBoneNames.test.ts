/** Humanoid bones of a plain glTF found by name and, where names are ambiguous, by the hierarchy. */
import { Bone } from "three";
import { describe, expect, it } from "vitest";
import { boneForNodeName, findHumanoidBones } from "../src/formats/avatar/index.ts";

/** A chain of bones named `names`, each the child of the one before; returns the root and the bones. */
function chain(names: string[], under?: Bone): Bone[] {
  const bones = names.map((n) => Object.assign(new Bone(), { name: n }));
  bones.forEach((b, i) => (i === 0 ? under?.add(b) : bones[i - 1].add(b)));
  return bones;
}

function skeleton(spine: string[], arm: (side: "Left" | "Right") => string[]) {
  const centre = chain(spine);
  const upper = centre[centre.length - 3]; // arms hang off the bone below the neck
  const left = chain(arm("Left"), upper), right = chain(arm("Right"), upper);
  return { root: centre[0], centre, left, right };
}

describe("avatar bone names", () => {
  it("maps Mixamo, Unreal, VRoid and VRM spellings", () => {
    expect(boneForNodeName("mixamorig:LeftForeArm")).toBe("leftLowerArm");
    expect(boneForNodeName("LeftHandPinky2")).toBe("leftLittleIntermediate");
    expect(boneForNodeName("upperarm_r")).toBe("rightUpperArm");
    expect(boneForNodeName("spine_03")).toBe("upperChest");
    expect(boneForNodeName("index_01_l")).toBe("leftIndexProximal");
    expect(boneForNodeName("J_Bip_L_UpperArm")).toBe("leftUpperArm");
    expect(boneForNodeName("J_Bip_R_Thumb1")).toBe("rightThumbMetacarpal");
    expect(boneForNodeName("J_Bip_C_UpperChest")).toBe("upperChest");
    expect(boneForNodeName("leftLowerArm")).toBe("leftLowerArm");
    expect(boneForNodeName("hair_01")).toBeUndefined();
  });

  it("Mixamo's LeftShoulder above LeftArm is the collar", () => {
    const s = skeleton(["mixamorig:Hips", "mixamorig:Spine", "mixamorig:Spine1", "mixamorig:Spine2", "mixamorig:Neck", "mixamorig:Head"], (S) => [`mixamorig:${S}Shoulder`, `mixamorig:${S}Arm`, `mixamorig:${S}ForeArm`, `mixamorig:${S}Hand`]);
    const bones = findHumanoidBones(s.root);
    expect(bones.leftShoulder).toBe(s.left[0]);
    expect(bones.leftUpperArm).toBe(s.left[1]);
    expect(bones.rightLowerArm).toBe(s.right[2]);
  });

  it("a Biovision LeftShoulder under a LeftCollar is the upper arm: the hierarchy decides", () => {
    const s = skeleton(["Hips", "Chest", "Chest2", "Neck", "Head"], (S) => [`${S}Collar`, `${S}Shoulder`, `${S}Elbow`, `${S}Wrist`]);
    const bones = findHumanoidBones(s.root);
    expect(bones.leftShoulder).toBe(s.left[0]);
    expect(bones.leftUpperArm).toBe(s.left[1]);
    expect(bones.leftLowerArm).toBe(s.left[2]);
    expect(bones.leftHand).toBe(s.left[3]);
  });

  it("an arm without a collar under the upper chest: no shoulder bone", () => {
    const s = skeleton(["Hips", "Spine", "Chest", "Neck", "Head"], (S) => [`${S}UpperArm`, `${S}LowerArm`, `${S}Hand`]);
    const bones = findHumanoidBones(s.root);
    expect(bones.rightShoulder).toBeUndefined();
    expect(bones.rightUpperArm).toBe(s.right[0]);
  });

  it("spine bones with unknown names between hips and neck are numbered up from the hips", () => {
    const s = skeleton(["Hips", "torso_a", "torso_b", "Neck", "Head"], (S) => [`${S}Arm`, `${S}ForeArm`, `${S}Hand`]);
    const bones = findHumanoidBones(s.root);
    expect(bones.spine).toBe(s.centre[1]);
    expect(bones.chest).toBe(s.centre[2]);
    expect(bones.upperChest).toBeUndefined();
  });
});
