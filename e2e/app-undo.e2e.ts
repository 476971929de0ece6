// Undo and redo step through a sequence of mixed edits and give back the exact poses.
import { describe, expect, it } from "vitest";
import { settled, useApp } from "./support/app.ts";

const { app, page } = useApp();

const snapshot = () => page.evaluate(() => ({ angles: window.__elbowroom!.angles(), settings: window.__elbowroom!.settings() }));

async function slider(name: string, degrees: number): Promise<void> {
  await page.getByRole("slider", { name, exact: true }).fill(String(degrees));
}

async function dragRightTarget(dx: number, dy: number): Promise<void> {
  const p = await page.evaluate(() => window.__elbowroom!.project(window.__elbowroom!.ik().right.shownTarget));
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  await page.mouse.move(p.x + dx, p.y + dy, { steps: 4 });
  await page.mouse.up();
}

/** Keyboard focus off any field, so the app's shortcuts get the keys. */
async function blur(): Promise<void> {
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
}

describe("posing app: undo and redo", () => {
  it("undoes and redoes ten mixed edits, one step each, back to the exact poses", async () => {
    const edits: (() => Promise<void>)[] = [
      () => slider("rightLowerArm flexion", 70),
      () => page.getByRole("button", { name: "right handshape 1", exact: true }).click(),
      () => dragRightTarget(-30, -40),
      () => slider("right elbow elevation", 20),
      () => slider("spine lateralBend", 5),
      () => page.getByRole("button", { name: "Mirror L↔R", exact: true }).click(),
      () => slider("left IK wrist flexion", 20),
      async () => void (await page.getByRole("combobox", { name: "right snap target" }).selectOption("chin")),
      () => slider("neck twist", 10),
      () => page.getByRole("button", { name: "Copy R→L", exact: true }).click(),
    ];
    const states = [await snapshot()];
    for (const edit of edits) {
      await edit();
      await settled(page);
      const s = await snapshot();
      expect(s).not.toEqual(states[states.length - 1]);
      states.push(s);
    }
    await blur();
    for (let i = edits.length - 1; i >= 0; i--) {
      await page.keyboard.press("Control+z");
      expect(await snapshot()).toEqual(states[i]);
    }
    expect((await page.evaluate(() => window.__elbowroom!.history())).canUndo).toBe(false);
    for (let i = 1; i <= edits.length; i++) {
      await page.keyboard.press("Control+Shift+z");
      expect(await snapshot()).toEqual(states[i]);
    }
    expect((await page.evaluate(() => window.__elbowroom!.history())).canRedo).toBe(false);
    expect(app.errors).toEqual([]);
  });

  it("Escape during a target drag discards it: the pose before the drag comes back", async () => {
    const before = await snapshot();
    const p = await page.evaluate(() => window.__elbowroom!.project(window.__elbowroom!.ik().right.shownTarget));
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    await page.mouse.move(p.x + 30, p.y + 20, { steps: 3 });
    expect(await snapshot()).not.toEqual(before);
    await page.keyboard.press("Escape");
    await page.mouse.up();
    expect(await snapshot()).toEqual(before);
  });
});
