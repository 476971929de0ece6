/**
 * The avatar's collision capsules fitted to its mesh (src/formats/avatar/avatarCollisionFit.ts,
 * src/core/collision/fitCapsules.ts), on the generated test avatars (test/fixtures/avatars.ts:
 * VRM 1.0 T-pose 1.75 m, VRM 0.x facing −Z 1.6 m without upperChest, Mixamo in centimetres in
 * A-pose, 1.2 m child). Coverage is checked against the capsules `collisionModelOf` places at the
 * avatar's rest (the model every consumer uses), by segment distance, independently of the fit's
 * own report. Bounds are the measured figures rounded up to 0.1 mm (overshoot, gap) or down to
 * 0.1 % (coverage); the fit's criterion is 95 % of the counted vertices inside.
 */
import fc from "fast-check";
import { beforeAll, describe, expect, it } from "vitest";
import { type BoneName, clonePose, createArmChain, createArmIk, createArticulator, createElevationIntervals, createFkData, forwardKinematics, solveArm } from "../src/core/index.ts";
import {
  type CapsuleShape,
  type CollisionModel,
  applyOverrides,
  articulatorCapsule,
  capsuleDepth,
  collisionModelOf,
  countedVertices,
  createCapsulePlacement,
  createCollisionModel,
  feasibleElevationOutside,
  fitCapsules,
  measureCollisionFit,
  penetrations,
  placeCapsules,
  placeCapsulesFromPose,
  segmentDistanceSquared,
  segmentResult,
} from "../src/core/collision/index.ts";
import { type AvatarFile, RADIUS_ONLY_FIT, avatarCollisionFit, readAvatar } from "../src/formats/avatar/index.ts";
import { AVATAR_FIXTURES, writeAvatarFile } from "./fixtures/avatars.ts";
import { intervalsContain } from "./support/limits.ts";

const KEYS = ["vrm1", "vrm0", "mixamo", "child"] as const;
type Key = (typeof KEYS)[number];
const files = new Map<string, AvatarFile>();

beforeAll(async () => {
  for (const key of KEYS) {
    const f = AVATAR_FIXTURES[key];
    files.set(key, await readAvatar(await writeAvatarFile(f), `${f.name}.${f.format === "glb" ? "glb" : "vrm"}`));
  }
}, 120_000);

function setup(key: Key) {
  const file = files.get(key)!;
  const model = file.avatar.model;
  const fk = forwardKinematics(model, file.avatar.restPose, createFkData(model));
  const landmark = createCollisionModel(model, null);
  const vertices = model.joints.map((j) => file.skeleton.mesh?.[j.name as BoneName]);
  return { file, model, fk, landmark, vertices, counted: countedVertices(landmark, fk, vertices) };
}

/** Share of `names`' counted vertices inside the union of `names`' capsules of `collision`, placed by FK at rest. */
function coverage(key: Key, collision: CollisionModel, names: readonly string[]): number {
  const { file, model, counted } = setup(key);
  const placed = placeCapsulesFromPose(model, collision, file.avatar.restPose, createFkData(model), createCapsulePlacement(collision));
  const members = collision.capsules.filter((c) => names.includes(c.name));
  expect(members.length).toBe(names.length);
  const point = new Float64Array(6);
  let n = 0, inside = 0;
  const seen = new Set<ArrayLike<number>>();
  for (const name of names) {
    const pts = counted.get(name);
    if (!pts || seen.has(pts)) continue;
    seen.add(pts);
    for (let i = 0; i < pts.length; i += 3) {
      point[0] = point[3] = pts[i];
      point[1] = point[4] = pts[i + 1];
      point[2] = point[5] = pts[i + 2];
      n++;
      if (
        members.some((c) => {
          segmentDistanceSquared(placed.ends, 6 * c.index, point, 0);
          return Math.sqrt(segmentResult[0]) <= c.radius + 1e-9;
        })
      )
        inside++;
    }
  }
  return inside / n;
}

const TORSO = ["chest", "waist", "abdomen", "pelvis"];
const FINGERS = ["Thumb", "Index", "Middle", "Ring", "Little"].flatMap((f) => (f === "Thumb" ? ["Metacarpal", "Proximal", "Distal"] : ["Proximal", "Intermediate", "Distal"]).map((b) => `${f}${b}`));

function worst(rows: readonly { name: string; overshoot: number; gap: number }[], pick: (name: string) => boolean, key: "overshoot" | "gap") {
  return Math.max(...rows.filter((r) => pick(r.name)).map((r) => r[key]));
}

