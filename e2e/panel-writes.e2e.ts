// The side panels during a target drag, in Chromium: each frame writes only what changed. A drag
// used to rebuild the IK readout, re-write the elevation bars of both arms, every toolbar
// button's state and the footage layers on every pointer-move (10–16 ms of style and layout a
// frame); now an unchanged value is never written, and the panels still show the pose.
import { describe, expect, it } from "vitest";
import { settled, useApp } from "./support/app.ts";

const { app, page } = useApp({ view: "Front", reload: "once" });

describe("side panels during a target drag", () => {
  it("write only changed values, rebuild nothing, and still show the dragged arm", async () => {
    const p = await page.evaluate(() => window.__elbowroom!.project(window.__elbowroom!.ik().right.shownTarget));
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    await page.mouse.move(p.x + 4, p.y + 4);
    await settled(page);
    const counts = await page.evaluate(({ x, y }) => {
      const canvas = document.querySelector("canvas.viewport-canvas") as HTMLCanvasElement;
      const where = (n: Node): string => {
        const e = (n.nodeType === 1 ? n : n.parentElement) as Element;
        if (e.closest(".toolbar")) return "toolbar";
        if (e.closest(".footage")) return "footage";
        if (e.matches("dl.readout")) return `${e.getAttribute("aria-label")} list`;
        if (e.closest("dl.readout")) return `${e.closest("dl.readout")!.getAttribute("aria-label")} cell`;
        if (e.closest(".feasible-bar")) return e.closest(".feasible-bar")!.getAttribute("aria-label")!;
        return "other";
      };
      const counts: Record<string, number> = {};
      const count = (recs: MutationRecord[]) => {
        for (const r of recs) counts[where(r.target)] = (counts[where(r.target)] ?? 0) + 1;
      };
      const mo = new MutationObserver(count);
      const elements = document.querySelectorAll(".side-panel *").length;
      mo.observe(document.body, { subtree: true, attributes: true, childList: true, characterData: true });
      for (let i = 0; i < 12; i++) {
        canvas.dispatchEvent(new PointerEvent("pointermove", { clientX: x + 10 + 3 * i, clientY: y + 2 * i, pointerId: 1, pointerType: "mouse", isPrimary: true, buttons: 1, bubbles: true }));
        window.__elbowroom!.timeFrame();
      }
      count(mo.takeRecords()); // the observer's callback would only run after this task
      mo.disconnect();
      counts.elementsBefore = elements;
      counts.elementsAfter = document.querySelectorAll(".side-panel *").length;
      return counts;
    }, p);
    await page.mouse.up();
    await settled(page);
    // Nothing the drag does not change is written: no toolbar state, no footage layer, not the
    // left arm's bars, and the readout list is never rebuilt (only its changed cells).
    expect(counts.toolbar ?? 0).toBe(0);
    expect(counts.footage ?? 0).toBe(0);
    expect(counts["left IK parameters list"] ?? 0).toBe(0);
    expect(counts["right IK parameters list"] ?? 0).toBe(0);
    expect(counts["left IK parameters cell"] ?? 0).toBe(0);
    expect(counts["left feasible elevations"] ?? 0).toBe(0);
    expect(counts["left elevations outside the body"] ?? 0).toBe(0);
    expect(counts.elementsAfter).toBe(counts.elementsBefore);
    // What does change is shown: the right readout's cells and bars follow the moves.
    expect(counts["right IK parameters cell"]).toBeGreaterThanOrEqual(12);
    expect(counts["right feasible elevations"]).toBeGreaterThan(0);
    const target = await page.evaluate(() => window.__elbowroom!.ik().right.target);
    const cells = await page.locator('dl[aria-label="right IK parameters"] dd').allTextContents();
    expect(cells[5]).toBe(target.map((v) => v.toFixed(3).replace(/^-0\.000$/, "0.000")).join(" "));
    const x = await page.getByRole("spinbutton", { name: "right target x" }).inputValue();
    expect(Number(x)).toBeCloseTo(target[0], 3);
    expect(app.errors).toEqual([]);
  });
});
