/** The benchmark figures quoted in README.md and docs/*.md are generated from bench/results.json, not copied. */
import { readFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { FIGURE_FILES, docFigures, renderRegions } from "../bench/docFigures.ts";
import type { Results } from "../bench/results.ts";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const results = JSON.parse(readFileSync(path.join(root, "bench", "results.json"), "utf8")) as Results;

describe("benchmark figures in the docs", () => {
  it("every marked region is what bench/docFigures.ts makes of bench/results.json (re-render: npm run bench -- --docs)", () => {
    const figures = docFigures(results);
    const used = new Set<string>();
    for (const f of FIGURE_FILES) {
      const text = readFileSync(path.join(root, f), "utf8");
      for (const m of text.matchAll(/<!-- bench:([a-z-]+) -->/g)) used.add(m[1]);
      expect(renderRegions(text, figures), f).toBe(text);
    }
    expect([...used].sort()).toEqual(Object.keys(figures).sort());
  });

  it("the README's allocation claim is what the harness measured: 'nothing' only while solve, recover and FK read 0.0 bytes per call", () => {
    const readme = readFileSync(path.join(root, "README.md"), "utf8");
    const rows = ["solveArm, swing", "recoverArm, swing", "forwardKinematics"].map((name) => results.benches.find((b) => b.group === "core" && b.name === name)!);
    const zero = rows.every((b) => b.bytesPerCall !== null && Number(b.bytesPerCall.toFixed(1)) === 0);
    if (zero) expect(readme).toContain("allocate nothing per call: the benchmark harness measures 0 bytes of heap per call");
    else expect(readme).not.toMatch(/allocate nothing per call/);
  });
});
