// IK in the browser: dragging targets, picking the articulator, FK→IK without a jump, the elbow
// elevation and targets that follow the body.
import { describe, expect, it } from "vitest";
import { settled, useApp } from "./support/app.ts";
import { type V3, dist, rayPlane } from "./support/geometry.ts";
import { createArticulator, createBodyModel, createFkData, createPose } from "../src/core/index.ts";
import { collisionModelOf, skinContactTarget } from "../src/core/collision/index.ts";

const figure = createBodyModel();

/**
 * Where the app's pose puts the right index tip's skin on the body point `point` (the core's
 * `skinContactTarget`, computed in Node from the page's pose): snapping lands the skin, not the tip's apex.
 */
async function indexSkinTarget(point: V3): Promise<V3> {
  const at = await page.evaluate(() => ({ angles: window.__elbowroom!.angles(), pose: window.__elbowroom!.pose() }));
  const pose = createPose(figure);
  pose.angles.set(at.angles);
  pose.rootPosition.set(at.pose.rootPosition);
  pose.rootRotation.set(at.pose.rootRotation);
  const out = skinContactTarget(figure, pose, createFkData(figure), collisionModelOf(figure), Float64Array.from(point), "right", createArticulator(figure, "right", "rightIndexTip"), new Float64Array(3));
  return [out[0], out[1], out[2]];
}

const hook = <T>(fn: (h: NonNullable<Window["__elbowroom"]>) => T): Promise<T> =>
  page.evaluate(`(${fn.toString()})(window.__elbowroom)`) as Promise<T>;

const { app, page } = useApp({ view: "Front" });

async function targetPixel(side: "left" | "right"): Promise<{ x: number; y: number }> {
  const t = await hook((h) => h.ik());
  const p = side === "right" ? t.right.shownTarget : t.left.shownTarget;
  return page.evaluate((p) => window.__elbowroom!.project(p), p);
}

async function setSlider(name: string, degrees: number): Promise<void> {
  await page.getByRole("slider", { name, exact: true }).fill(String(degrees));
  await settled(page);
}

