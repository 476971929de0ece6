// The timeline in Chromium: keying an animation through the UI, playing it, undo/redo of timeline
// edits, saving and opening project files, autosave recovery, bad files, and the Examples menu.
// Every test starts from a freshly loaded app with empty storage and builds what it needs.
import { readFileSync } from "node:fs";
import path from "node:path";
import { describe, expect, it } from "vitest";
import { ROOT, reloadApp, settled, useApp } from "./support/app.ts";
import { scrubTo } from "./support/timeline.ts";

const FOOD = readFileSync(path.join(ROOT, "examples/signs/food.json"), "utf8");

const { app, page } = useApp();

interface Marker {
  id: string;
  time: number;
  track: string;
}

const markers = (): Promise<Marker[]> =>
  page.$$eval(".key-marker", (els) => els.map((e) => ({ id: e.getAttribute("data-key-id")!, time: Number(e.getAttribute("data-time")), track: e.getAttribute("data-track")! })));

const elbow = async (): Promise<number> => {
  const dofs = await page.evaluate(() => window.__elbowroom!.dofs());
  const i = dofs.findIndex((d) => d.joint === "rightLowerArm" && d.dof === "flexion");
  return (await page.evaluate(() => window.__elbowroom!.angles()))[i];
};

/** Distinct right-elbow angles seen while playing, polled until `wanted` (or 10 s on a loaded machine). */
async function distinctElbows(wanted: number): Promise<Set<number>> {
  const seen = new Set<number>();
  for (let i = 0; i < 100 && seen.size < wanted; i++) {
    await page.waitForTimeout(100);
    seen.add(Math.round((await elbow()) * 1e4));
  }
  return seen;
}

/** Clicks the ruler at `time` seconds (the lanes span 2 s for these short animations). */
async function key(): Promise<void> {
  await page.getByRole("button", { name: "Key", exact: true }).click();
  await settled(page);
}

async function menu(name: string, item: string): Promise<void> {
  await page.locator("summary", { hasText: name }).click();
  await page.getByRole("menuitem", { name: item, exact: true }).click();
  await settled(page);
}

async function blur(): Promise<void> {
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
}

/** Keys the whole body at 0, 0.5 s (elbow 120°) and 1 s (elbow 20°) through the UI: 15 keys. */
async function threeKeys(): Promise<void> {
  await key();
  await scrubTo(page, 0.5);
  await page.getByRole("slider", { name: "rightLowerArm flexion", exact: true }).fill("120");
  await key();
  await scrubTo(page, 1);
  await page.getByRole("slider", { name: "rightLowerArm flexion", exact: true }).fill("20");
  await key();
  await blur();
}

async function openFile(name: string, text: string): Promise<void> {
  await page.setInputFiles('input[aria-label="open project file"]', { name, mimeType: "application/json", buffer: Buffer.from(text) });
  await page.waitForFunction(() => document.querySelector(".open-notice:not([hidden]), .file-message:not([hidden])") !== null);
  await settled(page);
}

