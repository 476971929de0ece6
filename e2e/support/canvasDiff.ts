/**
 * Before/after pixel comparisons of the viewport canvas, kept in the page (no megabytes over the
 * wire): `grabCanvas(page, name)` renders one frame and stores its pixels under `name` — the one
 * read-back of the canvas the e2e helpers share (figurePixels, facePixels); `canvasChanges(page,
 * a, b, within)` counts the pixels that differ between two grabs (some channel by more than
 * `threshold`) inside the given page-pixel discs or box and outside them; `canvasRegion` copies a
 * box of a grab out of the page.
 */
import type { Page } from "playwright-core";

export interface Disc {
  /** Page pixels (as `window.__elbowroom.project` returns them). */
  x: number;
  y: number;
  r: number;
}

/** A box in page pixels: x0 ≤ x < x1, y0 ≤ y < y1. */
export interface PageBox {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** Where the grabs live in the page (for helpers that read one there, e.g. figurePixels). */
export interface CanvasGrabs {
  __canvasGrabs?: Record<string, { data: Uint8ClampedArray; width: number; height: number }>;
}
type Grabs = CanvasGrabs;

export async function grabCanvas(page: Page, name: string): Promise<void> {
  await page.evaluate(async (name) => {
    const canvas = document.querySelector("canvas.viewport-canvas") as HTMLCanvasElement;
    window.__elbowroom!.timeRender();
    const img = new Image();
    img.src = canvas.toDataURL("image/png");
    await img.decode();
    const c2 = document.createElement("canvas");
    c2.width = canvas.width;
    c2.height = canvas.height;
    const ctx = c2.getContext("2d")!;
    ctx.drawImage(img, 0, 0);
    const w = window as unknown as Grabs;
    w.__canvasGrabs ??= {};
    w.__canvasGrabs[name] = { data: ctx.getImageData(0, 0, canvas.width, canvas.height).data, width: canvas.width, height: canvas.height };
  }, name);
}

/** `within`: discs, or one box (a pixel is in it when its centre is); `insideArea` counts its pixels. */
export async function canvasChanges(page: Page, a: string, b: string, within: readonly Disc[] | PageBox, threshold = 24): Promise<{ inside: number; outside: number; insideArea: number }> {
  const discs = "x0" in within ? [] : [...within];
  const box = "x0" in within ? within : null;
  return page.evaluate(
    ({ a, b, discs, box, threshold }) => {
      const grabs = (window as unknown as Grabs).__canvasGrabs!;
      const A = grabs[a], B = grabs[b];
      const canvas = document.querySelector("canvas.viewport-canvas") as HTMLCanvasElement;
      const rect = canvas.getBoundingClientRect();
      const scale = A.width / rect.width;
      const ds = discs.map((d) => ({ x: (d.x - rect.left) * scale, y: (d.y - rect.top) * scale, r2: (d.r * scale) ** 2 }));
      const bx = box && { x0: (box.x0 - rect.left) * scale, y0: (box.y0 - rect.top) * scale, x1: (box.x1 - rect.left) * scale, y1: (box.y1 - rect.top) * scale };
      const within = (x: number, y: number) => (bx ? x >= bx.x0 && x < bx.x1 && y >= bx.y0 && y < bx.y1 : ds.some((d) => (x - d.x) ** 2 + (y - d.y) ** 2 <= d.r2));
      let inside = 0, outside = 0, insideArea = 0;
      for (let y = 0; y < A.height; y++) {
        for (let x = 0; x < A.width; x++) {
          const i = 4 * (y * A.width + x);
          const changed = Math.abs(A.data[i] - B.data[i]) > threshold || Math.abs(A.data[i + 1] - B.data[i + 1]) > threshold || Math.abs(A.data[i + 2] - B.data[i + 2]) > threshold;
          const inRegion = within(x + 0.5, y + 0.5);
          if (inRegion) insideArea++;
          if (!changed) continue;
          if (inRegion) inside++;
          else outside++;
        }
      }
      return { inside, outside, insideArea };
    },
    { a, b, discs, box, threshold },
  );
}

/** The RGBA pixels of a grab in a box of canvas pixels (x, y, width, height), copied out of the page. */
export async function canvasRegion(page: Page, name: string, region: { x: number; y: number; width: number; height: number }): Promise<{ width: number; height: number; data: number[] }> {
  return page.evaluate(
    ({ name, region }) => {
      const g = (window as unknown as Grabs).__canvasGrabs![name];
      const data: number[] = [];
      for (let y = region.y; y < region.y + region.height; y++) {
        const row = 4 * (y * g.width + region.x);
        for (let i = 0; i < 4 * region.width; i++) data.push(g.data[row + i]);
      }
      return { width: region.width, height: region.height, data };
    },
    { name, region },
  );
}
