// Authoring FOOD from an empty project in Chromium, as a user would, counting every action
// (click, drag, key press, choice in a list): flat O hand, the middle fingertip as the contact
// point, the target snapped to the mouth for the two taps and dragged off it in between, a
// whole-body key at 0, 0.2, 0.4, 0.6 and 0.8 s (I/K), the playhead set by a click on the ruler.
// Fewer than 19 actions, and at both tap keys the fingertip is on the mouth landmark exactly.
// (FOOD, /work/shared/docs/anatomy.md: flat O, one hand, fingertips to the lips, tap twice.)
import { describe, expect, it } from "vitest";
import { settled, useApp } from "./support/app.ts";
import { createBodyModel } from "../src/core/index.ts";
import { collisionModelOf } from "../src/core/collision/index.ts";

/**
 * The middle fingertip's offset at FOOD's taps on the default figure (m): its distal phalanx lies
 * across the lips (its axis 8° from the face's plane, the tip pointing a little away from it), so
 * its side touches and the offset is the finger capsule's full radius (8.566 mm) — contacts land on
 * the skin; on the bare landmark the finger was half sunk into the face.
 */
const MIDDLE_RADIUS = collisionModelOf(createBodyModel()).capsules.find((c) => c.name === "rightMiddleDistal")!.radius;

const { app, page } = useApp({ view: "Front", reload: "once" });

/** Every user action goes through one of these, and is counted. */
let actions = 0;
const act = {
  async click(name: string): Promise<void> {
    actions++;
    await page.getByRole("button", { name, exact: true }).click();
    await settled(page);
  },
  async choose(label: string, value: string): Promise<void> {
    actions++;
    await page.getByRole("combobox", { name: label, exact: true }).selectOption(value);
    await settled(page);
  },
  async key(key: string): Promise<void> {
    actions++;
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press(key);
    await settled(page);
  },
  /** Drags the right target by (dx, dy) page pixels: one press, moves, one release. */
  async dragTarget(dx: number, dy: number): Promise<void> {
    actions++;
    const p = await page.evaluate(() => window.__elbowroom!.project(window.__elbowroom!.ik().right.shownTarget));
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    await page.mouse.move(p.x + dx, p.y + dy, { steps: 5 });
    await page.mouse.up();
    await settled(page);
  },
  /** Clicks the ruler at `time` seconds (the lanes span 2 s for an animation this short). */
  async ruler(time: number): Promise<void> {
    actions++;
    const box = (await page.locator(".timeline-ruler").boundingBox())!;
    await page.mouse.click(box.x + (box.width * time) / 2, box.y + box.height / 2);
    await settled(page);
  },
};

/** Not an authoring action: puts the playhead on an exact frame to check the result. */
async function atFrame(frame: number): Promise<{ tip: number[]; mouth: number[]; distance: number }> {
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press("Home");
  for (let i = 0; i < frame; i++) await page.keyboard.press("ArrowRight");
  await settled(page);
  return page.evaluate(() => {
    const h = window.__elbowroom!;
    const tip = h.articulators().right, mouth = h.landmarks().mouth;
    return { tip, mouth, distance: Math.hypot(tip[0] - mouth[0], tip[1] - mouth[1], tip[2] - mouth[2]) };
  });
}

describe("authoring FOOD", () => {
  it("takes 17 actions from an empty project, and both taps reach the mouth exactly", async () => {
    expect(await page.locator(".timeline").getAttribute("data-keys")).toBe("0");
    await act.click("right handshape flat O");
    await act.choose("right articulator", "rightMiddleTip");
    // Rest between taps: on the mouth, then off it (a drag frees the snap) — key 0.
    await act.choose("right snap target", "mouth");
    await act.dragTarget(0, 30);
    await act.key("k");
    // Tap 1 at 0.2 s: snapped to the mouth.
    await act.ruler(0.2);
    await act.choose("right snap target", "mouth");
    await act.key("k");
    // Off again at 0.4 s.
    await act.ruler(0.4);
    await act.dragTarget(0, 30);
    await act.key("k");
    // Tap 2 at 0.6 s.
    await act.ruler(0.6);
    await act.choose("right snap target", "mouth");
    await act.key("k");
    // Off at 0.8 s.
    await act.ruler(0.8);
    await act.dragTarget(0, 30);
    await act.key("k");

    expect(actions).toBe(17);
    expect(actions).toBeLessThan(19);
    const keys = await page.$$eval('.key-marker[data-track="rightArm"]', (els) => els.map((e) => Number(e.getAttribute("data-time"))));
    expect(keys.map((t) => Math.round(t * 30))).toEqual([0, 6, 12, 18, 24]);
    expect(await page.$$eval('.key-marker[data-track="rightHand"]', (els) => els.length)).toBe(5);

    // The taps: the middle fingertip's skin on the mouth, its apex MIDDLE_RADIUS (8.566 mm) off the
    // landmark, which lies on the head capsule (tolerance 1e-9 m); between them, off it.
    expect(MIDDLE_RADIUS).toBeGreaterThan(0.0085);
    for (const frame of [6, 18]) {
      const at = await atFrame(frame);
      expect(Math.abs(at.distance - MIDDLE_RADIUS)).toBeLessThanOrEqual(1e-9);
    }
    for (const frame of [0, 12, 24]) expect((await atFrame(frame)).distance).toBeGreaterThan(0.02);
    // The hand is the flat O all along (the fingers' MCP flexion of the preset, 86° for the index).
    const dofs = await page.evaluate(() => window.__elbowroom!.dofs());
    const mcp = dofs.findIndex((d) => d.joint === "rightIndexProximal" && d.dof === "flexion");
    await atFrame(9);
    expect(((await page.evaluate(() => window.__elbowroom!.angles()))[mcp] * 180) / Math.PI).toBeCloseTo(86, 6);
    expect((await page.evaluate(() => window.__elbowroom!.settings())).right.articulator).toEqual({ kind: "landmark", name: "rightMiddleTip" });
    await app.screenshot("food-authored");
    expect(app.errors).toEqual([]);
  });
});
