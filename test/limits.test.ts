import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  type LimitedArmStatus,
  type Side,
  clonePose,
  createArmIk,
  createArticulator,
  createElevationIntervals,
  createLimitModel,
  createPose,
  distance3,
  dot3,
  feasibleElevation,
  feasibleElevationHoldingHand,
  handLandmarkNames,
  quat,
  rotateVec3,
  setAngle,
  shoulderExcess,
  solveArmWithLimits,
  vec3,
  violations,
} from "../src/core/index.ts";
import { articulatorWorld, createRig } from "./support/rig.ts";

const rig = createRig();
const { model } = rig;
const limits = createLimitModel(model);
const deg = Math.PI / 180;
const cone = limits.shoulder;

/** A rotation carrying the right arm's rest direction (−X) onto `dir` by the shortest swing. */
function pointArm(dir: [number, number, number]) {
  const q = quat();
  const from = vec3(-1, 0, 0), to = vec3(...dir);
  const c = vec3(from[1] * to[2] - from[2] * to[1], from[2] * to[0] - from[0] * to[2], from[0] * to[1] - from[1] * to[0]);
  const s = Math.hypot(c[0], c[1], c[2]);
  const half = 0.5 * Math.atan2(s, dot3(from, to));
  const k = s > 0 ? Math.sin(half) / s : 0;
  q.set([c[0] * k, c[1] * k, c[2] * k, Math.cos(half)]);
  return q;
}

const excess = { cone: 0, twist: 0 };
function coneExcessDeg(dir: [number, number, number]): number {
  return shoulderExcess(cone, pointArm(dir), excess).cone / deg;
}

describe("the shoulder limit", () => {
  it("passes through the anatomical end points: extension 60°, straight up, horizontal adduction 40°", () => {
    const ext = (a: number): [number, number, number] => [0, -Math.cos(a * deg), -Math.sin(a * deg)];
    const across = (a: number): [number, number, number] => [Math.sin(a * deg), 0, Math.cos(a * deg)];
    expect(coneExcessDeg(ext(59.9))).toBe(0);
    expect(coneExcessDeg(ext(60.1))).toBeGreaterThan(0.01);
    expect(coneExcessDeg(across(39.9))).toBe(0);
    expect(coneExcessDeg(across(40.1))).toBeGreaterThan(0.01);
    // Straight up by flexion (forward) and by abduction (sideways): both reach it.
    expect(coneExcessDeg([0, Math.cos(0.1 * deg), Math.sin(0.1 * deg)])).toBe(0);
    expect(coneExcessDeg([-Math.sin(0.1 * deg), Math.cos(0.1 * deg), 0])).toBe(0);
    expect(Math.abs(dot3(cone.axis, vec3(0, 1, 0)) - cone.cosHalfAngle)).toBeLessThan(1e-15);
  });

  it("holds the T-pose, the hanging arm, arms forward and overhead; not behind the back or through the chest", () => {
    for (const inside of [[-1, 0, 0], [0, -1, 0], [0, 0, 1], [-0.7, 0.7, 0], [0, 0.7, 0.7]] as [number, number, number][]) {
      const n = Math.hypot(...inside);
      expect(coneExcessDeg(inside.map((x) => x / n) as [number, number, number])).toBe(0);
    }
    expect(coneExcessDeg([0, 0, -1])).toBeGreaterThan(5); // straight back, level
    expect(coneExcessDeg([Math.cos(0.01), 0, Math.sin(0.01)])).toBeGreaterThan(40); // through the chest
  });
});

