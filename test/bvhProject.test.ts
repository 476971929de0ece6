import { describe, expect, it } from "vitest";
import { allKeys } from "../src/animation/index.ts";
import {
  angleBetweenQuat,
  clonePose,
  createArmChain,
  createArmIk,
  createBodyModel,
  createFkData,
  distance3,
  forwardKinematics,
  maxAngleDifference,
  recoverArm,
  solveArm,
} from "../src/core/index.ts";
import { exportBvh } from "../src/formats/bvh/bvhExport.ts";
import { importBvh } from "../src/formats/bvh/bvhImport.ts";
import { parseBvh } from "../src/formats/bvh/bvhParse.ts";
import { clipFromProject, projectFromClip } from "../src/formats/bvh/projectClip.ts";
import { parseProject, serializeProject } from "../src/formats/projectDocument.ts";
import { randomClip } from "./support/interchange.ts";

const model = createBodyModel();

describe("BVH ↔ project", () => {
  const clip = randomClip(model, 51, 8);
  const project = projectFromClip(clip);

  it("a project exports, imports and saves back to the same poses (1e-6 rad, 1e-7 m)", () => {
    const bvh = exportBvh(model, clipFromProject(project));
    const imported = projectFromClip(importBvh(model, parseBvh(bvh)).clip);
    const reloaded = clipFromProject(parseProject(serializeProject(imported)));
    expect(reloaded.frames).toHaveLength(clip.frames.length);
    reloaded.frames.forEach((pose, f) => {
      expect(maxAngleDifference(pose, clip.frames[f])).toBeLessThan(1e-6);
      expect(distance3(pose.rootPosition, clip.frames[f].rootPosition)).toBeLessThan(1e-7);
      expect(angleBetweenQuat(pose.rootRotation, clip.frames[f].rootRotation)).toBeLessThan(1e-6);
    });
  });

  it("imported arm keys carry IK parameters recovered from the pose: the target is where the articulator is", () => {
    const fk = createFkData(model);
    const arms = allKeys(project.animation).filter((k) => k.arm !== null);
    expect(arms).toHaveLength(2 * clip.frames.length);
    for (const key of arms) {
      const frame = Math.round(key.time * clip.fps);
      forwardKinematics(model, clip.frames[frame], fk);
      const tip = model.landmarkIndex.get(key.arm!.articulator.landmark!)!;
      expect(distance3(key.arm!.target, fk.landmarkPosition[tip])).toBeLessThan(1e-9);
    }
  });

  it("an imported arm's elbow elevation can be changed from its key with the hand staying on its target (1e-9 m)", () => {
    const imported = importBvh(model, parseBvh(exportBvh(model, clip))).clip;
    const keys = allKeys(projectFromClip(imported).animation).filter((k) => k.track === "rightArm");
    const chain = createArmChain(model, "right");
    const fk = createFkData(model);
    for (const key of keys) {
      const pose = clonePose(imported.frames[Math.round(key.time * clip.fps)]);
      const ik = createArmIk("right", key.arm!.articulator, key.arm!.mode);
      ik.target.set(key.arm!.target);
      ik.wrist.set(key.arm!.wrist);
      ik.elevation = key.arm!.elevation + 0.3;
      solveArm(model, chain, pose, fk, ik);
      expect(ik.status).toBe("ok"); // the elevation swings the elbow about the shoulder–target line: the reach is unchanged
      forwardKinematics(model, pose, fk);
      const tip = model.landmarkIndex.get(key.arm!.articulator.landmark!)!;
      expect(distance3(fk.landmarkPosition[tip], key.arm!.target)).toBeLessThan(1e-9);
      const back = recoverArm(model, chain, pose, fk, createArmIk("right", ik.articulator, ik.mode));
      const turn = 2 * Math.PI;
      const diff = back.elevation - ik.elevation;
      expect(Math.abs(diff - turn * Math.round(diff / turn))).toBeLessThan(1e-9);
    }
  });
});
