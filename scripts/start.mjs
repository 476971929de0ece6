// `npm start`: installs what is missing, then serves the posing app and prints its URL.
import { spawn } from "node:child_process";
import { ensurePackages } from "./ensure.mjs";

ensurePackages();
const port = process.env.PORT || "5173";
const child = spawn("npx", ["vite", "--host", "127.0.0.1", "--port", port, "--strictPort"], { stdio: "inherit" });
child.on("exit", (code) => process.exit(code ?? 0));
