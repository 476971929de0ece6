/**
 * Retargeting (issue 11): a 2 s sign at 30 fps carried onto another body — the joint-space copy,
 * every arm key solved again, and the report's sampled measurements (aim: ≤ 50 ms) — and a batch
 * of 1000 signs through one `elbowroom retarget --lines` process.
 */
import { spawnSync } from "node:child_process";
import { readFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { createBodyModel } from "../src/core/index.ts";
import { proportionedModel } from "../src/core/proportions.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { retargetProject } from "../src/formats/retargetProject.ts";
import { bench, report } from "./harness.ts";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");

/** CLOTHES (both arms, path segments, eight contacts) stretched to 2 s. */
function twoSecondSign(): { json: Record<string, unknown>; text: string } {
  const json = JSON.parse(readFileSync(path.join(root, "examples/signs/clothes.json"), "utf8")) as { keys: { time: number }[] };
  const end = Math.max(...json.keys.map((k) => k.time));
  for (const k of json.keys) k.time = Math.round((k.time * 2000) / end) / 1000;
  return { json, text: JSON.stringify(json) };
}

const sign = twoSecondSign();
const project = parseProject(sign.text);
const child = proportionedModel(createBodyModel({ stature: 1.2 }), { head: 1.25, upperArm: 0.92, forearm: 0.92, hand: 0.95, shoulders: 0.95 });

bench("retarget a 2 s sign (30 fps) onto a child's proportions", () => {
  retargetProject(project, child);
}, { group: "retarget", note: "CLOTHES stretched to 2 s: 10 arm keys, 8 contacts, 8 path segments; copy + solves + report (61 sampled frames)", timeMs: 2000, allocationCalls: 20 });

report({
  id: "retarget-batch",
  title: "Retarget: a batch of 1000 signs through one --lines process",
  order: 60,
  run(ctx) {
    const count = ctx.quick ? 100 : 1000;
    const statures = [1.2, 1.45, 1.6, 1.75, 1.95];
    const lines = Array.from({ length: count }, (_, i) => JSON.stringify({ project: sign.json, model: { stature: statures[i % statures.length], proportions: { upperArm: 0.9 + 0.05 * (i % 5) } } }));
    const input = lines.join("\n") + "\n";
    const started = process.hrtime.bigint();
    const r = spawnSync(process.execPath, [path.join(root, "bin", "elbowroom.mjs"), "retarget", "--lines"], { input, cwd: root, maxBuffer: 2 ** 31 - 1 });
    const wallMs = Number(process.hrtime.bigint() - started) / 1e6;
    if (r.status !== 0) throw new Error(`retarget --lines exited ${r.status}: ${r.stderr.toString().slice(0, 200)}`);
    const out = r.stdout.toString("utf8").trimEnd().split("\n");
    const errors = out.filter((l) => l.startsWith('{"error"')).length;
    const worst = Math.max(...out.map((l) => (JSON.parse(l) as { report: { worstMm: number } }).report.worstMm));
    return {
      tables: [
        {
          columns: ["signs", "wall time", "per sign", "output", "errors", "worst contact error"],
          rows: [[count, `${(wallMs / 1000).toFixed(1)} s`, `${(wallMs / count).toFixed(1)} ms`, `${(r.stdout.length / 2 ** 20).toFixed(1)} MB`, errors, `${worst.toExponential(1)} mm`]],
        },
      ],
      notes: ["The 2 s CLOTHES sign onto five statures with varying upper arms, one request per line; wall time includes the process start (tsx) and JSON in and out."],
      headline: { retargetBatchMsPerSign: wallMs / count },
    };
  },
});
