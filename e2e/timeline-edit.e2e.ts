// Working like an animator on the timeline, in Chromium: ruler labels, the frame field and the play
// range (playback loops within it, Home / End go to its ends); box select across body and face
// lanes, moving and scaling the selection (undoable, a collision refused); mirroring a time range;
// copy / paste of face keys; auto-key; the changed mark and the question before the playhead
// leaves unkeyed changes (Key / Discard / Cancel).
import { describe, expect, it } from "vitest";
import { settled, useApp } from "./support/app.ts";
import { scrubTo } from "./support/timeline.ts";

const DEG = Math.PI / 180;

const { app, page } = useApp();

interface Marker {
  id: string;
  time: number;
  track: string;
  selected: boolean;
}

const markers = (selector = ".key-marker, .face-key-marker"): Promise<Marker[]> =>
  page.$$eval(selector, (els) =>
    els.map((e) => ({ id: e.getAttribute("data-key-id")!, time: Number(e.getAttribute("data-time")), track: e.getAttribute("data-track")!, selected: e.getAttribute("aria-pressed") === "true" })),
  );

async function angle(joint: string, dof: string): Promise<number> {
  const dofs = await page.evaluate(() => window.__elbowroom!.dofs());
  const i = dofs.findIndex((d) => d.joint === joint && d.dof === dof);
  return (await page.evaluate(() => window.__elbowroom!.angles()))[i];
}

const ruler = async () => (await page.locator(".timeline-ruler").boundingBox())!;

async function key(): Promise<void> {
  await page.getByRole("button", { name: "Key", exact: true }).click();
  await settled(page);
}

async function slider(name: string, degrees: number): Promise<void> {
  await page.getByRole("slider", { name, exact: true }).fill(String(degrees));
  await settled(page);
}

async function blur(): Promise<void> {
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
}

async function press(keys: string): Promise<void> {
  await page.keyboard.press(keys);
  await settled(page);
}

const frame = async (): Promise<number> => Number(/frame (\d+)/.exec((await page.getByLabel("current time").textContent())!)![1]);

async function keyExpression(name: string, weight: number): Promise<void> {
  await page.getByRole("combobox", { name: "expression", exact: true }).fill(name);
  await page.getByRole("slider", { name: "expression weight" }).fill(String(weight));
  await page.getByRole("button", { name: "Key expression" }).click();
  await settled(page);
}

/** Drags from one page point to another in steps, with modifier keys held. */
async function drag(x0: number, y0: number, x1: number, y1: number, modifiers: string[] = []): Promise<void> {
  for (const m of modifiers) await page.keyboard.down(m);
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  await page.mouse.move(x1, y1, { steps: 6 });
  await page.mouse.up();
  for (const m of modifiers) await page.keyboard.up(m);
  await settled(page);
}

async function centre(selector: string): Promise<{ x: number; y: number }> {
  const b = (await page.locator(selector).first().boundingBox())!;
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
}

describe("ruler, frame field and play range", () => {
  it("labels the ruler in seconds and frames; the frame field jumps; playback loops within the range; Home / End go to its ends", async () => {
    await key();
    await scrubTo(page, 1);
    await slider("rightLowerArm flexion", 90);
    await key();
    await blur();
    const labels = await page.$$eval(".ruler-tick", (els) => els.map((e) => e.textContent));
    expect(labels).toContain("0.5 s · 15");
    expect(labels).toContain("1 s · 30");
    expect(labels[0]).toBe("0 s · 0");

    await page.getByRole("spinbutton", { name: "frame", exact: true }).fill("12");
    await page.getByRole("spinbutton", { name: "frame", exact: true }).press("Enter");
    await settled(page);
    expect(await frame()).toBe(12);
    expect(await angle("rightLowerArm", "flexion")).toBeGreaterThan(0); // the pose of frame 12 shows
    expect(await angle("rightLowerArm", "flexion")).toBeLessThan(90 * DEG);

    await page.getByRole("spinbutton", { name: "range start" }).fill("6");
    await page.getByRole("spinbutton", { name: "range start" }).press("Enter");
    await page.getByRole("spinbutton", { name: "range end" }).fill("18");
    await page.getByRole("spinbutton", { name: "range end" }).press("Enter");
    await blur();
    await press("End");
    expect(await frame()).toBe(18);
    await press("Home");
    expect(await frame()).toBe(6);
    expect(await page.locator(".play-range").isVisible()).toBe(true);

    await press("Space");
    const seen: number[] = [];
    for (let i = 0; i < 60; i++) {
      await page.waitForTimeout(40);
      seen.push(await frame());
      if (seen.length > 3 && seen.some((f, j) => j > 0 && f < seen[j - 1])) break; // looped back
    }
    await press("Space");
    expect(Math.min(...seen)).toBeGreaterThanOrEqual(6);
    expect(Math.max(...seen)).toBeLessThanOrEqual(18);
    expect(seen.some((f, j) => j > 0 && f < seen[j - 1])).toBe(true);

    await page.getByRole("button", { name: "clear range" }).click();
    await blur();
    await press("End");
    expect(await frame()).toBe(30);
    expect(app.errors).toEqual([]);
  });
});

