// The collision body in the app: the "Collision body" toggle draws the core's capsules (pixels
// change where the torso is, and they follow the pose), and the timeline marks the frames where
// the played animation enters the body by more than 2 mm — a key with the hand driven into the
// chest is marked, a clean animation is not.
import { describe, expect, it } from "vitest";
import { settled, useApp } from "./support/app.ts";
import { canvasChanges, grabCanvas } from "./support/canvasDiff.ts";
import { seekFrame } from "./support/timeline.ts";

type V3 = [number, number, number];

const { app, page } = useApp({ view: "Front" });

const project = (p: V3) => page.evaluate((p) => window.__elbowroom!.project(p), p);
const landmark = async (name: string): Promise<V3> => (await page.evaluate(() => window.__elbowroom!.landmarks()))[name] as V3;
const joint = async (name: string): Promise<V3> => (await page.evaluate(() => window.__elbowroom!.joints()))[name] as V3;
const view = () => page.evaluate(() => window.__elbowroom!.collisionView());
const toggle = () => page.getByRole("button", { name: "Collision body", exact: true });
const marks = () => page.locator(".penetration-mark");

/** Keys the pose, and waits for the marks: they are sampled in idle slices after the edit. */
async function key(): Promise<void> {
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press("k");
  await settled(page);
  await page.waitForFunction(() => document.querySelector(".penetration-marks")?.hasAttribute("data-pending") === false);
}

async function setTarget(target: V3): Promise<void> {
  for (const [k, axis] of (["x", "y", "z"] as const).entries()) {
    const field = page.getByRole("spinbutton", { name: `right target ${axis}`, exact: true });
    await field.fill(String(target[k]));
    await field.press("Enter");
    await settled(page);
  }
}

describe("collision body view", () => {
  it("draws the capsules over the torso when toggled on, and they follow the pose (the right hand raised)", async () => {
    expect(await toggle().getAttribute("title")).toMatch(/collision body/i);
    expect((await view()).shown).toBe(false);
    const sternum = await project(await landmark("sternum"));
    const navel = await project(await landmark("navel"));
    const torso = [{ ...sternum, r: 12 }, { ...navel, r: 12 }];
    await grabCanvas(page, "off");
    await toggle().click();
    await settled(page);
    expect(await toggle().getAttribute("aria-pressed")).toBe("true");
    const v = await view();
    expect(v.shown).toBe(true);
    expect(v.inScene).toBe(true);
    expect(v.capsules).toEqual(expect.arrayContaining(["chest", "waist", "abdomen", "pelvis", "neck", "head", "rightUpperArm", "rightForearm", "leftPalm", "rightIndexDistal"]));
    expect(v.capsules).toHaveLength(42);
    await grabCanvas(page, "on");
    const on = await canvasChanges(page, "off", "on", torso);
    // The translucent capsules and their wireframe tint the torso: most of the discs change (measured 764 of 908 px).
    expect(on.inside).toBeGreaterThan(0.75 * on.insideArea);

    // Following the pose: bend the right elbow; where the forearm now is, the capsule is drawn, where it was, not.
    const midOf = async () => {
      const elbow = await joint("rightLowerArm"), wrist = await joint("rightHand");
      return project([(elbow[0] + wrist[0]) / 2, (elbow[1] + wrist[1]) / 2, (elbow[2] + wrist[2]) / 2]);
    };
    const was = await midOf();
    const tip = await page.evaluate(() => window.__elbowroom!.articulators().right);
    await setTarget([tip[0] + 0.15, tip[1] + 0.35, tip[2] + 0.15]);
    const mid = await midOf();

    expect(Math.hypot(mid.x - was.x, mid.y - was.y)).toBeGreaterThan(20);
    await grabCanvas(page, "bent on");
    await toggle().click();
    await settled(page);
    expect((await view()).shown).toBe(false);
    await grabCanvas(page, "bent off");
    const forearm = await canvasChanges(page, "bent off", "bent on", [{ ...mid, r: 4 }]);
    expect(forearm.inside).toBeGreaterThan(0.9 * forearm.insideArea); // measured 48 of 50 px
    const left = await canvasChanges(page, "bent off", "bent on", [{ ...was, r: 4 }]);
    expect(left.inside).toBe(0);
    expect(app.errors).toEqual([]);
  });
});

describe("timeline: where the body is entered", () => {
  it("marks the frames where playback (avoiding the body) still enters it: a key that drives the hand into the chest (posed with limits and avoidance off)", async () => {
    expect(await page.getByRole("button", { name: "Joint limits" }).getAttribute("aria-pressed")).toBe("false");
    expect(await page.getByRole("button", { name: "Avoid the body" }).getAttribute("aria-pressed")).toBe("false");
    await seekFrame(page, 0);
    await key();
    expect(await marks().count()).toBe(0);
    await seekFrame(page, 15);
    const sternum = await landmark("sternum");
    await setTarget([sternum[0] - 0.02, sternum[1], sternum[2] - 0.08]);
    const shown = await page.evaluate(() => window.__elbowroom!.penetrations());
    expect(shown[0].depth).toBeGreaterThan(2);
    await key();
    const frames = await marks().evaluateAll((ms) => ms.map((m) => Number((m as HTMLElement).dataset.frame)));
    // One run of frames on the way in, ending at the key (the animation ends there); frames 10–15 when measured.
    expect(frames[0]).toBeGreaterThan(0);
    expect(frames).toEqual(Array.from({ length: 16 - frames[0] }, (_, i) => frames[0] + i));
    // Playback avoids the body (the evaluator's default, whatever the toolbar's posing toggle): the
    // target is in the chest, so no elevation keeps the hand out and the key plays at the least
    // deep one — shallower than the pose shown while keying, by 7.9 mm when measured (the hand's and
    // fingers' capsules as they are since the fingertip caps end on the tip landmarks).
    const depth = Number(await page.locator('.penetration-mark[data-frame="15"]').getAttribute("data-depth"));
    expect(depth).toBeGreaterThan(2);
    expect(shown[0].depth - depth).toBeGreaterThan(7.6);
    expect(shown[0].depth - depth).toBeLessThan(8.2);
    const title = await page.locator('.penetration-mark[data-frame="15"]').getAttribute("title");
    expect(title).toMatch(/^frame 15 .*: right\w+ enters \w+ by \d+\.\d mm$/);
    expect(app.errors).toEqual([]);
  });

  it("shows no mark for a clean animation", async () => {
    await seekFrame(page, 0);
    await key();
    await seekFrame(page, 15);
    await page.getByRole("slider", { name: "rightLowerArm flexion", exact: true }).fill("30");
    await settled(page);
    expect(await page.evaluate(() => window.__elbowroom!.penetrations())).toEqual([]);
    await key();
    expect(await page.locator(".timeline").getAttribute("data-keys")).not.toBe("0");
    expect(await marks().count()).toBe(0);
    expect(await page.locator(".penetration-marks").getAttribute("data-count")).toBe("0");
  });
});
