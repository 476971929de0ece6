/** Moving the playhead through the UI, as the timeline e2e files do. */
import type { Page } from "playwright-core";
import { settled } from "./app.ts";

/**
 * Clicks the timeline ruler at `time` seconds, taking the ruler as 2 s wide (these tests' short
 * animations; a longer one puts `time` proportionally further).
 */
export async function scrubTo(page: Page, time: number): Promise<void> {
  const box = (await page.locator(".timeline-ruler").boundingBox())!;
  await page.mouse.click(box.x + (box.width * time) / 2, box.y + box.height / 2);
  await settled(page);
}

/** Home, then → `frames` times (the focus taken off any field first): the playhead on that exact frame. */
export async function seekFrame(page: Page, frames: number): Promise<void> {
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press("Home");
  for (let i = 0; i < frames; i++) await page.keyboard.press("ArrowRight");
  await settled(page);
}
