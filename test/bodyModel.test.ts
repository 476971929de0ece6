import { describe, expect, it } from "vitest";
import { BoneName, boneNames, createBodyModel, createFkData, createPose, forwardKinematics, handLandmarkNames, mirrorPose, clonePose, distance3 } from "../src/core/index.ts";

const model = createBodyModel();

describe("the body model", () => {
  it("has every VRM upper-body bone, parents before children", () => {
    expect(model.joints.map((j) => j.name).sort()).toEqual([...boneNames].sort());
    for (const j of model.joints) expect(j.parent).toBeLessThan(j.index);
    expect(model.joints[model.jointIndex[BoneName.leftShoulder]].parent).toBe(model.jointIndex.upperChest);
  });

  it("gives the DOFs the issue names: spine 3, collar 3, shoulder 3, elbow 1, wrist 3, finger proximal 2", () => {
    const count = (n: BoneName) => model.joints[model.jointIndex[n]].dofs.length;
    for (const n of ["spine", "chest", "upperChest", "neck", "head", "leftShoulder", "rightUpperArm", "leftHand"] as const) expect(count(n)).toBe(3);
    expect(count("rightLowerArm")).toBe(1);
    expect(count("leftIndexProximal")).toBe(2);
    expect(count("leftIndexIntermediate")).toBe(1);
    expect(count("rightThumbMetacarpal")).toBeGreaterThanOrEqual(2);
  });

  it("is in proportion: upper arm 0.186 H, forearm 0.146 H, hand 0.108 H (Drillis & Contini), scaled by stature", () => {
    for (const H of [1.5, 1.75, 1.9]) {
      const m = createBodyModel({ stature: H });
      const data = forwardKinematics(m, createPose(m), createFkData(m));
      const p = (n: BoneName) => data.worldPosition[m.jointIndex[n]];
      expect(distance3(p("rightUpperArm"), p("rightLowerArm"))).toBeCloseTo(0.186 * H, 12);
      expect(distance3(p("rightLowerArm"), p("rightHand"))).toBeCloseTo(0.146 * H, 12);
      const tip = data.landmarkPosition[m.landmarkIndex.get("rightMiddleTip")!];
      expect(p("rightHand")[0] - tip[0]).toBeCloseTo(0.108 * H, 12); // the hand runs along −X at rest
      expect(data.landmarkPosition[m.landmarkIndex.get("chin")!][1]).toBeCloseTo(0.87 * H, 12);
    }
  });

  it("faces +Z with its left at +X and Y up", () => {
    const data = forwardKinematics(model, createPose(model), createFkData(model));
    expect(data.worldPosition[model.jointIndex.leftHand][0]).toBeGreaterThan(0.5);
    expect(data.landmarkPosition[model.landmarkIndex.get("nose")!][2]).toBeGreaterThan(0.05);
    expect(data.worldPosition[model.jointIndex.head][1]).toBeGreaterThan(data.worldPosition[model.jointIndex.hips][1]);
  });

  it("has the landmarks signs need, and every fingertip, pads, palm and back of each hand", () => {
    for (const name of ["mouth", "chin", "nose", "forehead", "leftTemple", "rightTemple", "leftCheek", "rightCheek", "sternum", "leftUpperChest", "rightUpperChest", "navel"]) {
      expect(model.landmarkIndex.has(name), name).toBe(true);
    }
    for (const side of ["left", "right"] as const) {
      const names = handLandmarkNames(model, side);
      for (const f of ["Thumb", "Index", "Middle", "Ring", "Little"]) expect(names).toContain(`${side}${f}Tip`);
      for (const n of ["ThumbPad", "Palm", "HandBack"]) expect(names).toContain(`${side}${n}`);
    }
  });

  it("mirrors: the mirror of a pose puts every joint at the reflected position", () => {
    const pose = createPose(model);
    pose.angles.forEach((_, i) => (pose.angles[i] = Math.sin(i * 12.9898) * 0.6));
    pose.rootPosition.set([0.3, 1, -0.2]);
    pose.rootRotation.set([0.1, 0.2, -0.05, Math.sqrt(1 - 0.01 - 0.04 - 0.0025)]);
    const a = forwardKinematics(model, pose, createFkData(model));
    const b = forwardKinematics(model, mirrorPose(model, pose, clonePose(pose)), createFkData(model));
    for (const j of model.joints) {
      const p = a.worldPosition[j.index], q = b.worldPosition[j.mirror];
      expect(distance3([-p[0], p[1], p[2]], q)).toBeLessThan(1e-12);
    }
  });

  it("rejects a stature it cannot model, naming the field", () => {
    expect(() => createBodyModel({ stature: Number.NaN })).toThrow(/^stature:/);
    expect(() => createBodyModel({ stature: 12 })).toThrow(/^stature:/);
  });
});
