import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  type ElevationIntervals,
  type Pose,
  type Side,
  clonePose,
  createArmIk,
  createArticulator,
  createElevationIntervals,
  createLimitModel,
  distance3,
  feasibleElevationHoldingHand,
  forwardKinematics,
  angleBetweenQuat,
  solveArmHoldingHand,
} from "../src/core/index.ts";
import { articulatorArb, modeArb, poseArb, sideArb } from "./support/arbitraries.ts";
import { armWithinLimits, intervalsContain } from "./support/limits.ts";
import { articulatorWorld, createRig } from "./support/rig.ts";

const rig = createRig();
const { model } = rig;
const limits = createLimitModel(model);
const deg = Math.PI / 180;


const contains = intervalsContain;
const nearEnd = (set: ElevationIntervals, e: number) => {
  for (let i = 0; i < set.count; i++) if (Math.abs(e - set.from[i]) <= 1e-6 || Math.abs(e - set.to[i]) <= 1e-6) return true;
  return false;
};

/** The source pose with the arm's shoulder and elbow taken from `other`: the same body, another arm. */
function startPose(source: Pose, other: Pose, side: Side): Pose {
  const pose = clonePose(source);
  for (const j of [rig.chains[side].shoulder, rig.chains[side].elbow]) {
    const joint = model.joints[j];
    for (let k = 0; k < joint.dofs.length; k++) pose.angles[joint.dofOffset + k] = other.angles[joint.dofOffset + k];
  }
  return pose;
}

/**
 * The hand is held where `source` puts it. Its wrist angles are pulled 2 % inside their ranges:
 * fast-check likes range ends, and a hand held with the wrist exactly on a limit and the elbow
 * straight stays exactly on it at every elevation, where feasibility is a matter of rounding.
 */
const scenarioArb = fc
  .record({ side: sideArb, mode: modeArb, pose: poseArb(model), source: poseArb(model) })
  .map((s) => {
    const o = model.joints[rig.chains[s.side].wrist].dofOffset;
    for (let k = 0; k < 3; k++) s.source.angles[o + k] *= 0.98;
    return s;
  })
  .chain((s) => articulatorArb(model, s.side).map((articulator) => ({ ...s, articulator })));

describe("feasible elevation with the hand held in the world", () => {
  it("solveArmHoldingHand keeps the articulator on its target and the hand's world rotation at every elevation (seed 64)", () => {
    fc.assert(
      fc.property(scenarioArb, fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), (s, e) => {
        const art = createArticulator(model, s.side, s.articulator);
        const ik = createArmIk(s.side, art, s.mode);
        ik.target.set(articulatorWorld(rig, s.source, art));
        const hand = rig.data.worldRotation[rig.chains[s.side].wrist].slice();
        const pose = startPose(s.source, s.pose, s.side);
        ik.elevation = e;
        solveArmHoldingHand(model, rig.chains[s.side], pose, rig.data, ik, hand);
        expect(distance3(articulatorWorld(rig, pose, art), ik.target)).toBeLessThan(1e-9);
        forwardKinematics(model, pose, rig.data);
        expect(angleBetweenQuat(rig.data.worldRotation[rig.chains[s.side].wrist], hand)).toBeLessThan(1e-9);
      }),
      { seed: 64, numRuns: 300, endOnFailure: true },
    );
  });

  it("agrees with a 0.01° brute-force grid, wrist limits included, except within 1e-6 rad of the ends (seed 65)", () => {
    let partial = 0;
    const runs = 30;
    fc.assert(
      fc.property(scenarioArb, (s) => {
        const chain = rig.chains[s.side];
        const art = createArticulator(model, s.side, s.articulator);
        const ik = createArmIk(s.side, art, s.mode);
        ik.target.set(articulatorWorld(rig, s.source, art));
        const hand = rig.data.worldRotation[chain.wrist].slice();
        const pose = startPose(s.source, s.pose, s.side);
        const set = createElevationIntervals();
        feasibleElevationHoldingHand(model, chain, pose, rig.data, ik, hand, set, limits);
        let feasible = 0, mismatches = 0;
        for (let k = 0; k < 36000; k++) {
          const e = (-180 + 0.01 * k) * deg;
          if (nearEnd(set, e)) continue;
          ik.elevation = e;
          solveArmHoldingHand(model, chain, pose, rig.data, ik, hand);
          const brute = armWithinLimits(rig, limits, pose, s.side);
          if (brute) feasible++;
          if (brute !== contains(set, e)) mismatches++;
        }
        if (feasible > 0 && feasible < 36000) partial++;
        expect(mismatches).toBe(0);
      }),
      { seed: 65, numRuns: runs, endOnFailure: true },
    );
    expect(partial).toBeGreaterThan(runs / 4);
    console.log(`held hand: ${partial} of ${runs} cases partly feasible`);
  });
});
