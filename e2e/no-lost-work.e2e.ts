// No lost work (issue 14, app): opening over unsaved work asks and can be undone; the autosave of
// a session never overwrites the work offered from another; old sessions are kept up to a bound;
// a full storage shows a warning; autosaves this version cannot read are kept and explained; a
// file over the size limit is refused by its size before it is read.
import { readFileSync } from "node:fs";
import path from "node:path";
import { describe, expect, it } from "vitest";
import { ROOT, reloadApp, settled, useApp } from "./support/app.ts";

const FOOD = JSON.parse(readFileSync(path.join(ROOT, "examples/signs/food.json"), "utf8"));

const { app, page } = useApp();

const keyCount = () => page.locator(".key-marker").count();
const angles = () => page.evaluate(() => window.__elbowroom!.angles());
const autosaveKeys = () => page.evaluate(() => Object.keys(localStorage).filter((k) => k.startsWith("elbowroom.autosave")).sort());
const offer = () => page.getByRole("alertdialog", { name: "Restore autosaved work" });

async function menu(name: string, item: string): Promise<void> {
  await page.locator("summary", { hasText: name }).click();
  await page.getByRole("menuitem", { name: item, exact: true }).click();
  await settled(page);
}

/** Two keys and an elbow bend: unsaved work. */
async function someWork(): Promise<void> {
  await page.getByRole("button", { name: "Key", exact: true }).click();
  const ruler = (await page.locator(".timeline-ruler").boundingBox())!;
  await page.mouse.click(ruler.x + ruler.width / 4, ruler.y + ruler.height / 2);
  await page.getByRole("slider", { name: "rightLowerArm flexion", exact: true }).fill("75");
  await page.getByRole("button", { name: "Key", exact: true }).click();
  await settled(page);
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
}

/** Waits past the 300 ms autosave delay. */
const autosaved = () => page.waitForTimeout(600);

