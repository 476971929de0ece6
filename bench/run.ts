/**
 * The benchmark runner (started by `npm run bench`, see scripts/bench.mjs): imports every
 * `bench/*.bench.ts`, runs the timing cases and the reports they registered, prints one table,
 * and with `--json` / `--docs` writes bench/results.json and docs/benchmarks.md.
 *
 *   --filter <text>   only cases, reports and files whose name contains <text>
 *   --quick           a quarter of the sampling time and smaller report sizes (not for publishing)
 *   --json [path]     write the results (default bench/results.json)
 *   --docs            write the results and docs/benchmarks.md (with its SVG plots)
 */
import { readdirSync, writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { type BenchResult, type ReportResult, type RunContext, measure, registered, setCurrentFile } from "./harness.ts";
import { formatTable, printTable } from "./table.ts";
import { machineInfo, type Results } from "./results.ts";
import { writeDocs } from "./docs.ts";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");

interface Args {
  filter: string | null;
  quick: boolean;
  json: string | null;
  docs: boolean;
}

function parseArgs(argv: readonly string[]): Args {
  const args: Args = { filter: null, quick: false, json: null, docs: false };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === "--quick") args.quick = true;
    else if (a === "--docs") args.docs = true;
    else if (a === "--filter") {
      const value = argv[++i];
      if (!value) throw new Error("--filter: expected a text to match");
      args.filter = value.toLowerCase();
    } else if (a === "--json") {
      const next = argv[i + 1];
      args.json = next && !next.startsWith("--") ? path.resolve(argv[++i]) : path.join(root, "bench", "results.json");
    } else throw new Error(`${a}: unknown option (expected --filter <text>, --quick, --json [path], --docs)`);
  }
  if (args.docs && !args.json) args.json = path.join(root, "bench", "results.json");
  return args;
}

function matches(filter: string | null, ...names: string[]): boolean {
  return filter === null || names.some((n) => n.toLowerCase().includes(filter));
}

function formatNs(ns: number): string {
  if (ns >= 1e6) return `${(ns / 1e6).toFixed(2)} ms`;
  if (ns >= 1e4) return `${(ns / 1e3).toFixed(1)} µs`;
  return `${ns.toFixed(ns < 100 ? 1 : 0)} ns`;
}

/**
 * The results as JSON, one line per top-level entry, numbers to 6 significant digits: the file is
 * committed, so it stays small and diffs by section.
 */
function serialise(results: Results): string {
  const round = (_key: string, v: unknown) => (typeof v === "number" && !Number.isInteger(v) && Number.isFinite(v) ? Number(v.toPrecision(6)) : v);
  const entries = Object.entries(results).map(([k, v]) => {
    const value = Array.isArray(v) ? `[\n${v.map((x) => `  ${JSON.stringify(x, round)}`).join(",\n")}\n ]` : JSON.stringify(v, round);
    return ` ${JSON.stringify(k)}: ${value}`;
  });
  return `{\n${entries.join(",\n")}\n}\n`;
}

/** The rounds' range when they disagree, and the bytes outside the young generation when there are any (bench/harness.ts). */
function spread(r: BenchResult): string {
  const range = r.bytesPerCallRange, outside = r.outsideYoungBytesPerCall ?? 0;
  const parts: string[] = [];
  if (range && range[1] - range[0] >= 0.05) parts.push(`${range[0].toFixed(1)}–${range[1].toFixed(1)}`);
  if (outside >= 0.05) parts.push(`+${outside.toFixed(1)} outside young`);
  return parts.length ? ` [${parts.join(", ")}]` : "";
}

