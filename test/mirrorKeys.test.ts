// Mirroring a time range of an animation: the mirrored animation plays the mirror image of the
// original at every time in the range (joint and path mode), the IK parameters equal those keyed
// from the mirrored pose, keys outside the range stay, and the face's sides swap.
import { describe, expect, it } from "vitest";
import { createBodyModel, createPose, maxAngleDifference, mirrorPose, setAngle, vec3 } from "../src/core/index.ts";
import {
  createAnimation,
  createEvaluator,
  createFaceAnimation,
  createGazeTarget,
  createContact,
  evaluate,
  findKey,
  keyExpression,
  keyGaze,
  keyPose,
  mirrorAnimationRange,
  mirrorSideName,
} from "../src/animation/index.ts";

const model = createBodyModel();
const DEG = Math.PI / 180;

function poseA() {
  const p = createPose(model);
  setAngle(model, p, "rightUpperArm", "swingUp", 40 * DEG);
  setAngle(model, p, "rightUpperArm", "swingForward", 30 * DEG);
  setAngle(model, p, "rightLowerArm", "flexion", 90 * DEG);
  setAngle(model, p, "leftLowerArm", "flexion", 20 * DEG);
  setAngle(model, p, "rightIndexProximal", "flexion", 50 * DEG);
  setAngle(model, p, "neck", "twist", 15 * DEG);
  setAngle(model, p, "spine", "lateralBend", 5 * DEG);
  p.rootPosition[0] = 0.05;
  return p;
}

function poseB() {
  const p = createPose(model);
  setAngle(model, p, "rightUpperArm", "swingUp", 10 * DEG);
  setAngle(model, p, "rightLowerArm", "flexion", 30 * DEG);
  setAngle(model, p, "leftUpperArm", "swingUp", 60 * DEG);
  setAngle(model, p, "leftLowerArm", "flexion", 100 * DEG);
  setAngle(model, p, "head", "flexion", -8 * DEG);
  return p;
}

function twoKeyAnimation(mode: "joint" | "path") {
  const a = createAnimation(model);
  const interpolation = { leftArm: { mode }, rightArm: { mode } } as const;
  keyPose(a, { part: "body", time: 0, pose: poseA(), interpolation });
  keyPose(a, { part: "body", time: 1, pose: poseB(), interpolation });
  return a;
}

