// The posing app (index.html) plus every example page under examples/*/index.html, each its own
// entry, so adding an example page needs no change here.
import { existsSync, readFileSync, readdirSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { defineConfig } from "vite";

const root = path.dirname(fileURLToPath(import.meta.url));

function pages(): Record<string, string> {
  const input: Record<string, string> = { main: path.join(root, "index.html") };
  const examples = path.join(root, "examples");
  if (existsSync(examples)) {
    for (const dir of readdirSync(examples, { withFileTypes: true })) {
      const page = path.join(examples, dir.name, "index.html");
      if (dir.isDirectory() && existsSync(page)) input[`examples/${dir.name}`] = page;
    }
  }
  return input;
}

/** The example pages with their <title>s, for the app's Examples menu (`__EXAMPLE_PAGES__`). */
function examplePages(): { path: string; title: string }[] {
  return Object.entries(pages())
    .filter(([name]) => name.startsWith("examples/"))
    .map(([name, file]) => {
      const title = /<title>([^<]*)<\/title>/.exec(readFileSync(file, "utf8"))?.[1]?.replace(/^elbowroom\s*[—-]\s*/, "") ?? name;
      return { path: `${name}/`, title };
    });
}

export default defineConfig({
  root,
  define: { __EXAMPLE_PAGES__: JSON.stringify(examplePages()) },
  build: {
    // dist/ itself holds the library build (npm run build:lib); the app goes beside it.
    outDir: "dist/app",
    target: "es2022",
    chunkSizeWarningLimit: 1500,
    rolldownOptions: { input: pages() },
  },
  server: { host: "127.0.0.1" },
});
