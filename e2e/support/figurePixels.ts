/**
 * Reads back what the app drew and counts figure pixels inside the figure's projected box —
 * "skin" pixels (red clearly above blue), which neither the background nor the grey grid has.
 * The frame is read back by canvasDiff's grabCanvas (rendered and read in one task, so no
 * preserveDrawingBuffer is needed); the count runs in the page.
 */
import type { Page } from "playwright-core";
import { type CanvasGrabs, grabCanvas } from "./canvasDiff.ts";

export interface FigureCoverage {
  /** Pixels of the box around the projected joints. */
  box: number;
  /** Of those, skin-coloured ones. */
  skin: number;
}

export async function figureCoverage(page: Page, view = 0): Promise<FigureCoverage> {
  await grabCanvas(page, "figure-coverage");
  return page.evaluate((view) => {
    const hook = window.__elbowroom!;
    const grab = (window as unknown as CanvasGrabs).__canvasGrabs!["figure-coverage"];
    const canvas = document.querySelector("canvas.viewport-canvas") as HTMLCanvasElement;
    const rect = canvas.getBoundingClientRect();
    const pts = Object.values(hook.joints()).map((p) => hook.project(p, view));
    const xs = pts.map((p) => p.x), ys = pts.map((p) => p.y);
    const scale = grab.width / rect.width;
    const x0 = Math.max(0, Math.floor((Math.min(...xs) - rect.left) * scale)), x1 = Math.min(grab.width, Math.ceil((Math.max(...xs) - rect.left) * scale));
    const y0 = Math.max(0, Math.floor((Math.min(...ys) - rect.top) * scale)), y1 = Math.min(grab.height, Math.ceil((Math.max(...ys) - rect.top) * scale));
    const w = Math.max(1, x1 - x0), h = Math.max(1, y1 - y0);
    let skin = 0;
    for (let y = y0; y < y0 + h; y++) {
      for (let x = x0; x < x0 + w; x++) {
        const i = 4 * (y * grab.width + x);
        if (grab.data[i] > 90 && grab.data[i] > grab.data[i + 2] + 30) skin++;
      }
    }
    return { box: w * h, skin };
  }, view);
}