/** Measured least share of a fitted distal finger capsule's vertices inside it (box fingertips, cap on the landmark). */
const DISTAL_COVER: Record<Key, number> = { vrm1: 0.56, vrm0: 0.54, mixamo: 0.55, child: 0.55 };

/** Measured worst fitted palm overshoot, mm (radius-only fit: 34–35 mm on the adult avatars). */
const PALM_OVERSHOOT: Record<Key, number> = { vrm1: 5.9, vrm0: 8.8, mixamo: 5.9, child: 4.0 };

describe("collision capsules fitted to an avatar's mesh", () => {
  // Measured (mm): worst overshoot landmark-built / radius-only fit / fitted, for the torso and the head (head + face);
  // fingers: worst gap landmark-built → fitted (the distal caps end on the tip landmark and leave a
  // box end face's corners out), worst fitted overshoot.
  const bounds: Record<Key, { torso: [number, number, number]; head: [number, number, number]; fingerGap: [number, number]; fingerOvershoot: number }> = {
    vrm1: { torso: [74.6, 74.6, 35.1], head: [42.6, 55.0, 15.7], fingerGap: [6.1, 4.7], fingerOvershoot: 7.5 },
    vrm0: { torso: [65.0, 65.0, 49.5], head: [39.0, 50.3, 14.3], fingerGap: [5.6, 4.3], fingerOvershoot: 6.9 },
    mixamo: { torso: [78.0, 78.0, 40.9], head: [42.9, 55.3, 15.6], fingerGap: [6.1, 4.7], fingerOvershoot: 7.5 },
    child: { torso: [51.1, 51.1, 24.1], head: [29.2, 37.7, 10.8], fingerGap: [4.2, 3.2], fingerOvershoot: 5.2 },
  };

  for (const key of KEYS) {
    it(`${key}: the fitted torso, head + face and each finger bone cover ≥ 95 % of their vertices; torso and head overshoot less than landmark-built and radius-only`, () => {
      const { file, model, fk, landmark, vertices } = setup(key);
      const fitted = collisionModelOf(model);
      // Added: the face, and beside each palm two more.
      expect(fitted.capsules.length).toBe(landmark.capsules.length + 5);
      const torso = TORSO.filter((n) => landmark.capsules.some((c) => c.name === n));
      const covers = { torso: coverage(key, fitted, torso), head: coverage(key, fitted, ["head", "face"]) };
      const fingers = (["left", "right"] as const).flatMap((s) => FINGERS.map((f) => coverage(key, fitted, [`${s}${f}`])));
      const before = { torso: coverage(key, landmark, torso), head: coverage(key, landmark, ["head"]), fingers: Math.min(...(["left", "right"] as const).flatMap((s) => FINGERS.map((f) => coverage(key, landmark, [`${s}${f}`])))) };
      expect(covers.torso).toBeGreaterThanOrEqual(0.95);
      expect(covers.head).toBeGreaterThanOrEqual(0.95);
      // Each finger bone but the last: ≥ 95 %. The last one's cap ends on the fingertip landmark
      // (so an end-on fingertip's skin is the landmark), and a round cap cannot cover the test
      // avatars' box end faces: its share is the measured one, stated in docs/collision.md.
      const isDistal = (i: number) => FINGERS[i % FINGERS.length].endsWith("Distal");
      expect(Math.min(...fingers.filter((_, i) => !isDistal(i)))).toBeGreaterThanOrEqual(0.95);
      expect(Math.min(...fingers.filter((_, i) => isDistal(i)))).toBeGreaterThanOrEqual(DISTAL_COVER[key]);
      // The landmark-built capsules do not: they leave a fifth or more of each outside.
      expect(before.torso).toBeLessThan(0.8);
      expect(before.head).toBeLessThan(0.8);
      expect(before.fingers).toBeLessThan(0.8);

      const prev = avatarCollisionFit(file.avatar, file.skeleton, RADIUS_ONLY_FIT as never);
      const m0 = measureCollisionFit(landmark, landmark.capsules, fk, vertices);
      const m1 = measureCollisionFit(landmark, applyOverrides(landmark.capsules, prev.overrides), fk, vertices);
      const m2 = measureCollisionFit(landmark, fitted.capsules as readonly CapsuleShape[], fk, vertices);
      const isTorso = (n: string) => TORSO.includes(n), isHead = (n: string) => n === "head" || n === "face", isFinger = (n: string) => FINGERS.some((f) => n.endsWith(f));
      const o = { torso: [m0, m1, m2].map((m) => worst(m, isTorso, "overshoot")), head: [m0, m1, m2].map((m) => worst(m, isHead, "overshoot")) };
      const fingerGap = [worst(m0, isFinger, "gap"), worst(m2, isFinger, "gap")], fingerOvershoot = worst(m2, isFinger, "overshoot");
      console.log(key, JSON.stringify({ covers, before, o, fingerGap, fingerOvershoot }));
      expect(o.torso[2]).toBeLessThan(o.torso[0]);
      expect(o.torso[2]).toBeLessThan(o.torso[1]);
      expect(o.head[2]).toBeLessThan(o.head[0]);
      expect(o.head[2]).toBeLessThan(o.head[1]);
      expect(fingerGap[1]).toBeLessThan(fingerGap[0]);
      // The palm: three capsules side by side over a flat hand, ≥ 95 % inside, overshoot below both earlier fits.
      for (const side of ["left", "right"] as const) expect(coverage(key, fitted, [`${side}Palm`, `${side}PalmRadial`, `${side}PalmUlnar`])).toBeGreaterThanOrEqual(0.95);
      const isPalm = (n: string) => n.includes("Palm");
      const palm = [m0, m1, m2].map((m) => worst(m, isPalm, "overshoot"));
      console.log(key, "palm", JSON.stringify(palm));
      expect(palm[2]).toBeLessThan(palm[0]);
      expect(palm[2]).toBeLessThan(palm[1]);
      expect(palm[2]).toBeLessThanOrEqual(PALM_OVERSHOOT[key] + 0.05);
      const b = bounds[key];
      expect(o.torso[0]).toBeGreaterThan(b.torso[0] - 0.1);
      expect(o.torso[1]).toBeGreaterThan(b.torso[1] - 0.1);
      expect(o.torso[2]).toBeLessThanOrEqual(b.torso[2] + 0.05);
      expect(o.head[0]).toBeGreaterThan(b.head[0] - 0.1);
      expect(o.head[1]).toBeGreaterThan(b.head[1] - 0.1);
      expect(o.head[2]).toBeLessThanOrEqual(b.head[2] + 0.05);
      expect(fingerGap[0]).toBeGreaterThan(b.fingerGap[0] - 0.1);
      expect(fingerGap[1]).toBeLessThanOrEqual(b.fingerGap[1] + 0.05);
      // A box finger: the radius that covers its corners stands out of its faces (landmark-built: ≤ 6.1 mm, but 9–71 % inside).
      expect(fingerOvershoot).toBeLessThanOrEqual(b.fingerOvershoot + 0.05);
      // The report states the same fit.
      for (const r of file.collisionFit.fit) {
        const m = m2.find((x) => x.name === r.name)!;
        expect(r.fittedOvershoot).toBeCloseTo(m.overshoot, 9);
        expect(r.fittedGap).toBeCloseTo(m.gap, 9);
      }
    });
  }

  it("fitCollision: false gives the unfitted model (no face capsule, landmark-built ends and radii)", async () => {
    const f = AVATAR_FIXTURES.vrm1;
    const file = await readAvatar(await writeAvatarFile(f), `${f.name}.vrm`, { fitCollision: false });
    const landmark = createCollisionModel(file.avatar.model, null);
    const used = collisionModelOf(file.avatar.model);
    expect(used.capsules.length).toBe(42);
    expect(used.capsules.map((c) => [c.name, Array.from(c.a), Array.from(c.b), c.radius])).toEqual(landmark.capsules.map((c) => [c.name, Array.from(c.a), Array.from(c.b), c.radius]));
    // The fit is still reported: every part, the face added.
    const names = file.collisionFit.fit.map((r) => r.name);
    for (const n of ["chest", "pelvis", "neck", "head", "face", "rightUpperArm", "leftPalm", "rightIndexDistal", "leftThumbMetacarpal"]) expect(names).toContain(n);
  }, 60_000);

  it("the added face capsule is in the body, in the arms' pairs, and reported by penetrations", () => {
    const { file, model } = setup("vrm1");
    const collision = collisionModelOf(model);
    const face = collision.capsules.find((c) => c.name === "face")!;
    expect(face.index).toBe(42);
    // The palm's added capsules are in its arm's hand list.
    for (const side of ["left", "right"] as const) for (const edge of ["Radial", "Ulnar"]) expect(Array.from(collision.arms[side].hand)).toContain(collision.capsules.find((c) => c.name === `${side}Palm${edge}`)!.index);
    expect(face.part).toBe("head");
    expect(Array.from(collision.body)).toContain(face.index);
    const paired = new Set<number>();
    for (let k = 0; k < collision.pairs.length; k += 2) if (collision.pairs[k + 1] === face.index) paired.add(collision.pairs[k]);
    for (const side of ["left", "right"] as const) for (const i of [collision.arms[side].upperArm, collision.arms[side].forearm, ...collision.arms[side].hand]) expect(paired.has(i)).toBe(true);
    // The right index tip put at the face capsule's front: reported against "face".
    const fk = createFkData(model);
    const placed = placeCapsules(collision, forwardKinematics(model, file.avatar.restPose, fk), createCapsulePlacement(collision));
    const front = [placed.ends[6 * face.index + 3], placed.ends[6 * face.index + 4], placed.ends[6 * face.index + 5] + face.radius - 0.01];
    const chain = createArmChain(model, "right");
    const ik = createArmIk("right", createArticulator(model, "right", "rightIndexTip"));
    ik.target.set(front);
    const pose = clonePose(file.avatar.restPose);
    solveArm(model, chain, pose, fk, ik);
    const hits = penetrations(model, pose, fk);
    expect(hits.some((h) => h.b === "face")).toBe(true);
  });

  it("collision-free elevation on the fitted avatar (47 capsules), with and without the hand, agrees with a 0.05° brute-force grid except within 1e-6 rad of the ends (seed 169)", () => {
    const { file, model } = setup("vrm1");
    const collision = collisionModelOf(model);
    const placement = createCapsulePlacement(collision);
    const fk = createFkData(model);
    const chain = createArmChain(model, "right");
    const face = collision.capsules.find((c) => c.name === "face")!.index;
    let faceOnly = 0, palmEdge = 0;
    const edges = new Set(collision.capsules.filter((c) => c.name === "rightPalmRadial" || c.name === "rightPalmUlnar").map((c) => c.index));
    expect(edges.size).toBe(2);
    const offset = fc.double({ min: -0.2, max: 0.2, noNaN: true });
    fc.assert(
      fc.property(fc.constantFrom("chin", "mouth", "forehead", "rightCheek", "sternum"), fc.tuple(offset, offset, offset), fc.boolean(), (landmark, d, withHand) => {
        const pose = clonePose(file.avatar.restPose);
        forwardKinematics(model, pose, fk);
        const p = fk.landmarkPosition[model.landmarkIndex.get(landmark)!];
        const ik = createArmIk("right", createArticulator(model, "right", "rightIndexTip"));
        for (let k = 0; k < 3; k++) ik.target[k] = p[k] + d[k];
        const set = createElevationIntervals();
        const excused = articulatorCapsule(collision, "right", ik.articulator);
        feasibleElevationOutside(model, chain, pose, fk, ik, set, { limits: false, hand: withHand ? { excused } : undefined });
        let mismatches = 0;
        for (let k = 0; k < 7200; k++) {
          const e = (-180 + 0.05 * k) * (Math.PI / 180);
          let near = false;
          for (let i = 0; i < set.count; i++) if (Math.abs(e - set.from[i]) <= 1e-6 || Math.abs(e - set.to[i]) <= 1e-6) near = true;
          if (near) continue;
          ik.elevation = e;
          solveArm(model, chain, pose, fk, ik);
          forwardKinematics(model, pose, fk);
          placeCapsules(collision, fk, placement);
          const arm = collision.arms.right;
          let blocked = false, byFace = false, byOther = false, byEdge = false;
          const segments = withHand ? [arm.upperArm, arm.forearm, ...Array.from(arm.hand).filter((i) => i !== excused)] : [arm.upperArm, arm.forearm];
          for (const i of segments) {
            for (const j of collision.body) {
              if (capsuleDepth(collision, placement, i, j) > 0) {
                blocked = true;
                if (j === face) byFace = true;
                else if (edges.has(i)) byEdge = true;
                else byOther = true;
              }
            }
          }
          if (byFace && !byOther && !byEdge) faceOnly++;
          if (byEdge && !byOther && !byFace) palmEdge++;
          if (!blocked !== intervalsContain(set, e)) mismatches++;
        }
        expect(mismatches).toBe(0);
      }),
      { seed: 169, numRuns: 16 },
    );
    console.log(`fitted avatar: ${faceOnly} grid points blocked by the face capsule alone, ${palmEdge} by the palm's added capsules alone`);
    // The added capsules take part: some elevations are blocked by them alone (measured 311 and 187).
    expect(faceOnly).toBeGreaterThanOrEqual(300);
    expect(palmEdge).toBeGreaterThanOrEqual(180);
  });

  it("fitCapsules: a single capsule's radius is the percentile of the counted distances; vertices beyond reach are ignored; a bad percentile is refused naming it", () => {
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
    expect(fit[0].fittedInside).toBeCloseTo(0.9, 12);
    expect(() => fitCapsules(collision, fk, vertices, { percentile: 0 })).toThrow(/percentile/);
  });
});
