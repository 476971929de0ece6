import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { type FkData, type Pose, clonePose, createArticulator, createFkData, createPose, distance3, forwardKinematics } from "../src/core/index.ts";
import { animationDuration, createContact, createEvaluator, evaluate } from "../src/animation/index.ts";
import { contactTarget } from "../src/animation/skinContact.ts";
import { type Project, parseProject, serializeProject } from "../src/formats/projectDocument.ts";
import { buildSigns } from "../scripts/make-examples.ts";
import { createFaceSampler } from "../src/formats/sampleFace.ts";
import { getAngle } from "../src/core/index.ts";

const FPS = 120;

interface Sampled {
  project: Project;
  times: number[];
  /** Landmark positions per frame, by name. */
  at: (frame: number, landmark: string) => Float64Array;
  /**
   * How far the right hand's articulator landmark `tip` is from its skin target on `landmark` at a
   * frame (`contactTarget`: contacts put the tip's skin on the body — 0 off the landmark end-on, up
   * to the finger's radius across). Metres.
   */
  skinGap: (frame: number, tip: string, landmark: string) => number;
}

function sample(name: string): Sampled {
  const project = parseProject(readFileSync(new URL(`../examples/signs/${name}.json`, import.meta.url), "utf8"));
  const { model, animation } = project;
  const evaluator = createEvaluator(model);
  const pose = createPose(model);
  const fk: FkData = createFkData(model);
  const frames: Float64Array[][] = [];
  const poses: Pose[] = [];
  const times: number[] = [];
  const end = animationDuration(animation);
  for (let i = 0; i <= Math.round(end * FPS); i++) {
    const t = Math.min(end, i / FPS);
    evaluate(animation, t, pose, evaluator);
    expect(evaluator.status.left).not.toBe("unreachable");
    expect(evaluator.status.right).not.toBe("unreachable");
    forwardKinematics(model, pose, fk);
    frames.push(fk.landmarkPosition.map((p) => p.slice()));
    poses.push(clonePose(pose));
    times.push(t);
  }
  const at = (f: number, l: string) => frames[f][model.landmarkIndex.get(l)!];
  const goal = new Float64Array(3);
  const skinGap = (f: number, tip: string, l: string) =>
    distance3(at(f, tip), contactTarget(model, poses[f], fk, createContact(model, { landmark: l }), createArticulator(model, "right", tip), goal));
  return { project, times, at, skinGap };
}

function expectSameJson(a: unknown, b: unknown, where: string): void {
  if (typeof a === "number" && typeof b === "number") {
    expect(Math.abs(a - b), where).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(b)));
  } else if (a !== null && b !== null && typeof a === "object" && typeof b === "object") {
    expect(Object.keys(a), where).toEqual(Object.keys(b));
    for (const k of Object.keys(a)) expectSameJson((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k], `${where}.${k}`);
  } else {
    expect(a, where).toEqual(b);
  }
}

/** Runs of consecutive frames where `inside` holds: [first, last] frame indices. */
function episodes(count: number, inside: (frame: number) => boolean): [number, number][] {
  const out: [number, number][] = [];
  for (let f = 0; f < count; f++) {
    if (!inside(f)) continue;
    if (out.length > 0 && out[out.length - 1][1] === f - 1) out[out.length - 1][1] = f;
    else out.push([f, f]);
  }
  return out;
}

function expectTaps(name: string, articulators: string[], target: string) {
  const s = sample(name);
  const gap = (f: number) => Math.min(...articulators.map((a) => s.skinGap(f, a, target)));
  const touches = episodes(s.times.length, (f) => gap(f) < 0.01);
  expect(touches.length).toBe(2);
  // Apart between the taps, and the taps ≈0.4 s apart.
  const between = Math.max(...Array.from({ length: touches[1][0] - touches[0][1] }, (_, k) => gap(touches[0][1] + k)));
  expect(between).toBeGreaterThan(0.03);
  const mid = (e: [number, number]) => (s.times[e[0]] + s.times[e[1]]) / 2;
  expect(mid(touches[1]) - mid(touches[0])).toBeCloseTo(0.4, 1);
}

