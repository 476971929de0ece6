// Benchmark: main-thread JavaScript time of one pointer-move during an IK target drag in the
// posing app, in Chromium — the handler's edit, both arms' recovery and the scene update
// (figure and handle transforms). Rendering runs at the next animation frame and is timed apart
// (panel sync + draw calls; GPU time not included).
//
//   npx tsx bench/app-drag.ts [--moves 3000]
//
// Method: build the app (test mode, for the `window.__elbowroom` hook), serve it cross-origin
// isolated (≈5 µs performance.now()), press on the right target with a real mouse press, then
// dispatch synthetic pointermove events synchronously in the page along a curve of reachable
// points, timing each dispatch with performance.now(). Warm-up moves are discarded. The JS heap
// is read after a forced GC before the measured moves and again right after them (separate tasks,
// since Chromium updates `performance.memory` between tasks): growth there is allocation.
import { openApp } from "../e2e/support/app.ts";

const argMoves = process.argv.indexOf("--moves");
const MOVES = argMoves > 0 ? Number(process.argv[argMoves + 1]) : 3000;
const WARMUP = 300;

interface BenchWindow {
  __bench: { canvas: HTMLCanvasElement; events: PointerEvent[]; times: Float64Array };
}

const app = await openApp({ isolated: true, chromiumArgs: ["--enable-precise-memory-info", "--js-flags=--expose-gc"] });
try {
  const { page } = app;
  await page.getByRole("button", { name: "Front", exact: true }).click();
  const p = await page.evaluate(() => window.__elbowroom!.project(window.__elbowroom!.ik().right.shownTarget));
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  await page.evaluate(
    ({ x, y, moves, warmup }) => {
      const canvas = document.querySelector("canvas.viewport-canvas") as HTMLCanvasElement;
      const hook = window.__elbowroom!;
      const events: PointerEvent[] = [];
      for (let i = 0; i < moves + warmup; i++) {
        const a = (i / 120) * 2 * Math.PI;
        const r = 25 + 15 * Math.sin(i / 37);
        events.push(new PointerEvent("pointermove", { clientX: x + r * Math.cos(a), clientY: y + r * Math.sin(a), pointerId: 1, pointerType: "mouse", isPrimary: true, buttons: 1, bubbles: true }));
      }
      // The moves must really drive the arm: two moves apart, the articulator has moved.
      canvas.dispatchEvent(events[0]);
      const a0 = hook.articulators().right;
      canvas.dispatchEvent(events[30]);
      const a1 = hook.articulators().right;
      const moved = Math.hypot(a1[0] - a0[0], a1[1] - a0[1], a1[2] - a0[2]);
      if (!(moved > 1e-3)) throw new Error(`bench: synthetic moves did not move the articulator (${moved} m)`);
      for (let i = 0; i < warmup; i++) canvas.dispatchEvent(events[i]);
      (window as unknown as BenchWindow).__bench = { canvas, events, times: new Float64Array(moves) };
    },
    { x: p.x, y: p.y, moves: MOVES, warmup: WARMUP },
  );
  const heap = () => page.evaluate(() => (performance as unknown as { memory: { usedJSHeapSize: number } }).memory.usedJSHeapSize);
  await page.evaluate(() => (globalThis as unknown as { gc: () => void }).gc());
  const heap0 = await heap();
  await page.evaluate((warmup) => {
    const { canvas, events, times } = (window as unknown as BenchWindow).__bench;
    performance.mark("drag-start");
    for (let i = 0; i < times.length; i++) {
      const t0 = performance.now();
      canvas.dispatchEvent(events[warmup + i]);
      times[i] = performance.now() - t0;
    }
    performance.mark("drag-end");
  }, WARMUP);
  const heap1 = await heap();
  // The same measurement around an empty task: what reading the heap itself costs.
  await page.evaluate(() => (globalThis as unknown as { gc: () => void }).gc());
  const idle0 = await heap();
  await page.evaluate(() => undefined);
  const idle1 = await heap();
  const result = await page.evaluate(() => {
    const { canvas, events, times } = (window as unknown as BenchWindow).__bench;
    const hook = window.__elbowroom!;
    const total = performance.measure("drag", "drag-start", "drag-end").duration;
    const frames = new Float64Array(200);
    for (let i = 0; i < frames.length; i++) {
      canvas.dispatchEvent(events[i]);
      frames[i] = hook.timeFrame();
    }
    const resolution = crossOriginIsolated ? "≈5 µs (cross-origin isolated)" : "100 µs (not isolated)";
    return { resolution, times: Array.from(times), frames: Array.from(frames), total, unreachable: hook.ik().right.status !== "ok" };
  });
  await page.mouse.up();
  const q = (xs: number[], f: number) => {
    const s = [...xs].sort((a, b) => a - b);
    return s[Math.min(s.length - 1, Math.floor(f * s.length))];
  };
  const ms = (v: number) => `${v.toFixed(3)} ms`;
  console.log(`Chromium ${await app.browser.version()}, ${MOVES} pointer-moves (after ${WARMUP} warm-up), timer resolution ${result.resolution}`);
  console.log(`pointer-move (edit + recovery of both arms + scene update): median ${ms(q(result.times, 0.5))}, p95 ${ms(q(result.times, 0.95))}, max ${ms(Math.max(...result.times))}`);
  console.log(`  mean ${ms(result.total / MOVES)} (performance.measure over all ${MOVES}; the max is a GC or another process)`);
  console.log(`  JS heap growth over the ${MOVES} moves: ${((heap1 - heap0) / 1024).toFixed(1)} KiB (an empty task: ${((idle1 - idle0) / 1024).toFixed(1)} KiB)`);
  console.log(`frame at the next rAF (panel sync + draw calls, no GPU wait): median ${ms(q(result.frames, 0.5))}, p95 ${ms(q(result.frames, 0.95))}`);
  if (result.unreachable) console.log("note: the last target was unreachable");
  if (app.errors.length) console.log("page errors:", app.errors);
} finally {
  await app.close();
}
