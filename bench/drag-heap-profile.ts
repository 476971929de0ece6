// Where a pointer-move of an IK target drag in the app allocates: CDP's sampling heap profiler
// over many synthetic moves (bench/pointerDrag.ts), every allocation sampled counted (also the
// ones a GC collected since), summed per function (self) and printed with bytes per move; and the
// JS heap growth per move after a forced GC (as bench/app-drag.ts reads it).
//
//   npx tsx bench/drag-heap-profile.ts [--moves 2000] [--top 25] [--unminified] [--profile-first]
//
// `--unminified` builds the app without minifying (openApp's `minify: false`, a build of its own
// under the temp dir), so the profile names the app's and three.js's functions.
import { openApp } from "../e2e/support/app.ts";
import { collectGarbage, jsHeapUsed, startTargetDrag } from "./pointerDrag.ts";

const arg = (name: string, fallback: number) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? Number(process.argv[i + 1]) : fallback;
};
const MOVES = arg("moves", 2000);
const TOP = arg("top", 25);
const WARMUP = 300;

interface ProfileNode {
  callFrame: { functionName: string; url: string; lineNumber: number; columnNumber: number };
  selfSize: number;
  children: ProfileNode[];
}

const FLAGS = ["--enable-precise-memory-info", process.env.TRACE_OPT ? "--js-flags=--expose-gc --trace-opt --trace-deopt" : "--js-flags=--expose-gc"];

const profiles: { head: ProfileNode }[] = [];
const app = await openApp({ isolated: true, chromiumArgs: FLAGS, minify: !process.argv.includes("--unminified") });
try {
  const { page } = app;
  await page.getByRole("button", { name: "Front", exact: true }).click();
  await startTargetDrag(page, MOVES, WARMUP, "articulator");
  const gc = () => collectGarbage(page);
  const heap = () => jsHeapUsed(page);
  // Heap growth per move, after a forced GC (separate tasks: Chromium updates performance.memory between them).
  // `--profile-first`: the sampling profile over the first pass instead (after the warm-up only).
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("HeapProfiler.enable");
  const sampling = { samplingInterval: 256, includeObjectsCollectedByMajorGC: true, includeObjectsCollectedByMinorGC: true };
  const first = process.argv.includes("--profile-first");
  if (first) await cdp.send("HeapProfiler.startSampling", sampling);
  // Three passes over the same moves: the first also pays for V8 compiling the hot code, the last is the steady state.
  const passes: number[] = [];
  for (let k = 0; k < 3; k++) {
    if (first && k === 1) profiles.push(((await cdp.send("HeapProfiler.stopSampling")) as { profile: { head: ProfileNode } }).profile);
    await gc();
    const h0 = await heap();
    await page.evaluate((warmup) => window.__pointerDrag!.time(warmup), WARMUP);
    passes.push(((await heap()) - h0) / MOVES);
  }
  await gc();
  const e0 = await heap();
  await page.evaluate(() => undefined);
  const e1 = await heap();
  // The same events dispatched on an element with an empty pointermove listener: what the
  // dispatch itself (Blink's event path, the page function's loop) leaves on the heap.
  await page.evaluate(() => {
    const d = window.__pointerDrag!;
    const empty = document.createElement("div");
    empty.addEventListener("pointermove", () => {});
    (d as unknown as { emptyTime(from: number): void }).emptyTime = (from: number) => {
      const times = d.times;
      for (let i = 0; i < times.length; i++) {
        const t0 = performance.now();
        empty.dispatchEvent(d.events[from + i]);
        times[i] = performance.now() - t0;
      }
    };
  });
  await gc();
  const b0 = await heap();
  await page.evaluate((warmup) => (window.__pointerDrag as unknown as { emptyTime(from: number): void }).emptyTime(warmup), WARMUP);
  const b1 = await heap();
  // The sampling profile over the same moves again.
  if (!first) {
    await gc();
    await cdp.send("HeapProfiler.startSampling", sampling);
    await page.evaluate((warmup) => window.__pointerDrag!.time(warmup), WARMUP);
    profiles.push(((await cdp.send("HeapProfiler.stopSampling")) as { profile: { head: ProfileNode } }).profile);
  }
  const profile = profiles[0];
  await page.mouse.up();
  const self = new Map<string, number>();
  const stacks = new Map<string, Map<string, number>>();
  const walk = (n: ProfileNode, path: string[]) => {
    const f = n.callFrame;
    const where = `${f.functionName || "(anonymous)"} ${f.url.replace(/^.*\//, "")}:${f.lineNumber + 1}:${f.columnNumber + 1}`;
    const here = [...path, where];
    if (n.selfSize > 0) {
      self.set(where, (self.get(where) ?? 0) + n.selfSize);
      const caller = here.slice(-4, -1).reverse().join(" ← ");
      const m = stacks.get(where) ?? new Map<string, number>();
      m.set(caller, (m.get(caller) ?? 0) + n.selfSize);
      stacks.set(where, m);
    }
    for (const c of n.children) walk(c, here);
  };
  walk(profile.head, []);
  const total = [...self.values()].reduce((a, b) => a + b, 0);
  console.log(`${MOVES} pointer-moves after ${WARMUP} warm-up; JS heap growth after a forced GC, three passes: ${passes.map((b) => b.toFixed(0)).join(", ")} B/move (an empty task: ${e1 - e0} B; the same events on an element with an empty listener: ${((b1 - b0) / MOVES).toFixed(0)} B/move)`);
  console.log(`sampled allocations over the ${first ? "first" : "fourth"} pass (every object, collected or not): ${(total / MOVES).toFixed(0)} B/move; by function (self), top ${TOP}:`);
  for (const [where, bytes] of [...self].sort((a, b) => b[1] - a[1]).slice(0, TOP)) {
    console.log(`  ${(bytes / MOVES).toFixed(1).padStart(8)} B/move  ${where}`);
    const callers = [...stacks.get(where)!].sort((a, b) => b[1] - a[1]).slice(0, 2);
    for (const [c, b] of callers) console.log(`                    ${(b / MOVES).toFixed(1)} ← ${c}`);
  }
  if (app.errors.length) console.log("page errors:", app.errors);
} finally {
  await app.close();
}
