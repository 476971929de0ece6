/**
 * Invariants of the arm solve that no other test pinned (issue 14):
 * - the elbow-root choice: of the two elbow flexions that give the reach, `chooseElbow` takes
 *   the one nearest the current elbow (flip its `<` to `>` and the first property fails);
 * - tracking continuity: a small target step gives a small joint step, on either root;
 * - solve and recovery checked against an FK oracle built from three.js Object3D chains, not
 *   against the core's own FK or the recovery's own residual;
 * - the singular directions, placed through the collar frame so they are really hit.
 * Tolerances are stated per test; the bounds asserted are the worst values measured for the
 * seed, rounded up to the next power of ten or half-decade.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  type ArmChain,
  type ElevationMode,
  type Pose,
  type Side,
  angleBetweenQuat,
  chooseElbow,
  clonePose,
  createArmIk,
  createArticulator,
  createFkData,
  forwardKinematics,
  recoverArm,
  solveArm,
  vec3,
} from "../src/core/index.ts";
import { articulatorAtRest, canonicalToWorld, forearmVector, shoulderFrame } from "../src/core/armGeometry.ts";
import { articulatorArb, modeArb, poseArb, sideArb } from "./support/arbitraries.ts";
import { createRig } from "./support/rig.ts";
import { createOracle, distance } from "./support/threeOracle.ts";

const rig = createRig();
const { model } = rig;
const oracle = createOracle(model);

const caseArb = fc
  .record({ side: sideArb, mode: modeArb, pose: poseArb(model), gamma: fc.double({ min: 0, max: 1, noNaN: true }), elevation: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }) })
  .chain((s) => articulatorArb(model, s.side).map((articulator) => ({ ...s, articulator })));

/** b (the articulator from the elbow, canonical frame) for the pose's wrist, as the solve computes it. */
function forearm(side: Side, pose: Pose, articulator: Parameters<typeof createArticulator>[2]) {
  const chain = rig.chains[side];
  const ik = createArmIk(side, createArticulator(model, side, articulator));
  const wrist = model.joints[chain.wrist].dofOffset;
  ik.wrist.set(pose.angles.subarray(wrist, wrist + 3));
  const b = vec3();
  forearmVector(model, chain, pose, rig.data, ik, b);
  return { chain, ik, b };
}

/**
 * Every elbow flexion in the chain's range whose reach |A0(γ)| is d, found by a 4 000-step scan
 * of |A0(γ)| − d and bisection to rounding: independent of chooseElbow's closed form.
 */
function reachRoots(chain: ArmChain, b: Float64Array, d: number): number[] {
  const a = vec3();
  const f = (g: number) => Math.hypot(...articulatorAtRest(chain, b, g, a)) - d;
  const lo = chain.elbowMin, hi = chain.elbowMax, n = 4000;
  const roots: number[] = [];
  let g0 = lo, f0 = f(lo);
  for (let i = 1; i <= n; i++) {
    const g1 = lo + ((hi - lo) * i) / n, f1 = f(g1);
    if (f0 === 0) roots.push(g0);
    else if (f0 * f1 < 0) {
      let x0 = g0, x1 = g1, y0 = f0;
      for (let k = 0; k < 200 && x1 - x0 > 1e-15; k++) {
        const m = 0.5 * (x0 + x1), y = f(m);
        if (y * y0 <= 0) x1 = m;
        else {
          x0 = m;
          y0 = y;
        }
      }
      roots.push(0.5 * (x0 + x1));
    }
    g0 = g1;
    f0 = f1;
  }
  if (f0 === 0) roots.push(g0);
  return roots;
}