describe("box select, move and scale", () => {
  it("box-selects body and face keys together, moves them, scales them, undoably; refuses keys landing on each other", async () => {
    await key();
    await scrubTo(page, 0.5);
    await slider("rightLowerArm flexion", 120);
    await key();
    await keyExpression("browRaise", 1);
    await blur();
    expect((await markers()).length).toBe(11);

    // A box around 0.5 s from above the torso lane to below the face lane.
    const r = await ruler();
    const torso = (await page.locator('.track-lane[data-track="torso"]').boundingBox())!;
    const faceLane = (await page.locator('.face-lane[data-track="face:browRaise"]').boundingBox())!;
    const x05 = r.x + r.width / 4;
    await drag(x05 - 15, torso.y + 2, x05 + 15, faceLane.y + faceLane.height - 2);
    const picked = (await markers()).filter((m) => m.selected);
    expect(picked.map((m) => m.track).sort()).toEqual(["face:browRaise", "leftArm", "leftHand", "rightArm", "rightHand", "torso"]);
    expect(picked.every((m) => m.time === 0.5)).toBe(true);

    // Drag one of them a quarter of the lanes (0.5 s): all six move to 1 s.
    const before = await markers();
    const face = await centre('.face-key-marker[aria-pressed="true"]');
    await drag(face.x, face.y, face.x + r.width / 4, face.y);
    const moved = await markers();
    expect(moved.filter((m) => m.selected).map((m) => m.time)).toEqual([1, 1, 1, 1, 1, 1]);
    expect(moved.filter((m) => !m.selected).map((m) => m.time)).toEqual([0, 0, 0, 0, 0]);
    await blur();
    await press("Control+z");
    expect((await markers()).map((m) => m.time)).toEqual(before.map((m) => m.time));

    // Alt+drag the 0.5 s right-arm key to 1.5 s with everything selected: scaled ×3 about 0.
    await drag(r.x + r.width / 2, torso.y + 2, r.x - 10, faceLane.y + faceLane.height - 2); // right to left, past 0 s
    expect((await markers()).every((m) => m.selected)).toBe(true);
    const arm = await centre('.key-marker[data-track="rightArm"][data-time="0.5"]');
    await drag(arm.x, arm.y, arm.x + r.width / 2, arm.y, ["Alt"]);
    expect([...new Set((await markers()).map((m) => m.time))].sort()).toEqual([0, 1.5]);
    expect((await markers('.face-key-marker')).map((m) => m.time)).toEqual([1.5]);
    await blur();
    await press("Control+z");
    expect((await markers()).map((m) => m.time)).toEqual(before.map((m) => m.time));

    // One key dragged onto another of its track: refused, nothing moves, the status says why.
    await page.getByRole("button", { name: "Right arm key at 0.50 s" }).click();
    const one = await centre('.key-marker[data-track="rightArm"][data-time="0.5"]');
    await drag(one.x, one.y, one.x - r.width / 4, one.y);
    expect((await markers()).map((m) => m.time)).toEqual(before.map((m) => m.time));
    expect(await page.locator(".status-bar").textContent()).toMatch(/two rightArm keys would land at 0\.000 s \(frame 0\); nothing moved/);
  });
});

describe("mirror a time range", () => {
  it("mirrors the play range's animation left ↔ right, undoably, and leaves keys outside it", async () => {
    await key();
    await scrubTo(page, 0.5);
    await slider("rightLowerArm flexion", 120);
    await slider("leftLowerArm flexion", 30);
    await key();
    await scrubTo(page, 1);
    await slider("rightLowerArm flexion", 60);
    await key();
    await blur();
    await page.getByRole("spinbutton", { name: "range start" }).fill("10");
    await page.getByRole("spinbutton", { name: "range start" }).press("Enter");
    await page.getByRole("spinbutton", { name: "range end" }).fill("20");
    await page.getByRole("spinbutton", { name: "range end" }).press("Enter");
    await page.getByRole("button", { name: "Mirror range L↔R" }).click();
    await settled(page);
    await scrubTo(page, 0.5);
    expect(await angle("leftLowerArm", "flexion")).toBeCloseTo(120 * DEG, 9);
    expect(await angle("rightLowerArm", "flexion")).toBeCloseTo(30 * DEG, 9);
    await scrubTo(page, 1);
    expect(await angle("rightLowerArm", "flexion")).toBeCloseTo(60 * DEG, 9); // outside the range
    await blur();
    await press("Control+z");
    await scrubTo(page, 0.5);
    expect(await angle("rightLowerArm", "flexion")).toBeCloseTo(120 * DEG, 9);
    expect(app.errors).toEqual([]);
  });
});

