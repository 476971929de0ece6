import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { createBodyModel, createFkData, createPose, forwardKinematics } from "../src/core/index.ts";
import {
  PENETRATION_TOLERANCE,
  createCapsulePlacement,
  createCollisionModel,
  createPenetrationList,
  findPenetrations,
  penetrations,
  placeCapsules,
  segmentDistanceSquared,
  segmentResult,
} from "../src/core/collision/index.ts";
import { poseArb } from "./support/arbitraries.ts";

/** Smallest distance between N evenly spaced points on each segment: ≥ the exact distance, and within (h₁ + h₂)/2 of it. */
function bruteSegmentDistance(e: ArrayLike<number>, a: number, b: number, n: number): { distance: number; slack: number } {
  let best = Infinity;
  const p = [0, 0, 0], q = [0, 0, 0];
  for (let i = 0; i < n; i++) {
    const s = i / (n - 1);
    for (let k = 0; k < 3; k++) p[k] = e[a + k] + s * (e[a + 3 + k] - e[a + k]);
    for (let j = 0; j < n; j++) {
      const t = j / (n - 1);
      for (let k = 0; k < 3; k++) q[k] = e[b + k] + t * (e[b + 3 + k] - e[b + k]);
      best = Math.min(best, Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
    }
  }
  const len = (o: number) => Math.hypot(e[o + 3] - e[o], e[o + 4] - e[o + 1], e[o + 5] - e[o + 2]);
  return { distance: best, slack: (len(a) + len(b)) / (2 * (n - 1)) };
}

describe("segment distance", () => {
  const coord = fc.double({ min: -1, max: 1, noNaN: true });
  const point = fc.tuple(coord, coord, coord);
  // Degenerate and parallel segments on purpose: a point, a copy shifted along itself.
  const segments = fc.oneof(
    fc.tuple(point, point, point, point),
    fc.tuple(point, point, point).map(([a, b, c]) => [a, a, b, c] as const),
    fc.tuple(point, point, point).map(([a, b, c]) => [a, b, c, [c[0] + 2 * (b[0] - a[0]), c[1] + 2 * (b[1] - a[1]), c[2] + 2 * (b[2] - a[2])]] as const),
  );
  it("is the minimum over dense point samples of both segments (seed 161)", () => {
    fc.assert(
      fc.property(segments, ([p0, p1, q0, q1]) => {
        const e = [...p0, ...p1, ...q0, ...q1];
        segmentDistanceSquared(e, 0, e, 6);
        const exact = Math.sqrt(segmentResult[0]);
        const brute = bruteSegmentDistance(e, 0, 6, 201);
        expect(exact).toBeLessThanOrEqual(brute.distance + 1e-12);
        expect(brute.distance - exact).toBeLessThanOrEqual(brute.slack + 1e-12);
      }),
      { seed: 161, numRuns: 400 },
    );
  });
});

describe("collision model", () => {
  for (const stature of [1.2, 1.75, 2.1]) {
    it(`scales with the body (stature ${stature}) and leaves the rest pose and the hanging arms free`, () => {
      const model = createBodyModel({ stature });
      const collision = createCollisionModel(model);
      const ref = createCollisionModel(createBodyModel());
      for (const c of collision.capsules) {
        const r = ref.capsules[c.index];
        expect(c.name).toBe(r.name);
        expect(c.radius).toBeCloseTo((r.radius * stature) / 1.75, 12);
      }
      const pose = createPose(model);
      const fk = createFkData(model);
      expect(penetrations(model, pose, fk, collision)).toEqual([]);
      for (const side of ["left", "right"] as const) pose.angles[model.joints[model.jointIndex[`${side}UpperArm`]].dofOffset + 1] = -88 * (Math.PI / 180);
      expect(penetrations(model, pose, fk, collision)).toEqual([]);
    });
  }

  it("has a capsule for the torso, neck, head and each arm's upper arm, forearm, palm and 15 finger bones", () => {
    const collision = createCollisionModel(createBodyModel());
    const names = collision.capsules.map((c) => c.name);
    for (const n of ["chest", "waist", "abdomen", "pelvis", "neck", "head", "rightUpperArm", "leftForearm", "rightPalm", "leftIndexDistal", "rightThumbMetacarpal"]) expect(names).toContain(n);
    expect(collision.arms.right.hand.length).toBe(16);
    expect(collision.body.length).toBe(6);
  });
});

describe("penetration report", () => {
  const model = createBodyModel();
  const collision = createCollisionModel(model);
  const fk = createFkData(model);
  const placement = createCapsulePlacement(collision);
  const list = createPenetrationList(collision);
  it("lists exactly the pairs a dense point sampling of the capsule axes finds intersecting, with their depth (seed 162)", () => {
    let found = 0;
    fc.assert(
      fc.property(poseArb(model), (pose) => {
        forwardKinematics(model, pose, fk);
        placeCapsules(collision, fk, placement);
        findPenetrations(collision, placement, list);
        const reported = new Map<string, number>();
        for (let k = 0; k < list.count; k++) reported.set(`${list.first[k]}/${list.second[k]}`, list.depth[k]);
        found += list.count;
        for (let k = 0; k < collision.pairs.length; k += 2) {
          const i = collision.pairs[k], j = collision.pairs[k + 1];
          const brute = bruteSegmentDistance(placement.ends, 6 * i, 6 * j, 41);
          const R = collision.capsules[i].radius + collision.capsules[j].radius;
          const bruteDepth = R - brute.distance; // ≤ the true depth by at most the slack
          const depth = reported.get(`${i}/${j}`);
          if (bruteDepth > PENETRATION_TOLERANCE) {
            expect(depth, `${collision.capsules[i].name}/${collision.capsules[j].name}`).toBeDefined();
            expect(depth!).toBeGreaterThanOrEqual(bruteDepth - 1e-12);
            expect(depth! - bruteDepth).toBeLessThanOrEqual(brute.slack + 1e-12);
          } else if (bruteDepth + brute.slack < PENETRATION_TOLERANCE) {
            expect(depth).toBeUndefined();
          }
        }
      }),
      { seed: 162, numRuns: 60 },
    );
    expect(found).toBeGreaterThan(30); // random poses do put the hands into the body
  });

  it("reports names and millimetres, deepest first", () => {
    const pose = createPose(model);
    const forward = model.joints[model.jointIndex.rightUpperArm].dofOffset;
    pose.angles[forward] = 120 * (Math.PI / 180); // swung forward and across …
    pose.angles[model.joints[model.jointIndex.rightLowerArm].dofOffset] = 150 * (Math.PI / 180); // … hand to the face
    const report = penetrations(model, pose, fk, collision);
    expect(report.length).toBeGreaterThan(0);
    for (let k = 1; k < report.length; k++) expect(report[k - 1].depth).toBeGreaterThanOrEqual(report[k].depth);
    expect(report[0].a.startsWith("right")).toBe(true);
    console.log("penetrations:", JSON.stringify(report.slice(0, 3)));
  });
});
