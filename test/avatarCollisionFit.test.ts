/**
 * The avatar's collision capsules fitted to its mesh (src/formats/avatar/avatarCollisionFit.ts,
 * src/core/collision/fitCapsules.ts), on three generated test avatars (test/fixtures/avatars.ts:
 * T-pose 1.75 m, A-pose 1.95 m with long arms, 1.2 m child). The mesh vertices are checked against
 * the capsules `collisionModelOf` places at the avatar's rest, independently of the fit's report.
 * Bounds are the measured figures rounded up to 0.1 mm.
 */
import { beforeAll, describe, expect, it } from "vitest";
import { type BoneName, createFkData } from "../src/core/index.ts";
import { type CollisionModel, collisionModelOf, createCapsulePlacement, createCollisionModel, fitCapsules, placeCapsulesFromPose, segmentDistanceSquared, segmentResult } from "../src/core/collision/index.ts";
import { type AvatarFile, AVATAR_FIT_PARTS, readAvatar } from "../src/formats/avatar/index.ts";
import { AVATAR_FIXTURES, writeAvatarFile } from "./fixtures/avatars.ts";

const KEYS = ["vrm1", "tall", "child"] as const;
const files = new Map<string, AvatarFile>();

beforeAll(async () => {
  for (const key of KEYS) {
    const f = AVATAR_FIXTURES[key];
    files.set(key, await readAvatar(await writeAvatarFile(f), `${f.name}.${f.format === "glb" ? "glb" : "vrm"}`));
  }
}, 120_000);

/** Per fitted capsule, the mesh vertices of its joint (within twice the landmark radius): the share inside and the farthest outside/inside, mm. */
function measure(file: AvatarFile, collision: CollisionModel, landmark: CollisionModel) {
  const model = file.avatar.model;
  const fk = createFkData(model);
  const placed = placeCapsulesFromPose(model, collision, file.avatar.restPose, fk, createCapsulePlacement(collision));
  const point = new Float64Array(6);
  const rows: { name: string; inside: number; gap: number; overshoot: number }[] = [];
  for (const c of collision.capsules) {
    if (!(AVATAR_FIT_PARTS as readonly string[]).includes(c.part)) continue;
    const pts = file.skeleton.mesh?.[model.joints[c.joint].name as BoneName];
    if (!pts) continue;
    let n = 0, inside = 0, gap = 0, near = Infinity;
    for (let i = 0; i < pts.length; i += 3) {
      point[0] = point[3] = pts[i];
      point[1] = point[4] = pts[i + 1];
      point[2] = point[5] = pts[i + 2];
      segmentDistanceSquared(placed.ends, 6 * c.index, point, 0);
      const d = Math.sqrt(segmentResult[0]);
      if (d > 2 * landmark.capsules[c.index].radius) continue;
      n++;
      if (d <= c.radius + 1e-9) inside++;
      gap = Math.max(gap, d - c.radius);
      near = Math.min(near, d);
    }
    rows.push({ name: c.name, inside: inside / n, gap: 1000 * gap, overshoot: 1000 * (c.radius - near) });
  }
  return rows;
}

