// Onion skins and motion trails in Chromium: ghosts of the animation at frame offsets change the
// pixels where the ghost is and hardly anywhere else, and are re-posed only when the playhead or
// the animation changes; each contact point's trail passes exactly through the articulator at
// every key and changes the pixels along it.
import { describe, expect, it } from "vitest";
import { settled, useApp } from "./support/app.ts";
import { type Disc, canvasChanges, grabCanvas } from "./support/canvasDiff.ts";
import { seekFrame } from "./support/timeline.ts";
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

const { app, page } = useApp({ view: "Front" });

const hook = () => page.evaluate(() => window.__elbowroom!.animatorViews()!);
const rightTip = () => page.evaluate(() => window.__elbowroom!.articulators().right);
const project = (p: V3) => page.evaluate((p) => window.__elbowroom!.project(p), p);

/** Two keys through the UI: the rest pose at frame 0 and the right elbow bent 120° at frame 15 (0.5 s). */
async function elbowAnimation(): Promise<void> {
  await seekFrame(page, 0);
  await page.keyboard.press("k");
  await seekFrame(page, 15);
  await page.getByRole("slider", { name: "rightLowerArm flexion", exact: true }).fill("120");
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press("k");
  await settled(page);
}

/** The onion skin offsets field, in the popover its ▾ button opens (the header keeps one row). */
async function offsetsField() {
  await page.getByRole("button", { name: "Onion skin offsets" }).click();
  const field = page.getByRole("textbox", { name: "onion skin offsets (frames)" });
  await expect.poll(() => field.isVisible()).toBe(true);
  return field;
}

/** FOOD from the Examples menu, motion trails on. */
async function openFoodWithTrails(): Promise<void> {
  await page.locator("summary", { hasText: "Examples" }).click();
  await page.getByRole("menuitem", { name: "FOOD", exact: true }).click();
  await settled(page);
  await page.getByRole("button", { name: "Motion trails" }).click();
  await settled(page);
}

/** Discs of radius r along the segment a→b (page pixels), a disc every r/2. */
async function along(a: V3, b: V3, r: number): Promise<Disc[]> {
  const pa = await project(a), pb = await project(b);
  const n = Math.max(1, Math.ceil(Math.hypot(pb.x - pa.x, pb.y - pa.y) / (r / 2)));
  return Array.from({ length: n + 1 }, (_, i) => ({ x: pa.x + ((pb.x - pa.x) * i) / n, y: pa.y + ((pb.y - pa.y) * i) / n, r }));
}

