import { readFileSync } from "node:fs";
import fc from "fast-check";
import { afterAll, describe, expect, it } from "vitest";
import { type BodyModel, angleBetweenQuat, createBodyModel, createFkData, createPose, forwardKinematics, jointRotation, quat } from "../src/core/index.ts";
import { type Animation, allKeys, createEvaluator, evaluate, frameCount, simplifyKeys } from "../src/animation/index.ts";
import { exportBvh } from "../src/formats/bvh/bvhExport.ts";
import { importBvh } from "../src/formats/bvh/bvhImport.ts";
import { parseBvh } from "../src/formats/bvh/bvhParse.ts";
import { clipFromProject, projectFromClip } from "../src/formats/bvh/projectClip.ts";
import { type Project, parseProject, serializeProject } from "../src/formats/projectDocument.ts";
import { conventionBvh, conventions, smoothClip } from "./support/conventionBvh.ts";

const TIPS = ["Thumb", "Index", "Middle", "Ring", "Little"].flatMap((f) => [`left${f}Tip`, `right${f}Tip`]);
const figures: string[] = [];

/** Worst joint rotation (radians) and fingertip distance (m) between two animations over the frames of `fps`, computed here. */
function difference(model: BodyModel, a: Animation, b: Animation, fps: number): { joint: number; tip: number } {
  const evA = createEvaluator(model), evB = createEvaluator(model);
  const pa = createPose(model), pb = createPose(model);
  const fa = createFkData(model), fb = createFkData(model);
  const qa = quat(), qb = quat();
  let joint = 0, tip = 0;
  const n = Math.max(frameCount(a, fps), frameCount(b, fps));
  for (let f = 0; f < n; f++) {
    evaluate(a, f / fps, pa, evA);
    evaluate(b, f / fps, pb, evB);
    forwardKinematics(model, pa, fa);
    forwardKinematics(model, pb, fb);
    joint = Math.max(joint, angleBetweenQuat(pa.rootRotation, pb.rootRotation));
    for (const j of model.joints) joint = Math.max(joint, angleBetweenQuat(jointRotation(qa, j, pa.angles), jointRotation(qb, j, pb.angles)));
    for (const t of TIPS) {
      const l = model.landmarkIndex.get(t)!;
      const p = fa.landmarkPosition[l], q = fb.landmarkPosition[l];
      tip = Math.max(tip, Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
    }
  }
  return { joint, tip };
}

const copy = (p: Project) => parseProject(serializeProject(p));
const TOL_JOINT = (0.2 * Math.PI) / 180, TOL_TIP = 0.0005;

describe("Simplify keys on the example signs (default tolerance 0.5 mm, 0.2°)", () => {
  for (const name of ["father", "mother", "thank-you", "idea", "food", "clothes"]) {
    it(`${name}: fewer or as many keys, every frame within the tolerance`, () => {
      const project = parseProject(readFileSync(new URL(`../examples/signs/${name}.json`, import.meta.url), "utf8"));
      const original = copy(project);
      const r = simplifyKeys(project.animation, project.fps);
      const d = difference(project.model, original.animation, project.animation, project.fps);
      figures.push(`${name}: ${r.before} → ${r.after} keys; reached ${(r.error.fingertipMetres * 1000).toFixed(3)} mm, ${((r.error.jointRadians * 180) / Math.PI).toFixed(3)}°`);
      expect(r.after).toBeLessThanOrEqual(r.before);
      expect(allKeys(project.animation).length).toBe(r.after);
      expect(d.tip).toBeLessThanOrEqual(TOL_TIP);
      expect(d.joint).toBeLessThanOrEqual(TOL_JOINT);
      expect(Math.abs(d.tip - r.error.fingertipMetres)).toBeLessThan(1e-12);
    });
  }
});

describe("Simplify keys on an imported capture (Mixamo A-pose, 90 frames)", () => {
  const model = createBodyModel();
  const convention = conventions.find((c) => c.name === "Mixamo (mixamorig:)")!;
  const clip = smoothClip(model, 5, 90);
  const imported = importBvh(model, parseBvh(conventionBvh(model, convention, clip, 3)));
  const project = projectFromClip(imported.clip, model.stature);
  const original = copy(project);
  const r = simplifyKeys(project.animation, project.fps);

  it("keeps the motion within 0.5 mm and 0.2° at every frame with far fewer keys", () => {
    const d = difference(model, original.animation, project.animation, project.fps);
    figures.push(`imported capture (90 frames, Mixamo): ${r.before} → ${r.after} keys (${r.pathSegments} path segments); reached ${(r.error.fingertipMetres * 1000).toFixed(3)} mm, ${((r.error.jointRadians * 180) / Math.PI).toFixed(3)}°`);
    expect(r.before).toBe(5 * 90);
    expect(r.after).toBeLessThan(r.before / 4);
    expect(d.tip).toBeLessThanOrEqual(TOL_TIP);
    expect(d.joint).toBeLessThanOrEqual(TOL_JOINT);
  });

  it("still round-trips: saved and loaded, and exported to BVH and imported, it gives the same frames", () => {
    const reloaded = copy(project);
    expect(allKeys(reloaded.animation).length).toBe(r.after);
    const same = difference(model, project.animation, reloaded.animation, project.fps);
    expect(same.joint).toBeLessThan(1e-9);
    const sampled = clipFromProject(project);
    const back = importBvh(model, parseBvh(exportBvh(model, sampled)));
    const fk = createFkData(model);
    let worst = 0;
    back.clip.frames.forEach((pose, f) => {
      const q = quat(), p = quat();
      for (const j of model.joints) worst = Math.max(worst, angleBetweenQuat(jointRotation(q, j, pose.angles), jointRotation(p, j, sampled.frames[f].angles)));
      forwardKinematics(model, pose, fk);
    });
    expect(worst).toBeLessThan(1e-6);
  });
});

describe("Simplify keys: the tolerance holds at every frame", () => {
  const model = createBodyModel();
  it("for random smooth motions and tolerances (seed 1515, 6 runs)", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 1e6 }), fc.integer({ min: 20, max: 50 }), fc.double({ min: 0.0002, max: 0.003, noNaN: true }), fc.double({ min: 0.001, max: 0.01, noNaN: true }), (seed, frames, tip, joint) => {
        const project = projectFromClip(smoothClip(model, seed, frames), model.stature);
        const original = copy(project);
        const r = simplifyKeys(project.animation, project.fps, { fingertipMetres: tip, jointRadians: joint });
        const d = difference(model, original.animation, project.animation, project.fps);
        expect(d.tip).toBeLessThanOrEqual(tip);
        expect(d.joint).toBeLessThanOrEqual(joint);
        expect(r.error.fingertipMetres).toBeLessThanOrEqual(tip);
        expect(r.after).toBeLessThan(r.before);
      }),
      { seed: 1515, numRuns: 6 },
    );
  });

  it("refuses a bad tolerance, naming the field", () => {
    const project = projectFromClip(smoothClip(model, 1, 5), model.stature);
    expect(() => simplifyKeys(project.animation, 30, { jointRadians: -1 })).toThrow(/^tolerance.jointRadians: /);
    expect(() => simplifyKeys(project.animation, 30, { fingertipMetres: Number.NaN })).toThrow(/^tolerance.fingertipMetres: /);
  });
});

afterAll(() => console.log(figures.join("\n")));
