/**
 * The paper's Figure 2 scenario: solve with an index-fingertip articulator and a bent wrist, then
 * straighten the elbow by FK. IK after the FK edit must start from the pose on screen: solving
 * with the recovered parameters moves nothing. The paper's printed inversion formula, kept here
 * only to show it, would make the arm jump.
 */
import { describe, expect, it } from "vitest";
import {
  type ElevationMode,
  type Quat,
  clonePose,
  copyArmIk,
  createArmIk,
  createArticulator,
  createPose,
  distance3,
  maxAngleDifference,
  multiplyConjQuat,
  multiplyQuatConj,
  jointRotation,
  quat,
  recoverArm,
  rotationXQuat,
  rotationZQuat,
  setAngle,
  solveArm,
} from "../src/core/index.ts";
import { createOracle, distance } from "./support/threeOracle.ts";
import { articulatorWorld, createRig, jointWorld } from "./support/rig.ts";

const rig = createRig();
const { model } = rig;
const chain = rig.chains.right;
const deg = Math.PI / 180;

/** δ by the paper's printed inversion R_δ' = R_θa'⁻¹ R_φa'⁻¹ R_D⁻¹ M' R_θs'⁻¹ R_φs'⁻¹, in column form. */
function printedElevation(m: Quat, phiS: number, thetaS: number, phiA: number, thetaA: number): { delta: number; offAxis: number } {
  const r = quat();
  // Row-vector A·B·C is column-vector Cᵀ·Bᵀ·Aᵀ: R_x(φs)⁻¹ · R_z(θs)⁻¹ · M · R_x(φa)⁻¹ · R_z(θa)⁻¹.
  multiplyConjQuat(r, rotationZQuat(quat(), thetaS), m);
  multiplyConjQuat(r, rotationXQuat(quat(), phiS), r);
  multiplyQuatConj(r, r, rotationXQuat(quat(), phiA));
  multiplyQuatConj(r, r, rotationZQuat(quat(), thetaA));
  const [x, y, z, w] = r;
  const r00 = 1 - 2 * (y * y + z * z);
  const r02 = 2 * (x * z + y * w);
  // A pure rotation about y has no x or z component.
  return { delta: Math.atan2(r02, r00), offAxis: Math.hypot(x, z) };
}

function scenario(mode: ElevationMode) {
  const pose = createPose(model);
  const articulator = createArticulator(model, "right", "rightIndexTip");
  const ik = createArmIk("right", articulator, mode);
  const shoulder = jointWorld(rig, pose, chain.shoulder);
  ik.target.set([shoulder[0] + 0.05, shoulder[1] - 0.12, shoulder[2] + 0.42]); // ahead of the shoulder
  ik.wrist.set([20 * deg, 45 * deg, 10 * deg]); // a bent wrist
  ik.elevation = 25 * deg;
  solveArm(model, chain, pose, rig.data, ik);
  expect(ik.status).toBe("ok");
  // FK edit: straighten the elbow.
  setAngle(model, pose, "rightLowerArm", "flexion", 0);
  return { pose, ik, articulator };
}

describe("Figure 2: IK, then straighten the elbow by FK, then IK again", () => {
  for (const mode of ["swing", "spherical"] as const) {
    it(`with recovery the next solve moves nothing (${mode} elevation)`, () => {
      const { pose, ik, articulator } = scenario(mode);
      const before = clonePose(pose);
      const hand = articulatorWorld(rig, pose, articulator);
      const elbow = jointWorld(rig, pose, chain.elbow);
      recoverArm(model, chain, pose, rig.data, ik);
      solveArm(model, chain, pose, rig.data, ik);
      expect(maxAngleDifference(before, pose)).toBeLessThan(1e-9);
      expect(distance3(articulatorWorld(rig, pose, articulator), hand)).toBeLessThan(1e-9);
      expect(distance3(jointWorld(rig, pose, chain.elbow), elbow)).toBeLessThan(1e-9);
    });
  }

  it("without recovery (stale IK parameters) the arm jumps back to the old target", () => {
    const { pose, ik, articulator } = scenario("spherical");
    const hand = articulatorWorld(rig, pose, articulator);
    solveArm(model, chain, pose, rig.data, ik);
    expect(distance3(articulatorWorld(rig, pose, articulator), hand)).toBeGreaterThan(0.01);
  });

  it("the paper's printed inversion is not a y-rotation and makes the elbow jump", () => {
    const { pose, ik, articulator } = scenario("spherical");
    recoverArm(model, chain, pose, rig.data, ik);
    const elbow = jointWorld(rig, pose, chain.elbow);
    const hand = articulatorWorld(rig, pose, articulator);
    // M = K⁻¹ · q · G⁻¹ from the shoulder's rotation.
    const q = jointRotation(quat(), model.joints[chain.shoulder], pose.angles);
    const m = multiplyQuatConj(quat(), multiplyConjQuat(quat(), chain.canonical, q), chain.childToCanonical);
    const inversion = printedElevation(m, ik.phiS, ik.thetaS, ik.phiA, ik.thetaA);
    expect(inversion.offAxis).toBeGreaterThan(1e-3);
    const printed = -inversion.delta;
    expect(Math.abs(printed - ik.elevation)).toBeGreaterThan(1 * deg);

    const jumped = clonePose(pose);
    const ikPrinted = copyArmIk(createArmIk("right", articulator, "spherical"), ik);
    ikPrinted.elevation = printed;
    solveArm(model, chain, jumped, rig.data, ikPrinted);
    // The hand stays (every elevation keeps it), but the elbow jumps.
    expect(distance3(articulatorWorld(rig, jumped, articulator), hand)).toBeLessThan(1e-9);
    const jump = distance3(jointWorld(rig, jumped, chain.elbow), elbow);
    console.log(`printed inversion: off-axis part ${inversion.offAxis.toFixed(3)}, elevation off by ${((printed - ik.elevation) / deg).toFixed(2)}°, elbow jumps ${(jump * 1000).toFixed(1)} mm`);
    expect(jump).toBeGreaterThan(0.01);
    // Against an FK oracle outside the core (three.js Object3D): solving with the recovered
    // elevation leaves the elbow where it is, with the printed one it moves by the jump above.
    const oracle = createOracle(model);
    oracle.set(pose);
    const elbowBefore = oracle.point(chain.elbow);
    const kept = clonePose(pose);
    solveArm(model, chain, kept, rig.data, copyArmIk(createArmIk("right", articulator, "spherical"), ik));
    oracle.set(kept);
    expect(distance(oracle.point(chain.elbow), elbowBefore)).toBeLessThan(1e-12);
    oracle.set(jumped);
    expect(Math.abs(distance(oracle.point(chain.elbow), elbowBefore) - jump)).toBeLessThan(1e-12);
  });
});
