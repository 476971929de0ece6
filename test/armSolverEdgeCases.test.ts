/** Unreachable, singular and hostile cases of the arm solve: reported, never NaN, never thrown. */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  type Pose,
  createArmIk,
  createArticulator,
  createPose,
  distance3,
  length3,
  recoverArm,
  solveArm,
  sub3,
  vec3,
} from "../src/core/index.ts";
import { articulatorArb, modeArb, poseArb, sideArb } from "./support/arbitraries.ts";
import { articulatorWorld, createRig, jointWorld } from "./support/rig.ts";

const rig = createRig();
const { model } = rig;

function allFinite(pose: Pose): boolean {
  return pose.angles.every(Number.isFinite) && pose.rootPosition.every(Number.isFinite) && pose.rootRotation.every(Number.isFinite);
}

describe("unreachable and singular targets", () => {
  it("a target beyond reach: status unreachable, the arm points at it, distance is what is left (seed 301)", () => {
    fc.assert(
      fc.property(poseArb(model), sideArb.chain((side) => articulatorArb(model, side).map((a) => ({ side, a }))), modeArb,
        fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })).filter((v) => length3(v) > 0.1),
        fc.double({ min: 1.2, max: 1e6, noNaN: true }),
        (pose, { side, a }, mode, direction, distance) => {
          const chain = rig.chains[side];
          const art = createArticulator(model, side, a);
          const ik = createArmIk(side, art, mode);
          const shoulder = jointWorld(rig, pose, chain.shoulder);
          const u = vec3(direction[0] / length3(direction), direction[1] / length3(direction), direction[2] / length3(direction));
          ik.target.set([shoulder[0] + u[0] * distance, shoulder[1] + u[1] * distance, shoulder[2] + u[2] * distance]);
          solveArm(model, chain, pose, rig.data, ik);
          expect(allFinite(pose)).toBe(true);
          expect(ik.status).toBe("unreachable");
          const hand = articulatorWorld(rig, pose, art);
          // The articulator lies on the shoulder → target line, and `distance` is the gap left.
          const toHand = sub3(vec3(), hand, shoulder);
          const along = toHand[0] * u[0] + toHand[1] * u[1] + toHand[2] * u[2];
          expect(length3(sub3(vec3(), toHand, vec3(u[0] * along, u[1] * along, u[2] * along)))).toBeLessThan(1e-9 * Math.max(1, distance));
          expect(Math.abs(distance3(hand, ik.target) - ik.distance)).toBeLessThan(1e-9 * Math.max(1, distance));
        }),
      { seed: 301, numRuns: 1000 },
    );
  });

  it("targets at the shoulder, inside the minimum reach, and on the singular directions give finite poses (seed 302)", () => {
    const special = fc.constantFrom(
      [0, 0, 0], [0, -1e-3, 0], [0, 1e-300, 0], [0, 0, -0.05], [0, -0.3, 0], [0, 0.3, 0], [0, -0.55, 0], [0, 0.55, 0], [0, 0, -0.5], [0, 0, -0.3], [1e-300, -0.5, 0], [0.05, 0, 0],
    );
    fc.assert(
      fc.property(poseArb(model), sideArb.chain((side) => articulatorArb(model, side).map((a) => ({ side, a }))), modeArb, special, fc.double({ min: -10, max: 10, noNaN: true }), (pose, { side, a }, mode, offset, elevation) => {
        const chain = rig.chains[side];
        const ik = createArmIk(side, createArticulator(model, side, a), mode);
        const shoulder = jointWorld(rig, pose, chain.shoulder);
        ik.target.set([shoulder[0] + offset[0], shoulder[1] + offset[1], shoulder[2] + offset[2]]);
        ik.elevation = elevation;
        solveArm(model, chain, pose, rig.data, ik);
        expect(allFinite(pose)).toBe(true);
        expect(Number.isFinite(ik.distance) && ik.aim.every(Number.isFinite)).toBe(true);
        if (ik.status === "ok") expect(distance3(articulatorWorld(rig, pose, ik.articulator), ik.target)).toBeLessThan(1e-9);
        recoverArm(model, chain, pose, rig.data, ik);
        expect(ik.target.every(Number.isFinite) && Number.isFinite(ik.elevation)).toBe(true);
      }),
      { seed: 302, numRuns: 2000 },
    );
  });

  it("a target too close for the elbow's range is reported with the gap left", () => {
    const pose = createPose(model);
    const chain = rig.chains.right;
    const ik = createArmIk("right", createArticulator(model, "right", "rightMiddleTip"));
    const shoulder = jointWorld(rig, pose, chain.shoulder);
    ik.target.set([shoulder[0], shoulder[1] - 0.02, shoulder[2] + 0.02]);
    solveArm(model, chain, pose, rig.data, ik);
    expect(ik.status).toBe("unreachable");
    expect(ik.distance).toBeGreaterThan(0.01);
    expect(pose.angles[model.joints[chain.elbow].dofOffset]).toBeCloseTo(chain.elbowMax, 12);
  });

  it("non-finite input is a programmer error naming the field", () => {
    const pose = createPose(model);
    const ik = createArmIk("right", createArticulator(model, "right", "rightIndexTip"));
    ik.target.set([Number.NaN, 0, 0]);
    expect(() => solveArm(model, rig.chains.right, pose, rig.data, ik)).toThrow(/^target:/);
    ik.target.set([0, 1, 0.3]);
    ik.elevation = Number.POSITIVE_INFINITY;
    expect(() => solveArm(model, rig.chains.right, pose, rig.data, ik)).toThrow(/^elevation:/);
    ik.elevation = 0;
    ik.wrist[1] = Number.NaN;
    expect(() => solveArm(model, rig.chains.right, pose, rig.data, ik)).toThrow(/^wrist:/);
  });

  it("an articulator off the arm's own hand is rejected naming the field", () => {
    expect(() => createArticulator(model, "right", "leftIndexTip")).toThrow(/^articulator: .*not on the right hand/);
    expect(() => createArticulator(model, "right", "nose")).toThrow(/^articulator:/);
    expect(() => createArticulator(model, "left", { joint: "rightHand", offset: [0, 0, 0] })).toThrow(/^articulator\.joint:/);
    expect(() => createArticulator(model, "left", { joint: "leftHand", offset: [0, Number.NaN, 0] })).toThrow(/^articulator\.offset:/);
  });
});

