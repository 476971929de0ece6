// Joint limits in the app: the elevation slider's feasible stretches, the limits toggle (IK
// elevation clamped to the nearest feasible value), FK shoulder sliders that stop at the cone.
import { describe, expect, it } from "vitest";
import { settled, useApp } from "./support/app.ts";
import { inIntervals, rightElevation } from "./support/elevations.ts";

const { page } = useApp();

async function setSlider(name: string, degrees: number): Promise<void> {
  await page.getByRole("slider", { name, exact: true }).fill(String(degrees));
  await settled(page);
}

const intervals = async (): Promise<[number, number][]> =>
  JSON.parse((await page.getByRole("img", { name: "right feasible elevations" }).getAttribute("data-intervals")) ?? "null");

describe("posing app: joint limits", () => {
  it("shows the feasible elevations under the slider and, with limits on, clamps the elevation to them", async () => {
    await setSlider("rightLowerArm flexion", 90);
    await setSlider("rightUpperArm swingUp", -60);
    const set = await intervals();
    expect(set.length).toBeGreaterThan(0);
    expect(inIntervals(set, await rightElevation(page))).toBe(true);
    // An elevation outside every interval: the middle of the largest gap.
    const ends = set.flat().sort((a, b) => a - b);
    let gap = { at: Number.NaN, width: 0 };
    for (let i = 0; i + 1 < ends.length; i++) if (ends[i + 1] - ends[i] > gap.width && !inIntervals(set, (ends[i] + ends[i + 1]) / 2)) gap = { at: (ends[i] + ends[i + 1]) / 2, width: ends[i + 1] - ends[i] };
    expect(gap.width).toBeGreaterThan(1);
    const request = Math.round(gap.at * 10) / 10;

    await setSlider("right elbow elevation", request);
    expect(await rightElevation(page)).toBeCloseTo(request, 6); // limits off: the slider goes anywhere

    await page.getByRole("button", { name: "Joint limits" }).click();
    expect(await page.getByRole("button", { name: "Joint limits" }).getAttribute("aria-pressed")).toBe("true");
    await setSlider("right elbow elevation", request);
    const clamped = await rightElevation(page);
    expect(inIntervals(set, clamped)).toBe(true);
    expect(Math.min(...ends.map((e) => Math.abs(e - clamped)))).toBeLessThan(0.1);
  });

  it("stops an FK shoulder slider where the upper arm meets its cone, with limits on", async () => {
    const field = page.getByRole("spinbutton", { name: "rightUpperArm swingForward value" });
    await setSlider("rightUpperArm swingForward", -85); // limits off: straight back is allowed
    expect(Number(await field.inputValue())).toBe(-85);
    await setSlider("rightUpperArm swingForward", 0);
    await page.getByRole("button", { name: "Joint limits" }).click();
    await setSlider("rightUpperArm swingForward", -85);
    const value = Number(await field.inputValue());
    expect(value).toBeGreaterThan(-85);
    expect(value).toBeLessThan(-40);
  });
});