describe("the elbow-root choice (chooseElbow)", () => {
  it("starting near either of two roots returns that root, within 1e-12 rad (seed 1501)", () => {
    let twoRoots = 0, worst = 0;
    fc.assert(
      fc.property(caseArb, fc.double({ min: -0.45, max: 0.45, noNaN: true }), (s, nudge) => {
        // Nearer this root than the other: at most 45 % of the gap away, on either side.
        const { chain, b } = forearm(s.side, s.pose, s.articulator);
        const g = chain.elbowMin + s.gamma * (chain.elbowMax - chain.elbowMin);
        const d = Math.hypot(...articulatorAtRest(chain, b, g, vec3()));
        const roots = reachRoots(chain, b, d);
        if (roots.length !== 2 || roots[1] - roots[0] < 0.02) return;
        twoRoots++;
        const gap = roots[1] - roots[0];
        for (const r of roots) {
          const current = r + nudge * gap;
          const chosen = chooseElbow(chain, b, d, current);
          worst = Math.max(worst, Math.abs(chosen - r));
          expect(Math.abs(chosen - r), `roots ${roots.join(", ")}, start ${current}`).toBeLessThan(1e-12);
        }
      }),
      { seed: 1501, numRuns: 3000 },
    );
    console.log(`two roots in range in ${twoRoots} of 3000 cases; worst chosen-root error ${worst.toExponential(2)} rad`);
    // The property means something only if two roots come up often (about a quarter of requests).
    expect(twoRoots).toBeGreaterThan(300);
  });

  it("the full solve keeps the elbow on the root it starts near, on both roots (seed 1502)", () => {
    let cases = 0;
    fc.assert(
      fc.property(caseArb, (s) => {
        const { chain, ik, b } = forearm(s.side, s.pose, s.articulator);
        const g = chain.elbowMin + (0.02 + 0.96 * s.gamma) * (chain.elbowMax - chain.elbowMin);
        const d = Math.hypot(...articulatorAtRest(chain, b, g, vec3()));
        // Roots at a range end are ill-conditioned (acos near ±1): kept out of this one.
        const roots = reachRoots(chain, b, d);
        if (roots.length !== 2 || roots[1] - roots[0] < 0.02 || roots[0] < chain.elbowMin + 0.01 || roots[1] > chain.elbowMax - 0.01) return;
        cases++;
        // A target at distance d from the shoulder, in a random direction: the elbow's reach decides.
        const shoulder = vec3();
        shoulderFrame(model, chain, s.pose, rig.data, shoulder);
        const dir = [Math.cos(s.elevation), Math.sin(s.elevation) * 0.6, 0.8 * Math.sin(s.elevation) + 0.5];
        const n = Math.hypot(...dir);
        ik.mode = s.mode;
        ik.elevation = s.elevation;
        for (const r of roots) {
          const pose = clonePose(s.pose);
          ik.target.set([shoulder[0] + (d * dir[0]) / n, shoulder[1] + (d * dir[1]) / n, shoulder[2] + (d * dir[2]) / n]);
          // Started 30 % of the gap from this root, towards the other one.
          pose.angles[model.joints[chain.elbow].dofOffset] = r + 0.3 * (roots[1] - roots[0]) * (r === roots[0] ? 1 : -1);
          solveArm(model, chain, pose, rig.data, ik);
          expect(Math.abs(ik.elbow - r)).toBeLessThan(1e-9);
        }
      }),
      { seed: 1502, numRuns: 1500 },
    );
    expect(cases).toBeGreaterThan(150);
  });
});

/** Largest rotation between the local rotations of shoulder, elbow and wrist in two poses, radians. */
function armStep(chain: ArmChain, a: Pose, b: Pose): number {
  const da = createFkData(model), db = createFkData(model);
  forwardKinematics(model, a, da);
  forwardKinematics(model, b, db);
  return Math.max(...[chain.shoulder, chain.elbow, chain.wrist].map((j) => angleBetweenQuat(da.localRotation[j], db.localRotation[j])));
}

describe("tracking continuity", () => {
  it("a 10 µm target step moves the arm joints by at most TRACKING_BOUND rad per metre of step, on either root (seed 1503)", () => {
    const STEP = 1e-5;
    let worst = 0, cases = 0;
    fc.assert(
      fc.property(caseArb, fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })).filter((u) => Math.hypot(...u) > 0.1), (s, u) => {
        const { chain, ik, b } = forearm(s.side, s.pose, s.articulator);
        ik.mode = s.mode as ElevationMode;
        ik.elevation = s.elevation;
        // Well-conditioned requests only: an elbow root away from the range ends and from the other root.
        const g = chain.elbowMin + (0.15 + 0.7 * s.gamma) * (chain.elbowMax - chain.elbowMin);
        const d = Math.hypot(...articulatorAtRest(chain, b, g, vec3()));
        const roots = reachRoots(chain, b, d).filter((r) => r > chain.elbowMin + 0.1 && r < chain.elbowMax - 0.1);
        if (roots.length === 0 || (roots.length === 2 && roots[1] - roots[0] < 0.2)) return;
        // A target in the canonical "ahead and down" quadrant, away from both references' singular directions.
        const collar = shoulderFrame(model, chain, s.pose, rig.data, vec3());
        const shoulder = vec3();
        shoulderFrame(model, chain, s.pose, rig.data, shoulder);
        const target = canonicalToWorld(chain, collar, shoulder, [0.5 * d, 0.6 * d, 0.62 * d], vec3());
        const n = Math.hypot(...u);
        for (const r of roots) {
          cases++;
          const pose = clonePose(s.pose);
          pose.angles[model.joints[chain.elbow].dofOffset] = r;
          ik.target.set(target);
          solveArm(model, chain, pose, rig.data, ik);
          const before = clonePose(pose);
          ik.target.set([target[0] + (STEP * u[0]) / n, target[1] + (STEP * u[1]) / n, target[2] + (STEP * u[2]) / n]);
          solveArm(model, chain, pose, rig.data, ik);
          const ratio = armStep(chain, before, pose) / STEP;
          worst = Math.max(worst, ratio);
          expect(ratio).toBeLessThan(TRACKING_BOUND);
        }
      }),
      { seed: 1503, numRuns: 1500 },
    );
    console.log(`tracking: worst joint step per metre of target step ${worst.toFixed(1)} rad/m over ${cases} solves`);
    expect(cases).toBeGreaterThan(500);
  });
});

