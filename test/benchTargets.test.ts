/**
 * Issue 17: the core.bench solve cases time the solve they mean to time — every target they cycle
 * through is reachable with the wrist they solve with (it was 282 of 10 000 unreachable when the
 * targets were made with random wrists and solved at wrist 0, so ~3 % took the clamp path).
 */
import { describe, expect, it } from "vitest";
import { armFixture, countUnreachable, reachableTargets } from "../bench/fixtures.ts";

describe("core.bench targets (issue 17)", () => {
  for (const mode of ["swing", "spherical"] as const) {
    it(`are all reachable with the wrist the bench solves with (${mode}, seed 11, the bench's elevations)`, () => {
      const f = armFixture("right", mode);
      const n = 1024;
      const targets = reachableTargets(f, n, 11, f.ik.wrist);
      const elevations = Float64Array.from({ length: n }, (_, i) => -1 + (2 * i) / n);
      expect(countUnreachable(f, targets, `test ${mode}`, f.ik.wrist, (k) => elevations[(k * 7) & (n - 1)])).toBe(0);
    });
  }

  it("the count sees unreachable targets: the same targets moved 2 m to the side are all counted", () => {
    const f = armFixture("right");
    const targets = reachableTargets(f, 256, 11, f.ik.wrist);
    for (let k = 0; k < targets.length; k += 3) targets[k] += 2;
    expect(countUnreachable(f, targets, "test (expected)", f.ik.wrist)).toBe(256);
  });
});
