/**
 * Reads back what the app drew and counts figure pixels inside the figure's projected box —
 * "skin" pixels (red clearly above blue), which neither the background nor the grey grid has.
 * Runs in the page: renders one frame and reads the canvas in the same task, so no
 * preserveDrawingBuffer is needed.
 */
import type { Page } from "playwright-core";

export interface FigureCoverage {
  /** Pixels of the box around the projected joints. */
  box: number;
  /** Of those, skin-coloured ones. */
  skin: number;
}

export async function figureCoverage(page: Page, view = 0): Promise<FigureCoverage> {
  return page.evaluate(async (view) => {
    const hook = window.__elbowroom!;
    const canvas = document.querySelector("canvas.viewport-canvas") as HTMLCanvasElement;
    const rect = canvas.getBoundingClientRect();
    const pts = Object.values(hook.joints()).map((p) => hook.project(p, view));
    const xs = pts.map((p) => p.x), ys = pts.map((p) => p.y);
    const scale = canvas.width / rect.width;
    const x0 = Math.max(0, Math.floor((Math.min(...xs) - rect.left) * scale)), x1 = Math.min(canvas.width, Math.ceil((Math.max(...xs) - rect.left) * scale));
    const y0 = Math.max(0, Math.floor((Math.min(...ys) - rect.top) * scale)), y1 = Math.min(canvas.height, Math.ceil((Math.max(...ys) - rect.top) * scale));
    hook.timeRender();
    const url = canvas.toDataURL("image/png");
    const img = new Image();
    img.src = url;
    await img.decode();
    const c2 = document.createElement("canvas");
    c2.width = canvas.width;
    c2.height = canvas.height;
    const ctx = c2.getContext("2d")!;
    ctx.drawImage(img, 0, 0);
    const w = Math.max(1, x1 - x0), h = Math.max(1, y1 - y0);
    const data = ctx.getImageData(x0, y0, w, h).data;
    let skin = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i] > 90 && data[i] > data[i + 2] + 30) skin++;
    return { box: w * h, skin };
  }, view);
}
