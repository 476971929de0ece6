// The default figure in Chromium: close-up views of the face and hands, face morph targets that
// change the face's pixels, FOOD's fingertip on the lips, O / flat O / F from the front and the
// side, and the landmarks on the drawn surface. Screenshots in test-results/screenshots/figure-*.
import { describe, expect, it } from "vitest";
import { reloadApp, settled, useApp } from "./support/app.ts";
import { type PageBox, canvasChanges, grabCanvas } from "./support/canvasDiff.ts";
import { createBodyModel } from "../src/core/index.ts";
import { collisionModelOf } from "../src/core/collision/index.ts";

/**
 * The middle fingertip's offset at FOOD's taps on the default figure (m): its distal phalanx lies
 * across the lips (its axis 8° from the face's plane, the tip pointing a little away from it), so
 * its side touches and the offset is the finger capsule's full radius (8.566 mm) — contacts land on
 * the skin; on the bare landmark the finger was half sunk into the face.
 */
const MIDDLE_RADIUS = collisionModelOf(createBodyModel()).capsules.find((c) => c.name === "rightMiddleDistal")!.radius;

type V3 = [number, number, number];

const { app } = useApp({ reload: "never" });
const page = () => app.page;

async function view(name: string): Promise<void> {
  // Choose another view first: choosing the current one again changes nothing.
  await page().getByRole("button", { name: name === "Front" ? "Side" : "Front", exact: true }).click();
  await page().getByRole("button", { name, exact: true }).click();
  await settled(page());
}

/** Camera from `offset` off a landmark, looking at it. */
async function lookAt(landmark: string, offset: V3): Promise<void> {
  await page().evaluate(
    ([l, o]) => {
      const h = window.__elbowroom!;
      const p = h.landmarks()[l as string] as V3;
      h.figure.setCamera([p[0] + o[0], p[1] + o[1], p[2] + o[2]], p);
    },
    [landmark, offset] as const,
  );
  await settled(page());
}

/** Pixels that differ (any channel by more than 24) between two renders around a morph change, in the given page box. */
async function changedPixels(change: string, box: PageBox): Promise<{ changed: number; total: number }> {
  await grabCanvas(page(), "morph-before");
  const [name, weight] = change.split("=");
  await page().evaluate(([n, w]) => window.__elbowroom!.figure.setMorph(n, Number(w)), [name, weight] as const);
  await grabCanvas(page(), "morph-after");
  const c = await canvasChanges(page(), "morph-before", "morph-after", box);
  return { changed: c.inside, total: c.insideArea };
}

/** The page box around the face: eyes, brows, mouth and chin projected, with a margin. */
async function faceBox(): Promise<PageBox> {
  return page().evaluate(() => {
    const h = window.__elbowroom!;
    const l = h.landmarks();
    const pts = ["forehead", "chin", "leftCheek", "rightCheek", "leftTemple", "rightTemple", "mouth"].map((n) => h.project(l[n] as V3));
    const xs = pts.map((p) => p.x), ys = pts.map((p) => p.y);
    return { x0: Math.min(...xs) - 10, y0: Math.min(...ys) - 10, x1: Math.max(...xs) + 10, y1: Math.max(...ys) + 10 };
  });
}

describe("the default figure: face", () => {
  it("the Face close-up puts the face in the middle of the view, filling it", async () => {
    await view("Face");
    expect(await page().evaluate(() => window.__elbowroom!.ui().camera)).toBe("face");
    const r = await page().evaluate(() => {
      const h = window.__elbowroom!;
      const c = (document.querySelector("canvas.viewport-canvas") as HTMLCanvasElement).getBoundingClientRect();
      const l = h.landmarks();
      const nose = h.project(l.nose as V3), chin = h.project(l.chin as V3), top = h.project(l.topOfHead as V3);
      return { dx: (nose.x - (c.left + c.width / 2)) / c.width, dy: (nose.y - (c.top + c.height / 2)) / c.height, height: (chin.y - top.y) / c.height };
    });
    expect(Math.abs(r.dx)).toBeLessThan(0.05);
    expect(Math.abs(r.dy)).toBeLessThan(0.1);
    expect(r.height).toBeGreaterThan(0.5);
    await app.screenshot("figure-face-front");
    await lookAt("nose", [0.6, 0.02, -0.05]);
    await app.screenshot("figure-face-side");
  });

  it("has the face morph targets by name, and every one but neutral changes the face's pixels (front and side)", async () => {
    const names = await page().evaluate(() => window.__elbowroom!.figure.morphs());
    expect(names).toEqual(expect.arrayContaining(["happy", "aa", "blink", "lookUp", "neutral", "browRaise", "mouthTeeth", "tongueOut", "cheekPuff"]));
    expect(names.length).toBe(29);
    for (const side of [false, true]) {
      await view("Face");
      if (side) await lookAt("nose", [0.6, 0.02, -0.05]);
      const box = await faceBox();
      const counts: Record<string, number> = {};
      for (const name of names) {
        const c = await changedPixels(`${name}=1`, box);
        await page().evaluate(() => window.__elbowroom!.figure.clearMorphs());
        counts[name] = c.changed / c.total;
      }
      // neutral is the rest face: not one pixel changes. Every other shape changes some of the face
      // box (measured: least lookUp, 0.45 % front and 0.21 % side; mouthOpen 11 % front).
      expect(counts.neutral, "neutral").toBe(0);
      // From the figure's left the right eye is hidden behind the nose: its blink cannot show.
      for (const name of names) if (name !== "neutral" && !(side && name === "blinkRight")) expect(counts[name], `${name} ${side ? "side" : "front"}`).toBeGreaterThan(0.0015);
      if (!side) expect(counts.mouthOpen).toBeGreaterThan(0.05);
    }
    for (const [shape, file] of [
      ["browRaise=1", "brow-raise"],
      ["mouthOpen=1", "mouth-open"],
      ["blink=1", "blink"],
      ["mouthRound=1", "mouth-round"],
      ["mouthTeeth=1", "mouth-teeth"],
      ["cheekPuff=1", "cheek-puff"],
    ] as const) {
      await view("Face");
      const [n, w] = shape.split("=");
      await page().evaluate(([n, w]) => window.__elbowroom!.figure.setMorph(n, Number(w)), [n, w] as const);
      await settled(page());
      await app.screenshot(`figure-face-${file}-front`);
      await lookAt("nose", [0.6, 0.02, -0.05]);
      await app.screenshot(`figure-face-${file}-side`);
      await page().evaluate(() => window.__elbowroom!.figure.clearMorphs());
    }
    expect(app.errors).toEqual([]);
  });

  it("every landmark lies on the drawn surface (≤ 2.0 mm, as in test/figure.test.ts)", async () => {
    await reloadApp(page());
    const d = await page().evaluate(() => window.__elbowroom!.figure.landmarkSurfaceDistances());
    const worst = Object.entries(d).reduce((a, b) => (b[1] > a[1] ? b : a));
    expect(worst[1], worst[0]).toBeLessThanOrEqual(0.002);
    for (const n of ["mouth", "chin", "nose", "forehead", "sternum", "rightIndexTip"]) expect(d[n], n).toBeLessThanOrEqual(0.0012);
  });
});

