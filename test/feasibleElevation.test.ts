import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  type ElevationIntervals,
  type ElevationMode,
  type LimitModel,
  type Pose,
  type ShoulderExcess,
  type Side,
  clonePose,
  createArmIk,
  createArticulator,
  createElevationIntervals,
  createLimitModel,
  feasibleElevation,
  rangeExcess,
  shoulderExcessOfPose,
  solveArm,
} from "../src/core/index.ts";
import { articulatorArb, modeArb, poseArb, sideArb } from "./support/arbitraries.ts";
import { articulatorWorld, createRig } from "./support/rig.ts";

const rig = createRig();
const { model } = rig;
const limits: LimitModel = createLimitModel(model);
const deg = Math.PI / 180;
const excess: ShoulderExcess = { cone: 0, twist: 0 };

/** Direct evaluation: are the arm's shoulder, elbow and wrist of `pose` inside their limits? */
function armWithinLimits(pose: Pose, side: Side): boolean {
  const c = rig.chains[side];
  shoulderExcessOfPose(limits.shoulder, model.joints[c.shoulder], pose.angles, excess);
  if (excess.cone > 0 || excess.twist !== 0) return false;
  for (const j of [c.elbow, c.wrist]) {
    const joint = model.joints[j];
    for (let k = 0; k < joint.dofs.length; k++) {
      const a = joint.dofOffset + k;
      if (rangeExcess(limits.ranges[limits.rangeOfAngle[a]], pose.angles[a]) !== 0) return false;
    }
  }
  return true;
}

function contains(set: ElevationIntervals, e: number): boolean {
  for (let i = 0; i < set.count; i++) if (e >= set.from[i] && e <= set.to[i]) return true;
  return false;
}

function nearEnd(set: ElevationIntervals, e: number, tolerance: number): boolean {
  for (let i = 0; i < set.count; i++) {
    if (Math.abs(e - set.from[i]) <= tolerance || Math.abs(e - set.to[i]) <= tolerance) return true;
  }
  return false;
}

interface Scenario {
  side: Side;
  mode: ElevationMode;
  pose: Pose;
  source: Pose;
  articulator: Parameters<typeof createArticulator>[2];
  wristOutside: boolean;
}

const scenarioArb: fc.Arbitrary<Scenario> = fc
  .record({ side: sideArb, mode: modeArb, pose: poseArb(model), source: poseArb(model), wristOutside: fc.integer({ min: 0, max: 9 }).map((k) => k === 0) })
  .chain((s) => articulatorArb(model, s.side).map((articulator) => ({ ...s, articulator })));

/** Compares the analytic set with a 0.01° grid classified by solving and evaluating the pose. */
function compareWithGrid(s: Scenario): { mismatches: number; feasibleFraction: number; set: ElevationIntervals } {
  const art = createArticulator(model, s.side, s.articulator);
  const ik = createArmIk(s.side, art, s.mode);
  ik.target.set(articulatorWorld(rig, s.source, art));
  const wrist = model.joints[rig.chains[s.side].wrist].dofOffset;
  ik.wrist.set(s.source.angles.subarray(wrist, wrist + 3));
  if (s.wristOutside) ik.wrist[2] = 25 * deg; // deviation: radial 20° at most
  const pose = clonePose(s.pose);
  const set = createElevationIntervals();
  feasibleElevation(model, rig.chains[s.side], pose, rig.data, ik, set, limits);
  let mismatches = 0;
  let feasible = 0;
  const steps = 36000;
  for (let k = 0; k < steps; k++) {
    const e = (-180 + 0.01 * k) * deg;
    if (nearEnd(set, e, 1e-6)) continue;
    ik.elevation = e;
    solveArm(model, rig.chains[s.side], pose, rig.data, ik);
    const brute = armWithinLimits(pose, s.side);
    if (brute) feasible++;
    if (brute !== contains(set, e)) mismatches++;
  }
  return { mismatches, feasibleFraction: feasible / steps, set };
}

describe("feasible elevation", () => {
  it("agrees with a 0.01° brute-force grid except within 1e-6 rad of the interval ends (seed 61)", () => {
    let partial = 0;
    let arcs = 0;
    const runs = 120;
    fc.assert(
      fc.property(scenarioArb, (s) => {
        const r = compareWithGrid(s);
        if (r.feasibleFraction > 0 && r.feasibleFraction < 1) partial++;
        arcs += r.set.count;
        expect(r.mismatches).toBe(0);
        if (s.wristOutside) expect(r.set.count).toBe(0);
      }),
      { seed: 61, numRuns: runs },
    );
    // Not vacuous: most cases have both feasible and infeasible stretches.
    expect(partial).toBeGreaterThan(runs / 3);
    console.log(`grid comparison: ${partial} of ${runs} cases partly feasible, ${arcs} intervals`);
  });
});