describe("sign examples, checked by their contacts", () => {
  it("the committed files are what scripts/make-examples.ts makes (numbers within 1e-9)", () => {
    const signs = buildSigns();
    expect(signs.map((s) => s.name)).toEqual(["food", "idea", "clothes", "mother", "father", "thank-you", "yes-no-question", "wh-question"]);
    for (const { name, project } of signs) {
      const made = JSON.parse(serializeProject(project));
      const committed = JSON.parse(readFileSync(new URL(`../examples/signs/${name}.json`, import.meta.url), "utf8"));
      // Exact up to rounding: a core change that moves the last digits must not fail this.
      expectSameJson(made, committed, name);
    }
  });

  it("FOOD: the flat-O fingertips come within 1 cm of the mouth twice, ≈0.4 s a tap", () => {
    expectTaps("food", ["rightIndexTip", "rightMiddleTip"], "mouth");
  });

  it("MOTHER: the thumb tip of the 5 hand taps the chin twice", () => {
    expectTaps("mother", ["rightThumbTip"], "chin");
  });

  it("FATHER: the thumb tip of the 5 hand taps the forehead twice", () => {
    expectTaps("father", ["rightThumbTip"], "forehead");
  });

  it("IDEA: the little fingertip starts at the side of the forehead and moves forward and up, ≈0.7 s", () => {
    const s = sample("idea");
    const last = s.times.length - 1;
    expect(s.skinGap(0, "rightLittleTip", "rightTemple")).toBeLessThan(0.01);
    const start = s.at(0, "rightLittleTip"), end = s.at(last, "rightLittleTip");
    expect(end[2] - start[2]).toBeGreaterThan(0.1);
    expect(end[1] - start[1]).toBeGreaterThan(0.05);
    expect(s.times[last]).toBeCloseTo(0.7, 1);
  });

  it("CLOTHES: both thumb tips stay within 2 cm of the upper chest while moving down, twice", () => {
    const s = sample("clothes");
    /** Distance of a point from the chest's front plane (through both upper-chest landmarks and the sternum). */
    const offChest = (f: number, p: Float64Array) => {
      const a = s.at(f, "rightUpperChest"), b = s.at(f, "leftUpperChest"), c = s.at(f, "sternum");
      const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
      const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
      const len = Math.hypot(n[0], n[1], n[2]);
      return Math.abs(((p[0] - a[0]) * n[0] + (p[1] - a[1]) * n[1] + (p[2] - a[2]) * n[2]) / len);
    };
    const onChest = (f: number, thumb: string) => {
      const p = s.at(f, thumb), sternum = s.at(f, "sternum");
      return offChest(f, p) < 0.02 && Math.abs(p[0] - sternum[0]) < 0.16 && Math.abs(p[1] - sternum[1]) < 0.1;
    };
    const brushes = episodes(s.times.length, (f) => onChest(f, "rightThumbTip") && onChest(f, "leftThumbTip"));
    expect(brushes.length).toBe(2);
    // Each brush moves down the chest steadily to its lowest point (the lift may begin on the chest).
    for (const [first, last] of brushes) {
      for (const thumb of ["rightThumbTip", "leftThumbTip"]) {
        let lowest = first;
        for (let f = first; f <= last; f++) if (s.at(f, thumb)[1] < s.at(lowest, thumb)[1]) lowest = f;
        expect(s.at(first, thumb)[1] - s.at(lowest, thumb)[1]).toBeGreaterThan(0.05);
        for (let f = first + 1; f <= lowest; f++) expect(s.at(f, thumb)[1]).toBeLessThanOrEqual(s.at(f - 1, thumb)[1] + 1e-9);
      }
    }
    expect(s.times.at(-1)).toBeCloseTo(1.1, 1);
  });

  it("THANK-YOU: the flat hand's fingertips start at the chin and move forward and down", () => {
    const s = sample("thank-you");
    const last = s.times.length - 1;
    expect(s.skinGap(0, "rightMiddleTip", "chin")).toBeLessThan(0.01);
    const start = s.at(0, "rightMiddleTip"), end = s.at(last, "rightMiddleTip");
    expect(end[2] - start[2]).toBeGreaterThan(0.15);
    expect(start[1] - end[1]).toBeGreaterThan(0.05);
  });
});

