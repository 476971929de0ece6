/**
 * The benchmark figures quoted outside docs/benchmarks.md (README.md, docs/limits.md,
 * docs/interchange.md), generated from bench/results.json into marked regions
 *
 *   <!-- bench:NAME --> … <!-- /bench:NAME -->
 *
 * so no figure is copied by hand. `npm run bench -- --docs` rewrites them with the page
 * (bench/docs.ts); `test/docFigures.test.ts` fails when a region differs from what the committed
 * results give (a hand edit, or results re-run without re-rendering).
 */
import { readFileSync, writeFileSync } from "node:fs";
import path from "node:path";
import type { Results } from "./results.ts";

type Bench = Results["benches"][number];

function bench(results: Results, group: string, name: string): Bench {
  const b = results.benches.find((x) => x.group === group && x.name === name);
  if (!b) throw new Error(`bench/results.json has no "${group}" / "${name}": run the full benchmarks`);
  return b;
}

function headline(results: Results, file: string, key: string): number {
  const r = results.reports.find((x) => x.file === file);
  const v = r?.headline?.[key];
  if (typeof v !== "number") throw new Error(`bench/results.json has no headline "${key}" in ${file}`);
  return v;
}

function table(results: Results, file: string, index: number) {
  const r = results.reports.find((x) => x.file === file);
  const t = r?.tables[index];
  if (!t) throw new Error(`bench/results.json has no table ${index} in ${file}`);
  return t;
}

/** A figure that may be missing from the results (rows added since the last full run): "not measured". */
function optionalBench(results: Results, name: string): Bench | undefined {
  return results.benches.find((x) => x.group === "core" && x.name === name);
}

function optionalHeadline(results: Results, file: string, key: string): number | undefined {
  const v = results.reports.find((x) => x.file === file)?.headline?.[key];
  return typeof v === "number" ? v : undefined;
}

const nsOrMissing = (b: Bench | undefined) => (b ? `${Math.round(b.medianNs)} ns` : "not measured");
const countOrMissing = (v: number | undefined) => (v === undefined ? "not measured" : `${Number(v.toFixed(2))}`);

const us = (ns: number) => `${(ns / 1000).toFixed(ns < 10_000 ? 1 : 0)} µs`;
const ms = (ns: number) => `${Math.round(ns / 1e6)} ms`;
const times = (x: number) => `${x.toFixed(1)}×`;
const bytes = (b: number | null) => (b === null ? "n/a" : `${Math.round(b)}`);
const percent = (x: number) => `${Math.round(x)} %`;
const mm = (x: number) => (x < 1e-3 ? x.toExponential(1) : x < 10 ? x.toFixed(2) : Math.round(x).toString());