describe("no lost work", () => {
  it("opening an example over unsaved work asks first; Cancel keeps it; after Open, Ctrl+Z brings it back exactly", async () => {
    await someWork();
    const work = { keys: await keyCount(), angles: await angles() };
    expect(work.keys).toBe(10);

    await menu("Examples", "FOOD");
    const ask = page.getByRole("alertdialog", { name: "Unsaved work" });
    await ask.waitFor();
    expect(await ask.textContent()).toContain("not saved to a file");
    await ask.getByRole("button", { name: "Cancel" }).click();
    expect(await keyCount()).toBe(work.keys);

    await menu("Examples", "FOOD");
    await page.getByRole("alertdialog", { name: "Unsaved work" }).getByRole("button", { name: "Open", exact: true }).click();
    await settled(page);
    expect(await keyCount()).toBe(25);
    expect(await page.evaluate(() => window.__elbowroom!.history().undoLabel)).toBe("Open example FOOD");

    await page.keyboard.press("Control+z");
    await settled(page);
    expect(await keyCount()).toBe(work.keys);
    expect(await angles()).toEqual(work.angles);
    // The work before it is still undoable too: the open did not clear the history.
    expect(await page.evaluate(() => window.__elbowroom!.history().canUndo)).toBe(true);
    expect(app.errors).toEqual([]);
  });

  it("opening a file over unsaved work asks too, and the notice's Undo brings the work back", async () => {
    await someWork();
    const before = await angles();
    await page.setInputFiles('input[aria-label="open project file"]', { name: "food.json", mimeType: "application/json", buffer: Buffer.from(JSON.stringify(FOOD)) });
    await page.getByRole("alertdialog", { name: "Unsaved work" }).getByRole("button", { name: "Open", exact: true }).click();
    await settled(page);
    expect(await keyCount()).toBe(25);
    await page.locator(".open-notice").getByRole("button", { name: "Undo" }).click();
    await settled(page);
    expect(await keyCount()).toBe(10);
    expect(await angles()).toEqual(before);
  });

  it("an edit made while the restore offer shows does not overwrite the offered autosave", async () => {
    await someWork();
    await autosaved();
    await reloadApp(page, undefined, { keepStorage: true });
    await offer().waitFor();
    const [offered] = await autosaveKeys();
    const offeredText = await page.evaluate((k) => localStorage.getItem(k), offered);
    expect(await offer().textContent()).toContain("(10 keys)");

    await page.getByRole("slider", { name: "rightLowerArm flexion", exact: true }).fill("30");
    await page.getByRole("button", { name: "Key", exact: true }).click();
    await autosaved();
    expect(await page.evaluate((k) => localStorage.getItem(k), offered)).toBe(offeredText);
    expect((await autosaveKeys()).length).toBe(2);

    // Still offered after another reload, next to the newer session's work; restoring it asks
    // (there is unsaved work on screen) and brings the ten keys back.
    await reloadApp(page, undefined, { keepStorage: true });
    await offer().waitFor();
    const rows = offer().getByRole("group");
    expect(await rows.count()).toBe(2);
    await offer().getByRole("group", { name: /\(10 keys\)/ }).getByRole("button", { name: "Restore" }).click();
    await settled(page);
    expect(await keyCount()).toBe(10);
  });

  it("keeps the autosaves of the last five sessions and no more", async () => {
    await page.evaluate((food) => {
      for (let i = 0; i < 8; i++) {
        const savedAt = new Date(Date.UTC(2026, 0, 1 + i)).toISOString();
        localStorage.setItem(`elbowroom.autosave.test${i}`, JSON.stringify({ savedAt, project: food, pose: undefined }));
      }
    }, FOOD);
    await reloadApp(page, undefined, { keepStorage: true });
    await offer().waitFor();
    // Four older sessions are kept (the newest), this session is the fifth.
    expect(await autosaveKeys()).toEqual(["elbowroom.autosave.test4", "elbowroom.autosave.test5", "elbowroom.autosave.test6", "elbowroom.autosave.test7"]);
    expect(await offer().getByRole("group").count()).toBe(4);
    await page.getByRole("button", { name: "Key", exact: true }).click();
    await autosaved();
    expect((await autosaveKeys()).length).toBe(5);
  });

  it("a full browser storage shows a visible warning, which goes when a save succeeds", async () => {
    // Fill the storage to the last few characters: chunks of 256 Ki, then 1 Ki, then 16 characters.
    const filled = await page.evaluate(() => {
      let i = 0;
      for (const size of [256 * 1024, 1024, 16]) {
        const chunk = "x".repeat(size);
        try {
          for (; i < 100_000; i++) localStorage.setItem(`filler${i}`, chunk);
        } catch {
          // full at this chunk size: go on with smaller ones
        }
      }
      return i;
    });
    expect(filled).toBeGreaterThan(0);
    await page.getByRole("button", { name: "Key", exact: true }).click();
    const warning = page.locator(".storage-warning");
    await warning.waitFor({ state: "visible" });
    expect(await warning.getAttribute("role")).toBe("alert");
    expect(await warning.textContent()).toMatch(/Autosave failed: browser storage is full .*File → Save project/);

    await page.evaluate(() => {
      for (const k of Object.keys(localStorage)) if (k.startsWith("filler")) localStorage.removeItem(k);
    });
    await page.getByRole("slider", { name: "rightLowerArm flexion", exact: true }).fill("40");
    await warning.waitFor({ state: "hidden" });
    expect((await autosaveKeys()).length).toBe(1);
  });

  it("autosaves from a newer version or with an unknown joint are kept and offered with the reason", async () => {
    const newer = JSON.stringify({ savedAt: "2026-01-02T00:00:00.000Z", project: { ...FOOD, version: 9 }, pose: {} });
    const badJoint = JSON.stringify({ savedAt: "2026-01-01T00:00:00.000Z", project: JSON.parse(JSON.stringify(FOOD).replace('"rightHand"', '"rightHandd"')), pose: {} });
    await page.evaluate(
      ([a, b]) => {
        localStorage.setItem("elbowroom.autosave", a); // the single entry of the versions before sessions
        localStorage.setItem("elbowroom.autosave.other", b);
      },
      [newer, badJoint],
    );
    await reloadApp(page, undefined, { keepStorage: true });
    await offer().waitFor();
    const text = await offer().textContent();
    expect(text).toMatch(/cannot be opened by this version of the app: version: this file is version 9/);
    expect(text).toMatch(/unknown joint "rightHandd"/);
    expect(text).toContain("It is kept");

    const [download] = await Promise.all([page.waitForEvent("download"), offer().getByRole("group").first().getByRole("button", { name: "Download" }).click()]);
    expect(readFileSync((await download.path())!, "utf8")).toBe(newer);

    await page.getByRole("button", { name: "Key", exact: true }).click();
    await autosaved();
    expect(await page.evaluate(() => localStorage.getItem("elbowroom.autosave"))).toBe(newer);
    expect(await page.evaluate(() => localStorage.getItem("elbowroom.autosave.other"))).toBe(badJoint);
  });

  it("a 600 MB file is refused by its size before it is read; the message names the limit", async () => {
    await page.getByRole("button", { name: "Key", exact: true }).click();
    const before = await keyCount();
    await page.evaluate(() => {
      // 600 parts that all point at one 1 MiB blob: a 600 MiB file without 600 MiB of memory.
      const mib = new Blob([" ".repeat(1024 * 1024)]);
      const file = new File([...Array.from({ length: 600 }, () => mib), new Blob(["{}"])], "huge.json", { type: "application/json" });
      const data = new DataTransfer();
      data.items.add(file);
      window.dispatchEvent(new DragEvent("drop", { dataTransfer: data, bubbles: true, cancelable: true }));
    });
    const alert = page.locator(".file-message");
    await alert.waitFor({ state: "visible" });
    const text = (await alert.textContent())!;
    expect(text).toContain("Could not open huge.json: the file is 600 MB, more than the 64 MB a project file may have");
    expect(text).not.toContain("not JSON");
    expect(await keyCount()).toBe(before);
  });
});
