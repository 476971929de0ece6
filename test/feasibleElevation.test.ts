import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  type ElevationIntervals,
  type ElevationMode,
  type LimitModel,
  type Pose,
  type Side,
  clonePose,
  createArmIk,
  createArticulator,
  createElevationIntervals,
  createLimitModel,
  createPose,
  feasibleElevation,
  mirrorPose,
  recoverArm,
  solveArm,
} from "../src/core/index.ts";
import { articulatorArb, modeArb, poseArb, sideArb } from "./support/arbitraries.ts";
import { armWithinLimits, intervalsContain } from "./support/limits.ts";
import { articulatorWorld, createRig } from "./support/rig.ts";

const rig = createRig();
const { model } = rig;
const limits: LimitModel = createLimitModel(model);
const deg = Math.PI / 180;
const poseAtRest = createPose(model);


const contains = intervalsContain;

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
    const brute = armWithinLimits(rig, limits, pose, s.side);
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

/** The largest single interval of the feasible set, radians (an interval split at ±π counts whole). */
function widest(set: ElevationIntervals): { width: number; from: number; to: number } {
  let best = { width: 0, from: Number.NaN, to: Number.NaN };
  for (let i = 0; i < set.count; i++) {
    let from = set.from[i], to = set.to[i];
    if (to === Math.PI) for (let j = 0; j < set.count; j++) if (set.from[j] === -Math.PI) to = set.to[j] + 2 * Math.PI;
    if (from === -Math.PI && set.count > 1) for (let j = 0; j < set.count; j++) if (set.to[j] === Math.PI && j !== i) from = Number.NaN;
    if (Number.isNaN(from)) continue;
    if (to - from > best.width) best = { width: to - from, from, to };
  }
  return best;
}

describe("narrow feasible arcs", () => {
  const side: Side = "right";
  const chain = rig.chains[side];
  const art = createArticulator(model, side, "rightIndexTip");
  const shoulder = articulatorWorld(rig, clonePose(createPoseWithBentElbow()), { joint: chain.shoulder, offset: new Float64Array(3) });
  const base = articulatorWorld(rig, createPoseWithBentElbow(), art);

  function createPoseWithBentElbow(): Pose {
    const p = clonePose(poseAtRest);
    p.angles[model.joints[chain.elbow].dofOffset] = 70 * deg;
    p.angles[model.joints[chain.shoulder].dofOffset] = 60 * deg; // swung forward
    return p;
  }

  /** The target turned about the shoulder by λ about a world axis, and its feasible set. */
  function setAt(axis: [number, number, number], lambda: number, ik: ReturnType<typeof createArmIk>, set: ElevationIntervals) {
    const c = Math.cos(lambda), s = Math.sin(lambda);
    const v = [base[0] - shoulder[0], base[1] - shoulder[1], base[2] - shoulder[2]];
    const k = axis[0] * v[0] + axis[1] * v[1] + axis[2] * v[2];
    const x = [axis[1] * v[2] - axis[2] * v[1], axis[2] * v[0] - axis[0] * v[2], axis[0] * v[1] - axis[1] * v[0]];
    for (let i = 0; i < 3; i++) ik.target[i] = shoulder[i] + v[i] * c + x[i] * s + axis[i] * k * (1 - c); // Rodrigues
    feasibleElevation(model, chain, createPoseWithBentElbow(), rig.data, ik, set, limits);
    return widest(set);
  }

  const within = (ik: ReturnType<typeof createArmIk>, e: number) => {
    const pose = createPoseWithBentElbow();
    ik.elevation = e;
    solveArm(model, chain, pose, rig.data, ik);
    return armWithinLimits(rig, limits, pose, side);
  };

  for (const { axis, width } of [
    { axis: [1, 0, 0] as [number, number, number], width: 0.4 * deg },
    { axis: [0, 1, 0] as [number, number, number], width: 0.05 * deg },
    { axis: [1, 0, 0] as [number, number, number], width: 0.001 * deg },
    { axis: [0, 1, 0] as [number, number, number], width: 0.2 * deg },
    { axis: [0, 1, 0] as [number, number, number], width: 1e-5 * deg },
  ]) {
    it(`finds an arc ${(width / deg).toFixed(3)}° wide (target turned about [${axis.join(", ")}])`, () => {
      const ik = createArmIk(side, art);
      const set = createElevationIntervals();
      // Construction: scan λ for where the widest arc falls below `width`, then bisect to it.
      let lo = Number.NaN, hi = Number.NaN;
      for (let l = 0; l <= 2 * Math.PI && Number.isNaN(hi); l += 0.5 * deg) {
        const w = setAt(axis, l, ik, set).width;
        if (w >= width) lo = l;
        else if (!Number.isNaN(lo) && w < width) hi = l;
      }
      expect(Number.isNaN(hi)).toBe(false);
      for (let i = 0; i < 60; i++) {
        const mid = 0.5 * (lo + hi);
        if (setAt(axis, mid, ik, set).width >= width) lo = mid;
        else hi = mid;
      }
      const arc = setAt(axis, lo, ik, set);
      expect(arc.width).toBeGreaterThan(0);
      expect(arc.width).toBeLessThan(0.5 * deg);
      // Checked by direct evaluation of the solved poses, not by the analytic set.
      const eps = 1e-7;
      expect(within(ik, 0.5 * (arc.from + arc.to))).toBe(true);
      expect(within(ik, arc.from - eps)).toBe(false);
      expect(within(ik, arc.to + eps)).toBe(false);
      if (arc.width > 2 * eps) {
        expect(within(ik, arc.from + eps)).toBe(true);
        expect(within(ik, arc.to - eps)).toBe(true);
      }
    });
  }
});

