// The defects of issue 13 that a new user met, each pinned in Chromium: the target's press area,
// snapping selecting a joint, a view preset not re-framing, the clock's "frame 6 / 0", the
// Play/Pause width, Space only with the timeline focused, paste leaving the previous pose, and
// undo after scrubbing showing a pose that does not belong to the playhead. Plus the timeline
// keys from anywhere (← → Home End I K) and their rows in the help overlay.
import { readFileSync } from "node:fs";
import path from "node:path";
import { describe, expect, it } from "vitest";
import { ROOT, settled, useApp } from "./support/app.ts";
import { scrubTo } from "./support/timeline.ts";

const FOOD = readFileSync(path.join(ROOT, "examples/signs/food.json"), "utf8");
const DEG = Math.PI / 180;
/** The issue asks for handles of at least 12 px on screen (the app's HANDLE_PICK_PX). */
const HANDLE_PICK_PX = 12;

const { app, page } = useApp({ view: "Front" });

const clock = async () => (await page.getByLabel("current time").textContent())!;
const keyCount = () => page.locator(".key-marker").count();
const blur = () => page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());

async function rightElbow(): Promise<number> {
  return page.evaluate(() => {
    const h = window.__elbowroom!;
    const i = h.dofs().findIndex((d) => d.joint === "rightLowerArm" && d.dof === "flexion");
    return h.angles()[i];
  });
}

/** Clicks the ruler at `time` seconds (the lanes span 2 s for short animations). */
async function openFood(): Promise<void> {
  await page.setInputFiles('input[aria-label="open project file"]', { name: "food.json", mimeType: "application/json", buffer: Buffer.from(FOOD) });
  await page.locator(".open-notice").waitFor({ state: "visible" });
  await settled(page);
}

async function slider(name: string, degrees: number): Promise<void> {
  await page.getByRole("slider", { name, exact: true }).fill(String(degrees));
  await settled(page);
}

