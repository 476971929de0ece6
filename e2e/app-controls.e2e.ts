// The remaining controls: IK vs FK wrist, selecting a joint by clicking the body, the rotate
// gizmo, handshapes, mirror/copy/reset and the help overlay.
import { describe, expect, it } from "vitest";
import { settled, useApp } from "./support/app.ts";
import { dist } from "./support/geometry.ts";

const { app, page } = useApp({ view: "Front" });

const state = () =>
  page.evaluate(() => {
    const h = window.__elbowroom!;
    return { a: h.articulators().right, wrist: h.joints().rightHand, elbow: h.joints().rightLowerArm, pose: h.pose(), ui: h.ui() };
  });

describe("posing app: wrist, selection and tools", () => {
  it("IK wrist turns the hand about the pinned articulator; FK wrist moves the articulator", async () => {
    const s0 = await state();
    await page.getByRole("slider", { name: "right IK wrist flexion", exact: true }).fill("35");
    await settled(page);
    const s1 = await state();
    expect(dist(s1.a, s0.a)).toBeLessThan(1e-6);
    expect(dist(s1.wrist, s0.wrist)).toBeGreaterThan(0.01);
    expect(s1.pose.joints.rightHand.flexion).toBeCloseTo(35, 6);
    await page.getByRole("slider", { name: "right FK wrist flexion", exact: true }).fill("-20");
    await settled(page);
    const s2 = await state();
    expect(dist(s2.a, s1.a)).toBeGreaterThan(0.02);
    expect(dist(s2.wrist, s1.wrist)).toBeLessThan(1e-9);
    expect(await page.getByRole("slider", { name: "rightHand flexion", exact: true }).inputValue()).toBe("-20");
  });

  it("clicking a body segment selects its joint and shows its FK group", async () => {
    const p = await page.evaluate(() => {
      const h = window.__elbowroom!;
      const j = h.joints();
      const mid = [0, 1, 2].map((i) => (j.leftUpperArm[i] + j.leftLowerArm[i]) / 2) as [number, number, number];
      return h.project(mid);
    });
    expect((await page.evaluate(({ x, y }) => window.__elbowroom!.hitAt(x, y), p)).joint).toBe("leftUpperArm");
    await page.mouse.click(p.x, p.y);
    await settled(page);
    expect((await state()).ui.selectedJoint).toBeGreaterThanOrEqual(0);
    await expect.poll(() => page.locator("fieldset.joint-group.selected").getAttribute("data-joint")).toBe("leftUpperArm");
  });

  it("the rotate gizmo on the selected joint changes only that joint's angles, as one undo step", async () => {
    const p = await page.evaluate(() => {
      const h = window.__elbowroom!;
      const j = h.joints();
      return h.project([0, 1, 2].map((i) => (j.neck[i] + j.head[i]) / 2 + (i === 1 ? 0.02 : 0)) as [number, number, number]);
    });
    await page.mouse.click(p.x, p.y);
    await page.getByRole("button", { name: "Rotate gizmo", exact: true }).click();
    await settled(page);
    const before = await state();
    const head = await page.evaluate(() => window.__elbowroom!.project(window.__elbowroom!.joints().head));
    // Grab the gizmo's rings around the head joint: search outwards for a spot where a press rotates it.
    let changed = false;
    for (const [dx, dy] of [[0, -40], [40, 0], [0, 40], [-40, 0], [0, -55], [55, 0]]) {
      await page.mouse.move(head.x + dx, head.y + dy);
      await page.mouse.down();
      await page.mouse.move(head.x + dx + 25, head.y + dy + 10, { steps: 4 });
      await page.mouse.up();
      await settled(page);
      const now = await state();
      if (JSON.stringify(now.pose) !== JSON.stringify(before.pose)) {
        changed = true;
        const selected = await page.evaluate((j) => Object.keys(window.__elbowroom!.joints())[j], now.ui.selectedJoint);
        const differing = Object.entries(now.pose.joints)
          .filter(([joint, dofs]) => Object.entries(dofs).some(([d, v]) => Math.abs(v - before.pose.joints[joint][d]) > 1e-9))
          .map(([joint]) => joint);
        expect(["neck", "head"]).toContain(selected);
        expect(differing).toEqual([selected]);
        await app.screenshot("rotate-gizmo");
        break;
      }
    }
    expect(changed).toBe(true);
    expect((await page.evaluate(() => window.__elbowroom!.history())).undoLabel).toBe("Rotate joint");
  });

  it("handshape presets, mirror, copy and reset change the pose as named", async () => {
    await page.getByRole("button", { name: "right handshape S", exact: true }).click();
    let s = await state();
    expect(s.pose.joints.rightIndexProximal.flexion).toBeCloseTo(85, 6);
    expect(s.pose.joints.leftIndexProximal.flexion).toBeCloseTo(0, 6);
    await page.getByRole("button", { name: "Mirror L↔R", exact: true }).click();
    s = await state();
    expect(s.pose.joints.leftIndexProximal.flexion).toBeCloseTo(85, 6);
    expect(s.pose.joints.rightIndexProximal.flexion).toBeCloseTo(0, 6);
    await page.getByRole("button", { name: "Copy L→R", exact: true }).click();
    s = await state();
    expect(s.pose.joints.rightIndexProximal.flexion).toBeCloseTo(85, 6);
    await page.getByRole("button", { name: "Reset", exact: true }).click();
    s = await state();
    expect(s.pose.joints.rightIndexProximal.flexion).toBeCloseTo(0, 6);
  });

  it("lists the shortcuts in a help overlay (? opens, Escape closes)", async () => {
    const dialog = page.getByRole("dialog", { name: "Keyboard shortcuts" });
    expect(await dialog.isVisible()).toBe(false);
    await page.keyboard.press("?");
    await expect.poll(() => dialog.isVisible()).toBe(true);
    expect(await dialog.textContent()).toContain("Ctrl+Shift+Z");
    await page.keyboard.press("Escape");
    await expect.poll(() => dialog.isVisible()).toBe(false);
    expect(app.errors).toEqual([]);
  });
});
