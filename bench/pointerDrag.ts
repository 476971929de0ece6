/**
 * The synthetic pointer drag shared by the in-browser drag benchmarks (app-drag.ts,
 * avatar-drag.ts, drag-heap-profile.ts), with the press that starts it (`startTargetDrag`) and
 * the page's GC and heap reading they use: pointermove events on the viewport canvas along one curve around the pressed
 * point (a circle of 25 ± 15 px, 120 moves a turn), a check that the moves really drive the pose,
 * warm-up, and moves dispatched synchronously and timed with performance.now().
 *
 * A function given to `page.evaluate` is sent as its source and cannot import, so the page side
 * is one self-contained function (`pointerDragInPage`) installed once as `window.__pointerDrag`.
 */
import type { Page } from "playwright-core";

/** What the moves must move, read through the app's test hook (two moves apart, > 1 mm). */
export type DragProbe = "articulator" | "avatarHand";

export interface PointerDrag {
  readonly canvas: HTMLCanvasElement;
  /** The prepared moves (warm-up first). */
  readonly events: PointerEvent[];
  /** Move `i` of the curve around (x, y). */
  event(x: number, y: number, i: number): PointerEvent;
  /** The time of each move of the last `time` call, ms (allocated by `prepare`, `moves` long). */
  times: Float64Array;
  /** Builds `moves + warmup` moves around (x, y), checks that they move `probe`, dispatches the warm-up. */
  prepare(x: number, y: number, moves: number, warmup: number, probe: DragProbe): void;
  /** Dispatches prepared moves `from …` one by one into `times` (allocates nothing itself). */
  time(from: number): void;
}

declare global {
  interface Window {
    __pointerDrag?: PointerDrag;
  }
}

/** Page side: self-contained (no imports, no outer names), installed by `installPointerDrag`. */
function pointerDragInPage(): void {
  const canvas = document.querySelector("canvas.viewport-canvas") as HTMLCanvasElement;
  const event = (x: number, y: number, i: number): PointerEvent => {
    const a = (i / 120) * 2 * Math.PI;
    const r = 25 + 15 * Math.sin(i / 37);
    return new PointerEvent("pointermove", { clientX: x + r * Math.cos(a), clientY: y + r * Math.sin(a), pointerId: 1, pointerType: "mouse", isPrimary: true, buttons: 1, bubbles: true });
  };
  const events: PointerEvent[] = [];
  const probes = {
    articulator: () => window.__elbowroom!.articulators().right,
    avatarHand: () => window.__elbowroom!.avatar.bones().rightHand,
  };
  window.__pointerDrag = {
    canvas,
    events,
    event,
    times: new Float64Array(0),
    prepare(x, y, moves, warmup, probe) {
      events.length = 0;
      this.times = new Float64Array(moves);
      for (let i = 0; i < moves + warmup; i++) events.push(event(x, y, i));
      canvas.dispatchEvent(events[0]);
      const p0 = probes[probe]();
      canvas.dispatchEvent(events[30]);
      const p1 = probes[probe]();
      const moved = Math.hypot(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]);
      if (!(moved > 1e-3)) throw new Error(`bench: synthetic moves did not move the ${probe} (${moved} m)`);
      for (let i = 0; i < warmup; i++) canvas.dispatchEvent(events[i]);
    },
    time(from) {
      const times = this.times;
      for (let i = 0; i < times.length; i++) {
        const t0 = performance.now();
        canvas.dispatchEvent(events[from + i]);
        times[i] = performance.now() - t0;
      }
    },
  };
}

/** Installs `window.__pointerDrag` in the page (after the app has drawn its canvas). */
export async function installPointerDrag(page: Page): Promise<void> {
  // tsx names a function's inner closures with its `__name` helper, which the page lacks.
  await page.evaluate("globalThis.__name = (f) => f");
  await page.evaluate(pointerDragInPage);
}

/**
 * Presses the mouse on the right arm's IK target where the view shows it, installs the drag and
 * prepares `moves` moves around that point after `warmup` (checked to move `probe`; the warm-up
 * dispatched). Returns the pressed point (page pixels); release with `page.mouse.up()`.
 */
export async function startTargetDrag(page: Page, moves: number, warmup: number, probe: DragProbe): Promise<{ x: number; y: number }> {
  const p = await page.evaluate(() => window.__elbowroom!.project(window.__elbowroom!.ik().right.shownTarget));
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  await installPointerDrag(page);
  await page.evaluate(({ x, y, moves, warmup, probe }) => window.__pointerDrag!.prepare(x, y, moves, warmup, probe), { x: p.x, y: p.y, moves, warmup, probe });
  return p;
}

/** A full GC in the page (Chromium started with `--js-flags=--expose-gc`). */
export async function collectGarbage(page: Page): Promise<void> {
  await page.evaluate(() => (globalThis as unknown as { gc: () => void }).gc());
}

/**
 * The page's used JS heap, bytes (`--enable-precise-memory-info`; Chromium updates it between
 * tasks, so read it in a task of its own).
 */
export function jsHeapUsed(page: Page): Promise<number> {
  return page.evaluate(() => (performance as unknown as { memory: { usedJSHeapSize: number } }).memory.usedJSHeapSize);
}
