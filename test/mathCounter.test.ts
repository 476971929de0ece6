import { describe, expect, it } from "vitest";
import { countMathCalls, totalCalls, zeroCounts } from "../bench/mathCounter.ts";
import { articulatorAtRest } from "../src/core/armGeometry.ts";
import { createArmChain, createBodyModel, vec3 } from "../src/core/index.ts";

describe("bench/mathCounter: the instrumented count of Math calls (issue 17)", () => {
  const chain = createArmChain(createBodyModel(), "right");

  it("counts each call of a wrapped function, and adds to what the counts hold", () => {
    const counts = zeroCounts();
    countMathCalls(counts, () => articulatorAtRest(chain, vec3(0.1, 0.2, 0.3), 0.4, vec3()));
    expect(counts.sin).toBe(1);
    expect(counts.cos).toBe(1);
    expect(totalCalls(counts)).toBe(2);
    countMathCalls(counts, () => Math.atan2(1, 2) + Math.sqrt(2) + Math.hypot(3, 4) + Math.acos(0.5));
    expect([counts.atan2, counts.sqrt, counts.hypot, counts.acos, totalCalls(counts)]).toEqual([1, 1, 1, 1, 6]);
  });

  it("returns the function's result unchanged", () => {
    expect(countMathCalls(zeroCounts(), () => Math.sin(0.3) * Math.atan2(2, -1))).toBe(Math.sin(0.3) * Math.atan2(2, -1));
  });

  it("restores Math after the run, also when the function throws", () => {
    const sin = Math.sin, sqrt = Math.sqrt;
    const counts = zeroCounts();
    expect(() =>
      countMathCalls(counts, () => {
        Math.sqrt(4);
        throw new Error("boom");
      }),
    ).toThrow("boom");
    expect(Math.sin).toBe(sin);
    expect(Math.sqrt).toBe(sqrt);
    Math.sin(1);
    expect(counts.sin).toBe(0);
    expect(counts.sqrt).toBe(1);
  });
});
