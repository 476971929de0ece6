/**
 * Issue 17: the live solveArm / recoverArm against the frozen pre-optimisation copy in
 * test/oracle/ — every output (the pose's angles, every IK field) within 1e-12 (radians, metres,
 * quaternion components) on seeded random requests: random full-body poses (torso, collar, both
 * arms, wrists, fingers, root; angles up to 10 % beyond their ranges), either arm, either
 * elevation reference, any hand landmark, reachable and unreachable targets, any elevation and
 * wrist, with and without FK run before. Each side keeps its own FkData across runs, so FK's memo
 * is exercised as in the app.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  type ArmIk,
  type ElevationMode,
  type Pose,
  type Side,
  copyArmIk,
  copyPose,
  createArmChain,
  createArmIk,
  createArticulator,
  createBodyModel,
  createFkData,
  createPose,
  forwardKinematics,
  handLandmarkNames,
  recoverArm,
  solveArm,
} from "../src/core/index.ts";
import { createOracleFkData, oracleForwardKinematics, oracleRecoverArm, oracleSolveArm } from "./oracle/index.ts";

const TOLERANCE = 1e-12;
const model = createBodyModel();
const chains = { right: createArmChain(model, "right"), left: createArmChain(model, "left") };
const landmarks = { right: handLandmarkNames(model, "right"), left: handLandmarkNames(model, "left") };
const liveData = createFkData(model);
const oracleData = createOracleFkData(model);
const scratchData = createFkData(model);

const unit = fc.double({ min: 0, max: 1, noNaN: true });
const unitVector = (n: number) => fc.array(unit, { minLength: n, maxLength: n });

interface Request {
  side: Side;
  mode: ElevationMode;
  landmark: number;
  angles: number[];
  rootRotation: number[];
  rootPosition: number[];
  /** Reachable: FK of the pose with these arm angles; else the shoulder plus `offset`. */
  reachable: boolean;
  armAngles: number[];
  offset: number[];
  elevation: number;
  wrist: number[];
  fkFirst: boolean;
}

const request: fc.Arbitrary<Request> = fc.record({
  side: fc.constantFrom<Side>("right", "left"),
  mode: fc.constantFrom<ElevationMode>("swing", "spherical"),
  landmark: fc.nat(),
  angles: unitVector(model.dofCount),
  rootRotation: unitVector(4),
  rootPosition: unitVector(3),
  reachable: fc.boolean(),
  armAngles: unitVector(7),
  offset: unitVector(3),
  elevation: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
  wrist: unitVector(3),
  fkFirst: fc.boolean(),
});

/** Maps u ∈ [0, 1] onto the DOF's range widened by `widen` of it on each side. */
function inRange(dofIndex: number, u: number, widen = 0.1): number {
  for (const j of model.joints) {
    const k = dofIndex - j.dofOffset;
    if (k >= 0 && k < j.dofs.length) {
      const { min, max } = j.dofs[k];
      const margin = widen * (max - min);
      return min - margin + (max - min + 2 * margin) * u;
    }
  }
  throw new Error(`no DOF ${dofIndex}`);
}

function makePose(r: Request): Pose {
  const pose = createPose(model);
  r.angles.forEach((u, i) => (pose.angles[i] = inRange(i, u)));
  const q = r.rootRotation.map((u) => 2 * u - 1);
  const n = Math.hypot(...q);
  if (n > 1e-3) pose.rootRotation.set(q.map((x) => x / n));
  pose.rootPosition.set(r.rootPosition.map((u) => 2 * u - 1));
  return pose;
}

/** The request's IK state: articulator, mode, target, elevation and wrist. */
function makeIk(r: Request, pose: Pose): ArmIk {
  const chain = chains[r.side];
  const name = landmarks[r.side][r.landmark % landmarks[r.side].length];
  const ik = createArmIk(r.side, createArticulator(model, r.side, name), r.mode);
  const wristOffset = model.joints[chain.wrist].dofOffset;
  r.wrist.forEach((u, k) => (ik.wrist[k] = inRange(wristOffset + k, u)));
  ik.elevation = r.elevation;
  const other = createPose(model);
  copyPose(other, pose);
  const arm = [chain.shoulder, chain.elbow, chain.wrist].flatMap((j) => model.joints[j].dofs.map((_, k) => model.joints[j].dofOffset + k));
  if (r.reachable) {
    arm.forEach((i, k) => (other.angles[i] = inRange(i, r.armAngles[k], 0))); // the elbow inside its range
    other.angles.set(ik.wrist, wristOffset); // made with the wrist the solve uses: reachable
    forwardKinematics(model, other, scratchData);
    ik.target.set(scratchData.landmarkPosition[model.landmarkIndex.get(name)!]);
  } else {
    forwardKinematics(model, other, scratchData);
    const s = scratchData.worldPosition[chain.shoulder];
    ik.target.set(r.offset.map((u, k) => s[k] + 2.4 * u - 1.2));
  }
  return ik;
}

const NUMERIC: readonly (keyof ArmIk)[] = ["elevation", "elbow", "phiS", "thetaS", "phiA", "thetaA", "distance", "elevationResidual"];

