import { describe, expect, it } from "vitest";
import { boneNames } from "../src/core/index.ts";
import { boneForBvhName, bvhExportName } from "../src/formats/bvh/bvhNames.ts";

describe("BVH joint names", () => {
  it("reads back every name it writes, and every VRM name", () => {
    for (const bone of boneNames) {
      expect(boneForBvhName(bvhExportName[bone])).toBe(bone);
      expect(boneForBvhName(bone)).toBe(bone);
    }
    expect(new Set(Object.values(bvhExportName)).size).toBe(boneNames.length);
  });

  it("knows the spellings of common motion-capture sets", () => {
    const cases: [string, string][] = [
      ["mixamorig:LeftForeArm", "leftLowerArm"],
      ["mixamorig:RightHandPinky2", "rightLittleIntermediate"],
      ["mixamorig:Spine1", "chest"],
      ["LowerBack", "spine"],
      ["LThumb", "leftThumbMetacarpal"],
      ["clavicle_r", "rightShoulder"],
      ["upperarm_l", "leftUpperArm"],
      ["lowerarm_r", "rightLowerArm"],
      ["index_02_l", "leftIndexIntermediate"],
      ["pelvis", "hips"],
      ["Bip01 L UpperArm", "leftUpperArm"],
      ["Bip01 R Forearm", "rightLowerArm"],
      ["DEF-hand.L", "leftHand"],
    ];
    for (const [name, bone] of cases) expect(boneForBvhName(name), name).toBe(bone);
    expect(boneForBvhName("LeftUpLeg")).toBeUndefined();
    expect(boneForBvhName("HeadTop_End")).toBeUndefined();
  });
});
