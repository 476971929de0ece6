import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  type AvoidanceReport,
  type Side,
  clonePose,
  createArmIk,
  createArticulator,
  createElevationIntervals,
  createLimitModel,
  createPose,
  forwardKinematics,
  solveArm,
  solveArmWithLimits,
  violations,
} from "../src/core/index.ts";
import { capsuleDepth, collisionModelOf, createCapsulePlacement, feasibleElevationOutside, penetrations, placeCapsules } from "../src/core/collision/index.ts";
import { articulatorArb, modeArb, poseArb, sideArb } from "./support/arbitraries.ts";
import { createRig } from "./support/rig.ts";

const rig = createRig();
const { model } = rig;
const collision = collisionModelOf(model);
const placement = createCapsulePlacement(collision);
const limitModel = createLimitModel(model);
const deg = Math.PI / 180;

/** Deepest upper-arm or forearm penetration of the torso, neck or head in `pose` (metres, by FK). */
function armDepth(pose: ReturnType<typeof createPose>, side: Side): number {
  forwardKinematics(model, pose, rig.data);
  placeCapsules(collision, rig.data, placement);
  const arm = collision.arms[side];
  let worst = 0;
  for (const i of [arm.upperArm, arm.forearm]) for (const j of collision.body) worst = Math.max(worst, capsuleDepth(collision, placement, i, j));
  return worst;
}

function distanceToSet(set: ReturnType<typeof createElevationIntervals>, e: number): number {
  let best = Infinity;
  for (let i = 0; i < set.count; i++) {
    for (const shift of [-2 * Math.PI, 0, 2 * Math.PI]) {
      const x = e + shift;
      best = Math.min(best, x < set.from[i] ? set.from[i] - x : x > set.to[i] ? x - set.to[i] : 0);
    }
  }
  return best;
}

const offset = fc.double({ min: -0.25, max: 0.25, noNaN: true });
const scenarioArb = fc
  .record({
    side: sideArb,
    mode: modeArb,
    torso: poseArb(model),
    body: fc.constantFrom("chin", "mouth", "sternum", "navel", "rightUpperChest", "leftUpperChest", "rightCheek", "forehead"),
    offset: fc.tuple(offset, offset, offset),
    elevation: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
    clamp: fc.boolean(),
  })
  .chain((s) => articulatorArb(model, s.side).map((articulator) => ({ ...s, articulator })));

describe("solve with collisions: avoid", () => {
  it("lands outside the body at the free elevation nearest the request, or says it cannot and how deep it stays (seed 166)", () => {
    const seen = { free: 0, penetrating: 0 };
    fc.assert(
      fc.property(scenarioArb, (s) => {
        const chain = rig.chains[s.side];
        const ik = createArmIk(s.side, createArticulator(model, s.side, s.articulator), s.mode);
        forwardKinematics(model, s.torso, rig.data);
        const p = rig.data.landmarkPosition[model.landmarkIndex.get(s.body)!];
        for (let k = 0; k < 3; k++) ik.target[k] = p[k] + s.offset[k];
        ik.elevation = s.elevation;
        const pose = clonePose(s.torso);
        const set = createElevationIntervals();
        const probe = clonePose(s.torso);
        const report: AvoidanceReport = { free: false, depth: -1 };
        const limits = s.clamp ? "clamp" : "off";
        const status = solveArmWithLimits(model, chain, pose, rig.data, ik, { limits, limitModel, collisions: "avoid", avoidance: report });
        if (!Number.isNaN(report.depth)) {
          const requestIk = createArmIk(s.side, ik.articulator, s.mode);
          requestIk.target.set(ik.target);
          requestIk.wrist.set(ik.wrist);
          feasibleElevationOutside(model, chain, probe, rig.data, requestIk, set, { limits: s.clamp, limitModel });
        }
        for (const v of pose.angles) expect(Number.isFinite(v)).toBe(true);
        if (report.free) {
          seen.free++;
          expect(armDepth(pose, s.side)).toBeLessThanOrEqual(1e-9);
          if (s.clamp) expect(violations(model, pose, limitModel).filter((v) => v.joint.startsWith(s.side) && !v.joint.endsWith("Shoulder"))).toEqual([]);
          // Nearest: no free elevation is closer to the request than the one used.
          const moved = Math.abs(Math.atan2(Math.sin(ik.elevation - s.elevation), Math.cos(ik.elevation - s.elevation)));
          expect(Math.abs(moved - distanceToSet(set, s.elevation))).toBeLessThanOrEqual(1e-12);
        } else if (!Number.isNaN(report.depth)) {
          seen.penetrating++;
          expect(set.count).toBe(0);
          expect(["penetrating", "unreachable"]).toContain(status);
          expect(report.depth).toBeGreaterThan(0);
          expect(Math.abs(armDepth(pose, s.side) - report.depth)).toBeLessThanOrEqual(1e-9);
          // Least deep: not deeper than at the requested elevation.
          const atRequest = clonePose(s.torso);
          const again = createArmIk(s.side, ik.articulator, s.mode);
          again.target.set(ik.target);
          again.wrist.set(ik.wrist);
          again.elevation = s.elevation;
          solveArm(model, chain, atRequest, rig.data, again);
          if (!s.clamp) expect(report.depth).toBeLessThanOrEqual(armDepth(atRequest, s.side) + 1e-12);
        }
      }),
      { seed: 166, numRuns: 300 },
    );
    expect(seen.free).toBeGreaterThan(100);
    expect(seen.penetrating).toBeGreaterThan(3);
    console.log(`avoid: ${seen.free} free, ${seen.penetrating} penetrating of 300`);
  });

  it("takes the forearm out of the torso for a target behind the back (the report is empty)", () => {
    const chain = rig.chains.right;
    const ik = createArmIk("right", createArticulator(model, "right", "rightIndexTip"));
    ik.target.set([-0.4, 0.85, -0.2]); // behind the back, to the right, at the waist
    ik.elevation = -40 * deg;
    const pose = createPose(model);
    solveArmWithLimits(model, chain, pose, rig.data, ik, { limits: "clamp", limitModel });
    const plain = penetrations(model, pose, rig.data).filter((p) => p.a === "rightForearm" || p.a === "rightUpperArm");
    expect(plain.length).toBeGreaterThan(0); // without avoidance the forearm goes through the body
    const report: AvoidanceReport = { free: false, depth: 0 };
    const status = solveArmWithLimits(model, chain, pose, rig.data, ik, { limits: "clamp", limitModel, collisions: "avoid", avoidance: report });
    expect(status).toBe("ok");
    expect(report.free).toBe(true);
    expect(penetrations(model, pose, rig.data)).toEqual([]);
    console.log(`behind the back: plain ${JSON.stringify(plain)}; avoid elevation ${(ik.elevation / deg).toFixed(2)}°`);
  });

  it("rejects an unknown collisions mode, naming the field", () => {
    const ik = createArmIk("right", createArticulator(model, "right", "rightIndexTip"));
    ik.target.set([-0.3, 1.2, 0.3]);
    expect(() => solveArmWithLimits(model, rig.chains.right, createPose(model), rig.data, ik, { collisions: "dodge" as "avoid" })).toThrow(/^collisions: /);
  });
});