describe("the swing reference versus the paper's spherical one near the hanging arm", () => {
  it("a 2 mm hand move 1 mm from the vertical below the shoulder (elbow bent) moves the elbow far less with swing", () => {
    const moved = { swing: 0, spherical: 0 };
    for (const mode of ["swing", "spherical"] as const) {
      const pose = createPose(model);
      const chain = rig.chains.right;
      const ik = createArmIk("right", createArticulator(model, "right", { joint: "rightHand", offset: [0, 0, 0] }), mode);
      const shoulder = jointWorld(rig, pose, chain.shoulder);
      // The wrist 0.45 m below the shoulder, 1 mm off the vertical, then 2 mm across it.
      ik.target.set([shoulder[0] - 0.001, shoulder[1] - 0.45, shoulder[2]]);
      solveArm(model, chain, pose, rig.data, ik);
      const e0 = jointWorld(rig, pose, chain.elbow);
      ik.target.set([shoulder[0] + 0.001, shoulder[1] - 0.45, shoulder[2]]);
      solveArm(model, chain, pose, rig.data, ik);
      moved[mode] = distance3(jointWorld(rig, pose, chain.elbow), e0);
    }
    console.log(`elbow moved: swing ${(moved.swing * 1000).toFixed(2)} mm, spherical ${(moved.spherical * 1000).toFixed(1)} mm`);
    expect(moved.swing).toBeLessThan(0.003);
    expect(moved.spherical).toBeGreaterThan(0.05);
  });
});
