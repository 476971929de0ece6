// `npm test`: every check the project has, in one command, ending with "N passed, N failed".
// Installs npm packages and Debian's Chromium where missing (see ensure.mjs).
import { spawnSync } from "node:child_process";
import { existsSync, mkdirSync, readFileSync, rmSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { ensureChromium, ensurePackages } from "./ensure.mjs";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const results = path.join(root, "test-results");
rmSync(results, { recursive: true, force: true });
mkdirSync(results, { recursive: true });

ensurePackages();
ensureChromium();

let passed = 0;
let failed = 0;
const failures = [];

function step(name, cmd, args) {
  console.log(`\n=== ${name}: ${cmd} ${args.join(" ")}`);
  const r = spawnSync(cmd, args, { cwd: root, stdio: "inherit", env: { ...process.env, FORCE_COLOR: "0" } });
  return r.status === 0;
}

function check(name, cmd, args) {
  if (step(name, cmd, args)) passed++;
  else {
    failed++;
    failures.push(name);
  }
}

function vitest(name, config) {
  const out = path.join(results, `${name}.json`);
  const ok = step(name, "npx", ["vitest", "run", "--config", config, "--reporter=default", "--reporter=json", `--outputFile.json=${out}`]);
  if (!existsSync(out)) {
    failed++;
    failures.push(`${name} (no report)`);
    return;
  }
  const report = JSON.parse(readFileSync(out, "utf8"));
  passed += report.numPassedTests;
  failed += report.numFailedTests;
  if (report.numFailedTests > 0 || !ok) failures.push(name);
  if (!ok && report.numFailedTests === 0) failed++; // a suite that failed to load
}

check("typecheck", "npx", ["tsc", "--noEmit", "-p", "."]);
check("typecheck (core without DOM)", "npx", ["tsc", "--noEmit", "-p", "tsconfig.core.json"]);
check("lint", "npx", ["eslint", "."]);
vitest("unit", "vitest.config.ts");
vitest("e2e", "vitest.e2e.config.ts");

console.log(`\nscreenshots and reports: ${path.relative(root, results)}/`);
if (failures.length) console.log(`failed: ${failures.join(", ")}`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed > 0 ? 1 : 0);
