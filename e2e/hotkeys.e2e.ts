// The animator's keys of issue 13 in Chromium: G moves the active target (X / Y / Z hold an
// axis, click or Enter keeps, Esc or right-click cancels), R turns the rotate gizmo on the
// selected joint on and off, F frames the selection, 1…7 choose the views; all listed in the
// help overlay and in the toolbar's tooltips.
import { beforeEach, describe, expect, it } from "vitest";
import { settled, useApp } from "./support/app.ts";

type V3 = [number, number, number];

const { app, page } = useApp({ view: "Perspective" });

beforeEach(async () => {
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
});

const rightTarget = () => page.evaluate(() => window.__elbowroom!.ik().right.target);
const project = (p: readonly number[]) => page.evaluate((q) => window.__elbowroom!.project(q as V3), p);
const camera = () => page.evaluate(() => window.__elbowroom!.camera());
const history = () => page.evaluate(() => window.__elbowroom!.history());

async function canvasCentre() {
  const b = (await page.locator(".viewport-canvas").boundingBox())!;
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
}

/** Puts the pointer on the canvas, presses G, moves the pointer by (dx, dy) px. */
async function grabAndMove(dx: number, dy: number, beforeMove?: () => Promise<void>) {
  const c = await canvasCentre();
  const from = { x: c.x - 200, y: c.y + 100 };
  await page.mouse.move(from.x, from.y);
  await page.keyboard.press("g");
  await beforeMove?.();
  await page.mouse.move(from.x + dx, from.y + dy, { steps: 4 });
  await settled(page);
  return from;
}

describe("G: move the active target from the keyboard", () => {
  it("follows the pointer with no button held; Enter keeps it as one undo step", async () => {
    const before = await rightTarget();
    await grabAndMove(40, -30);
    const moving = await rightTarget();
    expect(Math.hypot(moving[0] - before[0], moving[1] - before[1], moving[2] - before[2])).toBeGreaterThan(0.02);
    await page.keyboard.press("Enter");
    await settled(page);
    expect((await history()).undoLabel).toBe("Move IK target");
    // After Enter the pointer no longer moves it.
    await page.mouse.move(100, 100, { steps: 2 });
    await settled(page);
    expect(await rightTarget()).toEqual(moving);
  });

  it("Esc cancels (the target comes back exactly); a right-click cancels; a click keeps", async () => {
    const before = await rightTarget();
    await grabAndMove(50, 20);
    expect(await rightTarget()).not.toEqual(before);
    await page.keyboard.press("Escape");
    await settled(page);
    expect(await rightTarget()).toEqual(before);
    expect((await history()).canUndo).toBe(false);

    const at = await grabAndMove(-40, 30);
    expect(await rightTarget()).not.toEqual(before);
    await page.mouse.click(at.x - 40, at.y + 30, { button: "right" });
    await settled(page);
    expect(await rightTarget()).toEqual(before);
    expect((await history()).canUndo).toBe(false);
    expect(await page.evaluate(() => window.__elbowroom!.ui().selectedJoint)).toBe(-1);

    const at2 = await grabAndMove(30, 30);
    const moved = await rightTarget();
    await page.mouse.click(at2.x + 30, at2.y + 30);
    await settled(page);
    // Kept where the pointer left it. Since the timeline's unkeyed-change tracking landed, the
    // commit on a click comes back up to 1.1e-16 m off in the last bit (measured); the grab moved
    // it by centimetres, so 1e-12 m still tells a kept target from a moved or restored one.
    const kept = await rightTarget();
    expect(Math.max(...kept.map((v, i) => Math.abs(v - moved[i])))).toBeLessThan(1e-12);
    expect((await history()).undoLabel).toBe("Move IK target");
    // The click that confirmed did not also select a joint or start an orbit.
    expect(await page.evaluate(() => window.__elbowroom!.ui().selectedJoint)).toBe(-1);
  });

  it("with Z held it changes only z (x and y to 1e-12 m), and the gizmo shows the Z arrow lit", async () => {
    const before = await rightTarget();
    let lit: string | null = null;
    await grabAndMove(-30, 60, async () => {
      await page.keyboard.press("z");
      lit = (await page.evaluate(() => window.__elbowroom!.moveGizmo())).highlighted;
    });
    expect(lit).toBe("Z");
    await page.keyboard.press("Enter");
    await settled(page);
    const after = await rightTarget();
    expect(Math.abs(after[0] - before[0])).toBeLessThan(1e-12);
    expect(Math.abs(after[1] - before[1])).toBeLessThan(1e-12);
    expect(Math.abs(after[2] - before[2])).toBeGreaterThan(0.02);
  });
});

