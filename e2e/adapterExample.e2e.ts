// The adapter example page (examples/adapter): a skinned A-pose character with its own bone axes
// follows the numeric IK target, the elevation slider and the FK sliders, with every bone where
// the model's FK puts it.
import { beforeAll, describe, expect, it } from "vitest";
import { useApp } from "./support/app.ts";

const { app, page } = useApp({ path: "examples/adapter/index.html", reload: "never" });

beforeAll(async () => {
  await page.waitForFunction(() => "__adapterExample" in window);
});

type Probe = { boneError(): number; targetError(): number; status(): string };
const probe = () =>
  page.evaluate(() => {
    const p = (window as unknown as { __adapterExample: Probe }).__adapterExample;
    return { bones: p.boneError(), target: p.targetError(), status: p.status() };
  });

describe("adapter example page", () => {
  it("loads without console errors and puts the character's bones where FK puts them", async () => {
    expect(app.errors).toEqual([]);
    expect((await probe()).bones).toBeLessThan(1e-5);
  });

  it("puts the right middle fingertip on a typed target, and keeps it there while the elevation changes", async () => {
    const target = page.locator("#ik input[type=number]");
    for (const [i, v] of ["-0.30", "1.40", "0.35"].entries()) {
      await target.nth(i).fill(v);
      await target.nth(i).dispatchEvent("change");
    }
    let p = await probe();
    expect(p.status).toBe("ok");
    expect(p.target).toBeLessThan(1e-6);
    expect(p.bones).toBeLessThan(1e-5);
    await page.locator("#ik input[type=range]").fill("80");
    expect(await page.locator("#ik output").textContent()).toBe("80°");
    p = await probe();
    expect(p.target).toBeLessThan(1e-6);
    expect(p.bones).toBeLessThan(1e-5);
  });

  it("recovers the IK target from an FK change: the target fields follow the hand", async () => {
    const x = page.locator("#ik input[type=number]").first();
    const before = await x.inputValue();
    await page.locator("#fk input[type=range]").first().fill("15");
    expect(await page.locator("#fk output").first().textContent()).toBe("15°");
    expect(await x.inputValue()).not.toBe(before);
    const p = await probe();
    expect(p.target).toBeLessThan(1e-6);
    expect(p.bones).toBeLessThan(1e-5);
    expect(app.errors).toEqual([]);
  });

  it("after an FK change, typing one target axis leaves the other axes and the elevation exactly as recovered (no jump)", async () => {
    await page.locator("#fk input[type=range]").nth(3).fill("12"); // rightShoulder elevation: the recovered target and elevation are not round
    const recovered = await ikState();
    const z = page.locator("#ik input[type=number]").nth(2);
    await z.fill((recovered.target[2] + 0.01).toFixed(3));
    await z.dispatchEvent("change");
    const after = await ikState();
    // Before the fix the page re-read x and y from their 3-decimal fields and the elevation from
    // its 0.5° slider, so each typed edit moved the hand by 0.2–0.6 mm along the untouched axes.
    expect(after.target[0]).toBe(recovered.target[0]);
    expect(after.target[1]).toBe(recovered.target[1]);
    expect(after.elevation).toBe(recovered.elevation);
    const p = await probe();
    expect(p.status).toBe("ok");
    expect(p.target).toBeLessThan(1e-6);
    expect(app.errors).toEqual([]);
  });
});

const ikState = () =>
  page.evaluate(() => (window as unknown as { __adapterExample: { ik(): { target: number[]; elevation: number } } }).__adapterExample.ik());
