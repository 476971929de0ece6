// Benchmark: main-thread JavaScript time of one pointer-move during an IK target drag in the
// posing app, in Chromium — the handler's edit, both arms' recovery and the scene update
// (figure and handle transforms). Rendering runs at the next animation frame and is timed apart
// (panel sync + draw calls; GPU time not included).
//
//   npx tsx bench/app-drag.ts [--moves 3000] [--real 400]
//
// Method: build the app (test mode, for the `window.__elbowroom` hook), serve it cross-origin
// isolated (≈5 µs performance.now()), press on the right target with a real mouse press, then
// dispatch synthetic pointermove events synchronously in the page along a curve of reachable
// points, timing each dispatch with performance.now(). Warm-up moves are discarded. The JS heap
// is read after a forced GC before the measured moves and again right after them (separate tasks,
// since Chromium updates `performance.memory` between tasks): growth there is allocation.
//
// With the side panels open (IK, hands, FK — the page's default layout), two more measurements:
// - per frame, in parts (`timeFrameParts`): a synthetic move, then the before-render work (panel
//   sync), the draw calls, and the style recalculation + layout the panels' DOM writes cost
//   (forced at once by a layout read). "Panel update" = panel sync + style/layout.
// - paced moves: `--real` pointermoves dispatched from timer tasks ≈8 ms apart (a 125 Hz mouse),
//   frames drawn by the browser. From each move to the end of the app's handler (pose updated),
//   and to the end of the next frame (its rAF work, style, layout and paint: a message posted from
//   a rAF callback after the app's runs once the frame is done). CDP `Performance.getMetrics`
//   gives the style and layout time over the same stretch, per frame drawn. (Input sent through
//   CDP was held for seconds at a time under load on this machine, so the moves are made in the page.)
import { openApp } from "../e2e/support/app.ts";
import { collectGarbage, jsHeapUsed, startTargetDrag } from "./pointerDrag.ts";

const argMoves = process.argv.indexOf("--moves");
const MOVES = argMoves > 0 ? Number(process.argv[argMoves + 1]) : 3000;
const WARMUP = 300;
const argReal = process.argv.indexOf("--real");
const REAL = argReal > 0 ? Number(process.argv[argReal + 1]) : 400;