/** The text of every region, by name. */
export function docFigures(results: Results): Record<string, string> {
  const solve = bench(results, "core", "solveArm, swing");
  const recover = bench(results, "core", "recoverArm, swing");
  const fk = bench(results, "core", "forwardKinematics");
  const cold = table(results, "solvers", 0).rows[0];
  const tracking = table(results, "solvers", 1).rows[0];
  const h = (k: string) => headline(results, "solvers", k);
  const dlsTracking = h("tracking: DLS time / elbowroom time");
  const m = results.machine;
  const limitsFeasible = bench(results, "limits", "feasibleElevation");
  const limitsClamp = bench(results, "limits", "solveArmWithLimits, clamp");
  const bvhExport = bench(results, "BVH (10 000 frames)", "exportBvh");
  const bvhParse = bench(results, "BVH (10 000 frames)", "parseBvh");
  const bvhImport = bench(results, "BVH (10 000 frames)", "parseBvh + importBvh");
  const setPose = bench(results, "three.js adapter (A-pose character)", "setPose");
  const getPose = bench(results, "three.js adapter (A-pose character)", "getPose");
  const when = `${results.date.slice(0, 10)}, ${m.cores} cores, Node ${m.node}, load average ${m.loadAverage} at the start`;
  return {
    "readme-allocation": [solve, recover, fk].every((b) => b.bytesPerCall !== null && Math.round(b.bytesPerCall) === 0)
      ? `The core (\`src/core\`) is strict TypeScript with no DOM and no three.js; solve, recover and FK ` +
        `allocate nothing per call: the benchmark harness measures 0 bytes of heap per call for \`solveArm\`, ` +
        `\`recoverArm\` and \`forwardKinematics\` (scratch is module-level, and no double crosses a call V8 might ` +
        `not inline; [docs/benchmarks.md](docs/benchmarks.md)).`
      : `The core (\`src/core\`) is strict TypeScript with no DOM and no three.js; solve, recover and FK ` +
        `create no objects per call (their scratch is module-level), but the benchmark harness measures ` +
        `${bytes(solve.bytesPerCall)}, ${bytes(recover.bytesPerCall)} and ${bytes(fk.bytesPerCall)} bytes of heap per call ` +
        `(\`solveArm\`, \`recoverArm\`, \`forwardKinematics\`; V8 boxing doubles across calls it does not inline; ` +
        `[docs/benchmarks.md](docs/benchmarks.md)).`,
    "readme-measured": [
      `From [docs/benchmarks.md](docs/benchmarks.md) (\`npm run bench -- --docs\`; ${when}), same arm, same seeded targets:`,
      "",
      "| | elbowroom | three.js CCDIKSolver (10 / 100 iterations) | damped least squares (textbook baseline) |",
      "| --- | --- | --- | --- |",
      `| time per solve, cold start | ${Number(cold[1]).toFixed(1)} µs | ${times(h("cold start: CCD (10 it.) time / elbowroom time"))} / ${times(h("cold start: CCD (100 it.) time / elbowroom time"))} slower | ${times(h("cold start: DLS time / elbowroom time"))} slower |`,
      `| time per solve, tracking a path | ${Number(tracking[1]).toFixed(1)} µs | ${times(h("tracking: CCD (10 it.) time / elbowroom time"))} / ${times(h("tracking: CCD (100 it.) time / elbowroom time"))} slower | ${Math.abs(dlsTracking - 1) < 0.15 ? "about the same" : `${times(dlsTracking)} slower`} |`,
      `| within 1e-6 m of the target (cold start) | ${percent(h("cold start: elbowroom within 1e-6 m (%)"))} | 0 % / ${percent(h("cold start: CCD (100 it.) within 1e-6 m (%)"))} | ${percent(h("cold start: DLS within 1e-6 m (%)"))} |`,
      "",
      `The jump after an FK edit (10 000 random edits, largest joint displacement caused by the next IK ` +
        `operation): without recovery p99 ${mm(headline(results, "jump", "jump p99, no recovery (mm)"))} mm; recovery by the paper's printed formula p99 ` +
        `${mm(headline(results, "jump", "jump p99, printed inversion (mm)"))} mm; elbowroom ≤ ${mm(Math.max(headline(results, "jump", "jump max, elbowroom (spherical) (mm)"), headline(results, "jump", "jump max, elbowroom (swing) (mm)")))} mm. ` +
        `At the hanging arm, the paper's spherical elevation moves the elbow ${mm(headline(results, "pole", "elbow mm per hand mm, 0.1° from straight down: spherical"))} mm per mm of hand motion; ` +
        `the swing reference, ${mm(headline(results, "pole", "elbow mm per hand mm, 0.1° from straight down: swing"))} mm.`,
      "",
      `With the torso posed (torso, collar, wrist and fingers as FK or the previous solve left them; issue 17's aims ` +
        `in [docs/benchmarks.md](docs/benchmarks.md)): median ${nsOrMissing(optionalBench(results, "solveArm, swing, posed torso held (IK drag)"))} ` +
        `per solve during an IK drag and ${nsOrMissing(optionalBench(results, "recoverArm, posed torso held (FK edit of the arm)"))} per recovery ` +
        `after an FK edit of the arm; ${countOrMissing(optionalHeadline(results, "core-transcendentals", "solveArm after FK posed calls"))} ` +
        `transcendental calls per solve after FK (before issue 17: ` +
        `${countOrMissing(optionalHeadline(results, "core-transcendentals", "solveArm after FK posed calls (before issue 17)"))}).`,
    ].join("\n"),
    "limits-speed": [
      `Median per call (\`npm run bench -- --filter limits\`; ${when}):`,
      "",
      "| case | median | p95 | bytes/call |",
      "| --- | --- | --- | --- |",
      `| \`feasibleElevation\` (one arm, index fingertip, seeded reachable targets) | ${us(limitsFeasible.medianNs)} | ${us(limitsFeasible.p95Ns)} | ${bytes(limitsFeasible.bytesPerCall)} |`,
      `| \`solveArmWithLimits\`, clamp (intervals + nearest elevation + solve, or the limited fallback) | ${us(limitsClamp.medianNs)} | ${us(limitsClamp.p95Ns)} | ${bytes(limitsClamp.bytesPerCall)} |`,
    ].join("\n"),
    "interchange-bvh":
      `Benchmark (\`npm run bench -- --filter bvh\`, \`bench/bvh-export.bench.ts\`; ${when}): export of ${bvhExport.note ?? "10 000 frames"} ` +
      `of random whole-body poses — median **${ms(bvhExport.medianNs)}** (p95 ${ms(bvhExport.p95Ns)}, fastest ${ms(bvhExport.minNs)}); ` +
      `parse ${ms(bvhParse.medianNs)}; parse + retargeting import ${ms(bvhImport.medianNs)}. The three.js adapter (\`--filter adapter\`): ` +
      `\`setPose\` ${us(setPose.medianNs)} and \`getPose\` ${us(getPose.medianNs)} median for the 45 bones of the example character.`,
    "interchange-adapter":
      `\`setPose\` creates no objects: ${us(setPose.medianNs)} median a call for 45 bones, ${bytes(setPose.bytesPerCall)} bytes of boxed numbers ` +
      `(the core's \`forwardKinematics\` alone leaves ${bytes(fk.bytesPerCall)}); \`getPose\` ${us(getPose.medianNs)} (\`npm run bench -- --filter adapter\`).`,
  };
}

/** Files holding regions (relative to the repository root). */
export const FIGURE_FILES = ["README.md", "docs/limits.md", "docs/interchange.md"];

const REGION = /<!-- bench:([a-z-]+) -->\n([\s\S]*?)\n<!-- \/bench:\1 -->/g;

/** `text` with every region replaced by its generated text; unknown regions are an error. */
export function renderRegions(text: string, figures: Record<string, string>): string {
  return text.replace(REGION, (_, name: string) => {
    const body = figures[name];
    if (body === undefined) throw new Error(`unknown bench region "${name}"`);
    return `<!-- bench:${name} -->\n${body}\n<!-- /bench:${name} -->`;
  });
}

/** Rewrites the regions of FIGURE_FILES under `root`; returns the files changed. */
export function writeDocFigures(results: Results, root: string): string[] {
  const figures = docFigures(results);
  const changed: string[] = [];
  for (const f of FIGURE_FILES) {
    const file = path.join(root, f);
    const text = readFileSync(file, "utf8");
    const next = renderRegions(text, figures);
    if (next !== text) {
      writeFileSync(file, next);
      changed.push(file);
    }
  }
  return changed;
}
