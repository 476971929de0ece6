#!/usr/bin/env node
// The CLI: in a checkout, the TypeScript sources directly (no build step) through tsx's ESM
// loader; in the installed package (which ships dist/, not src/), the built JavaScript.
import { existsSync } from "node:fs";
import { URL } from "node:url";

// A reader that stops early (`… --lines | head`) closes the pipe: that ends the job, not an error.
// Any other write error (a full disk) reaches the write's callback, where main reports it in one
// line and exits 3; here it must not become an uncaught exception with a stack trace.
process.stdout.on("error", (error) => {
  if (error.code === "EPIPE") process.exit(0);
});

let main;
if (existsSync(new URL("../src/cli/main.ts", import.meta.url))) {
  const { register } = await import("tsx/esm/api");
  register();
  ({ main } = await import("../src/cli/main.ts"));
} else {
  ({ main } = await import("../dist/cli/main.js"));
}
process.exitCode = await main(process.argv.slice(2), process);
