/**
 * The benchmark baselines are only worth comparing against if they are correct: the three.js
 * chain is the core's arm, CCD and DLS reach what they should, and the printed inversion is wrong
 * in the way the paper's note says while the core's recovery is exact.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  clonePose,
  createFkData,
  createPose,
  forwardKinematics,
  jointRotation,
  maxAngleDifference,
  quat,
  recoverArm,
  solveArm,
} from "../src/core/index.ts";
import { createDlsSolver } from "../bench/baselines/dampedLeastSquares.ts";
import { canonicalShoulder, printedDelta, recoverArmPrinted } from "../bench/baselines/printedInversion.ts";
import { createOracle, distance } from "./support/threeOracle.ts";
import { createThreeArmChain, setThreePose, setThreeTarget, setThreeWrist, threeError } from "../bench/baselines/threeArmChain.ts";
import { armFixture, poseSampler } from "../bench/fixtures.ts";
import { Vector3 } from "three";

const f = armFixture("right", "spherical");
const { model } = f;
const deg = Math.PI / 180;

function tipOf(pose: ReturnType<typeof createPose>): Float64Array {
  const data = createFkData(model);
  forwardKinematics(model, pose, data);
  return data.landmarkPosition[f.tipLandmark].slice();
}

describe("three.js arm chain", () => {
  it("puts the fingertip where the core's FK does, over random arm poses (seed 7; 1e-12 m)", () => {
    const chain = createThreeArmChain(model, "right", { iterations: 10 });
    const pose = createPose(model);
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 2 ** 30 }), (seed) => {
        poseSampler(model, seed, "right")(pose, "arm");
        setThreePose(model, chain, pose);
        const tip = tipOf(pose);
        const p = new Vector3().setFromMatrixPosition(chain.tip.matrixWorld);
        const e = new Vector3().setFromMatrixPosition(chain.effector.matrixWorld);
        expect(p.distanceTo(new Vector3(tip[0], tip[1], tip[2]))).toBeLessThan(1e-12);
        expect(e.distanceTo(p)).toBeLessThan(1e-12); // the effector sits on the fingertip
      }),
      { seed: 7, numRuns: 50 },
    );
  });

  it("CCD brings the fingertip to a nearby reachable target (within 1 mm with 100 iterations)", () => {
    const chain = createThreeArmChain(model, "right", { iterations: 100 });
    const start = createPose(model);
    start.angles[model.joints[f.chain.elbow].dofOffset] = 0.3;
    setThreePose(model, chain, start);
    const goal = clonePose(start);
    goal.angles[model.joints[f.chain.shoulder].dofOffset] = 30 * deg; // swing the arm forward
    goal.angles[model.joints[f.chain.elbow].dofOffset] = 60 * deg;
    const t = tipOf(goal);
    setThreeTarget(chain, t[0], t[1], t[2]);
    const before = threeError(chain);
    chain.solver.update();
    expect(before).toBeGreaterThan(0.05);
    expect(threeError(chain)).toBeLessThan(1e-3);
  });

  it("the wrist can be set and the effector follows the fingertip", () => {
    const chain = createThreeArmChain(model, "right", { iterations: 1 });
    const pose = createPose(model);
    const wrist = model.joints[f.chain.wrist];
    pose.angles.set([20 * deg, 40 * deg, -10 * deg], wrist.dofOffset);
    const q = quat();
    jointRotation(q, wrist, pose.angles);
    setThreeWrist(chain, q);
    const tip = tipOf(pose);
    const e = new Vector3().setFromMatrixPosition(chain.effector.matrixWorld);
    expect(e.distanceTo(new Vector3(tip[0], tip[1], tip[2]))).toBeLessThan(1e-12);
  });
});

describe("damped least squares baseline", () => {
  it("reaches a reachable target to 1e-9 m, and the pose it writes puts the core's fingertip there", () => {
    const dls = createDlsSolver(model, "right", createFkData(model));
    const goal = createPose(model);
    const arm = model.joints[f.chain.shoulder].dofOffset;
    goal.angles.set([40 * deg, -20 * deg, 10 * deg], arm);
    goal.angles[model.joints[f.chain.elbow].dofOffset] = 70 * deg;
    const t = tipOf(goal);
    const pose = createPose(model);
    pose.angles[model.joints[f.chain.elbow].dofOffset] = 0.3;
    dls.start(pose);
    const error = dls.solve(t[0], t[1], t[2]);
    expect(error).toBeLessThan(1e-9);
    expect(dls.iterations).toBeGreaterThan(1);
    dls.writePose(pose);
    const tip = tipOf(pose);
    expect(Math.hypot(tip[0] - t[0], tip[1] - t[1], tip[2] - t[2])).toBeLessThan(1e-9);
  });

  it("setWrist changes the held wrist: a target made with a bent wrist is reached after it", () => {
    const dls = createDlsSolver(model, "right", createFkData(model));
    const goal = createPose(model);
    goal.angles.set([30 * deg, 10 * deg, 0], model.joints[f.chain.shoulder].dofOffset);
    goal.angles[model.joints[f.chain.elbow].dofOffset] = 50 * deg;
    const wrist = [25 * deg, 50 * deg, -15 * deg];
    goal.angles.set(wrist, model.joints[f.chain.wrist].dofOffset);
    const t = tipOf(goal);
    const pose = createPose(model);
    pose.angles[model.joints[f.chain.elbow].dofOffset] = 0.3;
    dls.start(pose); // wrist straight
    dls.setWrist(wrist);
    expect(dls.solve(t[0], t[1], t[2])).toBeLessThan(1e-9);
    pose.angles.set(wrist, model.joints[f.chain.wrist].dofOffset);
    dls.writePose(pose);
    const tip = tipOf(pose);
    expect(Math.hypot(tip[0] - t[0], tip[1] - t[1], tip[2] - t[2])).toBeLessThan(1e-9);
  });

  it("keeps the elbow inside its range", () => {
    const dls = createDlsSolver(model, "right", createFkData(model), { maxIterations: 50 });
    const pose = createPose(model);
    dls.start(pose);
    const s = tipOf(pose);
    dls.solve(s[0] + 5, s[1], s[2]); // far out of reach: the arm straightens, the elbow stops at 0
    dls.writePose(pose);
    const elbow = pose.angles[model.joints[f.chain.elbow].dofOffset];
    const range = model.joints[f.chain.elbow].dofs[0];
    expect(elbow).toBeGreaterThanOrEqual(range.min);
    expect(elbow).toBeLessThanOrEqual(range.max);
  });
});

describe("the paper's printed inversion", () => {
  // An ordinary pose: arm forward and down, elbow and wrist bent, torso a little turned.
  function ordinaryPose() {
    const pose = createPose(model);
    pose.angles.set([35 * deg, 20 * deg, 25 * deg], model.joints[f.chain.shoulder].dofOffset);
    pose.angles[model.joints[f.chain.elbow].dofOffset] = 70 * deg;
    pose.angles.set([15 * deg, 30 * deg, 10 * deg], model.joints[f.chain.wrist].dofOffset);
    pose.angles[model.joints[model.jointIndex.chest].dofOffset + 2] = 8 * deg;
    return pose;
  }

  it("gives a δ more than 1e-3 rad from the true one, and solving with it moves the arm", () => {
    const pose = ordinaryPose();
    const ik = f.ik;
    recoverArm(model, f.chain, pose, f.data, ik);
    const trueElevation = ik.elevation;
    const m = canonicalShoulder(model, f.chain, pose, new Float64Array(4));
    const printed = -printedDelta(m, ik.phiS, ik.thetaS, ik.phiA, ik.thetaA);
    expect(Math.abs(printed - trueElevation)).toBeGreaterThan(1e-3);

    const moved = clonePose(pose);
    recoverArmPrinted(model, f.chain, moved, f.data, ik);
    solveArm(model, f.chain, moved, f.data, ik);
    expect(maxAngleDifference(moved, pose)).toBeGreaterThan(1e-3);
    // Measured by an FK oracle outside the core (three.js Object3D): the elbow moved, the hand did not.
    const oracle = createOracle(model);
    oracle.set(pose);
    const elbow = oracle.point(f.chain.elbow), hand = oracle.articulator(ik.articulator);
    oracle.set(moved);
    expect(distance(oracle.point(f.chain.elbow), elbow)).toBeGreaterThan(1e-3);
    expect(distance(oracle.articulator(ik.articulator), hand)).toBeLessThan(1e-12);
  });

  it("while elbowroom's recovered δ reproduces the pose within 1e-9 rad", () => {
    const pose = ordinaryPose();
    const before = clonePose(pose);
    recoverArm(model, f.chain, pose, f.data, f.ik);
    solveArm(model, f.chain, pose, f.data, f.ik);
    expect(maxAngleDifference(before, pose)).toBeLessThan(1e-9);
  });
});