describe("R, F and the number keys", () => {
  it("R turns the rotate gizmo on the selected joint on and off; with nothing selected it says what to do", async () => {
    await page.keyboard.press("r");
    await settled(page);
    expect(await page.evaluate(() => window.__elbowroom!.gizmoRings())).toEqual([]);
    expect(await page.locator(".status-bar").textContent()).toContain("Select a joint first");
    await page.getByRole("button", { name: "select rightLowerArm" }).click();
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press("r");
    await settled(page);
    expect(await page.evaluate(() => window.__elbowroom!.gizmoRings())).toEqual(["Y"]);
    expect(await page.getByRole("button", { name: "Rotate gizmo" }).getAttribute("aria-pressed")).toBe("true");
    await page.keyboard.press("r");
    await settled(page);
    expect(await page.evaluate(() => window.__elbowroom!.gizmoRings())).toEqual([]);
    // Shift+R is still the reset, not the gizmo.
    await page.keyboard.press("Shift+R");
    await settled(page);
    expect(await page.getByRole("button", { name: "Rotate gizmo" }).getAttribute("aria-pressed")).toBe("false");
  });

  it("F frames the active target (nothing selected), then the selected joint: centred on screen at 0.9 m, the view direction kept", async () => {
    const box = (await page.locator(".viewport-canvas").boundingBox())!;
    const dir0 = (await camera()).direction;
    await page.keyboard.press("f");
    await settled(page);
    const t = (await page.evaluate(() => window.__elbowroom!.ik().right.shownTarget)) as V3;
    const c = await canvasCentre();
    let p = await project(t);
    expect(Math.hypot(p.x - c.x, p.y - c.y)).toBeLessThan(1);
    let cam = await camera();
    expect(Math.hypot(cam.position[0] - t[0], cam.position[1] - t[1], cam.position[2] - t[2])).toBeCloseTo(0.9, 9);
    for (let k = 0; k < 3; k++) expect(cam.direction[k]).toBeCloseTo(dir0[k], 9);
    expect(box.width).toBeGreaterThan(0);

    await page.getByRole("button", { name: "select chest" }).click();
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press("f");
    await settled(page);
    const j = (await page.evaluate(() => window.__elbowroom!.joints().chest)) as V3;
    p = await project(j);
    expect(Math.hypot(p.x - c.x, p.y - c.y)).toBeLessThan(1);
    cam = await camera();
    expect(Math.hypot(cam.position[0] - j[0], cam.position[1] - j[1], cam.position[2] - j[2])).toBeCloseTo(0.9, 9);
    expect(cam.target).toEqual(j);
  });

  it("1…7 choose Front, Side, Top, Perspective, Face, Right hand, Left hand", async () => {
    const views = ["front", "side", "top", "perspective", "face", "rightHand", "leftHand"];
    for (const [i, v] of views.entries()) {
      await page.keyboard.press(String(i + 1));
      await settled(page);
      expect(await page.evaluate(() => window.__elbowroom!.ui().camera)).toBe(v);
    }
    await page.keyboard.press("2");
    await settled(page);
    const side = await camera();
    expect(side.direction[0]).toBeCloseTo(-1, 6); // looking along −x at the figure's left side
    await page.keyboard.press("1");
    await settled(page);
    expect((await camera()).direction[2]).toBeCloseTo(-1, 6);
  });

  it("the help overlay and the toolbar tooltips show the keys", async () => {
    await page.keyboard.press("?");
    const help = page.getByRole("dialog", { name: "Keyboard shortcuts" });
    const rows = await help.locator("tr").allInnerTexts();
    const row = (k: string) => rows.find((r) => r.startsWith(`${k}\t`)) ?? "";
    expect(row("G")).toContain("Move the active arm's target");
    expect(row("R")).toContain("Rotate the selected joint");
    expect(row("F")).toContain("Frame the selection");
    expect(row("1")).toContain("Front view");
    expect(row("5")).toContain("Face close-up");
    expect(row("Enter (moving)")).toContain("Keep the move");
    await page.keyboard.press("Escape");
    expect(await page.getByRole("button", { name: "Front", exact: true }).getAttribute("title")).toContain("(1)");
    expect(await page.getByRole("button", { name: "Left hand", exact: true }).getAttribute("title")).toContain("(7)");
    expect(await page.getByRole("button", { name: "Rotate gizmo" }).getAttribute("title")).toContain("(R)");
    expect(await page.getByRole("button", { name: "Move gizmo" }).getAttribute("title")).toContain("G moves");
    expect(app.errors).toEqual([]);
  });
});