describe("onion skins", () => {
  it("draws a ghost at the chosen offset where the animation was, changing pixels there and hardly elsewhere", async () => {
    await elbowAnimation();
    // Where the ghost will be: the pose at frame 0 (forearm hanging).
    await seekFrame(page, 0);
    const joints0 = await page.evaluate(() => window.__elbowroom!.joints());
    const tip0 = await rightTip();
    await seekFrame(page, 15);
    const tip15 = await rightTip();
    expect(Math.hypot(tip15[0] - tip0[0], tip15[1] - tip0[1], tip15[2] - tip0[2])).toBeGreaterThan(0.2);

    const offsets = await offsetsField();
    await offsets.fill("-15");
    await offsets.press("Enter");
    // Applied: the popover closes and its button's tooltip says the offsets.
    expect(await offsets.isVisible()).toBe(false);
    expect(await page.getByRole("button", { name: "Onion skin offsets" }).getAttribute("title")).toBe("Onion skin offsets: -15 frames");
    await grabCanvas(page, "off");
    await page.getByRole("button", { name: "Onion skins" }).click();
    await settled(page);
    expect(await page.getByRole("button", { name: "Onion skins" }).getAttribute("aria-pressed")).toBe("true");
    const v = await hook();
    expect(v.onion.offsets).toEqual([-15]);
    expect(v.onion.times).toEqual([0]);
    await grabCanvas(page, "on");
    await app.screenshot("onion-skin");

    // The ghost's forearm and hand: from the elbow at frame 0 to the fingertip at frame 0.
    const ghost = await along(joints0.rightLowerArm, tip0, 22);
    const c = await canvasChanges(page, "off", "on", ghost);
    // Measured: 645 of the 3738 pixels in the discs change (the ghost's forearm is thinner than
    // them), 0 outside them: where the ghost and the live figure coincide, the live one hides it.
    expect(c.inside).toBeGreaterThanOrEqual(500);
    expect(c.outside).toBeLessThanOrEqual(5);

    // Off again: the same pixels as before.
    await page.getByRole("button", { name: "Onion skins" }).click();
    await grabCanvas(page, "off2");
    const back = await canvasChanges(page, "off", "off2", ghost);
    expect(back.inside + back.outside).toBe(0);
    expect(app.errors).toEqual([]);
  });

  it("re-poses the ghosts only when the playhead or the animation changes, not for a view change or a redraw", async () => {
    await elbowAnimation();
    await seekFrame(page, 10);
    await page.getByRole("button", { name: "Onion skins" }).click();
    await settled(page);
    const r0 = (await hook()).onion.reposes;
    expect(r0).toBe(1);
    expect((await hook()).onion.times.map((t) => Math.round(t * 30))).toEqual([8, 9, 11, 12]);
    await page.getByRole("button", { name: "Side", exact: true }).click();
    await page.evaluate(() => window.__elbowroom!.timeRender());
    await page.getByRole("button", { name: "Front", exact: true }).click();
    await settled(page);
    expect((await hook()).onion.reposes).toBe(r0);
    await page.keyboard.press("ArrowRight");
    await settled(page);
    expect((await hook()).onion.reposes).toBe(r0 + 1);
    expect((await hook()).onion.times.map((t) => Math.round(t * 30))).toEqual([9, 10, 12, 13]);
    // Past the last key there is nothing to show: that ghost hides.
    await seekFrame(page, 14);
    expect((await hook()).onion.times.map((t) => (Number.isNaN(t) ? null : Math.round(t * 30)))).toEqual([12, 13, 15, null]);
  });

  it("refuses bad offsets with a message naming the field, keeping the ones it had", async () => {
    const offsets = await offsetsField();
    await offsets.fill("-1 zero 2");
    await offsets.press("Enter");
    await expect.poll(() => page.locator(".status-bar").textContent()).toContain("onion skin offsets");
    expect(await offsets.inputValue()).toBe("-2 -1 1 2");
    expect((await hook()).onion.offsets).toEqual([-2, -1, 1, 2]);
    // Refused: the popover stays open on the field; Escape closes it, dropping what was typed.
    expect(await offsets.isVisible()).toBe(true);
    await offsets.fill("-3 3");
    await offsets.press("Escape");
    expect(await offsets.isVisible()).toBe(false);
    expect(await page.evaluate(() => document.activeElement?.getAttribute("aria-label"))).toBe("Onion skin offsets");
    expect((await hook()).onion.offsets).toEqual([-2, -1, 1, 2]);
    expect(await page.locator(".onion-offsets").inputValue()).toBe("-2 -1 1 2"); // hidden: not in the accessibility tree
  });
});

