/**
 * Before/after pixel comparisons of the viewport canvas, kept in the page (no megabytes over the
 * wire): `grabCanvas(page, name)` renders one frame and stores its pixels under `name`;
 * `canvasChanges(page, a, b, discs)` counts the pixels that differ between two grabs (some channel
 * by more than `threshold`) inside the given page-pixel discs and outside all of them.
 */
import type { Page } from "playwright-core";

export interface Disc {
  /** Page pixels (as `window.__elbowroom.project` returns them). */
  x: number;
  y: number;
  r: number;
}

interface Grabs {
  __canvasGrabs?: Record<string, { data: Uint8ClampedArray; width: number; height: number }>;
}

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

export async function canvasChanges(page: Page, a: string, b: string, discs: readonly Disc[], threshold = 24): Promise<{ inside: number; outside: number; insideArea: number }> {
  return page.evaluate(
    ({ a, b, discs, threshold }) => {
      const grabs = (window as unknown as Grabs).__canvasGrabs!;
      const A = grabs[a], B = grabs[b];
      const canvas = document.querySelector("canvas.viewport-canvas") as HTMLCanvasElement;
      const rect = canvas.getBoundingClientRect();
      const scale = A.width / rect.width;
      const ds = discs.map((d) => ({ x: (d.x - rect.left) * scale, y: (d.y - rect.top) * scale, r2: (d.r * scale) ** 2 }));
      let inside = 0, outside = 0, insideArea = 0;
      for (let y = 0; y < A.height; y++) {
        for (let x = 0; x < A.width; x++) {
          const i = 4 * (y * A.width + x);
          const changed = Math.abs(A.data[i] - B.data[i]) > threshold || Math.abs(A.data[i + 1] - B.data[i + 1]) > threshold || Math.abs(A.data[i + 2] - B.data[i + 2]) > threshold;
          const inDisc = ds.some((d) => (x + 0.5 - d.x) ** 2 + (y + 0.5 - d.y) ** 2 <= d.r2);
          if (inDisc) insideArea++;
          if (!changed) continue;
          if (inDisc) inside++;
          else outside++;
        }
      }
      return { inside, outside, insideArea };
    },
    { a, b, discs: [...discs], threshold },
  );
}
