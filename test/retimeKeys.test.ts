// Retiming a key selection (body and face together): moves and scales, snapped; a collision on a
// track or a time out of range is refused as a whole and changes nothing.
import { describe, expect, it } from "vitest";
import { createBodyModel, createPose } from "../src/core/index.ts";
import { createAnimation, createFaceAnimation, keyExpression, keyPose, retimeKeys, scaleAbout, selectionSpan } from "../src/animation/index.ts";

const model = createBodyModel();
const frame = (t: number) => Math.round(t * 30) / 30;

function setup() {
  const a = createAnimation(model);
  for (const time of [0, 0.5, 1]) keyPose(a, { part: "rightArm", time, pose: createPose(model) });
  keyPose(a, { part: "torso", time: 0.5, pose: createPose(model) });
  const face = createFaceAnimation();
  for (const time of [0.2, 0.6]) keyExpression(face, { expression: "browRaise", time, weight: 0.5 });
  return { a, face, arm: a.tracks.rightArm.keys.map((k) => k.id), brow: face.expressions[0].keys.map((k) => k.id) };
}

const times = (s: ReturnType<typeof setup>) => ({ arm: s.a.tracks.rightArm.keys.map((k) => [k.id, k.time]), torso: s.a.tracks.torso.keys.map((k) => k.time), brow: s.face.expressions[0].keys.map((k) => [k.id, k.time]) });

describe("retimeKeys", () => {
  it("moves body and face keys together, snapped to frames", () => {
    const s = setup();
    expect(retimeKeys(s.a, s.face, [s.arm[1], s.arm[2], s.brow[1]], (t) => t + 0.51, frame)).toBe(3);
    expect(times(s)).toEqual({ arm: [[s.arm[0], 0], [s.arm[1], 1], [s.arm[2], 1.5]], torso: [0.5], brow: [[s.brow[0], 0.2], [s.brow[1], frame(1.11)]] });
  });

  it("scales about the selection's start; the span says where it is", () => {
    const s = setup();
    const ids = [...s.arm, ...s.brow];
    expect(selectionSpan(s.a, s.face, ids)).toEqual({ start: 0, end: 1 });
    retimeKeys(s.a, s.face, ids, scaleAbout(0, 2), frame);
    expect(times(s).arm.map((k) => k[1])).toEqual([0, 1, 2]);
    expect(times(s).brow.map((k) => k[1])).toEqual([0.4, 1.2]);
    expect(selectionSpan(s.a, s.face, ["nope"])).toBeNull();
  });

  it("refuses keys landing on each other or on an unmoved key, and changes nothing", () => {
    const s = setup();
    const before = times(s);
    expect(() => retimeKeys(s.a, s.face, s.arm, scaleAbout(0, 0.01), frame)).toThrow(/^keys: two rightArm keys would land at 0\.000 s; nothing moved/);
    expect(() => retimeKeys(s.a, s.face, [s.arm[0]], (t) => t + 0.5, frame)).toThrow(/^keys: two rightArm keys would land at 0\.500 s/);
    expect(() => retimeKeys(s.a, s.face, [s.brow[0]], (t) => t + 0.4, frame)).toThrow(/^keys: two face browRaise keys would land/);
    expect(() => retimeKeys(s.a, s.face, [s.arm[1]], (t) => t - 1, frame)).toThrow(/outside 0…3600 s; nothing moved/);
    expect(times(s)).toEqual(before);
  });

  it("keys moving past each other on one track keep each other", () => {
    const s = setup();
    retimeKeys(s.a, s.face, [s.arm[0]], (t) => t + 2, frame);
    expect(times(s).arm).toEqual([[s.arm[1], 0.5], [s.arm[2], 1], [s.arm[0], 2]]);
  });

  it("refuses a scale factor ≤ 0", () => {
    expect(() => scaleAbout(0, 0)).toThrow(/^scale:/);
  });
});
