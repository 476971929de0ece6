import fc from "fast-check";
import { Euler, Quaternion, Vector3 } from "three";
import { describe, expect, it } from "vitest";
import {
  DEFAULT_EYE_RANGE,
  createBodyModel,
  createFkData,
  createPose,
  forwardKinematics,
  setAngle,
  vec3,
} from "../src/core/index.ts";
import {
  type Easing,
  type FaceInterpolationMode,
  createAnimation,
  createFaceAnimation,
  createFaceEvaluator,
  createFaceFrame,
  createGazeTarget,
  evaluateFace,
  expressionWeightAt,
  findExpressionTrack,
  keyExpression,
  keyGaze,
  missingExpressions,
  missingExpressionsNotice,
  removeFaceKey,
  retimeKeys,
} from "../src/animation/index.ts";
import * as animationApi from "../src/animation/index.ts";

const model = createBodyModel();
const DEG = Math.PI / 180;
const easingArb = fc.constantFrom<Easing>("linear", "in", "out", "inOut");
const modeArb = fc.constantFrom<FaceInterpolationMode>("blend", "hold");
const weightArb = fc.double({ min: 0, max: 1, noNaN: true });
const keysArb = fc.uniqueArray(fc.tuple(fc.integer({ min: 0, max: 300 }), weightArb, modeArb, easingArb), { minLength: 2, maxLength: 6, selector: (k) => k[0] });

function faceWith(keys: [number, number, FaceInterpolationMode, Easing][]) {
  const face = createFaceAnimation();
  for (const [t, weight, mode, ease] of keys) keyExpression(face, { expression: "browRaise", time: t / 100, weight, interpolation: { mode, ease } });
  return face;
}

