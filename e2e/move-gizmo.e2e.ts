// The move gizmo on the active arm's IK target (issue 13): axis arrows and plane squares, at
// least 12 px on screen at any zoom, highlighted under the pointer and while dragged. A drag on
// the Z arrow changes only z (x and y bit-identical), a drag on a square keeps the third
// coordinate, and the articulator follows the target (IK) to 1e-9 m.
import { describe, expect, it } from "vitest";
import { settled, useApp } from "./support/app.ts";

type V3 = [number, number, number];
/** The issue asks for handles at least this wide on screen. */
const MIN_PX = 12;

const { app, page } = useApp({ view: "Perspective" });

const gizmo = () => page.evaluate(() => window.__elbowroom!.moveGizmo());
const project = (p: V3) => page.evaluate((q) => window.__elbowroom!.project(q), p);
const hitAt = (x: number, y: number) => page.evaluate(({ x, y }) => window.__elbowroom!.hitAt(x, y).handle, { x, y });
const rightIk = () => page.evaluate(() => window.__elbowroom!.ik().right);
const articulator = () => page.evaluate(() => window.__elbowroom!.articulators().right);

async function handle(name: string) {
  const g = await gizmo();
  const h = g.handles.find((k) => k.name === name)!;
  expect(h.visible).toBe(true);
  const c = await project(h.centre);
  const tip = await project(h.tip);
  return { c, tip };
}

/** Presses a handle's centre, drags by (dx, dy) px in steps, releases. */
async function drag(from: { x: number; y: number }, dx: number, dy: number, during?: () => Promise<void>): Promise<void> {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + dx / 2, from.y + dy / 2, { steps: 3 });
  await during?.();
  await page.mouse.move(from.x + dx, from.y + dy, { steps: 3 });
  await page.mouse.up();
  await settled(page);
}