describe("issue 13 defects", () => {
  it(`a target handle takes a press ${HANDLE_PICK_PX} px from its centre (was about 4 px), and the drag moves it`, async () => {
    const c = await page.evaluate(() => window.__elbowroom!.project(window.__elbowroom!.ik().right.shownTarget));
    const near = { x: c.x + HANDLE_PICK_PX - 1, y: c.y };
    expect((await page.evaluate(({ x, y }) => window.__elbowroom!.hitAt(x, y), near)).handle).toBe("right target");
    const far = { x: c.x + HANDLE_PICK_PX + 3, y: c.y };
    expect((await page.evaluate(({ x, y }) => window.__elbowroom!.hitAt(x, y), far)).handle).not.toBe("right target");
    const before = await page.evaluate(() => window.__elbowroom!.ik().right.target);
    await page.mouse.move(near.x, near.y);
    await page.mouse.down();
    await page.mouse.move(near.x + 30, near.y - 20, { steps: 4 });
    await page.mouse.up();
    await settled(page);
    const after = await page.evaluate(() => window.__elbowroom!.ik().right.target);
    expect(Math.hypot(after[0] - before[0], after[1] - before[1])).toBeGreaterThan(0.02);
  });

  it("snapping a target to a clicked body point does not also select the joint under it", async () => {
    await page.keyboard.press("b");
    const px = await page.evaluate(() => {
      const h = window.__elbowroom!;
      const s = h.landmarks().leftUpperChest;
      return h.project([s[0], s[1] + 0.05, s[2]]);
    });
    await page.mouse.click(px.x, px.y);
    await settled(page);
    expect((await page.evaluate(() => window.__elbowroom!.settings().right)).binding.kind).toBe("bodyPoint");
    expect((await page.evaluate(() => window.__elbowroom!.ui())).selectedJoint).toBe(-1);
  });

  it("choosing the view already shown re-frames the camera (button and key)", async () => {
    const point: [number, number, number] = [0, 1.4, 0];
    const framed = await page.evaluate((p) => window.__elbowroom!.project(p), point);
    const box = (await page.locator(".viewport-canvas").boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.wheel(0, -600);
    await page.waitForTimeout(200);
    const zoomed = await page.evaluate((p) => window.__elbowroom!.project(p), point);
    expect(Math.hypot(zoomed.x - framed.x, zoomed.y - framed.y)).toBeGreaterThan(5);
    await page.getByRole("button", { name: "Front", exact: true }).click();
    await settled(page);
    const again = await page.evaluate((p) => window.__elbowroom!.project(p), point);
    expect(Math.hypot(again.x - framed.x, again.y - framed.y)).toBeLessThan(0.5);

    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.wheel(0, -600);
    await page.waitForTimeout(200);
    await blur();
    await page.keyboard.press("1"); // the Front view's key (F frames the selection)
    await settled(page);
    const byKey = await page.evaluate((p) => window.__elbowroom!.project(p), point);
    expect(Math.hypot(byKey.x - framed.x, byKey.y - framed.y)).toBeLessThan(0.5);
  });

  it('the clock never reads "frame 6 / 0": with no keys it says so', async () => {
    await scrubTo(page, 0.2);
    const text = await clock();
    expect(text).toMatch(/^0\.20 s · frame 6/);
    expect(text).not.toMatch(/\/ 0$/);
    expect(text).toContain("no keys yet");
  });

  it("the Play/Pause button keeps its width: the bar does not shift", async () => {
    await openFood();
    const play = page.getByRole("button", { name: "play" });
    const loop = page.getByLabel("loop");
    const before = { play: (await play.boundingBox())!, loop: (await loop.boundingBox())! };
    await play.click();
    await page.waitForFunction(() => document.querySelector('[aria-label="play"]')?.textContent === "Pause");
    const during = { play: (await play.boundingBox())!, loop: (await loop.boundingBox())! };
    await play.click();
    expect(during.play.width).toBe(before.play.width);
    expect(during.loop.x).toBe(before.loop.x);
  });

  it("Space plays from anywhere, also with a toolbar button focused (which it does not press)", async () => {
    await openFood();
    await page.getByRole("button", { name: "Side", exact: true }).focus();
    await page.keyboard.press(" ");
    const play = page.getByRole("button", { name: "play" });
    expect(await play.getAttribute("aria-pressed")).toBe("true");
    expect((await page.evaluate(() => window.__elbowroom!.ui())).camera).toBe("front");
    await blur();
    await page.keyboard.press(" ");
    expect(await play.getAttribute("aria-pressed")).toBe("false");
    await page.keyboard.press(" ");
    expect(await play.getAttribute("aria-pressed")).toBe("true");
    await page.keyboard.press(" ");
  });

  it("← / → step a frame, Home / End jump to the ends, I and K key the chosen part; all listed in the help", async () => {
    await openFood();
    await blur();
    await page.keyboard.press("End");
    expect(await clock()).toMatch(/^0\.80 s · frame 24 \/ 24$/);
    await page.keyboard.press("Home");
    expect(await clock()).toMatch(/^0\.00 s · frame 0 /);
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("ArrowLeft");
    expect(await clock()).toMatch(/^0\.03 s · frame 1 /);
    const before = await keyCount();
    await page.keyboard.press("i");
    await settled(page);
    expect(await keyCount()).toBe(before + 5); // the whole body: five tracks
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("k");
    await settled(page);
    expect(await keyCount()).toBe(before + 10);
    // A focused slider keeps its arrow keys.
    const s = page.getByRole("slider", { name: "rightLowerArm flexion", exact: true });
    await s.focus();
    await page.keyboard.press("ArrowRight");
    expect(await clock()).toMatch(/frame 2 /);
    await blur();
    await page.keyboard.press("?");
    const help = page.getByRole("dialog", { name: "Keyboard shortcuts" });
    for (const k of ["Space", "←", "→", "Home", "End", "I or K"]) expect(await help.locator("th", { hasText: k }).count()).toBeGreaterThan(0);
    await page.keyboard.press("Escape");
  });

  it("pasting a key shows its pose; Key after it keeps the pasted pose", async () => {
    await page.getByRole("button", { name: "Key", exact: true }).click();
    const rest = await rightElbow();
    await scrubTo(page, 0.5);
    await slider("rightLowerArm flexion", 120);
    await page.getByRole("button", { name: "Key", exact: true }).click();
    await page.getByRole("button", { name: "Right arm key at 0.00 s" }).click();
    await page.getByRole("button", { name: "Copy", exact: true }).click();
    await scrubTo(page, 1);
    expect(await rightElbow()).toBeCloseTo(120 * DEG, 9); // held after the last key
    await page.getByRole("button", { name: "Paste", exact: true }).click();
    await settled(page);
    expect(await rightElbow()).toBe(rest);
    await page.getByRole("button", { name: "Key", exact: true }).click();
    await scrubTo(page, 0.5);
    await scrubTo(page, 1);
    expect(await rightElbow()).toBe(rest);
  });

  it("undo after scrubbing goes back to the frame of the step: the pose shown belongs to the playhead", async () => {
    await page.getByRole("button", { name: "Key", exact: true }).click();
    await scrubTo(page, 1);
    await slider("rightLowerArm flexion", 90);
    await page.getByRole("button", { name: "Key", exact: true }).click();
    await settled(page);
    await scrubTo(page, 0);
    await blur();
    await page.keyboard.press("Control+z"); // the key at 1 s
    await settled(page);
    expect(await clock()).toMatch(/^1\.00 s/);
    expect(await rightElbow()).toBeCloseTo(90 * DEG, 9);
    await page.keyboard.press("Control+Shift+z");
    await settled(page);
    expect(await clock()).toMatch(/^1\.00 s/);
    expect(await rightElbow()).toBeCloseTo(90 * DEG, 9);
    expect(app.errors).toEqual([]);
  });

  it("the rotate gizmo on the 1-DOF elbow shows one ring (about its flexion axis), not three", async () => {
    // In the side view (from the figure's left), a point of the left forearm that no handle covers (the elbow ring's press area is around the elbow).
    await page.getByRole("button", { name: "Side", exact: true }).click();
    await settled(page);
    const px = await page.evaluate(() => {
      const h = window.__elbowroom!;
      const j = h.joints();
      for (const f of [0.5, 0.6, 0.7, 0.8]) {
        const p = h.project(j.leftLowerArm.map((v, i) => v + f * (j.leftHand[i] - v)) as [number, number, number]);
        const hit = h.hitAt(p.x, p.y);
        if (hit.handle === null && hit.joint === "leftLowerArm") return p;
      }
      return null;
    });
    expect(px).not.toBeNull();
    await page.mouse.click(px!.x, px!.y);
    await page.getByRole("button", { name: "Rotate gizmo", exact: true }).click();
    await settled(page);
    expect(await page.evaluate(() => window.__elbowroom!.gizmoRings())).toEqual(["Y"]);
    // A 3-DOF joint keeps all three rings (and the view ring).
    const head = await page.evaluate(() => window.__elbowroom!.project(window.__elbowroom!.landmarks().forehead));
    await page.mouse.click(head.x, head.y);
    await settled(page);
    expect(await page.evaluate(() => window.__elbowroom!.gizmoRings())).toEqual(["E", "X", "XYZE", "Y", "Z"]);
  });

  it("the split view labels its halves Front and Side and draws a divider between them", async () => {
    const labels = page.locator(".view-label");
    expect(await labels.first().isVisible()).toBe(false);
    await blur();
    await page.keyboard.press("v");
    await settled(page);
    const canvas = (await page.locator(".viewport-canvas").boundingBox())!;
    const mid = canvas.x + canvas.width / 2;
    const front = (await page.locator(".view-label", { hasText: "Front" }).boundingBox())!;
    const side = (await page.locator(".view-label", { hasText: "Side" }).boundingBox())!;
    const divider = (await page.locator(".view-divider").boundingBox())!;
    expect(front.x + front.width).toBeLessThan(mid);
    expect(side.x).toBeGreaterThan(mid);
    expect(Math.abs(divider.x + divider.width / 2 - mid)).toBeLessThanOrEqual(1);
    expect(divider.height).toBeCloseTo(canvas.height, 0);
    await page.keyboard.press("v");
    await settled(page);
    expect(await labels.first().isVisible()).toBe(false);
  });

  it("the IK panel speaks plain words; the paper's terms are in the tooltips", async () => {
    const panel = page.getByRole("complementary", { name: "IK" });
    const text = (await panel.innerText()).replace(/spherical \(paper\)/g, "");
    for (const word of ["Articulator", "Elevation ref.", "φs", "φa", "γ"]) expect(text).not.toContain(word);
    const contact = panel.locator(".field-label", { hasText: "Contact point" }).first();
    expect(await contact.getAttribute("title")).toContain("articulator");
    expect(await panel.locator(".field-label", { hasText: "Swing from" }).first().getAttribute("title")).toContain("elevation reference");
    expect(await panel.locator("dt", { hasText: "elbow bend" }).first().getAttribute("title")).toContain("γ");
    expect(await panel.locator("dt", { hasText: "hand aim" }).first().getAttribute("title")).toContain("φs, θs");
  });

  it("a target drag held to Z with the Z key changes only z (depth placed in one view); X holds it to x", async () => {
    await page.getByRole("button", { name: "Perspective", exact: true }).click();
    await settled(page);
    const start = await page.evaluate(() => window.__elbowroom!.ik().right.target);
    const c = await page.evaluate(() => window.__elbowroom!.project(window.__elbowroom!.ik().right.shownTarget));
    await page.mouse.move(c.x, c.y);
    await page.mouse.down();
    await page.mouse.move(c.x + 5, c.y + 5, { steps: 2 });
    await page.keyboard.press("z");
    await page.mouse.move(c.x + 40, c.y + 60, { steps: 4 });
    await page.mouse.up();
    await settled(page);
    const z = await page.evaluate(() => window.__elbowroom!.ik().right.target);
    // The held coordinates come back from the arm's recovery: equal to 1e-12 m (measured ~1e-16).
    expect(Math.abs(z[0] - start[0])).toBeLessThan(1e-12);
    expect(Math.abs(z[1] - start[1])).toBeLessThan(1e-12);
    expect(Math.abs(z[2] - start[2])).toBeGreaterThan(0.02);
    expect(await page.evaluate(() => window.__elbowroom!.history().undoLabel)).toBe("Move IK target");

    const c2 = await page.evaluate(() => window.__elbowroom!.project(window.__elbowroom!.ik().right.shownTarget));
    await page.mouse.move(c2.x, c2.y);
    await page.mouse.down();
    await page.keyboard.press("x");
    await page.mouse.move(c2.x - 50, c2.y - 30, { steps: 4 });
    await page.mouse.up();
    await settled(page);
    const x = await page.evaluate(() => window.__elbowroom!.ik().right.target);
    expect(Math.abs(x[1] - z[1])).toBeLessThan(1e-12);
    expect(Math.abs(x[2] - z[2])).toBeLessThan(1e-12);
    expect(Math.abs(x[0] - z[0])).toBeGreaterThan(0.02);

    // Unconstrained, the same kind of drag moves the target in the view plane: more than one coordinate.
    const c3 = await page.evaluate(() => window.__elbowroom!.project(window.__elbowroom!.ik().right.shownTarget));
    await page.mouse.move(c3.x, c3.y);
    await page.mouse.down();
    await page.mouse.move(c3.x + 40, c3.y + 60, { steps: 4 });
    await page.mouse.up();
    await settled(page);
    const free = await page.evaluate(() => window.__elbowroom!.ik().right.target);
    expect([0, 1, 2].filter((k) => Math.abs(free[k] - x[k]) > 1e-3).length).toBeGreaterThan(1);
  });
});
