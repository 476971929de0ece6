// The face tracks in Chromium: keying a brow raise and a mouth shape through the UI, playing, and
// seeing the face change in the Front and Side views (pixels in the face region, none at the hips);
// undo of a face key; a non-manual marker from the menu; opening a version-1 project.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { reloadApp, settled, useApp } from "./support/app.ts";
import { changedPixels, regionPixels } from "./support/facePixels.ts";
import { scrubTo } from "./support/timeline.ts";

const { app, page } = useApp({ reload: "never" });

async function keyExpression(name: string, weight: number): Promise<void> {
  await page.getByRole("combobox", { name: "expression", exact: true }).fill(name);
  await page.getByRole("slider", { name: "expression weight" }).fill(String(weight));
  await page.getByRole("button", { name: "Key expression" }).click();
  await settled(page);
}

const weights = async (): Promise<Record<string, number>> => JSON.parse((await page.locator(".face-timeline").getAttribute("data-weights")) ?? "{}");
const faceKeys = async (): Promise<number> => Number(await page.locator(".face-timeline").getAttribute("data-face-keys"));

async function faceViews() {
  return { front: await regionPixels(page, 0, "face"), side: await regionPixels(page, 1, "face"), hipsFront: await regionPixels(page, 0, "hips"), hipsSide: await regionPixels(page, 1, "hips") };
}

describe("face tracks in the app", () => {
  it("keys a brow raise and a mouth shape through the UI; playing changes the face in the front and side views", async () => {
    await reloadApp(page);
    await page.getByRole("button", { name: "Front + Side", exact: true }).click();
    await settled(page);
    await scrubTo(page, 0);
    await keyExpression("browRaise", 0);
    await keyExpression("mouthRound", 0);
    await scrubTo(page, 0.5);
    await keyExpression("browRaise", 1);
    await keyExpression("mouthRound", 1);
    expect(await faceKeys()).toBe(4);
    expect(await page.locator('.face-key-marker[data-track="face:browRaise"]').count()).toBe(2);
    expect(await page.locator('.face-key-marker[data-track="face:mouthRound"]').count()).toBe(2);
    expect(await page.locator(".face-notice").textContent()).toBe("");

    await scrubTo(page, 0);
    expect(await weights()).toEqual({ browRaise: 0, mouthRound: 0 });
    const before = await faceViews();
    await app.screenshot("face-neutral");

    // Play: the weights move between the keys.
    await page.getByRole("button", { name: "play" }).click();
    const seen = new Set<number>();
    for (let i = 0; i < 100 && seen.size < 3; i++) {
      await page.waitForTimeout(50);
      const w = (await weights()).browRaise;
      if (w > 0 && w < 1) seen.add(Math.round(w * 100));
    }
    await page.getByRole("button", { name: "play" }).click();
    expect(seen.size).toBeGreaterThanOrEqual(3);

    await scrubTo(page, 0.5);
    expect(await weights()).toEqual({ browRaise: 1, mouthRound: 1 });
    const after = await faceViews();
    await app.screenshot("face-brows-oo");
    const front = changedPixels(before.front, after.front), side = changedPixels(before.side, after.side);
    // The face changed in both views; the hips (same-sized box) did not.
    expect(front).toBeGreaterThan(15);
    expect(side).toBeGreaterThan(10);
    expect(changedPixels(before.hipsFront, after.hipsFront)).toBe(0);
    expect(changedPixels(before.hipsSide, after.hipsSide)).toBe(0);
    console.log(`face pixels changed: front ${front} of ${after.front.width * after.front.height}, side ${side} of ${after.side.width * after.side.height}`);

    // Undo removes the last face key; redo brings it back.
    await page.keyboard.press("Control+z");
    await settled(page);
    expect(await faceKeys()).toBe(3);
    await page.keyboard.press("Control+Shift+z");
    await settled(page);
    expect(await faceKeys()).toBe(4);
    expect(app.errors).toEqual([]);
  });

  it("applies a yes/no-question marker from the menu: brows raised over the span, the head forward", async () => {
    await reloadApp(page);
    await scrubTo(page, 0.3);
    await page.getByRole("combobox", { name: "marker", exact: true }).selectOption("yesNoQuestion");
    await page.getByRole("spinbutton", { name: "marker length" }).fill("1");
    await page.getByRole("button", { name: "Apply marker" }).click();
    await settled(page);
    expect(await page.locator('.face-key-marker[data-track="face:browRaise"]').count()).toBe(4);
    await scrubTo(page, 0.8);
    expect((await weights()).browRaise).toBe(1);
    const neck = await page.evaluate(() => {
      const hook = window.__elbowroom!;
      const i = hook.dofs().findIndex((d) => d.joint === "neck" && d.dof === "flexion");
      return (hook.angles()[i] * 180) / Math.PI;
    });
    expect(neck).toBeCloseTo(8, 6);
    expect(await page.locator(".face-notice").textContent()).toBe("");
    expect(app.errors).toEqual([]);
  });

  it("retimes a face key by dragging its marker, undoably", async () => {
    await reloadApp(page);
    await scrubTo(page, 0.5);
    await keyExpression("mouthOpen", 1);
    const marker = page.locator('.face-key-marker[data-track="face:mouthOpen"]');
    expect(await marker.getAttribute("data-time")).toBe("0.5");
    const box = (await marker.boundingBox())!;
    const lane = (await page.locator('.face-lane[data-track="face:mouthOpen"]').boundingBox())!;
    // The lanes span 2 s (as the body lanes): +0.5 s is a quarter of the lane.
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + lane.width / 4, box.y + box.height / 2, { steps: 5 });
    await page.mouse.up();
    await settled(page);
    expect(Number(await marker.getAttribute("data-time"))).toBeCloseTo(1, 1);
    await page.keyboard.press("Control+z");
    await settled(page);
    expect(await marker.getAttribute("data-time")).toBe("0.5");
  });

  it("keys a custom expression the figure lacks: a notice names it and the key is kept", async () => {
    await reloadApp(page);
    await keyExpression("Smirk", 1);
    expect(await faceKeys()).toBe(1);
    expect(await page.locator(".face-notice").textContent()).toBe('The figure has no expression "Smirk": the key is kept and plays on avatars that have it');
  });

  it("opens a version-1 project file: keys as they were, no face keys, no error", async () => {
    await reloadApp(page);
    const text = readFileSync(new URL("../test/fixtures/project-v1/food.json", import.meta.url), "utf8");
    const v1 = JSON.parse(text);
    await page.setInputFiles('input[aria-label="open project file"]', { name: "food-v1.json", mimeType: "application/json", buffer: Buffer.from(text) });
    await settled(page);
    expect(await page.locator(".file-message").isVisible()).toBe(false);
    const ids = await page.$$eval(".key-marker", (els) => els.map((e) => e.getAttribute("data-key-id")));
    expect(ids.sort()).toEqual(v1.keys.map((k: { id: string }) => k.id).sort());
    expect(await faceKeys()).toBe(0);
    expect(app.errors).toEqual([]);
  });
});