describe("face keys: copy and paste", () => {
  it("copies a face key (Ctrl+C on the face lanes) and pastes it at the playhead (Ctrl+V), undoably", async () => {
    await scrubTo(page, 0.2);
    await keyExpression("mouthRound", 0.6);
    await page.locator('.face-key-marker[data-track="face:mouthRound"]').click();
    await press("Control+c");
    await scrubTo(page, 1);
    await page.locator(".face-timeline").focus();
    await press("Control+v");
    const face = await markers(".face-key-marker");
    expect(face.map((m) => m.time)).toEqual([0.2, 1]);
    expect(face[1].selected).toBe(true);
    expect(await page.locator('.face-key-marker[data-time="1"]').getAttribute("aria-label")).toBe("mouthRound 0.60 at 1.00 s");
    await blur();
    await press("Control+z");
    expect((await markers(".face-key-marker")).map((m) => m.time)).toEqual([0.2]);
    // The bar's Paste pastes face keys too.
    await page.getByRole("button", { name: "Paste", exact: true }).click();
    await settled(page);
    expect((await markers(".face-key-marker")).map((m) => m.time)).toEqual([0.2, 1]);
  });
});

describe("auto-key and unkeyed changes", () => {
  it("auto-key: an edit of a part keys that part at the playhead", async () => {
    await page.getByRole("button", { name: "Auto-key" }).click();
    expect(await page.getByRole("button", { name: "Auto-key" }).getAttribute("aria-pressed")).toBe("true");
    await scrubTo(page, 0.5);
    await slider("rightLowerArm flexion", 90);
    await page.waitForFunction(() => document.querySelectorAll(".key-marker").length > 0);
    const keys = await markers(".key-marker");
    expect(keys.map((k) => [k.track, k.time])).toEqual([["rightArm", 0.5]]);
    await slider("neck flexion", 10);
    await page.waitForFunction(() => document.querySelectorAll(".key-marker").length === 2);
    expect((await markers(".key-marker")).map((k) => k.track).sort()).toEqual(["rightArm", "torso"]);
    await page.getByRole("button", { name: "Auto-key" }).click();
    await slider("neck flexion", 20);
    expect((await markers(".key-marker")).length).toBe(2);
  });

  it("marks a part changed since its key and asks before the playhead leaves it: Cancel stays, Discard drops, Key keeps", async () => {
    await key();
    await scrubTo(page, 1);
    await key();
    await scrubTo(page, 0.5);
    const keyed = await angle("rightLowerArm", "flexion");
    const row = page.locator(".timeline-row", { has: page.locator('.track-lane[data-track="rightArm"]') });
    expect(await row.getAttribute("data-changed")).not.toBe("true");
    await slider("rightLowerArm flexion", 100);
    expect(await row.getAttribute("data-changed")).toBe("true");
    expect(await page.locator('.timeline-row[data-changed="true"]').count()).toBe(1);
    await blur();

    const dialog = page.getByRole("alertdialog", { name: "Unkeyed changes" });
    await press("ArrowRight");
    expect(await dialog.textContent()).toContain("right arm");
    await dialog.getByRole("button", { name: "Cancel" }).click();
    await settled(page);
    expect(await frame()).toBe(15);
    expect(await angle("rightLowerArm", "flexion")).toBeCloseTo(100 * DEG, 9);

    await press("ArrowRight");
    await dialog.getByRole("button", { name: "Discard changes" }).click();
    await settled(page);
    expect(await frame()).toBe(16);
    expect(await angle("rightLowerArm", "flexion")).toBeCloseTo(keyed, 9);
    expect(await row.getAttribute("data-changed")).toBe("false");

    await slider("rightLowerArm flexion", 70);
    await scrubTo(page, 1.5);
    await dialog.getByRole("button", { name: "Key, then go on" }).click();
    await settled(page);
    expect(await frame()).toBe(45);
    expect((await markers(".key-marker")).filter((k) => k.track === "rightArm").map((k) => k.time)).toEqual([0, 16 / 30, 1]);
    await page.getByRole("spinbutton", { name: "frame", exact: true }).fill("16");
    await page.getByRole("spinbutton", { name: "frame", exact: true }).press("Enter");
    await settled(page);
    expect(await angle("rightLowerArm", "flexion")).toBeCloseTo(70 * DEG, 9);
    expect(app.errors).toEqual([]);
  });
});
