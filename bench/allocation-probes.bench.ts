/**
 * Issue 17: the allocation probes' figures in the results — `allocation-probe.ts` (solve,
 * recover, FK) and, in a full run, `collision-allocation-probe.ts` (the collision-free intervals
 * and a playback frame with avoidance), each run as it is meant to be run: in a process of its
 * own (`node --expose-gc --max-semi-space-size=64 --import tsx bench/<probe>.ts`), so V8's
 * inlining there depends on the probe alone, not on everything `npm run bench` imported. Their
 * output lines "<case>  <bytes> bytes/call" become the table; the probes themselves are not
 * changed here.
 */
import { spawnSync } from "node:child_process";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { type Cell, report } from "./harness.ts";

const here = path.dirname(fileURLToPath(import.meta.url));

/** The probe's "<case>  <bytes> bytes/call" lines (an optional "(rounds lo–hi)" after them), in order. */
export function parseProbeOutput(text: string): { name: string; bytes: number }[] {
  const rows: { name: string; bytes: number }[] = [];
  for (const line of text.split("\n")) {
    const m = /^(.*\S)\s+(-?\d+(?:\.\d+)?(?:e[+-]?\d+)?) bytes\/call(?:\s+\(rounds [^)]*\))?\s*$/.exec(line);
    if (m) rows.push({ name: m[1], bytes: Number(m[2]) });
  }
  return rows;
}

function runProbe(file: string): { name: string; bytes: number }[] {
  const r = spawnSync(process.execPath, ["--expose-gc", "--max-semi-space-size=64", "--import", "tsx", path.join(here, file)], {
    cwd: path.dirname(here),
    encoding: "utf8",
    timeout: 600_000,
  });
  if (r.status !== 0) throw new Error(`bench/${file} exited with ${r.status ?? r.signal}: ${(r.stderr ?? "").trim().split("\n").slice(-3).join(" / ")}`);
  const rows = parseProbeOutput(r.stdout);
  if (!rows.length) throw new Error(`bench/${file}: no "<case> <bytes> bytes/call" line in its output`);
  return rows;
}

report({
  id: "allocation-probes",
  title: "Bytes per call, allocation probes (each in a process of its own)",
  order: 25,
  run: ({ quick }) => {
    const probes = quick ? ["allocation-probe.ts"] : ["allocation-probe.ts", "collision-allocation-probe.ts"];
    const rows: Cell[][] = [];
    const headline: Record<string, number> = {};
    for (const file of probes) {
      for (const { name, bytes } of runProbe(file)) {
        rows.push([file.replace(/\.ts$/, ""), name, bytes]);
        headline[`probe: ${name} (bytes/call)`] = bytes;
      }
    }
    return {
      tables: [{ columns: ["probe", "case", "bytes/call"], rows }],
      notes: [
        "heapUsed before and after a long loop of calls following gc(), median of seven rounds, in a separate process per probe (see the probes' headers); the harness's bytes/call in the timing table are measured inside the full run, on the young generation (bench/harness.ts).",
        ...(quick ? ["Quick run: collision-allocation-probe.ts is left out."] : []),
      ],
      headline,
    };
  },
});