describe("collision capsules fitted to an avatar's mesh", () => {
  // Measured (mm): largest gap fitted / landmark-built, largest fitted overshoot — over the neck, head, arms and palms.
  const bounds = { vrm1: [9.0, 21.3, 55.1], tall: [10.0, 23.8, 61.7], child: [6.2, 14.6, 37.8] } as const;

  for (const key of KEYS) {
    it(`${key}: collisionModelOf(avatar.model) is the fitted model; 95 % of each capsule's vertices inside, none more than ${bounds[key][0]} mm outside (landmark-built: ${bounds[key][1]} mm), overshoot at most ${bounds[key][2]} mm`, () => {
      const file = files.get(key)!;
      const model = file.avatar.model;
      const fitted = collisionModelOf(model);
      const landmark = createCollisionModel(model, null);
      for (const r of file.collisionFit.fit) expect(fitted.capsules.find((c) => c.name === r.name)!.radius).toBe(r.fittedRadius);
      const after = measure(file, fitted, landmark);
      const before = measure(file, landmark, landmark);
      expect(after.length).toBe(8);
      const max = (rows: typeof after, k: "gap" | "overshoot") => Math.max(...rows.map((r) => r[k]));
      for (const r of after) expect(r.inside, r.name).toBeGreaterThanOrEqual(0.95);
      console.log(key, max(after, "gap").toFixed(2), max(before, "gap").toFixed(2), max(after, "overshoot").toFixed(2), max(before, "overshoot").toFixed(2), Math.min(...before.map((r) => r.inside)).toFixed(3));
      expect(max(after, "gap")).toBeLessThanOrEqual(bounds[key][0]);
      expect(max(before, "gap")).toBeGreaterThan(bounds[key][1] - 0.1);
      expect(max(after, "overshoot")).toBeLessThanOrEqual(bounds[key][2]);
      // The report states the same fit.
      expect(Math.max(...file.collisionFit.fit.map((r) => r.fittedGap))).toBeCloseTo(max(after, "gap"), 6);
      // The landmark-built capsules leave the palm's and head's skin well outside: some capsule has fewer than 95 % inside.
      expect(Math.min(...before.map((r) => r.inside))).toBeLessThan(0.95);
    });
  }

  it("fitCollision: false keeps the landmark-built capsules; the torso and fingers are never fitted", async () => {
    const f = AVATAR_FIXTURES.vrm1;
    const file = await readAvatar(await writeAvatarFile(f), `${f.name}.vrm`, { fitCollision: false });
    const landmark = createCollisionModel(file.avatar.model, null);
    expect(collisionModelOf(file.avatar.model).capsules.map((c) => c.radius)).toEqual(landmark.capsules.map((c) => c.radius));
    expect(file.collisionFit.fit.map((r) => r.name).sort()).toEqual(["head", "leftForearm", "leftPalm", "leftUpperArm", "neck", "rightForearm", "rightPalm", "rightUpperArm"]);
  }, 60_000);

  it("fitCapsules: the radius is the percentile of the counted distances; vertices beyond reach are ignored; a bad percentile is refused naming it", () => {
    const model = files.get("vrm1")!.avatar.model;
    const collision = createCollisionModel(model, null);
    const neck = collision.capsules.find((c) => c.name === "neck")!;
    const fk = { worldPosition: model.joints.map(() => [0, 0, 0] as const), worldRotation: model.joints.map(() => [0, 0, 0, 1] as const) };
    const mid = [0.5 * (neck.a[0] + neck.b[0]), 0.5 * (neck.a[1] + neck.b[1]), 0.5 * (neck.a[2] + neck.b[2])];
    // Across the axis: x̂ × (b − a), normalised.
    const u = [0, -(neck.b[2] - neck.a[2]), neck.b[1] - neck.a[1]];
    const l = Math.hypot(u[1], u[2]);
    const at = (d: number) => [mid[0], mid[1] + (d * u[1]) / l, mid[2] + (d * u[2]) / l];
    // Ten vertices across the axis, 1..10 mm beyond the radius, and one far (hair): ignored.
    const pts: number[] = [];
    for (let k = 1; k <= 10; k++) pts.push(...at(neck.radius + k / 1000));
    pts.push(...at(3 * neck.radius));
    const vertices = model.joints.map((_, j) => (j === neck.joint ? pts : undefined));
    const { fit, overrides } = fitCapsules(collision, fk, vertices, { percentile: 0.9 });
    expect(fit).toHaveLength(1);
    expect(fit[0].vertices).toBe(10);
    expect(overrides.neck.radius).toBeCloseTo(neck.radius + 0.009, 12);
    expect(fit[0].fittedGap).toBeCloseTo(1, 9);
    expect(fit[0].gap).toBeCloseTo(10, 9);
    expect(() => fitCapsules(collision, fk, vertices, { percentile: 0 })).toThrow(/percentile/);
  });
});