describe("violations", () => {
  it("are empty for the rest pose and report what a constructed pose breaks, by how much (degrees)", () => {
    const pose = createPose(model);
    expect(violations(model, pose, limits)).toEqual([]);
    setAngle(model, pose, "rightLowerArm", "flexion", 160 * deg);
    setAngle(model, pose, "leftUpperArm", "twist", 80 * deg);
    setAngle(model, pose, "rightHand", "deviation", -35 * deg);
    setAngle(model, pose, "leftShoulder", "elevation", 50 * deg);
    setAngle(model, pose, "leftIndexIntermediate", "flexion", -5 * deg);
    const v = violations(model, pose, limits);
    const by = Object.fromEntries(v.map((x) => [`${x.joint} ${x.limit}`, x.by]));
    expect(Object.keys(by).sort()).toEqual(
      ["leftIndexIntermediate flexion.min", "leftShoulder elevation.max", "leftUpperArm twist.max", "rightHand deviation.min", "rightLowerArm flexion.max"].sort(),
    );
    expect(by["rightLowerArm flexion.max"]).toBeCloseTo(10, 10);
    expect(by["leftUpperArm twist.max"]).toBeCloseTo(10, 10);
    expect(by["rightHand deviation.min"]).toBeCloseTo(5, 10);
    expect(by["leftShoulder elevation.max"]).toBeCloseTo(5, 10);
    expect(by["leftIndexIntermediate flexion.min"]).toBeCloseTo(5, 10);
  });

  it("measure the shoulder cone on both arms alike: arm swung straight back", () => {
    const pose = createPose(model);
    setAngle(model, pose, "rightUpperArm", "swingForward", -90 * deg);
    setAngle(model, pose, "leftUpperArm", "swingForward", -90 * deg);
    const v = violations(model, pose, limits);
    const expected = Math.acos(-cone.axis[2]) / deg - cone.halfAngle / deg; // direction (0, 0, −1)
    expect(v.map((x) => [x.joint, x.limit])).toEqual([
      ["rightUpperArm", "cone"],
      ["leftUpperArm", "cone"],
    ]);
    for (const x of v) expect(x.by).toBeCloseTo(expected, 9);
  });
});

const armOf = (side: Side) => [rig.chains[side].shoulder, rig.chains[side].elbow, rig.chains[side].wrist].map((j) => model.joints[j].name as string);

const torsoJoints = new Set(["spine", "chest", "upperChest", "leftShoulder", "rightShoulder"]);
const torsoDofs = model.joints.filter((j) => torsoJoints.has(j.name)).flatMap((j) => j.dofs.map((d, k) => ({ index: j.dofOffset + k, min: d.min, max: d.max })));
/** Uniform in [min, max] (fast-check's doubles crowd at 0 and the ends, which is not what a target sweep wants). */
const uniform = (min: number, max: number) => fc.integer({ min: 0, max: 1 << 20 }).map((k) => min + ((max - min) * k) / (1 << 20));
const requestArb = fc.record({
  side: fc.constantFrom<Side>("left", "right"),
  mode: fc.constantFrom("swing" as const, "spherical" as const),
  torso: fc.tuple(...torsoDofs.map(() => uniform(0, 1))),
  landmark: fc.nat(20),
  // Targets anywhere within 0.8 m of the shoulder: most reachable, some not.
  offset: fc.tuple(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)).filter((u) => Math.hypot(...u) > 0.05),
  radius: uniform(0, 0.8),
  elevation: uniform(-4, 4),
  wrist: fc.tuple(uniform(-100, 100), uniform(-100, 100), uniform(-40, 40)),
  elbow: uniform(0, 150),
});

