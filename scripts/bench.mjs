// `npm run bench [-- options]`: runs every bench/*.bench.ts through bench/run.ts (options there:
// --filter <text>, --quick, --json [path], --docs). `--docs-only` re-renders docs/benchmarks.md
// from an existing bench/results.json without measuring.
//
// Node flags: --expose-gc for the allocation measurement, and a 64 MB young generation so that no
// collection runs inside an allocation round (see bench/harness.ts).
import { spawnSync } from "node:child_process";
import path from "node:path";
import { fileURLToPath } from "node:url";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const args = process.argv.slice(2);
const docsOnly = args.includes("--docs-only");
const script = docsOnly ? "bench/docs.ts" : "bench/run.ts";
const rest = args.filter((a) => a !== "--docs-only");
const flags = ["--expose-gc", "--min-semi-space-size=64", "--max-semi-space-size=64", "--import", "tsx"];
const r = spawnSync(process.execPath, [...flags, path.join(root, script), ...rest], { cwd: root, stdio: "inherit" });
process.exit(r.status ?? 1);
