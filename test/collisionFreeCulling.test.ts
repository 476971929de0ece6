import fc from "fast-check";
import { afterEach, describe, expect, it } from "vitest";
import {
  type ElevationIntervals,
  type Pose,
  type Side,
  createArmIk,
  createArticulator,
  createElevationIntervals,
  createLimitModel,
  forwardKinematics,
} from "../src/core/index.ts";
import { articulatorCapsule, collisionModelOf, feasibleElevationOutside } from "../src/core/collision/index.ts";
import { collisionFreeCulling, lastArmSegmentCount, pairClearanceAt, pieceCertified } from "../src/core/collision/collisionFreeElevation.ts";
import { feasibleElevationOutside as feasibleElevationOutsideBefore } from "../bench/baselines/collisionFreeBefore.ts";
import { articulatorArb, modeArb, poseArb, sideArb } from "./support/arbitraries.ts";
import { createRig } from "./support/rig.ts";

// The broad phase (a pair's (h, ρ) boxes about the turning axis) and the curvature certificates
// (a piece provably inside or outside is not bisected) only skip work: the intervals with them
// must be the intervals without them, bit for bit. And the search as a whole must give what it
// gave before it was sped up (bench/baselines/collisionFreeBefore.ts) within 1e-12 rad.

const rig = createRig();
const { model } = rig;
const collision = collisionModelOf(model);
const limitModel = createLimitModel(model);

interface Scenario {
  side: Side;
  mode: "swing" | "spherical";
  torso: Pose;
  wrist: Pose;
  articulator: Parameters<typeof createArticulator>[2];
  body: string;
  offset: [number, number, number];
  limits: boolean;
  hand: boolean;
  requested: number;
}

const offset = fc.double({ min: -0.25, max: 0.25, noNaN: true });
const scenarioArb: fc.Arbitrary<Scenario> = fc
  .record({
    side: sideArb,
    mode: modeArb,
    torso: poseArb(model),
    wrist: poseArb(model),
    body: fc.constantFrom("chin", "mouth", "sternum", "navel", "rightUpperChest", "leftUpperChest", "rightCheek", "forehead", "leftCheek"),
    offset: fc.tuple(offset, offset, offset),
    limits: fc.boolean(),
    hand: fc.boolean(),
    requested: fc.integer({ min: -3141, max: 3141 }).map((m) => m / 1000),
  })
  .chain((s) => articulatorArb(model, s.side).map((articulator) => ({ ...s, articulator })));

function intervals(s: Scenario, fn: typeof feasibleElevationOutside): ElevationIntervals {
  const art = createArticulator(model, s.side, s.articulator);
  const ik = createArmIk(s.side, art, s.mode);
  const chain = rig.chains[s.side];
  forwardKinematics(model, s.torso, rig.data);
  const p = rig.data.landmarkPosition[model.landmarkIndex.get(s.body)!];
  for (let k = 0; k < 3; k++) ik.target[k] = p[k] + s.offset[k];
  const w = model.joints[chain.wrist].dofOffset;
  ik.wrist.set(s.wrist.angles.subarray(w, w + 3));
  ik.elevation = s.requested;
  const out = createElevationIntervals();
  const hand = s.hand ? { excused: articulatorCapsule(collision, s.side, art) } : undefined;
  fn(model, chain, s.torso, rig.data, ik, out, { limits: s.limits, limitModel, collisionModel: collision, hand });
  return out;
}

function ends(set: ElevationIntervals): number[] {
  const r: number[] = [];
  for (let i = 0; i < set.count; i++) r.push(set.from[i], set.to[i]);
  return r;
}

afterEach(() => {
  collisionFreeCulling.pairs = true;
  collisionFreeCulling.curvature = true;
});

describe("collision-free intervals: culling changes nothing", () => {
  it("with the pair broad phase and the curvature certificates off, the intervals are the same bit for bit (seed 171; both arms, random torsos, targets near the body, ± limits, ± hand)", () => {
    let partial = 0;
    const runs = 300;
    fc.assert(
      fc.property(scenarioArb, (s) => {
        collisionFreeCulling.pairs = true;
        collisionFreeCulling.curvature = true;
        const culled = ends(intervals(s, feasibleElevationOutside));
        collisionFreeCulling.pairs = false;
        collisionFreeCulling.curvature = false;
        const plain = ends(intervals(s, feasibleElevationOutside));
        if (culled.length > 0 && !(culled.length === 2 && culled[1] - culled[0] > 2 * Math.PI - 1e-9)) partial++;
        expect(culled).toEqual(plain);
      }),
      { seed: 171, numRuns: runs },
    );
    expect(partial).toBeGreaterThan(runs / 3); // the body really cuts the circle in most cases
  });

  it("agrees with the search before its speed-up within 1e-12 rad, the same number of intervals (seed 172)", () => {
    let worst = 0;
    fc.assert(
      fc.property(scenarioArb, (s) => {
        const now = ends(intervals(s, feasibleElevationOutside));
        const before = ends(intervals(s, feasibleElevationOutsideBefore));
        expect(now.length).toBe(before.length);
        for (let i = 0; i < now.length; i++) worst = Math.max(worst, Math.abs(now[i] - before[i]));
        expect(worst).toBeLessThanOrEqual(1e-12);
      }),
      { seed: 172, numRuns: 300 },
    );
  });
});

describe("collision-free intervals: the curvature certificate", () => {
  it("a piece it proves inside (or outside) has g < 0 (≥ 0) at 400 points across it (seed 173; random pairs and pieces 1e-4 to 1 rad wide)", () => {
    let inside = 0, outside = 0, mixed = 0;
    fc.assert(
      fc.property(scenarioArb, fc.array(fc.tuple(fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), fc.double({ min: -4, max: 0, noNaN: true })), { minLength: 40, maxLength: 40 }), (s, pieces) => {
        intervals({ ...s, hand: true }, feasibleElevationOutside);
        const segments = lastArmSegmentCount();
        pieces.forEach(([a, logWidth], n) => {
          const segment = n % segments, body = Math.floor(n / segments) % collision.body.length;
          const b = a + 10 ** logWidth;
          const verdict = pieceCertified(segment, body, a, b);
          if (verdict === 0) return;
          if (verdict < 0) inside++;
          else outside++;
          const gA = pairClearanceAt(segment, body, a), gB = pairClearanceAt(segment, body, b);
          let sawOther = false;
          for (let k = 1; k < 400; k++) {
            const g = pairClearanceAt(segment, body, a + ((b - a) * k) / 400);
            if ((g < 0) !== (verdict < 0)) sawOther = true;
          }
          if (Math.min(gA, gB) < 0.005 && Math.max(gA, gB) > -0.005) mixed++; // pieces near a zero: where a wrong certificate would show
          expect(sawOther, `segment ${segment}, body ${body}, [${a}, ${b}]`).toBe(false);
        });
      }),
      { seed: 173, numRuns: 150 },
    );
    expect(inside).toBeGreaterThan(100);
    expect(outside).toBeGreaterThan(100);
    expect(mixed).toBeGreaterThan(50);
  });
});
