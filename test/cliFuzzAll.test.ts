/**
 * The seeded, smaller form of bench/cliFuzz.ts (`npx tsx bench/cliFuzz.ts 100000 14` is the full
 * run): every command through `main` with oversized and hostile values. Aim and assertion: no
 * crash, no internal error, no wrong exit code, no multi-line message, no unreadable output.
 */
import { describe, expect, it } from "vitest";
import { fuzzCli } from "../bench/cliFuzz.ts";

describe("CLI fuzz over every command", () => {
  it("800 hostile runs through main: 0 crashes, internal errors, wrong exits, multi-line messages, unreadable outputs (seed 2026)", async () => {
    const t = await fuzzCli(800, 2026);
    expect(t.examples).toEqual([]);
    expect({ crash: t.crash, internal: t.internal, wrongExit: t.wrongExit, multiLine: t.multiLine, unreadable: t.unreadable }).toEqual({ crash: 0, internal: 0, wrongExit: 0, multiLine: 0, unreadable: 0 });
    // Both outcomes in quantity: the run reaches the work and the refusals.
    expect(t.ok).toBeGreaterThan(300);
    expect(t.refused).toBeGreaterThan(100);
  }, 300_000);
});
