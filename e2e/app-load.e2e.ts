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

  it("fits the header on one row at a 1440 × 900 window, every button named in full", async () => {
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
    // The whole header is one row: the brand, the menus, the toolbar and the animator views
    // side by side (each child's top within 2 px of the menus'), the last ending inside the
    // window, and the header no taller than its tallest child plus its 4 px padding and border.
    const header = await app.page.locator("header.app-header").evaluate((h) => ({
      height: h.getBoundingClientRect().height,
      kids: [...h.children].map((c) => ({ cls: c.className, top: c.getBoundingClientRect().top, right: c.getBoundingClientRect().right, height: c.getBoundingClientRect().height })),
    }));
    expect(header.kids.map((k) => k.cls)).toEqual(["brand", "menu-bar", "toolbar", "animator-views"]);
    const menuTop = header.kids[1].top;
    for (const k of header.kids) expect(Math.abs(k.top + k.height / 2 - (menuTop + header.kids[1].height / 2)), k.cls).toBeLessThanOrEqual(2);
    expect(Math.max(...header.kids.map((k) => k.right))).toBeLessThanOrEqual(1440 - 10);
    expect(header.height).toBeLessThanOrEqual(Math.max(...header.kids.map((k) => k.height)) + 9);
    // The animator views' short labels keep their full accessible names.
    const views = await app.page.getByRole("group", { name: "Animator views" }).getByRole("button").evaluateAll((bs) => bs.map((b) => b.getAttribute("aria-label") ?? b.textContent ?? ""));
    expect(views).toEqual(["Onion skins", "Onion skin offsets", "Motion trails"]);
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
