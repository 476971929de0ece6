/**
 * The core's hypot2/3/4 replace Math.hypot in hot paths (which allocates on Node 20): they must
 * agree with it to rounding in the ordinary range and exactly where it takes over (huge, tiny,
 * subnormal, zero), and never give NaN or Infinity for finite input.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { hypot2, hypot3, hypot4 } from "../src/core/math/hypot.ts";

const ulps = (a: number, b: number) => (a === b ? 0 : Math.abs(a - b) / (Number.EPSILON * Math.max(Math.abs(a), Math.abs(b))));

describe("hypot2/3/4", () => {
  it("agree with Math.hypot within 2 ulps on random finite values over the whole double range (seed 31)", () => {
    const value = fc.double({ noNaN: true, noDefaultInfinity: true });
    fc.assert(
      fc.property(value, value, value, value, (x, y, z, w) => {
        expect(ulps(hypot2(x, y), Math.hypot(x, y))).toBeLessThanOrEqual(2);
        expect(ulps(hypot3(x, y, z), Math.hypot(x, y, z))).toBeLessThanOrEqual(2);
        expect(ulps(hypot4(x, y, z, w), Math.hypot(x, y, z, w))).toBeLessThanOrEqual(2);
      }),
      { seed: 31, numRuns: 20_000 },
    );
  });

  it("agree with Math.hypot within 2 ulps in the range the core works in, ±1000 (seed 32)", () => {
    const value = fc.double({ min: -1000, max: 1000, noNaN: true });
    fc.assert(
      fc.property(value, value, value, value, (x, y, z, w) => {
        expect(ulps(hypot2(x, y), Math.hypot(x, y))).toBeLessThanOrEqual(2);
        expect(ulps(hypot3(x, y, z), Math.hypot(x, y, z))).toBeLessThanOrEqual(2);
        expect(ulps(hypot4(x, y, z, w), Math.hypot(x, y, z, w))).toBeLessThanOrEqual(2);
      }),
      { seed: 32, numRuns: 20_000 },
    );
  });

  it("stay finite and exact where the sum of squares would overflow or underflow", () => {
    expect(hypot3(1e200, 1e200, 0)).toBe(Math.hypot(1e200, 1e200, 0));
    expect(hypot2(3e-200, 4e-200)).toBe(Math.hypot(3e-200, 4e-200));
    expect(hypot4(5e-324, 0, 0, 0)).toBe(5e-324);
    expect(hypot3(0, -0, 0)).toBe(0);
    expect(hypot2(-3, 4)).toBe(5);
    expect(Number.isFinite(hypot4(1.7e308, 1.7e308, 0, 0))).toBe(false); // as Math.hypot: the true value overflows
  });
});