const app = await openApp({ isolated: true, chromiumArgs: ["--enable-precise-memory-info", "--js-flags=--expose-gc"] });
try {
  const { page } = app;
  await page.getByRole("button", { name: "Front", exact: true }).click();
  const p = await startTargetDrag(page, MOVES, WARMUP, "articulator");
  // Paced moves, frames by the browser: one move every ≈8 ms (a 125 Hz mouse) from a timer task.
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("Performance.enable");
  const metric = async () => {
    const { metrics } = await cdp.send("Performance.getMetrics");
    const m = Object.fromEntries(metrics.map((x: { name: string; value: number }) => [x.name, x.value]));
    return { style: m.RecalcStyleDuration * 1000, layout: m.LayoutDuration * 1000 };
  };
  // Let the GPU process finish what is queued (SwiftShader draws on the CPU), so frames come at their own pace.
  const finishGpu = () => page.evaluate(() => (document.querySelector("canvas.viewport-canvas") as HTMLCanvasElement).getContext("webgl2")?.finish());
  await finishGpu();
  const m0 = await metric();
  const real = await page.evaluate(
    ({ count, x, y }) =>
      new Promise<{ posed: number[]; framed: number[]; frames: number }>((resolve) => {
        const { canvas, event } = window.__pointerDrag!;
        const rec = { posed: [] as number[], framed: [] as number[], frames: 0 };
        const pending: number[] = [];
        let scheduled = false;
        const channel = new MessageChannel();
        channel.port1.onmessage = () => {
          const now = performance.now();
          for (const t of pending) rec.framed.push(now - t);
          pending.length = 0;
          if (rec.posed.length >= count) resolve(rec);
        };
        let i = 0;
        const move = () => {
          const e = event(x, y, i);
          const t0 = performance.now();
          canvas.dispatchEvent(e);
          rec.posed.push(performance.now() - t0);
          pending.push(t0);
          if (!scheduled) {
            scheduled = true;
            // The app's frame was requested in the handler, so its rAF callback runs before this one;
            // the message posted here is handled once that frame's style, layout and paint are done.
            requestAnimationFrame(() => {
              scheduled = false;
              rec.frames++;
              channel.port2.postMessage(0);
            });
          }
          if (++i < count) setTimeout(move, 8);
        };
        move();
      }),
    { count: REAL, x: p.x, y: p.y },
  );
  const m1 = await metric();
  const heap = () => jsHeapUsed(page);
  await collectGarbage(page);
  const heap0 = await heap();
  await page.evaluate((warmup) => {
    performance.mark("drag-start");
    window.__pointerDrag!.time(warmup);
    performance.mark("drag-end");
  }, WARMUP);
  const heap1 = await heap();
  // The same measurement around an empty task: what reading the heap itself costs.
  await collectGarbage(page);
  const idle0 = await heap();
  await page.evaluate(() => undefined);
  const idle1 = await heap();
  const result = await page.evaluate(() => {
    const { canvas, events, times } = window.__pointerDrag!;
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
  // The same moves again: the heap growth of a pass whose code V8 has optimised. The first pass
  // after the warm-up still runs the figure's per-joint update in lower tiers (on-stack-replaced
  // code that deoptimises at each loop exit until TurboFan has compiled the whole function), where
  // every double read is boxed: kilobytes per move, once (bench/drag-heap-profile.ts shows where).
  await collectGarbage(page);
  const again0 = await heap();
  await page.evaluate((warmup) => window.__pointerDrag!.time(warmup), WARMUP);
  const again1 = await heap();
  await finishGpu();
  // Per frame in parts, side panels open: move, then panel sync, draw, style + layout.
  const parts = await page.evaluate(() => {
    const { canvas, events } = window.__pointerDrag!;
    const hook = window.__elbowroom!;
    const out = { panels: [] as number[], draw: [] as number[], styleLayout: [] as number[], update: [] as number[] };
    for (let i = 0; i < 300; i++) {
      canvas.dispatchEvent(events[i]);
      const f = hook.timeFrameParts();
      if (i < 20) continue; // warm-up
      out.panels.push(f.panels);
      out.draw.push(f.draw);
      out.styleLayout.push(f.styleLayout);
      out.update.push(f.panels + f.styleLayout);
    }
    return out;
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
  console.log(`  JS heap growth over the ${MOVES} moves: ${((heap1 - heap0) / 1024).toFixed(1)} KiB (an empty task: ${((idle1 - idle0) / 1024).toFixed(1)} KiB); the same moves again: ${((again1 - again0) / 1024).toFixed(1)} KiB (${((again1 - again0) / MOVES).toFixed(0)} B/move)`);
  console.log(`frame at the next rAF (panel sync + draw calls, no GPU wait): median ${ms(q(result.frames, 0.5))}, p95 ${ms(q(result.frames, 0.95))}`);
  const stat = (xs: number[]) => `median ${ms(q(xs, 0.5))}, p95 ${ms(q(xs, 0.95))}`;
  console.log(`side panels open, per frame in parts (${parts.update.length} frames after a synthetic move each):`);
  console.log(`  panel update (panel sync + the style/layout it causes): ${stat(parts.update)}`);
  console.log(`    panel sync (JS): ${stat(parts.panels)}; style + layout: ${stat(parts.styleLayout)}; draw calls: ${stat(parts.draw)}`);
  console.log(`paced moves (${REAL} pointermoves ≈8 ms apart from timer tasks, ${real.frames} frames drawn by the browser):`);
  console.log(`  pointer move → pose updated: ${stat(real.posed)}`);
  console.log(`  pointer move → next frame done: ${stat(real.framed)}`);
  const perFrame = (k: "style" | "layout") => ((m1[k] - m0[k]) / Math.max(1, real.frames)).toFixed(3);
  console.log(`  style recalc ${perFrame("style")} ms + layout ${perFrame("layout")} ms per frame (CDP Performance metrics, mean)`);
  if (result.unreachable) console.log("note: the last target was unreachable");
  if (app.errors.length) console.log("page errors:", app.errors);
} finally {
  await app.close();
}