describe("solve with limits: clamp", () => {
  it("never leaves a pose that breaks a limit of the arm, over 100 000 requests (seed 62)", () => {
    const pose = createPose(model);
    const ik = { left: createArmIk("left", createArticulator(model, "left", "leftIndexTip")), right: createArmIk("right", createArticulator(model, "right", "rightIndexTip")) };
    const names = { left: handLandmarkNames(model, "left"), right: handLandmarkNames(model, "right") };
    const counts: Record<LimitedArmStatus, number> = { ok: 0, unreachable: 0, limited: 0 };
    let moved = 0;
    fc.assert(
      fc.property(requestArb, (r) => {
        torsoDofs.forEach((d, i) => (pose.angles[d.index] = d.min + r.torso[i] * (d.max - d.min)));
        pose.angles[model.joints[rig.chains[r.side].elbow].dofOffset] = r.elbow * deg;
        const a = ik[r.side];
        a.mode = r.mode;
        a.articulator = createArticulator(model, r.side, names[r.side][r.landmark % names[r.side].length]);
        const shoulder = articulatorWorld(rig, pose, { joint: rig.chains[r.side].shoulder, offset: vec3() });
        const k = r.radius / Math.hypot(...r.offset);
        a.target.set([shoulder[0] + k * r.offset[0], shoulder[1] + k * r.offset[1], shoulder[2] + k * r.offset[2]]);
        a.elevation = r.elevation;
        a.wrist.set(r.wrist.map((x) => x * deg));
        const status = solveArmWithLimits(model, rig.chains[r.side], pose, rig.data, a, { limits: "clamp", limitModel: limits });
        counts[status]++;
        if (a.elevation !== r.elevation) moved++;
        const arm = new Set(armOf(r.side));
        expect(violations(model, pose, limits).filter((v) => arm.has(v.joint))).toEqual([]);
        if (status === "ok") expect(distance3(articulatorWorld(rig, pose, a.articulator), a.target)).toBeLessThan(1e-9);
        else expect(Math.abs(distance3(articulatorWorld(rig, pose, a.articulator), a.target) - a.distance)).toBeLessThan(1e-9);
      }),
      { seed: 62, numRuns: 100_000 },
    );
    console.log("clamp fuzz statuses", counts, "elevation moved", moved);
    // The run must exercise every branch: free, moved to an interval end, and limited.
    expect(counts.ok).toBeGreaterThan(1000);
    expect(counts.limited).toBeGreaterThan(100);
    expect(moved).toBeGreaterThan(1000);
  });

  it("keeps a feasible requested elevation and otherwise takes the nearest feasible one (seed 63)", () => {
    const set = createElevationIntervals();
    fc.assert(
      fc.property(requestArb, (r) => {
        const pose = createPose(model);
        torsoDofs.forEach((d, i) => (pose.angles[d.index] = d.min + r.torso[i] * (d.max - d.min)));
        const a = createArmIk(r.side, createArticulator(model, r.side, `${r.side}IndexTip`), r.mode);
        const shoulder = articulatorWorld(rig, pose, { joint: rig.chains[r.side].shoulder, offset: vec3() });
        const k = r.radius / Math.hypot(...r.offset);
        a.target.set([shoulder[0] + k * r.offset[0], shoulder[1] + k * r.offset[1], shoulder[2] + k * r.offset[2]]);
        a.elevation = r.elevation;
        a.wrist.set([0, 0, 0]);
        const before = clonePose(pose);
        feasibleElevation(model, rig.chains[r.side], before, rig.data, a, set, limits);
        solveArmWithLimits(model, rig.chains[r.side], pose, rig.data, a, { limits: "clamp", limitModel: limits });
        if (set.count === 0) return;
        const turn = 2 * Math.PI;
        const circ = (x: number, y: number) => Math.abs(((((x - y) % turn) + turn + Math.PI) % turn) - Math.PI);
        let best = Infinity;
        let inside = false;
        for (let i = 0; i < set.count; i++) {
          const e = r.elevation - turn * Math.round(r.elevation / turn);
          if (e >= set.from[i] && e <= set.to[i]) inside = true;
          best = Math.min(best, circ(r.elevation, set.from[i]), circ(r.elevation, set.to[i]));
        }
        if (inside) expect(a.elevation).toBe(r.elevation);
        else expect(Math.abs(circ(a.elevation, r.elevation) - best)).toBeLessThan(1e-12);
        expect(Math.abs(a.elevation - r.elevation)).toBeLessThanOrEqual(Math.PI + 1e-12);
      }),
      { seed: 63, numRuns: 2000 },
    );
  });
});

describe("rotations used by the tests", () => {
  it("pointArm points the rest arm where asked", () => {
    const d = rotateVec3(vec3(), pointArm([0, 0.6, 0.8]), vec3(-1, 0, 0));
    expect(distance3(d, vec3(0, 0.6, 0.8))).toBeLessThan(1e-15);
  });
});

describe("bad input", () => {
  it("names the field: non-finite target or wrist, an unknown limits mode, a hand that is not a rotation", () => {
    const pose = createPose(model);
    const ik = createArmIk("right", createArticulator(model, "right", "rightIndexTip"));
    const set = createElevationIntervals();
    ik.target.set([0, Number.NaN, 0]);
    expect(() => feasibleElevation(model, rig.chains.right, pose, rig.data, ik, set, limits)).toThrow(/^target: /);
    ik.target.set([-0.4, 1.2, 0.3]);
    ik.wrist[1] = Infinity;
    expect(() => feasibleElevation(model, rig.chains.right, pose, rig.data, ik, set, limits)).toThrow(/^wrist: /);
    ik.wrist[1] = 0;
    expect(() => solveArmWithLimits(model, rig.chains.right, pose, rig.data, ik, { limits: "on" as "clamp" })).toThrow(/^limits: /);
    expect(() => feasibleElevationHoldingHand(model, rig.chains.right, pose, rig.data, ik, quat(0, 0, 0, 2), set, limits)).toThrow(/^hand: /);
  });
});
