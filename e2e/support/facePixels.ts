/**
 * Reads the pixels of the figure's face in a view: the box around the projected head landmarks
 * (top of head, chin, temples, nose), padded, from one freshly rendered frame (canvasDiff's
 * grabCanvas reads it back).
 */
import type { Page } from "playwright-core";
import { canvasRegion, grabCanvas } from "./canvasDiff.ts";

export interface RegionPixels {
  width: number;
  height: number;
  /** RGBA. */
  data: number[];
}

/** Region "face": around the head landmarks; "hips": a box of the same size around the hips (a control). */
export async function regionPixels(page: Page, view: number, region: "face" | "hips"): Promise<RegionPixels> {
  await grabCanvas(page, "face-region");
  const box = await page.evaluate(
    ({ view, region }) => {
      const hook = window.__elbowroom!;
      const canvas = document.querySelector("canvas.viewport-canvas") as HTMLCanvasElement;
      const rect = canvas.getBoundingClientRect();
      const lm = hook.landmarks();
      const names = ["topOfHead", "chin", "rightTemple", "leftTemple", "nose", "rightCheek", "leftCheek"];
      let pts = names.map((n) => hook.project(lm[n], view));
      if (region === "hips") {
        const hips = hook.project(hook.joints().hips, view);
        const cx = pts.reduce((s, p) => s + p.x, 0) / pts.length, cy = pts.reduce((s, p) => s + p.y, 0) / pts.length;
        pts = pts.map((p) => ({ x: p.x - cx + hips.x, y: p.y - cy + hips.y }));
      }
      const scale = canvas.width / rect.width;
      const pad = 6;
      const xs = pts.map((p) => (p.x - rect.left) * scale), ys = pts.map((p) => (p.y - rect.top) * scale);
      const x0 = Math.max(0, Math.floor(Math.min(...xs)) - pad), x1 = Math.min(canvas.width, Math.ceil(Math.max(...xs)) + pad);
      const y0 = Math.max(0, Math.floor(Math.min(...ys)) - pad), y1 = Math.min(canvas.height, Math.ceil(Math.max(...ys)) + pad);
      return { x: x0, y: y0, width: Math.max(1, x1 - x0), height: Math.max(1, y1 - y0) };
    },
    { view, region },
  );
  return canvasRegion(page, "face-region", box);
}

/** Pixels whose colour differs by more than `threshold` in some channel (same-size regions). */
export function changedPixels(a: RegionPixels, b: RegionPixels, threshold = 24): number {
  if (a.width !== b.width || a.height !== b.height) throw new Error(`regions differ in size: ${a.width}×${a.height} vs ${b.width}×${b.height}`);
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (Math.abs(a.data[i] - b.data[i]) > threshold || Math.abs(a.data[i + 1] - b.data[i + 1]) > threshold || Math.abs(a.data[i + 2] - b.data[i + 2]) > threshold) n++;
  }
  return n;
}