describe("expression tracks", () => {
  it("weights hit their keys exactly (seed 21)", () => {
    fc.assert(
      fc.property(keysArb, (keys) => {
        const track = findExpressionTrack(faceWith(keys), "browRaise")!;
        for (const key of track.keys) expect(expressionWeightAt(track.keys, key.time)).toBe(key.weight);
      }),
      { seed: 21, numRuns: 200 },
    );
  });

  it("holds hold: a hold segment has its first key's weight until the next key (seed 22)", () => {
    fc.assert(
      fc.property(keysArb, fc.double({ min: 0, max: 0.999, noNaN: true }), (keys, s) => {
        const track = findExpressionTrack(faceWith(keys), "browRaise")!;
        for (let i = 0; i + 1 < track.keys.length; i++) {
          const a = track.keys[i], b = track.keys[i + 1];
          if (a.interpolation.mode !== "hold") continue;
          expect(expressionWeightAt(track.keys, a.time + s * (b.time - a.time))).toBe(a.weight);
        }
      }),
      { seed: 22, numRuns: 200 },
    );
  });

  it("easing is monotone between keys and stays between the two weights (seed 23, 1e-12)", () => {
    fc.assert(
      fc.property(weightArb, weightArb, easingArb, (wa, wb, ease) => {
        const face = createFaceAnimation();
        keyExpression(face, { expression: "aa", time: 0.5, weight: wa, interpolation: { mode: "blend", ease } });
        keyExpression(face, { expression: "aa", time: 1.3, weight: wb });
        const keys = findExpressionTrack(face, "aa")!.keys;
        const sign = Math.sign(wb - wa);
        let prev = wa;
        for (let i = 1; i <= 80; i++) {
          const w = expressionWeightAt(keys, 0.5 + (0.8 * i) / 80);
          expect(sign * (w - prev)).toBeGreaterThanOrEqual(-1e-12);
          expect(w).toBeGreaterThanOrEqual(Math.min(wa, wb) - 1e-12);
          expect(w).toBeLessThanOrEqual(Math.max(wa, wb) + 1e-12);
          prev = w;
        }
        expect(prev).toBe(wb);
      }),
      { seed: 23, numRuns: 200 },
    );
  });

  it("before the first key and after the last a track keeps their weights", () => {
    const face = createFaceAnimation();
    keyExpression(face, { expression: "ou", time: 1, weight: 0.3 });
    keyExpression(face, { expression: "ou", time: 2, weight: 0.8 });
    const keys = findExpressionTrack(face, "ou")!.keys;
    expect(expressionWeightAt(keys, 0)).toBe(0.3);
    expect(expressionWeightAt(keys, 5)).toBe(0.8);
  });

  it("rejects bad weights, names and times with the field", () => {
    const face = createFaceAnimation();
    expect(() => keyExpression(face, { expression: "aa", time: 0, weight: 1.5 })).toThrow("weight: expected a weight from 0 to 1, got 1.5");
    expect(() => keyExpression(face, { expression: "aa", time: 0, weight: Number.NaN })).toThrow("weight:");
    expect(() => keyExpression(face, { expression: "x".repeat(65), time: 0, weight: 1 })).toThrow("expression: expected an expression name of at most 64 characters, got 65");
    expect(() => keyExpression(face, { expression: "", time: 0, weight: 1 })).toThrow("expression: expected a non-empty");
    expect(() => keyExpression(face, { expression: "a\nb", time: 0, weight: 1 })).toThrow("control characters");
    expect(() => keyExpression(face, { expression: "aa", time: -1, weight: 1 })).toThrow("time: expected seconds from 0 to 3600");
    expect(face.expressions).toHaveLength(0);
  });

  it("keeps custom expressions and a key the avatar lacks, with a notice naming it", () => {
    const face = createFaceAnimation();
    keyExpression(face, { expression: "cheekPuff", time: 0, weight: 1 });
    keyExpression(face, { expression: "My Custom Smirk", time: 0.5, weight: 0.5 });
    keyExpression(face, { expression: "happy", time: 0, weight: 1 });
    const missing = missingExpressions(face, ["happy", "aa"]);
    expect(missing).toEqual(["cheekPuff", "My Custom Smirk"]);
    expect(missingExpressionsNotice(missing, "Avatar “Alicia”")).toBe(
      'Avatar “Alicia” has no expression "cheekPuff", "My Custom Smirk": the keys are kept and play on avatars that have them',
    );
    expect(missingExpressionsNotice([], "x")).toBeNull();
    expect(face.expressions.map((t) => t.name)).toEqual(["cheekPuff", "My Custom Smirk", "happy"]);
    const frame = evaluateFace(face, 0.5, forwardKinematics(model, createPose(model), createFkData(model)), vec3(), createFaceEvaluator(model), createFaceFrame());
    expect(frame.weights).toEqual({ cheekPuff: 1, "My Custom Smirk": 0.5, happy: 1 });
  });

  it("face keys retime through retimeKeys, the one rule: passing each other keeps both, landing on a key is refused naming the track and frame", () => {
    // The face-only retimeFaceKeys (which let a key landing on another replace it) is gone from
    // the API: retimeKeys is the one retime, for body and face keys alike.
    expect(Object.keys(animationApi)).not.toContain("retimeFaceKeys");
    const face = createFaceAnimation();
    const body = createAnimation(model);
    const a = keyExpression(face, { expression: "aa", time: 0.2, weight: 0.1 }).key;
    const b = keyExpression(face, { expression: "aa", time: 0.4, weight: 0.9 }).key;
    const g = keyGaze(face, { time: 0, target: createGazeTarget(model, { kind: "viewer" }) }).key;
    const g2 = keyGaze(face, { time: 1, target: createGazeTarget(model, { kind: "ahead" }) }).key;
    expect(retimeKeys(body, face, [a.id, g.id], (t) => t + 0.3)).toBe(2);
    expect(findExpressionTrack(face, "aa")!.keys.map((k) => [k.id, k.time])).toEqual([[b.id, 0.4], [a.id, 0.5]]);
    expect(face.gaze.map((k) => [k.id, k.time])).toEqual([[g.id, 0.3], [g2.id, 1]]);
    const before = structuredClone(face);
    expect(() => retimeKeys(body, face, [a.id], (t) => t - 0.1, (t) => Math.round(t * 30) / 30, 30)).toThrow(/^keys: two face aa keys would land at 0\.400 s \(frame 12\); nothing moved$/);
    expect(() => retimeKeys(body, face, [g.id], (t) => t + 0.7, (t) => t, 30)).toThrow(/^keys: two gaze keys would land at 1\.000 s \(frame 30\); nothing moved$/);
    expect(face).toEqual(before);
    expect(() => retimeKeys(body, face, [a.id], () => Number.NaN)).toThrow(/^keys: a face aa key would move to NaN s/);
  });

  it("keying the same moment replaces; removing the last key removes the track", () => {
    const face = createFaceAnimation();
    const a = keyExpression(face, { expression: "oh", time: 1, weight: 0.2 }).key;
    const b = keyExpression(face, { expression: "oh", time: 1, weight: 0.9 });
    expect(b.replaced).toBe(a);
    expect(findExpressionTrack(face, "oh")!.keys).toEqual([b.key]);
    expect(removeFaceKey(face, b.key.id)).toBe(b.key);
    expect(face.expressions).toHaveLength(0);
  });
});

