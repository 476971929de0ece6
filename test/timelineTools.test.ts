// The timeline's pure helpers: ruler labels, the play range, box-select hits and how they combine,
// the retime a key drag makes, and face key copy/paste.
import { describe, expect, it } from "vitest";
import { createBodyModel } from "../src/core/index.ts";
import { copyFaceKeys, createFaceAnimation, createGazeTarget, keyExpression, keyGaze, pasteFaceKeys } from "../src/animation/index.ts";
import { rulerTicks } from "../src/app/timeline/rulerTicks.ts";
import { advance, effectiveRange, rangeFromFrames } from "../src/app/timeline/playRange.ts";
import { combineSelection, markersInRect, rectFrom } from "../src/app/timeline/keySelection.ts";
import { dragRetime, mapOf } from "../src/app/timeline/keyRetimeDrag.ts";

describe("rulerTicks", () => {
  it("labels seconds and frames, at least 64 px apart, on whole frames", () => {
    const ticks = rulerTicks(2, 30, 1200);
    // 1200 px / 60 frames = 20 px a frame: 5 frames (100 px) is the first step ≥ 64 px.
    expect(ticks.map((t) => t.frame)).toEqual([0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50, 55, 60]);
    expect(ticks[6].label).toBe("1 s · 30");
    expect(ticks[3].label).toBe("0.5 s · 15");
    expect(rulerTicks(10, 24, 600).map((t) => t.label)).toEqual(["0 s · 0", "2 s · 48", "4 s · 96", "6 s · 144", "8 s · 192", "10 s · 240"]);
    expect(rulerTicks(0, 30, 600)).toEqual([]);
  });
});

describe("play range", () => {
  it("loops within the range, starts at its start from outside, stops at its end without loop", () => {
    const r = { start: 0.5, end: 1 };
    expect(advance(0.6, 0.1, r, true)).toEqual({ time: 0.7, stopped: false });
    expect(advance(0.9, 0.2, r, true).time).toBeCloseTo(0.6, 12);
    expect(advance(0.9, 0.2, r, false)).toEqual({ time: 1, stopped: true });
    expect(advance(0.1, 0.05, r, true).time).toBeCloseTo(0.55, 12);
    expect(advance(2, 0.05, r, true).time).toBeCloseTo(0.55, 12);
    expect(effectiveRange(null, 3)).toEqual({ start: 0, end: 3 });
  });

  it("reads frames, refusing bad ones with the field's name", () => {
    expect(rangeFromFrames(6, 24, 30)).toEqual({ start: 0.2, end: 0.8 });
    expect(() => rangeFromFrames(10, 10, 30)).toThrow(/^range end: expected a frame after the start/);
    expect(() => rangeFromFrames(-1, 10, 30)).toThrow(/^range start:/);
    expect(() => rangeFromFrames(0, 1.5, 30)).toThrow(/^range end: expected a whole frame/);
  });
});

describe("box select", () => {
  const markers = [
    { id: "k1", x: 10, y: 10 },
    { id: "k2", x: 50, y: 10 },
    { id: "f1", x: 50, y: 80 },
  ];
  it("takes markers whose centre is inside, across lanes", () => {
    expect(markersInRect(markers, rectFrom(60, 90, 40, 5))).toEqual(["k2", "f1"]);
    expect(markersInRect(markers, rectFrom(0, 0, 20, 20))).toEqual(["k1"]);
  });
  it("replaces, adds or toggles", () => {
    expect(combineSelection(["k1"], ["k2", "f1"], "replace")).toEqual(["k2", "f1"]);
    expect(combineSelection(["k1", "k2"], ["k2", "f1"], "add")).toEqual(["k1", "k2", "f1"]);
    expect(combineSelection(["k1", "k2"], ["k2", "f1"], "toggle")).toEqual(["k1", "f1"]);
  });
});

describe("dragRetime", () => {
  it("moves, never before 0", () => {
    expect(dragRetime(1, 0.5, 0.5, 1, false)).toEqual({ delta: 0.5 });
    expect(dragRetime(1, -2, 0.5, 1, false)).toEqual({ delta: -0.5 });
  });
  it("scales about the end away from the grabbed key, so the grabbed key follows", () => {
    const r = dragRetime(1, 0.5, 0.5, 1, true)!;
    expect(r).toEqual({ pivot: 0.5, factor: 2 });
    expect(mapOf(r)(1)).toBe(1.5);
    const l = dragRetime(0.5, -0.25, 0.5, 1, true)!;
    expect(l).toEqual({ pivot: 1, factor: 1.5 });
    expect(mapOf(l)(0.5)).toBe(0.25);
    expect(dragRetime(1, 0.5, 1, 1, true)).toBeNull();
  });
});

describe("face key copy / paste", () => {
  it("pastes expression and gaze keys with the earliest at the time, snapped", () => {
    const model = createBodyModel();
    const face = createFaceAnimation();
    const a = keyExpression(face, { expression: "browRaise", time: 0.2, weight: 0.8, interpolation: { mode: "hold" } }).key;
    const g = keyGaze(face, { time: 0.4, target: createGazeTarget(model, { kind: "articulator", side: "right" }) }).key;
    keyExpression(face, { expression: "mouthRound", time: 0.3, weight: 0.5 });
    const copies = copyFaceKeys(face, [a.id, g.id, "k1"]);
    expect(copies).toHaveLength(2);
    const ids = pasteFaceKeys(model, face, copies, 1.01, (t) => Math.round(t * 30) / 30);
    expect(ids).toHaveLength(2);
    const brow = face.expressions.find((t) => t.name === "browRaise")!.keys;
    expect(brow.map((k) => [k.time, k.weight, k.interpolation.mode])).toEqual([[0.2, 0.8, "hold"], [1, 0.8, "hold"]]);
    expect(face.gaze.map((k) => [k.time, k.target.kind])).toEqual([[0.4, "articulator"], [1.2, "articulator"]]);
    expect(new Set([a.id, g.id, ...ids]).size).toBe(4);
  });
});
