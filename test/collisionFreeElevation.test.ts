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
  forwardKinematics,
  solveArm,
} from "../src/core/index.ts";
import {
  capsuleDepth,
  collisionModelOf,
  createCapsulePlacement,
  articulatorCapsule,
  feasibleElevationOutside,
  placeCapsules,
} from "../src/core/collision/index.ts";
import { armWithinLimits, intervalsContain } from "./support/limits.ts";
import { articulatorArb, modeArb, poseArb, sideArb } from "./support/arbitraries.ts";
import { articulatorWorld, createRig } from "./support/rig.ts";

const rig = createRig();
const { model } = rig;
const collision = collisionModelOf(model);
const placement = createCapsulePlacement(collision);
const deg = Math.PI / 180;
const limitModel = createLimitModel(model);

function nearEnd(set: ElevationIntervals, e: number, tolerance: number): boolean {
  for (let i = 0; i < set.count; i++) {
    if (Math.abs(e - set.from[i]) <= tolerance || Math.abs(e - set.to[i]) <= tolerance) return true;
  }
  return false;
}

/** Brute force: the solved pose's upper arm or forearm capsule intersects a torso, neck or head capsule. */
function armInBody(pose: Pose, side: Side, hand: { excused: number } | null = null): boolean {
  forwardKinematics(model, pose, rig.data);
  placeCapsules(collision, rig.data, placement);
  const arm = collision.arms[side];
  const capsules = hand ? [arm.upperArm, arm.forearm, ...arm.hand].filter((i) => i !== hand.excused) : [arm.upperArm, arm.forearm];
  for (const i of capsules) for (const j of collision.body) if (capsuleDepth(collision, placement, i, j) > 0) return true;
  return false;
}

interface Scenario {
  side: Side;
  mode: "swing" | "spherical";
  torso: Pose;
  source: Pose;
  articulator: Parameters<typeof createArticulator>[2];
  nearBody: boolean;
  body: string;
  offset: [number, number, number];
}

const offset = fc.double({ min: -0.25, max: 0.25, noNaN: true });
const scenarioArb: fc.Arbitrary<Scenario> = fc
  .record({
    side: sideArb,
    mode: modeArb,
    torso: poseArb(model),
    source: poseArb(model),
    nearBody: fc.boolean(),
    body: fc.constantFrom("chin", "mouth", "sternum", "navel", "rightUpperChest", "leftUpperChest", "rightCheek", "forehead"),
    offset: fc.tuple(offset, offset, offset),
  })
  .chain((s) => articulatorArb(model, s.side).map((articulator) => ({ ...s, articulator })));

/** Every 0.01° of elevation classified by solving, FK and the capsule test, against the intervals. */
function compare(s: Scenario, limits: boolean, withHand = false, stepDeg = 0.01, requested = 0) {
  const art = createArticulator(model, s.side, s.articulator);
  const ik = createArmIk(s.side, art, s.mode);
  const chain = rig.chains[s.side];
  if (s.nearBody) {
    forwardKinematics(model, s.torso, rig.data);
    const p = rig.data.landmarkPosition[model.landmarkIndex.get(s.body)!];
    for (let k = 0; k < 3; k++) ik.target[k] = p[k] + s.offset[k];
  } else {
    const source = clonePose(s.torso);
    for (const j of [chain.shoulder, chain.elbow, chain.wrist]) {
      const o = model.joints[j].dofOffset;
      for (let k = 0; k < 3 && k < model.joints[j].dofs.length; k++) source.angles[o + k] = s.source.angles[o + k];
    }
    ik.target.set(articulatorWorld(rig, source, art));
  }
  const w = model.joints[chain.wrist].dofOffset;
  ik.wrist.set(s.source.angles.subarray(w, w + 3));
  const pose = clonePose(s.torso);
  const set = createElevationIntervals();
  const hand = withHand ? { excused: articulatorCapsule(collision, s.side, art) } : null;
  // With the hand, the request's own elevation (where the hand is placed by FK) is anywhere on the circle.
  ik.elevation = requested;
  feasibleElevationOutside(model, chain, pose, rig.data, ik, set, { limits, hand: hand ?? undefined });
  let mismatches = 0, free = 0, firstMismatch = Number.NaN, handOnly = 0;
  const steps = Math.round(360 / stepDeg);
  for (let k = 0; k < steps; k++) {
    const e = (-180 + stepDeg * k) * deg;
    if (nearEnd(set, e, 1e-6)) continue;
    ik.elevation = e;
    solveArm(model, chain, pose, rig.data, ik);
    const ok = !armInBody(pose, s.side, hand) && (!limits || armWithinLimits(rig, limitModel, pose, s.side));
    if (ok) free++;
    if (hand && !ok && !armInBody(pose, s.side)) handOnly++;
    if (ok !== intervalsContain(set, e)) {
      if (mismatches === 0) firstMismatch = e;
      mismatches++;
    }
  }
  return { mismatches, firstMismatch, freeFraction: free / steps, set, handOnly };
}

describe("collision-free elevation", () => {
  it("agrees with a 0.01° brute-force grid (solve, FK, capsule test) except within 1e-6 rad of the interval ends (seed 163)", () => {
    let partial = 0, intervals = 0;
    const runs = 24;
    fc.assert(
      fc.property(scenarioArb, (s) => {
        const r = compare(s, false);
        if (r.freeFraction > 0 && r.freeFraction < 1) partial++;
        intervals += r.set.count;
        expect(r.mismatches, `first at ${r.firstMismatch}`).toBe(0);
      }),
      { seed: 163, numRuns: runs },
    );
    expect(partial).toBeGreaterThan(runs / 3);
    console.log(`collision-free grid: ${partial} of ${runs} cases partly free, ${intervals} intervals`);
  });

  it("intersected with the joint limits, agrees with the grid classified by both (seed 164)", () => {
    let partial = 0;
    const runs = 12;
    fc.assert(
      fc.property(scenarioArb, (s) => {
        const r = compare(s, true);
        if (r.freeFraction > 0 && r.freeFraction < 1) partial++;
        expect(r.mismatches, `first at ${r.firstMismatch}`).toBe(0);
      }),
      { seed: 164, numRuns: runs },
    );
    expect(partial).toBeGreaterThan(runs / 4);
  });

  it("with the hand (palm and finger bones, the articulator's own capsule excused as on a contact), agrees with a 0.02° grid except within 1e-6 rad of the ends (seed 168)", () => {
    let partial = 0, handOnly = 0;
    const runs = 10;
    fc.assert(
      fc.property(scenarioArb, fc.integer({ min: -3141, max: 3141 }).map((m) => m / 1000), (s, requested) => {
        const r = compare(s, false, true, 0.02, requested);
        if (r.freeFraction > 0 && r.freeFraction < 1) partial++;
        handOnly += r.handOnly;
        expect(r.mismatches, `first at ${r.firstMismatch}`).toBe(0);
      }),
      { seed: 168, numRuns: runs, endOnFailure: true },
    );
    expect(partial).toBeGreaterThan(runs / 3);
    expect(handOnly).toBeGreaterThan(1000); // grid points where only the hand is in the body: the hand check matters
    console.log(`collision-free grid with the hand: ${partial} of ${runs} cases partly free, ${handOnly} points blocked by the hand alone`);
  });
});