/** rad per metre: the worst measured for seed 1503 (see the log line), rounded up. */
const TRACKING_BOUND = 26;

describe("solve and recovery against the three.js FK oracle", () => {
  it("the core's FK agrees with the Object3D chain to 1e-13 m at every joint and landmark (seed 1504)", () => {
    let worst = 0;
    fc.assert(
      fc.property(poseArb(model), (pose) => {
        const fk = createFkData(model);
        forwardKinematics(model, pose, fk);
        oracle.set(pose);
        const scale = Math.max(1, Math.hypot(...pose.rootPosition));
        model.joints.forEach((_, j) => (worst = Math.max(worst, distance(oracle.point(j), fk.worldPosition[j]) / scale)));
        model.landmarks.forEach((l, i) => (worst = Math.max(worst, distance(oracle.point(l.joint, l.offset), fk.landmarkPosition[i]) / scale)));
        expect(worst).toBeLessThan(1e-13);
      }),
      { seed: 1504, numRuns: 300 },
    );
    console.log(`FK vs three.js Object3D: worst ${worst.toExponential(2)} m (relative to max(1, |root|))`);
  });

  it("recover, then solve from a rest arm: the oracle puts elbow, wrist and articulator where they were, to 1e-12 m (seed 1505)", () => {
    let worst = 0;
    fc.assert(
      fc.property(caseArb, (s) => {
        const chain = rig.chains[s.side];
        const art = createArticulator(model, s.side, s.articulator);
        const ik = createArmIk(s.side, art, s.mode);
        recoverArm(model, chain, s.pose, rig.data, ik);
        oracle.set(s.pose);
        const was = [oracle.point(chain.elbow), oracle.point(chain.wrist), oracle.articulator(art)];
        // Shoulder and wrist reset; the elbow kept, so the solve stays on the pose's root.
        const pose = clonePose(s.pose);
        for (const j of [chain.shoulder, chain.wrist]) pose.angles.fill(0, model.joints[j].dofOffset, model.joints[j].dofOffset + model.joints[j].dofs.length);
        ik.aim.set([0, 0, 0, 1]);
        solveArm(model, chain, pose, rig.data, ik);
        oracle.set(pose);
        const now = [oracle.point(chain.elbow), oracle.point(chain.wrist), oracle.articulator(art)];
        const scale = Math.max(1, Math.hypot(...s.pose.rootPosition));
        for (let k = 0; k < 3; k++) worst = Math.max(worst, distance(now[k], was[k]) / scale);
        expect(worst).toBeLessThan(1e-12);
      }),
      { seed: 1505, numRuns: 2000 },
    );
    console.log(`recover → solve from a rest arm, by the oracle: worst ${worst.toExponential(2)} m`);
  });
});

describe("the singular directions, placed through the collar frame", () => {
  it("targets straight behind (swing) and straight above and below (spherical) the shoulder, in its own frame, give finite poses that reach (seed 1506)", () => {
    let hitSwing = 0, hitSpherical = 0;
    fc.assert(
      fc.property(caseArb, fc.double({ min: 0.15, max: 0.6, noNaN: true }), fc.constantFrom(0, 1e-12, 1e-9, 1e-6), (s, reach, tilt) => {
        const chain = rig.chains[s.side];
        const art = createArticulator(model, s.side, s.articulator);
        const ik = createArmIk(s.side, art, s.mode);
        const shoulder = vec3();
        const collar = shoulderFrame(model, chain, s.pose, rig.data, shoulder);
        // Canonical frame: swing is singular at −y, spherical at ±z (aimRotation).
        const canonical = s.mode === "swing" ? [tilt, -reach, 0] : [tilt, 0, s.gamma < 0.5 ? reach : -reach];
        ik.target.set(canonicalToWorld(chain, collar, shoulder, canonical, vec3()));
        ik.elevation = s.elevation;
        const pose = clonePose(s.pose);
        solveArm(model, chain, pose, rig.data, ik);
        if (s.mode === "swing") hitSwing++;
        else hitSpherical++;
        expect(pose.angles.every(Number.isFinite)).toBe(true);
        expect(ik.aim.every(Number.isFinite) && Number.isFinite(ik.phiA) && Number.isFinite(ik.thetaA)).toBe(true);
        oracle.set(pose);
        if (ik.status === "ok") expect(distance(oracle.articulator(art), ik.target)).toBeLessThan(1e-9);
        recoverArm(model, chain, pose, rig.data, ik);
        expect(ik.target.every(Number.isFinite) && Number.isFinite(ik.elevation)).toBe(true);
        // What was recovered solves back to the same place.
        const back = clonePose(pose);
        solveArm(model, chain, back, rig.data, ik);
        oracle.set(back);
        const again = oracle.articulator(art);
        oracle.set(pose);
        expect(distance(again, oracle.articulator(art))).toBeLessThan(1e-9);
      }),
      { seed: 1506, numRuns: 1500 },
    );
    expect(hitSwing).toBeGreaterThan(500);
    expect(hitSpherical).toBeGreaterThan(500);
  });
});
