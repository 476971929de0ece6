import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  type ElevationMode,
  type Pose,
  type Side,
  angleBetweenQuat,
  clonePose,
  createArmIk,
  createArticulator,
  createFkData,
  createPose,
  cross3,
  distance3,
  dot3,
  forwardKinematics,
  length3,
  mirrorPose,
  normalize3,
  recoverArm,
  solveArm,
  sub3,
  vec3,
} from "../src/core/index.ts";
import { anglesArb, articulatorArb, modeArb, poseArb, sideArb } from "./support/arbitraries.ts";
import { articulatorWorld, createRig, jointWorld } from "./support/rig.ts";

const rig = createRig();
const { model } = rig;
const deg = Math.PI / 180;

function armJoints(side: Side) {
  const c = rig.chains[side];
  return [c.shoulder, c.elbow, c.wrist];
}

/** Largest angle between the local rotations of the listed joints in two poses (radians). */
function rotationDifference(a: Pose, b: Pose, joints: number[]): number {
  const da = createFkData(model), db = createFkData(model);
  forwardKinematics(model, a, da);
  forwardKinematics(model, b, db);
  return Math.max(...joints.map((j) => angleBetweenQuat(da.localRotation[j], db.localRotation[j])));
}

/** A reachable scenario: the target is where `source`'s arm puts the articulator. */
const scenarioArb = fc.record({
  side: sideArb,
  mode: modeArb,
  source: poseArb(model),
  start: anglesArb(model, () => true),
  elevation: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
}).chain((s) => articulatorArb(model, s.side).map((articulator) => ({ ...s, articulator })));

function setup(s: { side: Side; mode: ElevationMode; source: Pose; articulator: Parameters<typeof createArticulator>[2] }) {
  const art = createArticulator(model, s.side, s.articulator);
  const ik = createArmIk(s.side, art, s.mode);
  const target = articulatorWorld(rig, s.source, art);
  const wristOffset = model.joints[rig.chains[s.side].wrist].dofOffset;
  ik.target.set(target);
  ik.wrist.set(s.source.angles.subarray(wristOffset, wristOffset + 3));
  return { art, ik, target };
}

