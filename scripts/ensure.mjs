// Installs what the project needs on a fresh machine: npm packages, and Debian's Chromium for
// the browser tests. Only Node built-ins here: it runs before anything is installed.
import { execSync } from "node:child_process";
import { existsSync, statSync } from "node:fs";
import { fileURLToPath } from "node:url";
import path from "node:path";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");

function run(cmd) {
  console.log(`$ ${cmd}`);
  execSync(cmd, { cwd: root, stdio: "inherit" });
}

export function ensurePackages() {
  const marker = path.join(root, "node_modules", ".package-lock.json");
  const lock = path.join(root, "package-lock.json");
  if (existsSync(marker) && statSync(marker).mtimeMs >= statSync(lock).mtimeMs) return;
  run("npm ci --no-audit --no-fund");
}

export const CHROMIUM = process.env.CHROMIUM_PATH || "/usr/bin/chromium";

export function ensureChromium() {
  if (existsSync(CHROMIUM)) return;
  const sudo = process.getuid && process.getuid() === 0 ? "" : "sudo ";
  console.log("Chromium is missing; installing Debian's chromium package for the browser tests.");
  run(`${sudo}apt-get update -qq`);
  run(`${sudo}env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium`);
  if (!existsSync(CHROMIUM)) throw new Error(`Chromium is still not at ${CHROMIUM}; set CHROMIUM_PATH to a Chromium binary.`);
}