describe("sign examples with non-manual markers, checked by their face and head", () => {
  /** Frames of `name` at FPS up to `end` seconds: each expression weight, the neck and head angles (degrees), landmarks. */
  function faceFrames(name: string, end: number) {
    const s = sample(name);
    const face = createFaceSampler(s.project);
    const ev = createEvaluator(s.project.model);
    const pose = createPose(s.project.model);
    const m = s.project.model;
    return Array.from({ length: Math.round(end * FPS) + 1 }, (_, i) => {
      const t = i / FPS;
      evaluate(s.project.animation, t, pose, ev);
      const g = (joint: "neck" | "head", dof: "flexion" | "lateralBend") => (getAngle(m, pose, joint, dof) * 180) / Math.PI;
      return { t, w: face(t).expressions, neckFlex: g("neck", "flexion"), headBend: g("head", "lateralBend"), s, i };
    });
  }

  it("FOOD: the mouth opens as the hand arrives — rising on each approach, ≥ 0.5 open whenever the fingertips are at the lips, ≤ 0.15 when away", () => {
    const s = sample("food");
    const frames = faceFrames("food", 0.8);
    const gap = (f: number) => Math.min(s.skinGap(f, "rightIndexTip", "mouth"), s.skinGap(f, "rightMiddleTip", "mouth"));
    let touching = 0;
    for (const f of frames) {
      if (f.i < s.times.length && gap(f.i) < 0.01) {
        touching++;
        expect(f.w.mouthOpen, `t=${f.t}`).toBeGreaterThanOrEqual(0.5);
      }
    }
    expect(touching).toBeGreaterThan(10);
    for (const t of [0, 0.4, 0.8]) expect(frames[Math.round(t * FPS)].w.mouthOpen).toBeLessThanOrEqual(0.15);
    // Approaching (0 → 0.2 s and 0.4 → 0.6 s): the mouth only opens wider.
    for (const [a, b] of [[0, 0.2], [0.4, 0.6]]) {
      for (let i = Math.round(a * FPS) + 1; i <= Math.round(b * FPS); i++) expect(frames[i].w.mouthOpen).toBeGreaterThanOrEqual(frames[i - 1].w.mouthOpen);
    }
  });

  it("yes/no question: brows raised and head forward from the first sign to the end of the held last sign; neutral outside", () => {
    const frames = faceFrames("yes-no-question", 1.6);
    const inside = frames.filter((f) => f.t >= 0.15 && f.t <= 1.3);
    for (const f of inside) {
      expect(f.w.browRaise, `t=${f.t}`).toBe(1);
      expect(f.w.eyeWide).toBe(0.5);
      expect(f.neckFlex, `t=${f.t}`).toBeCloseTo(8, 6);
    }
    expect(frames[0].w.browRaise).toBe(0);
    expect(frames[0].neckFlex).toBeCloseTo(0, 9);
    const after = frames.find((f) => f.t >= 1.45)!;
    expect(after.w.browRaise).toBe(0);
    expect(after.neckFlex).toBeCloseTo(0, 9);
    // The last sign is held: the hand does not move from 1.0 s to 1.3 s.
    const s = frames[0].s;
    const held = s.at(Math.round(1.0 * FPS), "rightMiddleTip");
    for (let i = Math.round(1.0 * FPS); i <= Math.round(1.3 * FPS); i++) expect(distance3(s.at(i, "rightMiddleTip"), held)).toBeLessThan(1e-9);
  });

  it("wh-question: brows furrowed (knit and lowered) and the head tilted across the question, no brow raise", () => {
    const frames = faceFrames("wh-question", 1.2);
    for (const f of frames.filter((f) => f.t >= 0.15 && f.t <= 1.0)) {
      expect(f.w.browKnit, `t=${f.t}`).toBe(1);
      expect(f.w.browLower).toBe(0.7);
      expect(f.headBend).toBeCloseTo(5, 6);
    }
    expect(frames[0].w.browKnit).toBe(0);
    expect(Object.keys(frames[0].w)).not.toContain("browRaise");
    expectTaps("wh-question", ["rightThumbTip"], "chin");
  });
});
