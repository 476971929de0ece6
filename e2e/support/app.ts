/**
 * Shared e2e support: builds the app once per source state (`vite build --mode test`, which keeps
 * the `window.__elbowroom` hook), serves the build from a tiny static server on a free localhost
 * port, and opens it in Debian's Chromium (headless, WebGL through SwiftShader) with console
 * errors and failed requests collected. An e2e file opens the app once and gets a fresh one per
 * test with one line (`useApp`):
 *
 *   const { app, page } = useApp({ view: "Front" });   // open, reload before each test, close
 *   await page.click(...); app.errors                   // in tests
 */
import { execFileSync } from "node:child_process";
import { createHash } from "node:crypto";
import { existsSync, mkdirSync, readFileSync, readdirSync, renameSync, rmSync, statSync, writeFileSync } from "node:fs";
import { createServer, type Server } from "node:http";
import type { AddressInfo } from "node:net";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { type Browser, type Page, chromium } from "playwright-core";
import { afterAll, beforeAll, beforeEach } from "vitest";

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
export const SCREENSHOTS = path.join(ROOT, "test-results", "screenshots");
const CHROMIUM = process.env.CHROMIUM_PATH || "/usr/bin/chromium";

function collect(dir: string, out: string[]): void {
  if (!existsSync(dir)) return;
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) collect(p, out);
    else out.push(p);
  }
}

/** A key for the inputs of the build: every source file's path, size and mtime. */
function sourceKey(): string {
  const files: string[] = [];
  for (const d of ["src", "examples", "public"]) collect(path.join(ROOT, d), files);
  for (const f of ["index.html", "vite.config.ts", "package-lock.json"]) if (existsSync(path.join(ROOT, f))) files.push(path.join(ROOT, f));
  const h = createHash("sha256");
  for (const f of files.sort()) {
    const s = statSync(f);
    h.update(`${f}:${s.size}:${s.mtimeMs}\n`);
  }
  return h.digest("hex").slice(0, 16);
}

/**
 * Builds the app (test mode) unless a build of the same sources exists; returns its directory.
 * Builds go to a private folder renamed into place, so test runs started side by side never see
 * a half-written build; builds more than an hour old are removed.
 */
export function buildApp(minify = true): string {
  const name = `elbowroom-e2e-${sourceKey()}${minify ? "" : "-unminified"}`;
  const dir = path.join(os.tmpdir(), name);
  if (existsSync(path.join(dir, ".built"))) return dir;
  const tmp = `${dir}.${process.pid}.tmp`;
  rmSync(tmp, { recursive: true, force: true });
  execFileSync("npx", ["vite", "build", "--mode", "test", ...(minify ? [] : ["--minify", "false"]), "--outDir", tmp, "--emptyOutDir", "--logLevel", "warn"], { cwd: ROOT, stdio: "inherit" });
  writeFileSync(path.join(tmp, ".built"), new Date().toISOString());
  try {
    renameSync(tmp, dir);
  } catch {
    rmSync(tmp, { recursive: true, force: true }); // another run put the same build in place first
  }
  // Old builds go after an hour: a test run started side by side may still be serving a recent one.
  for (const old of readdirSync(os.tmpdir())) {
    const p = path.join(os.tmpdir(), old);
    if (old.startsWith("elbowroom-e2e-") && old !== name && Date.now() - statSync(p).mtimeMs > 3_600_000) rmSync(p, { recursive: true, force: true });
  }
  return dir;
}

const TYPES: Record<string, string> = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript",
  ".css": "text/css",
  ".json": "application/json",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".glb": "model/gltf-binary",
  ".gltf": "model/gltf+json",
  ".bin": "application/octet-stream",
  ".vrm": "application/octet-stream",
};

/**
 * Serves `dir` on 127.0.0.1 at a free port. `isolated` adds the cross-origin isolation headers,
 * which give the page microsecond `performance.now()` (the benchmark needs it).
 */
export async function serve(dir: string, isolated = false): Promise<{ url: string; server: Server }> {
  const isolation = isolated ? { "cross-origin-opener-policy": "same-origin", "cross-origin-embedder-policy": "require-corp" } : {};
  const server = createServer((req, res) => {
    const url = new URL(req.url ?? "/", "http://localhost");
    let file = path.normalize(path.join(dir, decodeURIComponent(url.pathname)));
    if (!file.startsWith(dir)) {
      res.writeHead(403).end();
      return;
    }
    if (existsSync(file) && statSync(file).isDirectory()) file = path.join(file, "index.html");
    if (!existsSync(file)) {
      res.writeHead(404).end("not found");
      return;
    }
    res.writeHead(200, { "content-type": TYPES[path.extname(file)] ?? "application/octet-stream", ...isolation });
    res.end(readFileSync(file));
  });
  await new Promise<void>((resolve) => server.listen(0, "127.0.0.1", resolve));
  const { port } = server.address() as AddressInfo;
  return { url: `http://127.0.0.1:${port}/`, server };
}

export async function launchBrowser(extraArgs: readonly string[] = []): Promise<Browser> {
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: [
      "--no-sandbox",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      "--no-first-run",
      "--use-angle=swiftshader",
      "--enable-unsafe-swiftshader",
      "--ignore-gpu-blocklist",
      ...extraArgs,
    ],
  });
}