export function benchTable(results: readonly BenchResult[]) {
  return {
    columns: ["group", "case", "median", "p95", "min", "calls/s", "bytes/call"],
    rows: results.map((r) => [
      r.group,
      r.name,
      formatNs(r.medianNs),
      formatNs(r.p95Ns),
      formatNs(r.minNs),
      r.opsPerSecond >= 1e6 ? `${(r.opsPerSecond / 1e6).toFixed(2)} M` : r.opsPerSecond >= 1e3 ? `${(r.opsPerSecond / 1e3).toFixed(1)} k` : r.opsPerSecond.toFixed(2),
      r.bytesPerCall === null ? "n/a" : `${r.bytesPerCall.toFixed(r.bytesPerCall < 10 ? 1 : 0)}${spread(r)}${r.gcDuringAllocation ? " (gc)" : ""}`,
    ]),
  };
}

async function main(): Promise<void> {
  const args = parseArgs(process.argv.slice(2));
  const machine = machineInfo(); // before the run: its load average is the other work on the machine
  const benchDir = path.join(root, "bench");
  const files = readdirSync(benchDir)
    .filter((f) => f.endsWith(".bench.ts"))
    .sort();
  const failures: { readonly where: string; readonly error: string }[] = [];
  for (const f of files) {
    setCurrentFile(f.replace(/\.bench\.ts$/, ""));
    try {
      await import(pathToFileURL(path.join(benchDir, f)).href);
    } catch (e) {
      // One broken benchmark file must not hide every other result.
      failures.push({ where: f, error: String(e instanceof Error ? e.stack ?? e.message : e) });
      process.stderr.write(`bench: ${f} failed to load: ${String(e)}\n`);
    }
  }
  const { benches, reports } = registered();
  const settings = { quick: args.quick };

  const benchResults: BenchResult[] = [];
  for (const b of benches) {
    const group = b.options.group ?? b.file;
    if (!matches(args.filter, b.name, group, b.file)) continue;
    process.stderr.write(`bench: ${group} / ${b.name}\n`);
    benchResults.push(await measure(group, b.name, b.fn, b.options, settings));
  }
  if (benchResults.length) printTable({ title: "Timing (median and p95 per call; bytes reaching the heap per call)", ...benchTable(benchResults) });

  const context: RunContext = {
    quick: args.quick,
    measure: (name, fn, options = {}) => measure(options.group ?? "report", name, fn, options, settings),
  };
  const reportResults: Results["reports"][number][] = [];
  for (const r of [...reports].sort((a, b) => (a.order ?? 100) - (b.order ?? 100))) {
    if (!matches(args.filter, r.id, r.title, r.file)) continue;
    process.stderr.write(`report: ${r.title}\n`);
    const t0 = Date.now();
    let result: ReportResult;
    try {
      result = await r.run(context);
    } catch (e) {
      failures.push({ where: `${r.file}: ${r.title}`, error: String(e instanceof Error ? e.stack ?? e.message : e) });
      process.stderr.write(`report ${r.id} failed: ${String(e)}\n`);
      continue;
    }
    reportResults.push({ id: r.id, title: r.title, file: r.file, seconds: (Date.now() - t0) / 1000, ...result });
    console.log(`\n## ${r.title}`);
    for (const t of result.tables) printTable(t);
  }

  const results: Results = {
    machine,
    date: new Date().toISOString(),
    quick: args.quick,
    filter: args.filter,
    benches: benchResults,
    reports: reportResults,
    failures,
  };
  if (args.json) {
    writeFileSync(args.json, serialise(results));
    console.log(`\nresults: ${path.relative(process.cwd(), args.json)}`);
  }
  if (args.docs) {
    const written = writeDocs(results, path.join(root, "docs"));
    console.log(`docs: ${written.map((w) => path.relative(process.cwd(), w)).join(", ")}`);
  }
  if (!benchResults.length && !reportResults.length) console.log(formatTable({ columns: ["nothing matched"], rows: [] }));
  if (failures.length) {
    console.log(`\n${failures.length} benchmark file(s) or report(s) failed:\n${failures.map((f) => `- ${f.where}: ${f.error.split("\n")[0]}`).join("\n")}`);
    process.exitCode = 1;
  }
}

await main();