describe("feasible elevation and recovery", () => {
  it("holds a recovered elevation exactly when the pose's arm is within its limits (seed 66)", () => {
    let within = 0, outside = 0;
    const set = createElevationIntervals();
    fc.assert(
      fc.property(scenarioArb, (s) => {
        const chain = rig.chains[s.side];
        const art = createArticulator(model, s.side, s.articulator);
        const ik = createArmIk(s.side, art, s.mode);
        const pose = clonePose(s.source);
        recoverArm(model, chain, pose, rig.data, ik);
        feasibleElevation(model, chain, pose, rig.data, ik, set, limits);
        if (nearEnd(set, ik.elevation, 1e-6)) return;
        const ok = armWithinLimits(rig, limits, pose, s.side);
        if (ok) within++;
        else outside++;
        expect(contains(set, ik.elevation)).toBe(ok);
      }),
      { seed: 66, numRuns: 3000 },
    );
    expect(within).toBeGreaterThan(300);
    expect(outside).toBeGreaterThan(300);
  });

  it("gives mirrored arms the same intervals (seed 67)", () => {
    const a = createElevationIntervals(), b = createElevationIntervals();
    fc.assert(
      fc.property(scenarioArb, (s) => {
        const other: Side = s.side === "left" ? "right" : "left";
        const ik = createArmIk(s.side, createArticulator(model, s.side, `${s.side}IndexTip`), s.mode);
        const pose = clonePose(s.source);
        recoverArm(model, rig.chains[s.side], pose, rig.data, ik);
        feasibleElevation(model, rig.chains[s.side], pose, rig.data, ik, a, limits);
        const mirrored = mirrorPose(model, pose, clonePose(pose));
        const ikM = createArmIk(other, createArticulator(model, other, `${other}IndexTip`), s.mode);
        recoverArm(model, rig.chains[other], mirrored, rig.data, ikM);
        feasibleElevation(model, rig.chains[other], mirrored, rig.data, ikM, b, limits);
        expect(b.count).toBe(a.count);
        for (let i = 0; i < a.count; i++) {
          expect(Math.abs(b.from[i] - a.from[i])).toBeLessThan(1e-9);
          expect(Math.abs(b.to[i] - a.to[i])).toBeLessThan(1e-9);
        }
      }),
      { seed: 67, numRuns: 500 },
    );
  });
});
