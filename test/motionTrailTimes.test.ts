// The motion trails' sample times (src/app/scene/motionTrails.ts): every frame of the play range
// set on the timeline, else of 0 … the last key; thinned evenly past MAX_TRAIL_SAMPLES.
import { describe, expect, it } from "vitest";
import { MAX_TRAIL_SAMPLES, trailTimes } from "../src/app/scene/motionTrails.ts";

const frames = (times: number[], fps: number) => times.map((t) => Math.round(t * fps));

describe("motion trail times", () => {
  it("cover 0 … the last key without a range, and exactly the range's frames when one is set", () => {
    expect(frames(trailTimes(null, 0.5, 30, 2), 30)).toEqual(Array.from({ length: 16 }, (_, i) => i));
    const ranged = trailTimes({ start: 0.2, end: 0.4 }, 0.5, 30, 2);
    expect(frames(ranged, 30)).toEqual([6, 7, 8, 9, 10, 11, 12]);
    expect(ranged[0]).toBe(6 / 30); // on frames, as playback samples them
    // A range past the last key is sampled too (playback holds the last pose there).
    expect(frames(trailTimes({ start: 0.4, end: 1 }, 0.5, 30, 2), 30)).toEqual(Array.from({ length: 19 }, (_, i) => 12 + i));
    expect(trailTimes({ start: 0.2, end: 0.4 }, 0.5, 30, 0)).toEqual([]);
  });

  it("a long range is thinned evenly to at most MAX_TRAIL_SAMPLES, starting at its start and ending at its end", () => {
    const t = trailTimes({ start: 10, end: 200 }, 300, 30, 5);
    expect(t.length).toBeLessThanOrEqual(MAX_TRAIL_SAMPLES);
    expect(t.length).toBeGreaterThan(MAX_TRAIL_SAMPLES / 2);
    expect(t[0]).toBe(10);
    expect(t[t.length - 1]).toBe(200);
    // 2 048 frames and one more: the last frame is still in, within the bound.
    const edge = trailTimes({ start: 0, end: MAX_TRAIL_SAMPLES / 30 }, 300, 30, 5);
    expect(edge.length).toBeLessThanOrEqual(MAX_TRAIL_SAMPLES);
    expect(edge[edge.length - 1]).toBe(MAX_TRAIL_SAMPLES / 30);
  });
});