/** The eye's world direction as the three.js adapter turns the eye object: Euler(−pitch, yaw, 0, "YXZ") under the head. */
function threeGaze(headQ: ArrayLike<number>, yaw: number, pitch: number): Vector3 {
  const head = new Quaternion(headQ[0], headQ[1], headQ[2], headQ[3]);
  const eye = new Quaternion().setFromEuler(new Euler(-pitch, yaw, 0, "YXZ"));
  return new Vector3(0, 0, 1).applyQuaternion(head.multiply(eye));
}

function angleDeg(a: Vector3, b: Vector3): number {
  return a.angleTo(b) / DEG;
}

describe("eye gaze", () => {
  const r = DEFAULT_EYE_RANGE;
  // A head pose from the neck's and head's ranges (flexion, bend, twist; degrees).
  const headPoseArb = fc.tuple(fc.double({ min: -25, max: 25, noNaN: true }), fc.double({ min: -20, max: 20, noNaN: true }), fc.double({ min: -30, max: 30, noNaN: true }));

  function frameFor(head: [number, number, number], target: ReturnType<typeof createGazeTarget>) {
    const pose = createPose(model);
    setAngle(model, pose, "neck", "flexion", (head[0] / 2) * DEG);
    setAngle(model, pose, "head", "flexion", (head[0] / 2) * DEG);
    setAngle(model, pose, "neck", "lateralBend", head[1] * DEG);
    setAngle(model, pose, "head", "twist", head[2] * DEG);
    const fk = forwardKinematics(model, pose, createFkData(model));
    const face = createFaceAnimation();
    keyGaze(face, { time: 0, target });
    const ev = createFaceEvaluator(model);
    const frame = evaluateFace(face, 0, fk, vec3(0, 1.45, 2.4), ev, createFaceFrame());
    return { fk, ev, frame };
  }

  it("points each eye at a target inside the range within 0.1° (seed 24), head turned; measured worst 1.5e-6° (seed 24: below 2e-6°)", () => {
    let worst = 0;
    fc.assert(
      fc.property(
        headPoseArb,
        fc.double({ min: -0.95, max: 0.95, noNaN: true }),
        fc.double({ min: -0.95, max: 0.95, noNaN: true }),
        fc.double({ min: 0.25, max: 3, noNaN: true }),
        (head, sx, sy, dist) => {
          // A direction inside both eyes' ranges (the inner limit bounds both sides), from the midpoint.
          const yaw = sx * r.inner * 0.8, pitch = sy * Math.min(r.up, r.down) * 0.8;
          const { fk } = frameFor(head, createGazeTarget(model, { kind: "ahead" }));
          const hq = fk.worldRotation[model.jointIndex.head];
          // Each eye turns about a centre 12 mm behind its eye landmark, along the head's forward axis.
          const back = new Vector3(0, 0, -0.012).applyQuaternion(new Quaternion(hq[0], hq[1], hq[2], hq[3]));
          const eye = (side: "left" | "right") => new Vector3(...fk.landmarkPosition[model.landmarkIndex.get(`${side}Eye`)!]).add(back);
          const mid = eye("left").add(eye("right")).multiplyScalar(0.5);
          const target = threeGaze(hq, yaw, pitch).multiplyScalar(dist).add(mid);
          const { frame } = frameFor(head, createGazeTarget(model, { kind: "point", point: [target.x, target.y, target.z] }));
          for (const side of ["left", "right"] as const) {
            const a = frame.gaze[side];
            const want = target.clone().sub(eye(side));
            expect(a.clamped).toBe(false);
            const err = angleDeg(threeGaze(hq, a.yaw, a.pitch), want);
            expect(err).toBeLessThan(0.1);
            worst = Math.max(worst, err);
          }
        },
      ),
      { seed: 24, numRuns: 150 },
    );
    // The requirement is 0.1°; what is left is rounding: Vector3.angleTo (an acos) cannot resolve less than ≈ 1e-6° near 0.
    expect(worst).toBeLessThan(2e-6);
  });

  it("clamps a target outside the range to the range's edge (seed 25)", () => {
    fc.assert(
      fc.property(headPoseArb, fc.boolean(), fc.double({ min: 5, max: 80, noNaN: true }), (head, left, over) => {
        const probe = frameFor(head, createGazeTarget(model, { kind: "ahead" }));
        const hq = probe.fk.worldRotation[model.jointIndex.head];
        // Far to one side, level: beyond the outer limit of one eye and the inner of the other.
        const yaw = (left ? 1 : -1) * (r.outer + over * DEG);
        const target = threeGaze(hq, Math.max(-170 * DEG, Math.min(170 * DEG, yaw)), 0).multiplyScalar(2).add(new Vector3(...probe.ev.eye.left));
        const { frame } = frameFor(head, createGazeTarget(model, { kind: "point", point: [target.x, target.y, target.z] }));
        const outer = left ? frame.gaze.left : frame.gaze.right;
        const inner = left ? frame.gaze.right : frame.gaze.left;
        expect(outer.clamped).toBe(true);
        expect(inner.clamped).toBe(true);
        expect(outer.yaw).toBe(left ? r.outer : -r.outer);
        expect(inner.yaw).toBe(left ? r.inner : -r.inner);
        expect(Math.abs(outer.pitch)).toBeLessThan(2 * DEG);
      }),
      { seed: 25, numRuns: 150 },
    );
    const up = frameFor([0, 0, 0], createGazeTarget(model, { kind: "landmark", landmark: "topOfHead" })).frame.gaze.left;
    expect(up.pitch).toBe(r.up);
    expect(up.clamped).toBe(true);
  });

  it("follows the viewer, a landmark and a hand; blends between keys; a hold holds", () => {
    const pose = createPose(model);
    const fk = forwardKinematics(model, pose, createFkData(model));
    const ev = createFaceEvaluator(model);
    const viewer = vec3(0.6, 1.7, 2);
    const face = createFaceAnimation();
    keyGaze(face, { time: 0, target: createGazeTarget(model, { kind: "viewer" }), interpolation: { mode: "hold" } });
    keyGaze(face, { time: 1, target: createGazeTarget(model, { kind: "articulator", side: "right" }), interpolation: { mode: "blend", ease: "linear" } });
    keyGaze(face, { time: 2, target: createGazeTarget(model, { kind: "landmark", landmark: "leftPalm" }) });
    const hq = fk.worldRotation[model.jointIndex.head];
    const at = (t: number) => {
      const f = evaluateFace(face, t, fk, viewer, ev, createFaceFrame());
      return { yaw: f.gaze.left.yaw, pitch: f.gaze.left.pitch, target: Array.from(f.gaze.target) };
    };
    const v = at(0.5);
    expect(v.target).toEqual(Array.from(viewer));
    expect(angleDeg(threeGaze(hq, v.yaw, v.pitch), new Vector3(...viewer).sub(new Vector3(...ev.eye.left)))).toBeLessThan(0.1);
    expect(at(0.999)).toEqual(v);
    const tip = fk.landmarkPosition[model.landmarkIndex.get("rightIndexTip")!];
    expect(at(1).target).toEqual(Array.from(tip));
    const palm = Array.from(fk.landmarkPosition[model.landmarkIndex.get("leftPalm")!]);
    const mid = at(1.5);
    for (let c = 0; c < 3; c++) expect(mid.target[c]).toBeCloseTo((tip[c] + palm[c]) / 2, 12);
    const a = at(1), b = at(2);
    expect(mid.yaw).toBeCloseTo((a.yaw + b.yaw) / 2, 12);
    expect(at(3)).toEqual(b);
  });

  it("rejects bad gaze targets with the field", () => {
    expect(() => createGazeTarget(model, { kind: "landmark", landmark: "elbowPit" })).toThrow('target.landmark: unknown landmark "elbowPit"');
    expect(() => createGazeTarget(model, { kind: "point", point: [0, Number.NaN, 1] })).toThrow("target.point: expected [x, y, z]");
    expect(() => createGazeTarget(model, { kind: "articulator", side: "right", articulator: "leftIndexTip" })).toThrow("target.articulator");
    expect(() => createGazeTarget(model, { kind: "stare" } as never)).toThrow("target.kind: expected one of ahead, point, landmark, viewer, articulator");
  });
});
