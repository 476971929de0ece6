// Body awareness in the app: with "Avoid the body" on, a target behind the back keeps the forearm
// outside the torso (the penetration report is empty), and the elevation slider's second bar
// shows the stretch where the arm would enter the body.
import { describe, expect, it } from "vitest";
import { settled, useApp } from "./support/app.ts";
import { inIntervals, rightElevation } from "./support/elevations.ts";

const { page } = useApp();

async function setTarget(side: "right", target: [number, number, number]): Promise<void> {
  for (const [k, axis] of (["x", "y", "z"] as const).entries()) {
    const field = page.getByRole("spinbutton", { name: `${side} target ${axis}`, exact: true });
    await field.fill(String(target[k]));
    await field.press("Enter");
    await settled(page);
  }
}

type Penetration = { a: string; b: string; depth: number };
const report = async (): Promise<Penetration[]> => (await page.evaluate(() => (window.__elbowroom as unknown as { penetrations: () => Penetration[] }).penetrations())) as Penetration[];
const outside = async (): Promise<[number, number][]> =>
  JSON.parse((await page.getByRole("img", { name: "right elevations outside the body" }).getAttribute("data-intervals")) ?? "null");

describe("posing app: avoiding the body", () => {
  it("keeps the forearm out of the torso for a target behind the back, and the slider shows the excluded stretch", async () => {
    await page.getByRole("button", { name: "Joint limits" }).click();
    await setTarget("right", [-0.4, 0.85, -0.2]);
    await page.getByRole("slider", { name: "right elbow elevation", exact: true }).fill("-40");
    await settled(page);
    // Avoidance off: at −40° the upper arm and the forearm are in the torso.
    const plain = await report();
    expect(plain.some((p) => p.a === "rightForearm")).toBe(true);
    const set = await outside();
    expect(set.length).toBeGreaterThan(0);
    expect(inIntervals(set, -40)).toBe(false); // the excluded stretch covers the requested elevation

    await page.getByRole("button", { name: "Avoid the body" }).click();
    expect(await page.getByRole("button", { name: "Avoid the body" }).getAttribute("aria-pressed")).toBe("true");
    await page.getByRole("slider", { name: "right elbow elevation", exact: true }).fill("-40");
    await settled(page);
    expect(await report()).toEqual([]);
    const e = await rightElevation(page);
    expect(inIntervals(set, e)).toBe(true);
    // Moved to the nearest elevation both outside the body and within the limits: an end of one of the two bars' intervals.
    const limited: [number, number][] = JSON.parse((await page.getByRole("img", { name: "right feasible elevations" }).getAttribute("data-intervals")) ?? "null");
    expect(inIntervals(limited, e)).toBe(true);
    expect(Math.min(...[...set.flat(), ...limited.flat()].map((end) => Math.abs(end - e)))).toBeLessThan(0.1);
  });
});