describe("mirrorAnimationRange", () => {
  for (const mode of ["joint", "path"] as const) {
    it(`plays the mirror image at every frame of the range (${mode} mode, 1e-9 rad)`, () => {
      const original = twoKeyAnimation(mode);
      const mirrored = twoKeyAnimation(mode);
      expect(mirrorAnimationRange(mirrored, null, 0, 1)).toBe(10);
      const ev = createEvaluator(model);
      const a = createPose(model), b = createPose(model), m = createPose(model);
      let worst = 0;
      for (let f = 0; f <= 30; f++) {
        evaluate(original, f / 30, a, ev);
        evaluate(mirrored, f / 30, b, ev);
        mirrorPose(model, a, m);
        worst = Math.max(worst, maxAngleDifference(m, b));
        for (let i = 0; i < 3; i++) expect(b.rootPosition[i]).toBeCloseTo(m.rootPosition[i], 12);
      }
      expect(worst).toBeLessThan(1e-9);
    });
  }

  it("gives the IK parameters of keying the mirrored pose (1e-9)", () => {
    const a = createAnimation(model);
    keyPose(a, { part: "rightArm", time: 0, pose: poseA(), arms: { right: { contact: null } } });
    mirrorAnimationRange(a, null, 0, 0);
    const expected = createAnimation(model);
    const m = mirrorPose(model, poseA(), createPose(model));
    keyPose(expected, { part: "leftArm", time: 0, pose: m });
    const got = a.tracks.leftArm.keys[0].arm!;
    const want = expected.tracks.leftArm.keys[0].arm!;
    expect(a.tracks.rightArm.keys).toEqual([]);
    expect(got.articulator.landmark).toBe("leftMiddleTip");
    expect(got.articulator.joint).toBe(want.articulator.joint);
    for (let i = 0; i < 3; i++) {
      expect(got.target[i]).toBeCloseTo(want.target[i], 9);
      expect(got.wrist[i]).toBeCloseTo(want.wrist[i], 9);
      expect(got.articulator.offset[i]).toBeCloseTo(want.articulator.offset[i], 12);
    }
    expect(got.elevation).toBeCloseTo(want.elevation, 9);
  });

  it("mirrors a contact onto the other side's landmark", () => {
    const a = createAnimation(model);
    const pose = createPose(model);
    setAngle(model, pose, "rightUpperArm", "swingUp", 60 * DEG);
    setAngle(model, pose, "rightUpperArm", "swingForward", 60 * DEG);
    setAngle(model, pose, "rightLowerArm", "flexion", 120 * DEG);
    keyPose(a, { part: "rightArm", time: 0.5, pose, arms: { right: { contact: createContact(model, { landmark: "rightCheek" }, "contact", "right") } } });
    mirrorAnimationRange(a, null, 0, 1);
    const contact = a.tracks.leftArm.keys[0].arm!.contact!;
    expect(contact.landmark).toBe("leftCheek");
    expect(contact.joint).toBe(model.jointIndex.head);
  });

  it("leaves keys outside the range alone and keeps ids", () => {
    const a = twoKeyAnimation("joint");
    keyPose(a, { part: "body", time: 2, pose: poseA() });
    const outside = a.tracks.rightArm.keys.find((k) => k.time === 2)!;
    const before = outside.angles.slice();
    const rightId = a.tracks.rightArm.keys.find((k) => k.time === 1)!.id;
    const leftId = a.tracks.leftArm.keys.find((k) => k.time === 1)!.id;
    const rightAt0 = a.tracks.rightArm.keys[0];
    mirrorAnimationRange(a, null, 0.5, 1.5);
    expect(a.tracks.rightArm.keys.map((k) => [k.id, k.time])).toEqual([[rightAt0.id, 0], [leftId, 1], [outside.id, 2]]);
    expect(a.tracks.rightArm.keys[0]).toBe(rightAt0);
    expect(Array.from(outside.angles)).toEqual(Array.from(before));
    expect(findKey(a, rightId)!.track).toBe("leftArm");
  });

  it("swaps the face's sides: blinkLeft ↔ blinkRight, gaze at a hand or a point", () => {
    const a = createAnimation(model);
    const face = createFaceAnimation();
    keyExpression(face, { expression: "blinkLeft", time: 0.2, weight: 0.7 });
    keyExpression(face, { expression: "blinkLeft", time: 3, weight: 0.4 });
    keyExpression(face, { expression: "browRaise", time: 0.2, weight: 1 });
    keyGaze(face, { time: 0.2, target: createGazeTarget(model, { kind: "articulator", side: "right" }) });
    keyGaze(face, { time: 0.4, target: createGazeTarget(model, { kind: "point", point: [0.3, 1.5, 0.5] }) });
    keyGaze(face, { time: 0.6, target: createGazeTarget(model, { kind: "landmark", landmark: "leftPalm" }) });
    expect(mirrorAnimationRange(a, face, 0, 1)).toBe(4);
    expect(face.expressions.map((t) => [t.name, t.keys.map((k) => [k.time, k.weight])])).toEqual([
      ["blinkLeft", [[3, 0.4]]],
      ["browRaise", [[0.2, 1]]],
      ["blinkRight", [[0.2, 0.7]]],
    ]);
    const g = face.gaze.map((k) => k.target);
    expect(g[0]).toMatchObject({ kind: "articulator", side: "left", articulator: { landmark: "leftIndexTip" } });
    expect(g[1]).toEqual({ kind: "point", point: vec3(-0.3, 1.5, 0.5) });
    expect(g[2]).toMatchObject({ kind: "landmark", landmark: "rightPalm" });
    expect(mirrorSideName("chin")).toBe("chin");
  });

  it("refuses a bad range, naming it", () => {
    expect(() => mirrorAnimationRange(createAnimation(model), null, 2, 1)).toThrow(/^range:/);
  });
});
