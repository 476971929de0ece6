// Slider and number-field control (issue 13): the shoulder sliders against the cone limit (an IK
// result outside the old −100…100 box shows its true value, the allowed stretch is drawn), Shift
// for a tenth of the speed on a slider, and a sideways drag on a number field scrubbing it.
import { describe, expect, it } from "vitest";
import { settled, useApp } from "./support/app.ts";

const { app, page } = useApp({ view: "Front" });

async function angle(joint: string, dof: string): Promise<number> {
  return page.evaluate(
    ({ joint, dof }) => {
      const h = window.__elbowroom!;
      const i = h.dofs().findIndex((d) => d.joint === joint && d.dof === dof);
      return (h.angles()[i] * 180) / Math.PI;
    },
    { joint, dof },
  );
}

async function typeTarget(t: [number, number, number]): Promise<void> {
  for (const [k, axis] of ["x", "y", "z"].entries()) {
    await page.getByRole("spinbutton", { name: `right target ${axis}`, exact: true }).fill(String(t[k]));
    await page.getByRole("spinbutton", { name: `right target ${axis}`, exact: true }).press("Enter");
  }
  await settled(page);
}

const slider = (name: string) => page.getByRole("slider", { name, exact: true });
const field = (name: string) => page.getByRole("spinbutton", { name: `${name} value`, exact: true });

describe("shoulder sliders and the cone limit", () => {
  it("an IK result beyond the old −100° end (swingUp −106.7°, within the cone) shows its true value, inside the drawn allowed stretch", async () => {
    await page.getByRole("button", { name: "Joint limits" }).click();
    // Like the case (swingUp −106.7°): with joint limits on, this target and elbow swing give
    // swingUp ≈ −107.3°, reached and within the cone, beyond the old slider's −100° end.
    await typeTarget([0.1, 0.8, 0.2]);
    await slider("right elbow elevation").fill("-10");
    await settled(page);
    expect(await page.evaluate(() => window.__elbowroom!.ik().right.status)).toBe("ok");
    const up = await angle("rightUpperArm", "swingUp");
    expect(up).toBeLessThan(-105);
    const s = slider("rightUpperArm swingUp");
    // The slider and the field show the pose's value to their 0.1° display, not the old box's −100.
    expect(Number(await s.inputValue())).toBeCloseTo(up, 1);
    expect(Number(await field("rightUpperArm swingUp").inputValue())).toBeCloseTo(up, 1);
    expect(Number(await s.getAttribute("min"))).toBeLessThanOrEqual(-180);
    // The stretch the cone allows along swingUp (the other angles held) contains the value and ends inside ±180°.
    const allowed = JSON.parse((await page.getByRole("img", { name: "rightUpperArm swingUp allowed range" }).getAttribute("data-allowed"))!) as [number, number];
    expect(allowed[0]).toBeLessThanOrEqual(up + 1e-6);
    expect(allowed[1]).toBeGreaterThanOrEqual(up - 1e-6);
    expect(allowed[0]).toBeGreaterThan(-180);
    expect(allowed[1]).toBeLessThan(180);
    // A step of the slider from there moves 0.1°: it does not jump back to the old box's end.
    await s.focus();
    await page.keyboard.press("ArrowLeft");
    await settled(page);
    const stepped = await angle("rightUpperArm", "swingUp");
    expect(Math.abs(stepped - up)).toBeLessThan(0.25);
    expect(stepped).toBeLessThan(-105);
    expect(app.errors).toEqual([]);
  });

  it("with limits on, the shoulder slider stops at the allowed stretch's end it shows", async () => {
    await page.getByRole("button", { name: "Joint limits" }).click();
    const allowed = JSON.parse((await page.getByRole("img", { name: "rightUpperArm swingForward allowed range" }).getAttribute("data-allowed"))!) as [number, number];
    await slider("rightUpperArm swingForward").fill("-170");
    await settled(page);
    expect(await angle("rightUpperArm", "swingForward")).toBeCloseTo(allowed[0], 6);
  });
});

describe("fine control", () => {
  const NAME = "rightLowerArm flexion";

  it("Shift-drag on a slider moves it at a tenth of the speed, from where it was; a plain drag at full speed", async () => {
    await slider(NAME).fill("40");
    await settled(page);
    const box = (await slider(NAME).boundingBox())!;
    const min = Number(await slider(NAME).getAttribute("min")), max = Number(await slider(NAME).getAttribute("max"));
    const start = await angle("rightLowerArm", "flexion");
    expect(start).toBeCloseTo(40, 9);
    const y = box.y + box.height / 2;
    const x0 = box.x + box.width / 2; // anywhere on the track: the fine drag is relative, no jump
    await page.keyboard.down("Shift");
    await page.mouse.move(x0, y);
    await page.mouse.down();
    await page.mouse.move(x0 + 100, y, { steps: 5 });
    await page.mouse.up();
    await page.keyboard.up("Shift");
    await settled(page);
    const fine = (await angle("rightLowerArm", "flexion")) - start;
    const expected = ((100 / box.width) * (max - min)) / 10;
    expect(Math.abs(fine - expected)).toBeLessThan(1e-6);
    expect((await page.evaluate(() => window.__elbowroom!.history())).undoLabel).toBe("Set joint angle");

    // A plain drag of the same 100 px, starting on the thumb: about ten times as far.
    const at = await angle("rightLowerArm", "flexion");
    const thumb = box.x + 8 + ((at - min) / (max - min)) * (box.width - 16);
    await page.mouse.move(thumb, y);
    await page.mouse.down();
    await page.mouse.move(thumb + 100, y, { steps: 5 });
    await page.mouse.up();
    await settled(page);
    const coarse = (await angle("rightLowerArm", "flexion")) - at;
    expect(coarse).toBeGreaterThan(fine * 8);
  });

  it("a sideways drag on a number field scrubs its value (0.5° a pixel, a tenth with Shift) as one undo step; a click still types", async () => {
    await slider(NAME).fill("40");
    await settled(page);
    const box = (await field(NAME).boundingBox())!;
    const y = box.y + box.height / 2, x = box.x + box.width / 2;
    const before = await angle("rightLowerArm", "flexion");
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 40, y, { steps: 8 });
    await page.mouse.up();
    await settled(page);
    const scrubbed = await angle("rightLowerArm", "flexion");
    expect(scrubbed - before).toBeCloseTo(20, 9);
    expect(Number(await field(NAME).inputValue())).toBeCloseTo(60, 6);
    await page.keyboard.press("Control+z");
    await settled(page);
    expect(await angle("rightLowerArm", "flexion")).toBe(before);
    await page.keyboard.press("Control+Shift+z");
    await settled(page);

    await page.keyboard.down("Shift");
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x - 40, y, { steps: 8 });
    await page.mouse.up();
    await page.keyboard.up("Shift");
    await settled(page);
    expect((await angle("rightLowerArm", "flexion")) - scrubbed).toBeCloseTo(-2, 9);

    await field(NAME).click();
    await page.keyboard.type("33");
    await page.keyboard.press("Enter");
    await settled(page);
    expect(await angle("rightLowerArm", "flexion")).toBeCloseTo(33, 9);
  });
});
