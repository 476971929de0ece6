import { describe, expect, it } from "vitest";
import { runUsageExample } from "../examples/library/usage.ts";

describe("the README's library example", () => {
  it("solves, recovers after an FK edit, and the next solve moves nothing", () => {
    const r = runUsageExample();
    expect(r.solved.status).toBe("ok");
    expect(r.solved.distance).toBeLessThan(1e-12);
    expect(r.recoveredTargetError).toBeLessThan(1e-12);
    expect(r.moved).toBeLessThan(1e-12);
  });
});
