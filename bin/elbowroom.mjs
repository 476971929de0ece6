#!/usr/bin/env node
// Runs the TypeScript CLI directly (no build step) through tsx's ESM loader.
import { register } from "tsx/esm/api";

// A reader that stops early (`… --lines | head`) closes the pipe: that ends the job, not an error.
// Any other write error (a full disk) reaches the write's callback, where main reports it in one
// line and exits 3; here it must not become an uncaught exception with a stack trace.
process.stdout.on("error", (error) => {
  if (error.code === "EPIPE") process.exit(0);
});

register();
const { main } = await import("../src/cli/main.ts");
process.exitCode = await main(process.argv.slice(2), process);