describe("arm solve", () => {
  let worstReach = 0;

  // The README's figure: 1e-13 m is the measured worst (about 5e-15 m) with room for the
  // platform's libm, and far inside REACH_TOLERANCE (1e-9 m), which decides "ok".
  it("puts the articulator on any reachable target within 1e-13 m, both arms, both modes (seed 101)", () => {
    fc.assert(
      fc.property(scenarioArb, (s) => {
        const { art, ik, target } = setup(s);
        // Start from other arm angles, same torso and collar.
        const pose = clonePose(s.source);
        for (const j of armJoints(s.side)) {
          const jd = model.joints[j];
          for (let k = 0; k < jd.dofs.length; k++) pose.angles[jd.dofOffset + k] = s.start[jd.dofOffset + k];
        }
        ik.elevation = s.elevation;
        solveArm(model, rig.chains[s.side], pose, rig.data, ik);
        const error = distance3(articulatorWorld(rig, pose, art), target);
        worstReach = Math.max(worstReach, error);
        expect(ik.status).toBe("ok");
        expect(error).toBeLessThan(1e-13);
      }),
      { seed: 101, numRuns: 3000 },
    );
    console.log(`worst reach error over 3000 solves: ${worstReach.toExponential(2)} m`);
  });

  it("sweeping the elevation keeps articulator and shoulder fixed and moves the elbow on a circle about the shoulder–target axis (seed 102)", () => {
    fc.assert(
      fc.property(scenarioArb, fc.array(fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), { minLength: 3, maxLength: 8 }), (s, elevations) => {
        const { art, ik, target } = setup(s);
        const chain = rig.chains[s.side];
        const pose = clonePose(s.source);
        const shoulder = jointWorld(rig, pose, chain.shoulder);
        const axis = normalize3(vec3(), sub3(vec3(), target, shoulder));
        let radius = -1, along = 0;
        for (const e of elevations) {
          ik.elevation = e;
          solveArm(model, chain, pose, rig.data, ik);
          expect(distance3(articulatorWorld(rig, pose, art), target)).toBeLessThan(1e-9);
          expect(distance3(jointWorld(rig, pose, chain.shoulder), shoulder)).toBeLessThan(1e-12);
          const rel = sub3(vec3(), jointWorld(rig, pose, chain.elbow), shoulder);
          const a = dot3(rel, axis);
          const r = length3(cross3(vec3(), rel, axis));
          if (radius < 0) {
            radius = r;
            along = a;
          }
          expect(Math.abs(r - radius)).toBeLessThan(1e-9);
          expect(Math.abs(a - along)).toBeLessThan(1e-9);
        }
      }),
      { seed: 102, numRuns: 500 },
    );
  });

  it("positive elevation raises the elbow and swings it out, on both arms", () => {
    for (const side of ["left", "right"] as const) {
      const chain = rig.chains[side];
      const pose = createPose(model);
      const ik = createArmIk(side, createArticulator(model, side, `${side}MiddleTip`));
      const shoulder = jointWorld(rig, pose, chain.shoulder);
      ik.target.set([shoulder[0], shoulder[1] - 0.1, shoulder[2] + 0.35]); // ahead, a little low
      const elbowAt = (e: number) => {
        ik.elevation = e;
        solveArm(model, chain, pose, rig.data, ik);
        return jointWorld(rig, pose, chain.elbow);
      };
      const low = elbowAt(0), high = elbowAt(30 * deg);
      const outward = side === "left" ? 1 : -1;
      expect(high[1]).toBeGreaterThan(low[1] + 0.01);
      expect(outward * (high[0] - low[0])).toBeGreaterThan(0.01);
    }
  });

  it("mirrored requests give mirrored poses (seed 103)", () => {
    fc.assert(
      fc.property(scenarioArb, (s) => {
        const { ik } = setup(s);
        const other: Side = s.side === "left" ? "right" : "left";
        const mirroredArticulator = typeof s.articulator === "string"
          ? s.articulator.replace(s.side, other)
          : { joint: s.articulator.joint.replace(s.side, other), offset: [-s.articulator.offset[0], s.articulator.offset[1], s.articulator.offset[2]] };
        const ik2 = createArmIk(other, createArticulator(model, other, mirroredArticulator), s.mode);
        ik2.target.set([-ik.target[0], ik.target[1], ik.target[2]]);
        ik2.wrist.set(ik.wrist);
        ik.elevation = ik2.elevation = s.elevation;
        const pose = clonePose(s.source);
        const mirrored = mirrorPose(model, pose, clonePose(pose));
        solveArm(model, rig.chains[s.side], pose, rig.data, ik);
        solveArm(model, rig.chains[other], mirrored, rig.data, ik2);
        const back = mirrorPose(model, mirrored, clonePose(mirrored));
        expect(rotationDifference(pose, back, armJoints(s.side))).toBeLessThan(1e-9);
      }),
      { seed: 103, numRuns: 1000 },
    );
  });
});

describe("recovery", () => {
  // The README's figure: measured worst about 6e-14 rad.
  it("recover then solve returns the same joint rotations within 1e-12 rad, for any pose, articulator, arm and mode (seed 201)", () => {
    let worst = 0;
    fc.assert(
      fc.property(poseArb(model), sideArb, modeArb, sideArb.chain((side) => articulatorArb(model, side).map((a) => ({ side, a }))), (pose, _s, mode, { side, a }) => {
        const ik = createArmIk(side, createArticulator(model, side, a), mode);
        const chain = rig.chains[side];
        recoverArm(model, chain, pose, rig.data, ik);
        const before = clonePose(pose);
        solveArm(model, chain, pose, rig.data, ik);
        const diff = rotationDifference(before, pose, armJoints(side));
        worst = Math.max(worst, diff);
        expect(diff).toBeLessThan(1e-12);
        expect(ik.status).toBe("ok");
      }),
      { seed: 201, numRuns: 3000 },
    );
    console.log(`worst recover→solve rotation difference over 3000 poses: ${worst.toExponential(2)} rad`);
  });

  // (The recovery's own residual, true by construction, is no longer asserted: the independent
  // check is armInvariants.test.ts, "recover, then solve from a rest arm", by a three.js oracle.)

  it("the recovered target is the articulator's FK position (seed 203)", () => {
    fc.assert(
      fc.property(poseArb(model), sideArb.chain((side) => articulatorArb(model, side).map((a) => ({ side, a }))), (pose, { side, a }) => {
        const art = createArticulator(model, side, a);
        const ik = createArmIk(side, art);
        recoverArm(model, rig.chains[side], pose, rig.data, ik);
        expect(distance3(ik.target, articulatorWorld(rig, pose, art))).toBeLessThan(1e-12);
      }),
      { seed: 203, numRuns: 1000 },
    );
  });
});
