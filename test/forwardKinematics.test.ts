import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { createFkData, createPose, distance3, forwardKinematics, angleBetweenQuat, jointRotation, quat, rotateVec3, vec3, add3, multiplyQuat } from "../src/core/index.ts";
import { createRig } from "./support/rig.ts";
import { poseArb } from "./support/arbitraries.ts";
import { updateJoint, updateLandmarks } from "../src/core/forwardKinematics.ts";
import { createOracleFkData, oracleForwardKinematics } from "./oracle/index.ts";

const { model } = createRig();

describe("forward kinematics", () => {
  it("world_j = world_parent · T(offset_j) · R(q_j), checked joint by joint against a direct composition (seed 401)", () => {
    fc.assert(fc.property(poseArb(model), (pose) => {
      const data = forwardKinematics(model, pose, createFkData(model));
      for (const j of model.joints) {
        const q = jointRotation(quat(), j, pose.angles);
        if (j.parent < 0) {
          expect(distance3(data.worldPosition[j.index], pose.rootPosition)).toBe(0);
          expect(angleBetweenQuat(data.worldRotation[j.index], multiplyQuat(quat(), pose.rootRotation, q))).toBeLessThan(1e-12);
          continue;
        }
        const p = add3(vec3(), data.worldPosition[j.parent], rotateVec3(vec3(), data.worldRotation[j.parent], j.offset));
        expect(distance3(data.worldPosition[j.index], p)).toBeLessThan(1e-12);
        expect(angleBetweenQuat(data.worldRotation[j.index], multiplyQuat(quat(), data.worldRotation[j.parent], q))).toBeLessThan(1e-12);
      }
    }), { seed: 401, numRuns: 200 });
  });

  it("memoised local rotations never go stale: after any sequence of single-angle edits, FK equals FK on fresh data (seed 402)", () => {
    fc.assert(fc.property(poseArb(model), fc.array(fc.tuple(fc.nat(model.dofCount - 1), fc.double({ min: -3, max: 3, noNaN: true })), { minLength: 1, maxLength: 30 }), (pose, edits) => {
      const reused = createFkData(model);
      for (const [i, value] of edits) {
        pose.angles[i] = value;
        forwardKinematics(model, pose, reused);
      }
      const fresh = forwardKinematics(model, pose, createFkData(model));
      for (let j = 0; j < model.joints.length; j++) {
        expect(Array.from(reused.worldPosition[j])).toEqual(Array.from(fresh.worldPosition[j]));
        expect(Array.from(reused.worldRotation[j])).toEqual(Array.from(fresh.worldRotation[j]));
      }
    }), { seed: 402, numRuns: 200 });
  });

  it("the rest pose is the T-pose: every joint at the sum of its rest offsets", () => {
    const data = forwardKinematics(model, createPose(model), createFkData(model));
    for (const j of model.joints) {
      let expected = vec3();
      for (let k = j.index; k >= 0; k = model.joints[k].parent) expected = add3(expected, expected, model.joints[k].offset);
      expect(distance3(data.worldPosition[j.index], expected)).toBeLessThan(1e-15);
    }
  });
  it("FK's one written-out loop gives the pre-issue-17 FK's numbers bit for bit, and updateJoint joint by joint gives FK's (seed 403)", () => {
    // Every world rotation and position, Object.is (signed zeros too): the loop computes euler
    // joints over the layout's axis table, the oracle (test/oracle/) through jointRotation.
    const live = createFkData(model), single = createFkData(model), oracle = createOracleFkData(model);
    const same = (a: ArrayLike<number>, b: ArrayLike<number>) => Array.from(a).every((x, i) => Object.is(x, b[i]));
    fc.assert(fc.property(poseArb(model), (pose) => {
      forwardKinematics(model, pose, live);
      oracleForwardKinematics(model, pose, oracle);
      for (let j = 0; j < model.joints.length; j++) updateJoint(model, pose, single, j);
      updateLandmarks(model, single);
      for (let j = 0; j < model.joints.length; j++) {
        expect(same(live.worldRotation[j], oracle.worldRotation[j]) && same(live.worldPosition[j], oracle.worldPosition[j])).toBe(true);
        expect(same(single.worldRotation[j], live.worldRotation[j]) && same(single.worldPosition[j], live.worldPosition[j])).toBe(true);
      }
      expect(same(single.landmarkFlat, live.landmarkFlat)).toBe(true);
    }), { seed: 403, numRuns: 300 });
  });
});
