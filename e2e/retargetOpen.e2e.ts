// Opening a project made on another figure in Chromium: it is retargeted onto the app's figure and the report is shown.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { settled, useApp } from "./support/app.ts";

const { app, page } = useApp({ reload: "never" });

describe("opening a project of another figure", () => {
  it("FOOD made on a 1.5 m figure opens retargeted onto the 1.75 m figure: the message reports the contacts, and at the tap the fingertip is on this figure's mouth", async () => {
    const food = JSON.parse(readFileSync(new URL("../examples/signs/food.json", import.meta.url), "utf8"));
    // The same keys on a 1.5 m figure: its recorded targets and the keyed angles belong to that body.
    food.model.stature = 1.5;
    await page.setInputFiles('input[aria-label="open project file"]', { name: "food-1.5.json", mimeType: "application/json", buffer: Buffer.from(JSON.stringify(food)) });
    const alert = page.locator(".file-message");
    await alert.waitFor({ state: "visible" });
    const text = (await alert.textContent()) ?? "";
    expect(text).toMatch(/food-1\.5\.json was made on a 1\.50 m figure and has been retargeted onto this 1\.75 m one\. 2 contacts kept: off by up to \d+\.\d mm with the angles alone, 0\.000 mm after solving again\./);
    expect(await page.locator(".key-marker").count()).toBe(25);
    // Scrub to the first tap (0.2 s: the lanes span 2 s) and measure on the drawn figure's FK.
    const box = (await page.locator(".timeline-ruler").boundingBox())!;
    await page.mouse.click(box.x + (box.width * 0.2) / 2, box.y + box.height / 2);
    await settled(page);
    const lm = await page.evaluate(() => window.__elbowroom!.landmarks());
    const d = Math.hypot(...[0, 1, 2].map((c) => lm.rightMiddleTip[c] - lm.mouth[c]));
    expect(d).toBeLessThan(0.01);
    await app.screenshot("retarget-open-food");
  });
});
