// The adapter example page (examples/adapter): a skinned A-pose character with its own bone axes
// follows the numeric IK target, the elevation slider and the FK sliders, with every bone where
// the model's FK puts it.
import type { Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { type OpenApp, openApp } from "./support/app.ts";

let app: OpenApp;
let page: Page;

beforeAll(async () => {
  app = await openApp({ path: "examples/adapter/index.html" });
  page = app.page;
  await page.waitForFunction(() => "__adapterExample" in window);
});

afterAll(async () => {
  await app?.close();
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
});