/** The largest difference between two (pose, IK) results; Infinity when a status differs. */
function difference(a: Pose, ia: ArmIk, b: Pose, ib: ArmIk): number {
  if (ia.status !== ib.status) return Infinity;
  let d = 0;
  const worst = (x: number, y: number) => {
    d = Math.max(d, x === y ? 0 : Math.abs(x - y));
    if (Number.isNaN(x) !== Number.isNaN(y)) d = Infinity;
  };
  for (let i = 0; i < a.angles.length; i++) worst(a.angles[i], b.angles[i]);
  for (const key of NUMERIC) worst(ia[key] as number, ib[key] as number);
  for (let k = 0; k < 3; k++) worst(ia.target[k], ib.target[k]);
  for (let k = 0; k < 3; k++) worst(ia.wrist[k], ib.wrist[k]);
  for (let k = 0; k < 4; k++) worst(ia.aim[k], ib.aim[k]);
  return d;
}

function bothSolve(r: Request, pose: Pose, ik: ArmIk, oraclePose: Pose, oracleIk: ArmIk): number {
  const chain = chains[r.side];
  if (r.fkFirst) {
    forwardKinematics(model, pose, liveData);
    oracleForwardKinematics(model, oraclePose, oracleData);
  }
  solveArm(model, chain, pose, liveData, ik);
  oracleSolveArm(model, chain, oraclePose, oracleData, oracleIk);
  return difference(pose, ik, oraclePose, oracleIk);
}

function bothRecover(r: Request, pose: Pose, ik: ArmIk, oraclePose: Pose, oracleIk: ArmIk): number {
  const chain = chains[r.side];
  if (r.fkFirst) {
    forwardKinematics(model, pose, liveData);
    oracleForwardKinematics(model, oraclePose, oracleData);
  }
  recoverArm(model, chain, pose, liveData, ik);
  oracleRecoverArm(model, chain, oraclePose, oracleData, oracleIk);
  return difference(pose, ik, oraclePose, oracleIk);
}

function twin(r: Request): { pose: Pose; ik: ArmIk; oraclePose: Pose; oracleIk: ArmIk } {
  const pose = makePose(r);
  const ik = makeIk(r, pose);
  const oraclePose = createPose(model);
  copyPose(oraclePose, pose);
  const oracleIk = copyArmIk(createArmIk(r.side, ik.articulator, r.mode), ik);
  return { pose, ik, oraclePose, oracleIk };
}

describe("solveArm / recoverArm against the frozen pre-optimisation oracle (test/oracle, issue 17)", () => {
  it(`solveArm agrees with the oracle within ${TOLERANCE} on random requests (seed 1701)`, () => {
    fc.assert(
      fc.property(request, (r) => {
        const t = twin(r);
        expect(bothSolve(r, t.pose, t.ik, t.oraclePose, t.oracleIk)).toBeLessThanOrEqual(TOLERANCE);
      }),
      { seed: 1701, numRuns: 3000 },
    );
  });

  it(`recoverArm agrees with the oracle within ${TOLERANCE} on random poses (seed 1702)`, () => {
    fc.assert(
      fc.property(request, (r) => {
        const t = twin(r);
        expect(bothRecover(r, t.pose, t.ik, t.oraclePose, t.oracleIk)).toBeLessThanOrEqual(TOLERANCE);
      }),
      { seed: 1702, numRuns: 3000 },
    );
  });

  it(`a session of edits — solves and recoveries carrying pose and IK state — agrees within ${TOLERANCE} (seed 1703)`, () => {
    const step = fc.record({ recover: fc.boolean(), request });
    fc.assert(
      fc.property(request, fc.array(step, { minLength: 1, maxLength: 20 }), (first, steps) => {
        const t = twin(first);
        for (const s of steps) {
          const r = { ...s.request, side: first.side, mode: first.mode, landmark: first.landmark };
          if (s.recover) {
            // An FK edit (a new pose, the IK state kept), then the recovery.
            const edited = makePose(r);
            copyPose(t.pose, edited);
            copyPose(t.oraclePose, edited);
            expect(bothRecover(r, t.pose, t.ik, t.oraclePose, t.oracleIk)).toBeLessThanOrEqual(TOLERANCE);
          } else {
            // An IK edit: a new target, elevation and wrist on the current pose and IK state.
            const next = makeIk(r, t.pose);
            for (const ik of [t.ik, t.oracleIk]) {
              ik.target.set(next.target);
              ik.wrist.set(next.wrist);
              ik.elevation = next.elevation;
            }
            expect(bothSolve(r, t.pose, t.ik, t.oraclePose, t.oracleIk)).toBeLessThanOrEqual(TOLERANCE);
          }
        }
      }),
      { seed: 1703, numRuns: 300 },
    );
  });
});

describe("the oracle test's requests (seed 1701)", () => {
  it("cover both outcomes of the solve: the FK-made targets all reachable, about half the rest not", () => {
    let unreachable = 0, missed = 0;
    const sample = fc.sample(request, { seed: 1701, numRuns: 1000 });
    for (const r of sample) {
      const t = twin(r);
      const status = solveArm(model, chains[r.side], t.pose, liveData, t.ik).status;
      if (status === "unreachable") unreachable++;
      if (status === "unreachable" && r.reachable) missed++;
    }
    // Measured: 517 of 1000 unreachable, every one from the random-offset half.
    expect(unreachable).toBe(517);
    expect(missed).toBe(0);
  });
});