describe("posing app: IK", () => {
  it("drags a target with the mouse and puts the articulator on the dropped point (within 1 mm)", async () => {
    const p0 = await targetPixel("right");
    expect((await page.evaluate(({ x, y }) => window.__elbowroom!.hitAt(x, y), p0)).handle).toBe("right target");
    await page.mouse.move(p0.x, p0.y);
    await page.mouse.down();
    await page.mouse.move(p0.x - 35, p0.y - 45, { steps: 6 });
    await page.mouse.up();
    await settled(page);
    const end = { x: p0.x - 35, y: p0.y - 45 };
    const drag = await hook((h) => h.lastDrag());
    const ray = await page.evaluate(({ x, y }) => window.__elbowroom!.ray(x, y), end);
    const onPlane = rayPlane(ray.origin, ray.direction, drag.planePoint, drag.planeNormal);
    const expected: V3 = [onPlane[0] + drag.grabOffset[0], onPlane[1] + drag.grabOffset[1], onPlane[2] + drag.grabOffset[2]];
    const ik = await hook((h) => h.ik());
    expect(ik.right.status).toBe("ok");
    expect(dist(await hook((h) => h.articulators().right), expected)).toBeLessThan(1e-3);
    // The grab offset is the sub-pixel gap between the handle's centre and the press.
    expect(Math.hypot(...drag.grabOffset)).toBeLessThan(3e-3);
    expect(dist(expected, (await hook((h) => h.articulators().right)) as V3)).toBeLessThan(1e-3);
    expect((await hook((h) => h.history())).undoLabel).toBe("Move IK target");
  });

  it("drags a target in the Side half of the split view onto the point under the cursor (1 mm)", async () => {
    await page.getByRole("button", { name: "Front + Side", exact: true }).click();
    await settled(page);
    const t = (await hook((h) => h.ik())).right.shownTarget;
    const p0 = await page.evaluate((t) => window.__elbowroom!.project(t, 1), t);
    expect((await page.evaluate(({ x, y }) => window.__elbowroom!.hitAt(x, y), p0)).handle).toBe("right target");
    await page.mouse.move(p0.x, p0.y);
    await page.mouse.down();
    const end = { x: p0.x + 30, y: p0.y - 25 };
    await page.mouse.move(end.x, end.y, { steps: 5 });
    await page.mouse.up();
    await settled(page);
    const drag = await hook((h) => h.lastDrag());
    // The Side camera looks along −X: the drag plane is the figure's sagittal plane through the target.
    expect(Math.abs(drag.planeNormal[0])).toBeGreaterThan(0.99);
    const ray = await page.evaluate(({ x, y }) => window.__elbowroom!.ray(x, y), end);
    const onPlane = rayPlane(ray.origin, ray.direction, drag.planePoint, drag.planeNormal);
    const expected: V3 = [onPlane[0] + drag.grabOffset[0], onPlane[1] + drag.grabOffset[1], onPlane[2] + drag.grabOffset[2]];
    expect(dist(await hook((h) => h.articulators().right), expected)).toBeLessThan(1e-3);
    await app.screenshot("split-drag");
  });

  it("shows an unreachable target on its handle and in the panel, with the arm pointing at it", async () => {
    await page.getByRole("spinbutton", { name: "right target x", exact: true }).fill("-1.5");
    await page.getByRole("spinbutton", { name: "right target x", exact: true }).press("Enter");
    await settled(page);
    const ik = await hook((h) => h.ik().right);
    expect(ik.status).toBe("unreachable");
    expect(ik.shownTarget[0]).toBeCloseTo(-1.5, 9);
    expect(await page.getByRole("status", { name: "right target status" }).textContent()).toMatch(/^unreachable/);
    await app.screenshot("unreachable-target");
  });

  it("sets the articulator to the finger whose fingertip pixel is clicked", async () => {
    await page.getByRole("button", { name: "right pick articulator on hand", exact: true }).click();
    // Find a fingertip of the right hand that is visible (its pixel hits that finger, no handle on top).
    const found = await page.evaluate(() => {
      const h = window.__elbowroom!;
      const joints = h.joints();
      const landmarks = h.landmarks();
      for (const f of ["Little", "Ring", "Middle", "Thumb", "Index"]) {
        const distal = `right${f}Distal`;
        const j = joints[distal], tip = landmarks[`right${f}Tip`];
        for (const s of [0.6, 0.75, 0.45, 0.85]) {
          const p: [number, number, number] = [j[0] + s * (tip[0] - j[0]), j[1] + s * (tip[1] - j[1]), j[2] + s * (tip[2] - j[2])];
          const px = h.project(p);
          const hit = h.hitAt(px.x, px.y);
          if (hit.handle === null && hit.joint === distal) return { finger: f, px, point: hit.point! };
        }
      }
      return null;
    });
    expect(found).not.toBeNull();
    await page.mouse.click(found!.px.x, found!.px.y);
    await settled(page);
    const ref = await hook((h) => h.articulatorRefs().right);
    expect(ref.joint).toBe(`right${found!.finger}Distal`);
    // The clicked surface point is the articulator, and nothing moved.
    expect(dist(await hook((h) => h.articulators().right), found!.point)).toBeLessThan(1e-6);
    expect(await page.getByRole("combobox", { name: "right articulator" }).inputValue()).toBe("__clicked");
  });

  it("after FK edits (elbow, wrist, spine) an IK drag that does not move changes nothing (1e-6 m)", async () => {
    await setSlider("rightLowerArm flexion", 64);
    await setSlider("rightHand flexion", 25);
    await setSlider("spine flexion", 12);
    const before = await hook((h) => ({ a: h.articulators().right, e: h.joints().rightLowerArm, w: h.joints().rightHand }));
    const p0 = await targetPixel("right");
    await page.mouse.move(p0.x, p0.y);
    await page.mouse.down();
    // Out and back to the press point: the drag ends exactly where it started.
    await page.mouse.move(p0.x + 1, p0.y);
    await page.mouse.move(p0.x, p0.y);
    await page.mouse.up();
    await settled(page);
    expect((await hook((h) => h.history())).undoLabel).toBe("Move IK target");
    const after = await hook((h) => ({ a: h.articulators().right, e: h.joints().rightLowerArm, w: h.joints().rightHand }));
    expect(dist(after.a, before.a)).toBeLessThan(1e-6);
    expect(dist(after.e, before.e)).toBeLessThan(1e-6);
    expect(dist(after.w, before.w)).toBeLessThan(1e-6);
  });

  it("the elevation slider moves the elbow and keeps the articulator (1e-6 m)", async () => {
    const before = await hook((h) => ({ a: h.articulators().right, e: h.joints().rightLowerArm, elev: h.ik().right.elevation }));
    await setSlider("right elbow elevation", (before.elev * 180) / Math.PI + 35);
    const after = await hook((h) => ({ a: h.articulators().right, e: h.joints().rightLowerArm }));
    expect(dist(after.a, before.a)).toBeLessThan(1e-6);
    expect(dist(after.e, before.e)).toBeGreaterThan(0.05);
  });

  it("dragging the elbow ring swings the elbow about the shoulder–target axis, articulator fixed", async () => {
    const before = await hook((h) => ({ a: h.articulators().right, e: h.joints().rightLowerArm, elev: h.ik().right.elevation }));
    const p0 = await page.evaluate((e) => window.__elbowroom!.project(e), before.e);
    await page.mouse.move(p0.x, p0.y);
    await page.mouse.down();
    await page.mouse.move(p0.x - 30, p0.y - 30, { steps: 5 });
    await page.mouse.up();
    await settled(page);
    const after = await hook((h) => ({ a: h.articulators().right, e: h.joints().rightLowerArm, elev: h.ik().right.elevation }));
    expect(dist(after.a, before.a)).toBeLessThan(1e-6);
    // Dragged up and out: the elbow rises and the elevation grows.
    expect(after.e[1]).toBeGreaterThan(before.e[1] + 0.01);
    expect(after.elev).toBeGreaterThan(before.elev);
  });

  it("a target snapped to a clicked body point puts the fingertip's skin on it and follows that body part", async () => {
    await page.getByRole("button", { name: "right snap target to clicked point", exact: true }).click();
    const px = await page.evaluate(() => {
      const h = window.__elbowroom!;
      const s = h.landmarks().leftUpperChest;
      return h.project([s[0], s[1] + 0.05, s[2]]);
    });
    const hit = await page.evaluate(({ x, y }) => window.__elbowroom!.hitAt(x, y), px);
    expect(hit.joint).toBe("upperChest");
    await page.mouse.click(px.x, px.y);
    await settled(page);
    const settings = await hook((h) => h.settings().right);
    expect(settings.binding.kind).toBe("bodyPoint");
    const a0 = await hook((h) => ({ a: h.articulators().right, s: h.landmarks().sternum, status: h.ik().right.status }));
    expect(a0.status).toBe("ok");
    // The index tip's skin on the clicked point (its side on the chest: 8.57 mm, the finger's radius, off it).
    expect(dist(a0.a, await indexSkinTarget(hit.point!))).toBeLessThan(1e-6);
    expect(dist(a0.a, hit.point!)).toBeGreaterThan(0.0085);
    expect(dist(a0.a, hit.point!)).toBeLessThan(0.0086);
    await setSlider("chest twist", 12);
    await setSlider("spine flexion", 10);
    const a1 = await hook((h) => ({ a: h.articulators().right, s: h.landmarks().sternum }));
    expect(dist(a1.s, a0.s)).toBeGreaterThan(0.02);
    // Rigid with the chest: the same distance from the sternum.
    expect(Math.abs(dist(a1.a, a1.s) - dist(a0.a, a0.s))).toBeLessThan(1e-6);
  });

  it("a target snapped to the chin follows it when the spine bends: the fingertip's skin stays on the chin", async () => {
    await page.getByRole("combobox", { name: "right snap target" }).selectOption("chin");
    await settled(page);
    const at = await hook((h) => ({ a: h.articulators().right, chin: h.landmarks().chin, ik: h.ik().right, ref: h.articulatorRefs().right }));
    expect(at.ref.landmark).toBe("rightIndexTip");
    // The index tip's skin on the chin (the chin lies 2.31 mm inside the head capsule; the tip meets it obliquely): 5.11 mm off the landmark.
    expect(dist(at.a, await indexSkinTarget(at.chin))).toBeLessThan(1e-6);
    expect(dist(at.a, at.chin)).toBeGreaterThan(0.0051);
    expect(dist(at.a, at.chin)).toBeLessThan(0.0052);
    await setSlider("spine flexion", 15);
    await setSlider("neck lateralBend", -10);
    const bent = await hook((h) => ({ a: h.articulators().right, chin: h.landmarks().chin }));
    expect(dist(bent.chin, at.chin)).toBeGreaterThan(0.03);
    expect(dist(bent.a, await indexSkinTarget(bent.chin))).toBeLessThan(1e-6);
  });
});