describe("the default figure: FOOD and the hands", () => {
  it("FOOD: at the contact the middle finger's side is on the lips (its tip a finger radius off the mouth landmark, both on the drawn surface), shown front and side", async () => {
    await reloadApp(page());
    await page().locator("summary", { hasText: "Examples" }).click();
    await page().getByRole("menuitem", { name: "FOOD", exact: true }).click();
    await settled(page());
    const marker = (await page().getByLabel("Right arm key at 0.20 s", { exact: true }).boundingBox())!;
    const ruler = (await page().getByLabel("scrub", { exact: true }).boundingBox())!;
    await page().mouse.click(marker.x + marker.width / 2, ruler.y + ruler.height / 2);
    await settled(page());
    const r = await page().evaluate(() => {
      const h = window.__elbowroom!;
      const l = h.landmarks();
      const a = l.rightMiddleTip as V3, m = l.mouth as V3;
      const d = h.figure.landmarkSurfaceDistances();
      return { gap: Math.hypot(a[0] - m[0], a[1] - m[1], a[2] - m[2]), mouth: d.mouth, tip: d.rightMiddleTip };
    });
    // The finger's side on the lips: its apex a finger radius off the mouth landmark (1e-6 m), both on the drawn surface.
    expect(Math.abs(r.gap - MIDDLE_RADIUS)).toBeLessThan(1e-6);
    expect(r.mouth).toBeLessThan(0.0005);
    expect(r.tip).toBeLessThan(0.0005);
    await view("Face");
    await app.screenshot("figure-food-lips-front");
    await lookAt("mouth", [-0.5, 0.03, 0.12]);
    await app.screenshot("figure-food-lips-side");
    expect(app.errors).toEqual([]);
  });

  for (const shape of ["O", "flat O", "F"]) {
    it(`${shape}: the Right hand close-up, from the front and the side`, async () => {
      await reloadApp(page());
      await page().getByRole("button", { name: `right handshape ${shape}`, exact: true }).click();
      await view("Right hand");
      expect(await page().evaluate(() => window.__elbowroom!.ui().camera)).toBe("rightHand");
      const c = await page().evaluate(() => {
        const h = window.__elbowroom!;
        const r = (document.querySelector("canvas.viewport-canvas") as HTMLCanvasElement).getBoundingClientRect();
        const p = h.project(h.landmarks().rightMiddleKnuckle as V3);
        return { dx: (p.x - (r.left + r.width / 2)) / r.width, dy: (p.y - (r.top + r.height / 2)) / r.height };
      });
      expect(Math.abs(c.dx)).toBeLessThan(0.15);
      expect(Math.abs(c.dy)).toBeLessThan(0.15);
      const file = shape.replace(" ", "-");
      await app.screenshot(`figure-hand-${file}-front`);
      // The side: from the hand's thumb side (little knuckle → index knuckle), where the ring of O and F opens.
      await page().evaluate(() => {
        const h = window.__elbowroom!;
        const l = h.landmarks();
        const m = l.rightMiddleKnuckle as V3, i = l.rightIndexKnuckle as V3, k = l.rightLittleKnuckle as V3;
        const d = [i[0] - k[0], i[1] - k[1] + 0.01, i[2] - k[2]];
        const n = Math.hypot(d[0], d[1], d[2]);
        h.figure.setCamera([m[0] + (0.4 * d[0]) / n, m[1] + (0.4 * d[1]) / n, m[2] + (0.4 * d[2]) / n], m);
      });
      await settled(page());
      await app.screenshot(`figure-hand-${file}-side`);
    });
  }

  it("the Left hand close-up looks at the left hand", async () => {
    await view("Left hand");
    const p = await page().evaluate(() => {
      const h = window.__elbowroom!;
      const r = (document.querySelector("canvas.viewport-canvas") as HTMLCanvasElement).getBoundingClientRect();
      const q = h.project(h.landmarks().leftMiddleKnuckle as V3);
      return Math.hypot((q.x - (r.left + r.width / 2)) / r.width, (q.y - (r.top + r.height / 2)) / r.height);
    });
    expect(p).toBeLessThan(0.15);
    await app.screenshot("figure-hand-left");
    expect(app.errors).toEqual([]);
  });
});
