// The app loads cleanly, draws the figure in every view, and labels every FK control.
import { describe, expect, it } from "vitest";
import { settled, useApp } from "./support/app.ts";
import { figureCoverage } from "./support/figurePixels.ts";

const { app } = useApp();
const page = () => app.page;

describe("posing app: load and views", () => {
  it("loads with no console errors and no failed requests", async () => {
    await settled(app.page);
    expect(app.errors).toEqual([]);
    expect(app.failedRequests).toEqual([]);
  });

  for (const [button, name] of [
    ["Front", "front"],
    ["Side", "side"],
    ["Top", "top"],
    ["Perspective", "perspective"],
  ] as const) {
    it(`draws the figure in the ${name} view`, async () => {
      await app.page.getByRole("button", { name: button, exact: true }).click();
      await settled(app.page);
      expect(await app.page.evaluate(() => window.__elbowroom!.ui().camera)).toBe(name);
      const c = await figureCoverage(app.page);
      await app.screenshot(`view-${name}`);
      // At least 3% of the figure's box is skin; the background and grid have none.
      expect(c.skin / c.box).toBeGreaterThan(0.03);
    });
  }

  it("fits the toolbar on one row at a 1440 × 900 window, every button named in full", async () => {
    expect(app.page.viewportSize()).toEqual({ width: 1440, height: 900 });
    const buttons = await app.page.getByRole("toolbar", { name: "Tools" }).getByRole("button").evaluateAll((bs) =>
      bs.map((b) => ({ name: b.getAttribute("aria-label") ?? b.textContent ?? "", top: Math.round(b.getBoundingClientRect().top), right: b.getBoundingClientRect().right })),
    );
    expect(new Set(buttons.map((b) => b.top)).size).toBe(1); // one row
    expect(Math.max(...buttons.map((b) => b.right))).toBeLessThanOrEqual(1440);
    expect(buttons.map((b) => b.name)).toEqual([
      "Front", "Side", "Top", "Perspective", "Face", "Right hand", "Left hand", "Front + Side",
      "Undo", "Redo", "Reset", "Mirror L↔R", "Copy L→R", "Copy R→L",
      "Joint limits", "Avoid the body", "Move gizmo", "Rotate gizmo", "Help", "Collision body",
    ]);
    // The header keeps the brand, the menus and the toolbar on its first row.
    const top = async (sel: string) => Math.round((await app.page.locator(sel).boundingBox())!.y);
    expect(Math.abs((await top(".menu-bar")) - (await top(".toolbar")))).toBeLessThanOrEqual(2);
  });

  it("draws the figure in both halves of the split Front + Side view", async () => {
    await app.page.getByRole("button", { name: "Front + Side", exact: true }).click();
    await settled(app.page);
    expect(await app.page.evaluate(() => window.__elbowroom!.ui().layout)).toBe("split");
    for (const view of [0, 1]) {
      const c = await figureCoverage(app.page, view);
      expect(c.skin / c.box).toBeGreaterThan(0.03);
    }
    await app.screenshot("view-split");
    expect(app.errors).toEqual([]);
  });

  it("lists the example pages in the Examples menu", async () => {
    await page().getByText("Examples", { exact: true }).click();
    const link = page().getByRole("menuitem", { name: "three.js adapter example" });
    await expect.poll(() => link.isVisible()).toBe(true);
    expect(await link.getAttribute("href")).toBe("examples/adapter/");
    await page().getByText("Examples", { exact: true }).click();
  });

  it("renders on demand: no frames while idle", async () => {
    await settled(app.page);
    const before = await app.page.evaluate(() => window.__elbowroom!.frames());
    await app.page.waitForTimeout(400);
    expect(await app.page.evaluate(() => window.__elbowroom!.frames())).toBe(before);
  });

  it("finds every FK control by its accessible name, with the DOF's range in degrees", async () => {
    const dofs = await app.page.evaluate(() => window.__elbowroom!.dofs());
    expect(dofs.length).toBeGreaterThan(60);
    for (const d of dofs) {
      const slider = app.page.getByRole("slider", { name: `${d.joint} ${d.dof}`, exact: true });
      await expect.poll(() => slider.count()).toBe(1);
      // The shoulders' limit is a cone, not a box: their sliders span ±180°, all the IK can produce (docs/limits.md).
      const cone = d.joint.endsWith("UpperArm");
      expect(Number(await slider.getAttribute("min"))).toBeCloseTo(cone ? -180 : d.min, 1);
      expect(Number(await slider.getAttribute("max"))).toBeCloseTo(cone ? 180 : d.max, 1);
      await expect.poll(() => app.page.getByRole("spinbutton", { name: `${d.joint} ${d.dof} value`, exact: true }).count()).toBe(1);
    }
  });
});