describe("motion trails", () => {
  it("passes through the articulator at every key and changes the pixels along it", async () => {
    await elbowAnimation();
    await page.getByRole("button", { name: "Motion trails" }).click();
    await settled(page);
    const v = (await hook()).trails;
    expect(v.enabled).toBe(true);
    expect(v.right.keyTimes).toEqual([0, 0.5]);
    expect(v.right.points.length).toBe(16);
    for (const [i, frame] of [0, 15].entries()) {
      await seekFrame(page, frame);
      const tip = await rightTip();
      const k = v.right.keyPoints[i], s = v.right.points[frame];
      expect(Math.hypot(k[0] - tip[0], k[1] - tip[1], k[2] - tip[2])).toBeLessThanOrEqual(1e-9);
      expect(Math.hypot(s[0] - tip[0], s[1] - tip[1], s[2] - tip[2])).toBeLessThanOrEqual(1e-9);
    }
    // Between the keys too, the trail is where playback puts the contact point, frame by frame.
    for (const frame of [4, 8, 12]) {
      await seekFrame(page, frame);
      const tip = await rightTip(), s = v.right.points[frame];
      expect(Math.hypot(s[0] - tip[0], s[1] - tip[1], s[2] - tip[2])).toBeLessThanOrEqual(1e-9);
    }

    // Pixels: off vs on, in small discs around the samples between the keys (where the figure is not).
    await page.getByRole("button", { name: "Motion trails" }).click();
    await grabCanvas(page, "off");
    await page.getByRole("button", { name: "Motion trails" }).click();
    await grabCanvas(page, "on");
    await app.screenshot("motion-trail");
    const discs: Disc[] = [];
    for (const i of [3, 5, 7, 9, 11]) {
      const p = await project(v.right.points[i]);
      discs.push({ ...p, r: 4 });
    }
    const c = await canvasChanges(page, "off", "on", discs);
    // Measured: 72 of the 254 pixels in the five discs change (a 1-px line through each), and
    // 210 elsewhere: the rest of the line and its two key dots, a thin curve and not a figure.
    expect(c.inside).toBeGreaterThanOrEqual(50);
    expect(c.outside).toBeLessThanOrEqual(400);
    expect(app.errors).toEqual([]);
  });

  it("in FOOD, the trail follows the contact point its keys use (the middle fingertip) and its skin is on the mouth at both taps", async () => {
    await openFoodWithTrails();
    const v = (await hook()).trails;
    expect(v.right.keyTimes).toEqual([0, 0.2, 0.4, 0.6, 0.8]);
    for (const [i, frame] of [0, 6, 12, 18, 24].entries()) {
      await seekFrame(page, frame);
      const lm = await page.evaluate(() => window.__elbowroom!.landmarks());
      const k = v.right.keyPoints[i], tip = lm.rightMiddleTip, mouth = lm.mouth;
      expect(Math.hypot(k[0] - tip[0], k[1] - tip[1], k[2] - tip[2])).toBeLessThanOrEqual(1e-9);
      const onMouth = Math.hypot(k[0] - mouth[0], k[1] - mouth[1], k[2] - mouth[2]);
      // The taps (0.2 s, 0.6 s): the fingertip's skin on the mouth, its apex MIDDLE_RADIUS off it; the rests 7 cm off it.
      if (frame === 6 || frame === 18) expect(Math.abs(onMouth - MIDDLE_RADIUS)).toBeLessThanOrEqual(1e-9);
      else expect(onMouth).toBeGreaterThan(0.05);
    }
  });

  it("follows the play range: set to frames 6–18 of FOOD, the trail covers exactly those frames and the keys inside; cleared, 0 to the last key again", async () => {
    await openFoodWithTrails();
    expect((await hook()).trails.right.times.map((t) => Math.round(t * 30))).toEqual(Array.from({ length: 25 }, (_, i) => i));
    for (const [name, value] of [["range start", "6"], ["range end", "18"]]) {
      await page.getByRole("spinbutton", { name }).fill(value);
      await page.getByRole("spinbutton", { name }).press("Enter");
    }
    await settled(page);
    const v = (await hook()).trails;
    for (const side of ["right", "left"] as const) {
      expect(v[side].times.map((t) => Math.round(t * 30))).toEqual(Array.from({ length: 13 }, (_, i) => 6 + i));
      expect(v[side].points).toHaveLength(13);
    }
    expect(v.right.keyTimes).toEqual([0.2, 0.4, 0.6]);
    // The trail's first sample is where playback puts the fingertip at the range's start (Home goes there).
    await seekFrame(page, 0);
    const tip = (await page.evaluate(() => window.__elbowroom!.landmarks())).rightMiddleTip;
    const s0 = v.right.points[0];
    expect(Math.hypot(s0[0] - tip[0], s0[1] - tip[1], s0[2] - tip[2])).toBeLessThanOrEqual(1e-9);
    await page.getByRole("button", { name: "clear range" }).click();
    await settled(page);
    const cleared = (await hook()).trails;
    expect(cleared.right.times).toHaveLength(25);
    expect(cleared.right.keyTimes).toEqual([0, 0.2, 0.4, 0.6, 0.8]);
    expect(app.errors).toEqual([]);
  });
});