export interface OpenApp {
  readonly browser: Browser;
  readonly page: Page;
  readonly url: string;
  /** Console errors and uncaught exceptions seen so far. */
  readonly errors: string[];
  /** Requests that failed or answered ≥ 400. */
  readonly failedRequests: string[];
  /** Saves a screenshot under test-results/screenshots/. */
  screenshot(name: string): Promise<Buffer>;
  close(): Promise<void>;
}

export interface OpenOptions {
  /** Path under the build, e.g. "examples/adapter/". Default: the app. */
  readonly path?: string;
  readonly width?: number;
  readonly height?: number;
  /** More Chromium flags. */
  readonly chromiumArgs?: readonly string[];
  /** Serve with cross-origin isolation (fine-grained timers). */
  readonly isolated?: boolean;
  /** false: an unminified build, so profiles name the app's and three.js's functions. Default true. */
  readonly minify?: boolean;
}

/** Builds if needed, serves, opens the page and waits for the dev hook. */
export async function openApp(options: OpenOptions = {}): Promise<OpenApp> {
  const dir = buildApp(options.minify ?? true);
  const { url, server } = await serve(dir, options.isolated);
  const browser = await launchBrowser(options.chromiumArgs);
  const page = await browser.newPage({ viewport: { width: options.width ?? 1440, height: options.height ?? 900 } });
  const errors: string[] = [];
  const failedRequests: string[] = [];
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(m.text());
  });
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("requestfailed", (r) => failedRequests.push(`${r.url()} ${r.failure()?.errorText ?? ""}`));
  page.on("response", (r) => {
    if (r.status() >= 400) failedRequests.push(`${r.url()} ${r.status()}`);
  });
  // `reloadApp` asks for empty storage through this flag: cleared before any app script runs, so
  // an autosave timer of the page being left cannot leave work behind for the next test.
  await page.addInitScript(() => {
    if (sessionStorage.getItem("e2e.clear-storage") === null) return;
    sessionStorage.removeItem("e2e.clear-storage");
    localStorage.clear();
  });
  const full = url + (options.path ?? "");
  await page.goto(full);
  if (!options.path) await appDrawn(page);
  mkdirSync(SCREENSHOTS, { recursive: true });
  return {
    browser,
    page,
    url: full,
    errors,
    failedRequests,
    screenshot: (name) => page.screenshot({ path: path.join(SCREENSHOTS, `${name}.png`) }),
    close: async () => {
      await browser.close();
      await new Promise<void>((resolve) => server.close(() => resolve()));
    },
  };
}

/** Waits until the app has drawn the frame for its latest change (render on demand). */
/** Waits until the app's state hook is installed and a first frame has been drawn. */
function appDrawn(page: Page): Promise<unknown> {
  return page.waitForFunction(() => window.__elbowroom !== undefined && window.__elbowroom.frames() > 0);
}

/**
 * A fresh app for each test: empty browser storage (no autosave offer), reload, wait for the
 * first frame, optionally pick a camera view. `keepStorage` reloads with the storage as it is
 * (for the autosave tests).
 */
export async function reloadApp(page: Page, view?: "Front" | "Side" | "Top" | "Perspective", options: { keepStorage?: boolean } = {}): Promise<void> {
  if (!options.keepStorage) await page.evaluate(() => sessionStorage.setItem("e2e.clear-storage", "1"));
  await page.reload();
  await appDrawn(page);
  if (view) await page.getByRole("button", { name: view, exact: true }).click();
  await settled(page);
}

export async function settled(page: Page): Promise<void> {
  await page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve()))));
}

export interface UseAppOptions extends OpenOptions {
  /** The camera view picked after each reload. */
  readonly view?: "Front" | "Side" | "Top" | "Perspective";
  /**
   * "each" (default): a fresh app before every test (empty storage, `app.errors` cleared);
   * "once": reloaded once after opening, the tests share it; "never": as opened (a page other
   * than the app, or a file whose tests reload themselves).
   */
  readonly reload?: "each" | "once" | "never";
}

/** Forwards to the object `get` returns once the hooks have set it (methods bound to it). */
function forwarder<T extends object>(what: string, get: () => T | undefined): T {
  return new Proxy({} as T, {
    get(_, prop) {
      const target = get();
      if (!target) throw new Error(`useApp: the ${what} is used before beforeAll opened it (use it inside tests or hooks)`);
      const value: unknown = Reflect.get(target, prop, target);
      return typeof value === "function" ? (value as (...a: unknown[]) => unknown).bind(target) : value;
    },
    set(_, prop, value) {
      const target = get();
      if (!target) throw new Error(`useApp: the ${what} is used before beforeAll opened it`);
      return Reflect.set(target, prop, value, target);
    },
  });
}

/**
 * The e2e setup of one file: opens the app in `beforeAll`, reloads it (see `reload`) and clears
 * `app.errors` before each test, and closes it in `afterAll`. Returns the app and its page, usable
 * inside tests and hooks (they forward to the ones opened).
 */
export function useApp(options: UseAppOptions = {}): { readonly app: OpenApp; readonly page: Page } {
  const { view, reload = "each", ...open } = options;
  let opened: OpenApp | undefined;
  const fresh = async (): Promise<void> => {
    await reloadApp(opened!.page, view);
    opened!.errors.length = 0;
  };
  beforeAll(async () => {
    opened = await openApp(open);
    if (reload === "once") await fresh();
  });
  if (reload === "each") beforeEach(fresh);
  afterAll(async () => {
    await opened?.close();
  });
  return { app: forwarder("app", () => opened), page: forwarder("page", () => opened?.page) };
}
