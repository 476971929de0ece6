/** The right arm's elevation as the app reports it, and elevation intervals, for the limits and collision e2e files. */
import type { Page } from "playwright-core";

/** The right arm's recovered elevation, degrees (the hook gives radians). */
export async function rightElevation(page: Page): Promise<number> {
  return (((await page.evaluate(() => window.__elbowroom!.ik().right.elevation)) as number) * 180) / Math.PI;
}

/** Whether `e` (degrees) lies in one of the intervals `set` (degrees, 1e-6 slack at the ends). */
export function inIntervals(set: readonly [number, number][], e: number): boolean {
  return set.some(([a, b]) => e >= a - 1e-6 && e <= b + 1e-6);
}
