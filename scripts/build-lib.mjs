// `npm run build:lib` (and `npm pack`, through prepack): the library as ES modules with .d.ts
// types in dist/ — core, animation, formats, the three.js adapter and the CLI — by tsc
// (tsconfig.build.json). tsc rewrites the sources' relative ".ts" imports to ".js" in the
// JavaScript; the same is done here for the declaration files, so a consumer's TypeScript
// resolves them under any module resolution.
import { execFileSync } from "node:child_process";
import { readFileSync, readdirSync, rmSync, writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const dist = path.join(root, "dist");
for (const dir of ["core", "animation", "formats", "adapters", "cli"]) rmSync(path.join(dist, dir), { recursive: true, force: true });
execFileSync(process.execPath, [path.join(root, "node_modules/typescript/bin/tsc"), "-p", path.join(root, "tsconfig.build.json")], { stdio: "inherit" });

function walk(dir) {
  for (const entry of readdirSync(dir, { withFileTypes: true })) {
    const file = path.join(dir, entry.name);
    if (entry.isDirectory()) walk(file);
    else if (entry.name.endsWith(".d.ts")) {
      const text = readFileSync(file, "utf8");
      const fixed = text.replace(/(from\s+|import\()(["'])(\.{1,2}\/[^"']*?)\.ts\2/g, "$1$2$3.js$2");
      if (fixed !== text) writeFileSync(file, fixed);
    }
  }
}
for (const dir of ["core", "animation", "formats", "adapters", "cli"]) walk(path.join(dist, dir));
