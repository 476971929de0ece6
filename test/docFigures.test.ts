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

  it("the README states the measured allocation per call, not 'nothing'", () => {
    const readme = readFileSync(path.join(root, "README.md"), "utf8");
    expect(readme).not.toMatch(/allocate nothing per call/);
    const solve = results.benches.find((b) => b.group === "core" && b.name === "solveArm, swing")!;
    expect(readme).toContain(`measures ${Math.round(solve.bytesPerCall!)}, `);
  });
});