describe("move gizmo", () => {
  it("is on the right target with its arrows and squares; a press there grabs that handle, the middle is still the free drag", async () => {
    const g = await gizmo();
    expect(g.visible).toBe(true);
    expect(g.side).toBe("right");
    const t = (await rightIk()).shownTarget;
    const centre = await project(t);
    expect(await hitAt(centre.x, centre.y)).toBe("right target");
    for (const name of ["X", "Y", "Z", "XY", "YZ"]) {
      const { c } = await handle(name);
      expect(await hitAt(c.x, c.y)).toBe(`right move ${name}`);
    }
    // The third square is seen nearly edge-on from this view: hidden, not pickable.
    expect(g.handles.find((h) => h.name === "ZX")!.visible).toBe(false);
    expect(app.errors).toEqual([]);
  });

  it("a drag on the Z arrow changes only z (x and y unchanged to 1e-12 m), the articulator follows exactly, and it is one undo step", async () => {
    const before = await rightIk();
    const { c, tip } = await handle("Z");
    // Along the arrow's own screen direction, 40 px.
    const len = Math.hypot(tip.x - c.x, tip.y - c.y);
    const dx = ((tip.x - c.x) / len) * 40, dy = ((tip.y - c.y) / len) * 40;
    let highlighted: string | null = null;
    await drag(c, dx, dy, async () => {
      highlighted = (await gizmo()).highlighted;
    });
    expect(highlighted).toBe("Z");
    const after = await rightIk();
    expect(Math.abs(after.target[0] - before.target[0])).toBeLessThanOrEqual(1e-12);
    expect(Math.abs(after.target[1] - before.target[1])).toBeLessThanOrEqual(1e-12);
    expect(Math.abs(after.target[2] - before.target[2])).toBeGreaterThan(0.03);
    expect(after.status).toBe("ok");
    const a = await articulator();
    expect(Math.hypot(a[0] - after.target[0], a[1] - after.target[1], a[2] - after.target[2])).toBeLessThan(1e-9);
    expect((await gizmo()).highlighted).toBe(null);
    expect((await page.evaluate(() => window.__elbowroom!.history())).undoLabel).toBe("Move IK target");
    await page.keyboard.press("Control+z");
    await settled(page);
    expect((await rightIk()).target).toEqual(before.target);
  });

  it("a drag on the X arrow changes only x; a drag on the XY square keeps z exactly and moves x and y", async () => {
    const before = await rightIk();
    const x = await handle("X");
    await drag(x.c, -30, 0);
    const mid = await rightIk();
    expect(Math.abs(mid.target[1] - before.target[1])).toBeLessThanOrEqual(1e-12);
    expect(Math.abs(mid.target[2] - before.target[2])).toBeLessThanOrEqual(1e-12);
    expect(Math.abs(mid.target[0] - before.target[0])).toBeGreaterThan(0.02);

    const sq = await handle("XY");
    await drag(sq.c, -25, -30);
    const after = await rightIk();
    expect(Math.abs(after.target[2] - mid.target[2])).toBeLessThanOrEqual(1e-12);
    expect(Math.abs(after.target[0] - mid.target[0])).toBeGreaterThan(0.02);
    expect(Math.abs(after.target[1] - mid.target[1])).toBeGreaterThan(0.02);
    const a = await articulator();
    expect(after.status).toBe("ok");
    expect(Math.hypot(a[0] - after.target[0], a[1] - after.target[1], a[2] - after.target[2])).toBeLessThan(1e-9);
  });

  it(`handles stay the same size on screen, and at least ${MIN_PX} px wide, zoomed in and out`, async () => {
    const measure = async () => {
      const out: Record<string, number> = {};
      for (const name of ["X", "Y", "Z"]) {
        const { c, tip } = await handle(name);
        const len = Math.hypot(tip.x - c.x, tip.y - c.y);
        out[name] = len;
        // Across the arrow, 6 px either side of its middle: still that handle (≥ 12 px wide).
        const nx = -(tip.y - c.y) / len, ny = (tip.x - c.x) / len;
        for (const s of [-1, 1]) expect(await hitAt(c.x + nx * s * (MIN_PX / 2), c.y + ny * s * (MIN_PX / 2))).toBe(`right move ${name}`);
      }
      for (const name of ["XY", "YZ"]) {
        const { c } = await handle(name);
        let hits = 0;
        for (const [ox, oy] of [[-MIN_PX / 2, 0], [MIN_PX / 2, 0], [0, -MIN_PX / 2], [0, MIN_PX / 2]]) if ((await hitAt(c.x + ox, c.y + oy)) === `right move ${name}`) hits++;
        // A square seen at an angle is a parallelogram on screen: at least two of its 12 px crosses.
        expect(hits).toBeGreaterThanOrEqual(2);
      }
      return out;
    };
    const near = await measure();
    const t = (await rightIk()).shownTarget;
    const d0 = (await page.evaluate(() => window.__elbowroom!.moveGizmo())).metresPerPx;
    // Zoom out a long way about the target itself (zoom to cursor), so the view direction to the
    // target, and with it each arrow's foreshortening, stays as it was.
    const at = await project(t);
    await page.mouse.move(at.x, at.y);
    await page.mouse.wheel(0, 1500);
    await page.waitForTimeout(300);
    await settled(page);
    const far = await measure();
    const d1 = (await page.evaluate(() => window.__elbowroom!.moveGizmo())).metresPerPx;
    // The camera moved away: a gizmo sized in metres would shrink on screen by this factor.
    expect(d1).toBeGreaterThan(d0 * 1.5);
    // Sized in pixels, each half-arrow keeps its screen length (within 1 px: the perspective across the arrow's length).
    for (const name of ["X", "Y", "Z"]) expect(Math.abs(far[name] - near[name])).toBeLessThan(1);
    expect((await rightIk()).shownTarget).toEqual(t);
  });

  it("highlights the handle under the pointer (the pixels change), not another", async () => {
    const { c } = await handle("Y");
    const clip = { x: Math.round(c.x) - 4, y: Math.round(c.y) - 4, width: 8, height: 8 };
    const plain = await page.screenshot({ clip });
    await page.mouse.move(c.x, c.y);
    await settled(page);
    expect((await gizmo()).highlighted).toBe("Y");
    const lit = await page.screenshot({ clip });
    expect(lit.equals(plain)).toBe(false);
    await page.mouse.move(c.x + 300, c.y + 200);
    await settled(page);
    expect((await gizmo()).highlighted).toBe(null);
  });

  it("follows the active arm, and hides in the split view, in pick modes and with its toolbar toggle", async () => {
    await page.keyboard.press("l");
    await settled(page);
    const g = await gizmo();
    expect(g.side).toBe("left");
    const t = (await page.evaluate(() => window.__elbowroom!.ik().left)).shownTarget;
    const z = g.handles.find((h) => h.name === "X")!;
    expect(Math.abs(z.centre[1] - t[1])).toBeLessThan(1e-9);
    await page.keyboard.press("b");
    expect((await gizmo()).visible).toBe(false);
    await page.keyboard.press("Escape");
    expect((await gizmo()).visible).toBe(true);
    await page.getByRole("button", { name: "Move gizmo" }).click();
    expect((await gizmo()).visible).toBe(false);
    await page.getByRole("button", { name: "Move gizmo" }).click();
    await page.keyboard.press("v");
    expect((await gizmo()).visible).toBe(false);
  });
});