describe("timeline", () => {
  it("keys a three-key animation through the UI; playing it moves the figure", async () => {
    await threeKeys();
    const keys = await markers();
    expect(keys.length).toBe(15);
    expect([...new Set(keys.map((k) => k.time))].sort()).toEqual([0, 0.5, 1]);
    await scrubTo(page, 0.5);
    expect(await elbow()).toBeCloseTo((120 * Math.PI) / 180, 6);

    await scrubTo(page, 0);
    await page.getByRole("button", { name: "play" }).click();
    const seen = await distinctElbows(4);
    await page.getByRole("button", { name: "play" }).click();
    expect(seen.size).toBeGreaterThanOrEqual(4);
    const clock = await page.getByLabel("current time").textContent();
    expect(clock).toMatch(/s · frame \d+ \/ 30$/);
    expect(app.errors).toEqual([]);
  });

  it("undoes and redoes timeline edits: key, delete, retime by dragging", async () => {
    await threeKeys();
    const before = await markers();
    await page.getByRole("button", { name: "Right arm key at 0.50 s" }).click();
    await page.getByRole("button", { name: "Delete", exact: true }).click();
    await settled(page);
    expect((await markers()).length).toBe(14);
    await blur();
    await page.keyboard.press("Control+z");
    await settled(page);
    expect(await markers()).toEqual(before);
    await page.keyboard.press("Control+Shift+z");
    await settled(page);
    expect((await markers()).length).toBe(14);
    await page.keyboard.press("Control+z");
    await settled(page);

    const m = page.getByRole("button", { name: "Torso + head key at 1.00 s" });
    const box = (await m.boundingBox())!;
    const ruler = (await page.locator(".timeline-ruler").boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + ruler.width * 0.125, box.y + box.height / 2, { steps: 5 });
    await page.mouse.up();
    await settled(page);
    const torso = (await markers()).filter((k) => k.track === "torso").map((k) => k.time);
    expect(torso.slice(0, 2)).toEqual([0, 0.5]);
    expect(Math.abs(torso[2] - 1.25)).toBeLessThanOrEqual(1 / 30 + 1e-9); // a quarter of the 2 s lanes, snapped to a frame
    expect(Math.abs(torso[2] * 30 - Math.round(torso[2] * 30))).toBeLessThan(1e-9);
    await blur();
    await page.keyboard.press("Control+z");
    await settled(page);
    expect(await markers()).toEqual(before);
  });

  it("sets a segment's interpolation from the bar, undoably", async () => {
    await threeKeys();
    await page.getByRole("button", { name: "Right arm key at 0.50 s" }).click();
    await page.getByRole("combobox", { name: "segment mode" }).selectOption("path");
    await settled(page);
    const marker = page.getByRole("button", { name: "Right arm key at 0.50 s" });
    expect(await marker.getAttribute("data-mode")).toBe("path");
    await blur();
    await page.keyboard.press("Control+z");
    await settled(page);
    expect(await marker.getAttribute("data-mode")).toBe("joint");
  });

  it("copies and pastes keys at the current time", async () => {
    await threeKeys();
    const before = await markers();
    await page.getByRole("button", { name: "Right arm key at 0.50 s" }).click();
    await page.getByRole("button", { name: "Copy", exact: true }).click();
    await scrubTo(page, 1.5);
    await page.getByRole("button", { name: "Paste", exact: true }).click();
    await settled(page);
    const after = await markers();
    expect(after.length).toBe(before.length + 1);
    expect(after.filter((k) => k.track === "rightArm").map((k) => k.time)).toEqual([0, 0.5, 1, 1.5]);
    await blur();
    await page.keyboard.press("Control+z");
    await settled(page);
    expect(await markers()).toEqual(before);
  });

  it("saves a file, offers the autosave back after a reload, and opens the saved file (picker and drop)", async () => {
    await threeKeys();
    const keys = await markers();
    const [download] = await Promise.all([page.waitForEvent("download"), menu("File", "Save project")]);
    const saved = readFileSync((await download.path())!, "utf8");
    expect(JSON.parse(saved).keys.length).toBe(15);
    await page.waitForTimeout(500); // the autosave writes 300 ms after a change

    await reloadApp(page, undefined, { keepStorage: true });
    expect(await markers()).toEqual([]);
    await page.getByRole("alertdialog", { name: "Restore autosaved work" }).getByRole("button", { name: "Restore" }).click();
    await settled(page);
    expect(await markers()).toEqual(keys);

    await reloadApp(page, undefined, { keepStorage: true });
    await page.getByRole("alertdialog", { name: "Restore autosaved work" }).getByRole("button", { name: "Discard" }).click();
    expect(await markers()).toEqual([]);
    const [chooser] = await Promise.all([page.waitForEvent("filechooser"), menu("File", "Open project…")]);
    await chooser.setFiles({ name: "three-keys.json", mimeType: "application/json", buffer: Buffer.from(saved) });
    await settled(page);
    expect(await markers()).toEqual(keys);

    // And by dropping the file on the page.
    await menu("Examples", "IDEA");
    expect(await markers()).not.toEqual(keys);
    await page.evaluate((text) => {
      const data = new DataTransfer();
      data.items.add(new File([text], "dropped.json", { type: "application/json" }));
      window.dispatchEvent(new DragEvent("drop", { dataTransfer: data, bubbles: true, cancelable: true }));
    }, saved);
    await page.waitForFunction((n) => document.querySelectorAll(".key-marker").length === n, keys.length);
    expect(await markers()).toEqual(keys);
  });

  it("a broken file shows what is wrong and where, and the work survives", async () => {
    await openFile("food.json", FOOD);
    const keys = await markers();
    expect(keys.length).toBe(25);
    const doc = JSON.parse(FOOD);
    const rightHand = doc.keys.findIndex((k: { part: string }) => k.part === "rightArm");
    doc.keys[rightHand].pose.joints.rightHand.angles[1] = "12";
    const cases: [string, string, RegExp][] = [
      ["not-json.json", "{ oops", /not JSON/],
      ["future.json", JSON.stringify({ ...doc, version: 9 }), /version: this file is version 9/],
      ["wrong-type.json", JSON.stringify(doc), new RegExp(`keys\\[${rightHand}\\]\\.pose\\.joints\\.rightHand\\.angles\\[1\\]: expected a finite number of degrees, got "12"`)],
      ["unknown-joint.json", JSON.stringify(doc).replace('"rightHand"', '"rightHandd"'), /unknown joint "rightHandd"/],
    ];
    for (const [name, text, message] of cases) {
      await page.setInputFiles('input[aria-label="open project file"]', { name, mimeType: "application/json", buffer: Buffer.from(text) });
      const alert = page.locator(".file-message");
      await alert.waitFor({ state: "visible" });
      expect(await alert.textContent()).toMatch(message);
      expect(await alert.textContent()).toContain(name);
      expect(await markers()).toEqual(keys);
      await alert.getByRole("button", { name: "Dismiss" }).click();
    }
  });

  it("opens the examples from the menu; FOOD plays", async () => {
    await menu("Examples", "FOOD");
    const keys = await markers();
    expect(keys.length).toBe(25);
    expect(Math.max(...keys.map((k) => k.time))).toBeCloseTo(0.8, 6);
    await page.getByRole("button", { name: "play" }).click();
    const seen = await distinctElbows(3);
    await page.getByRole("button", { name: "play" }).click();
    expect(seen.size).toBeGreaterThanOrEqual(3);
    await app.screenshot("timeline-food");
    await menu("Examples", "CLOTHES");
    expect((await markers()).filter((k) => k.track === "leftArm").length).toBe(5);
    expect(app.errors).toEqual([]);
  });

  it("shows reference footage over the front view with its opacity", async () => {
    const png = Buffer.from("iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg==", "base64");
    await page.setInputFiles('input[aria-label="footage file"]', { name: "front.png", mimeType: "image/png", buffer: png });
    await blur();
    await page.keyboard.press("1"); // the Front view
    await settled(page);
    const layer = page.locator('.footage[data-view="front"]');
    expect(await layer.isVisible()).toBe(true);
    expect(await layer.evaluate((e) => getComputedStyle(e).opacity)).toBe("0.5");
    await page.keyboard.press("s");
    await settled(page);
    expect(await layer.isVisible()).toBe(false);
  });
});
