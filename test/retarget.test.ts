import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { type BodyModel, type FkData, createBodyModel, createArticulator, createFkData, createPose, distance3, forwardKinematics, rotateVec3 } from "../src/core/index.ts";
import { type Key, activeContactKey, animationDuration, createContact, createEvaluator, evaluate } from "../src/animation/index.ts";
import { type Project, parseProject, serializeProject } from "../src/formats/projectDocument.ts";
import { retargetProject } from "../src/formats/retargetProject.ts";
import { skinGoal, skinGoalOn } from "./support/skinGoal.ts";
import { retargetTargets } from "./support/retargetTargets.ts";

const SIGNS = ["food", "idea", "clothes", "mother", "father", "thank-you"];
const FPS = 120;

function sign(name: string): Project {
  return parseProject(readFileSync(new URL(`../examples/signs/${name}.json`, import.meta.url), "utf8"));
}

/** World position of a point of a joint, from FK (not from the evaluator's contact code). */
function pointAt(fk: FkData, joint: number, offset: Float64Array): Float64Array {
  const out = new Float64Array(3);
  rotateVec3(out, fk.worldRotation[joint], offset);
  for (let c = 0; c < 3; c++) out[c] += fk.worldPosition[joint][c];
  return out;
}

/** Frame times at `FPS` and every key time. */
function times(project: Project): number[] {
  const end = animationDuration(project.animation);
  const out = Array.from({ length: Math.round(end * FPS) + 1 }, (_, i) => Math.min(end, i / FPS));
  for (const track of ["leftArm", "rightArm"] as const) for (const k of project.animation.tracks[track].keys) out.push(k.time);
  return out.sort((a, b) => a - b);
}

/** Largest distance (m) between an arm's articulator and its active contact, by FK of the evaluated pose, and how many frames had one. */
function contactError(project: Project): { worst: number; frames: number } {
  const { model, animation } = project;
  const ev = createEvaluator(model), pose = createPose(model), fk = createFkData(model);
  let worst = 0, frames = 0;
  for (const t of times(project)) {
    evaluate(animation, t, pose, ev);
    forwardKinematics(model, pose, fk);
    for (const track of ["leftArm", "rightArm"] as const) {
      const key: Key | null = activeContactKey(animation.tracks[track].keys, t);
      if (!key) continue;
      const c = key.arm!.contact!;
      // A landmark contact is measured against the model's own landmark, independently of the contact's copy of it.
      const li = c.landmark === undefined ? undefined : model.landmarkIndex.get(c.landmark);
      const a = key.arm!.articulator;
      const art = a.landmark === undefined ? pointAt(fk, a.joint, a.offset) : fk.landmarkPosition[model.landmarkIndex.get(a.landmark)!];
      // On the skin (the evaluator's default): the contact as that landmark of this model, through contactTarget.
      const own = c.landmark === undefined ? c : createContact(model, { landmark: c.landmark }, "contact", track === "leftArm" ? "left" : "right");
      worst = Math.max(worst, distance3(art, li === undefined ? skinGoal(model, pose, c, a) : skinGoal(model, pose, own, a)));
      frames++;
    }
  }
  return { worst, frames };
}

describe("retarget by contacts: the six signs on other proportions", () => {
  for (const target of retargetTargets()) {
    for (const name of SIGNS) {
      it(`${name} on ${target.name}: every contact within 2e-8 m of its skin target at every frame where it is active (FK on the target, ${FPS} fps and key times)`, () => {
        const source = sign(name);
        const { project, report } = retargetProject(source, target.model);
        expect(project.model).toBe(target.model);
        const { worst, frames } = contactError(project);
        expect(frames).toBeGreaterThan(0);
        // Measured: at most 1.85e-8 m over all signs and targets (THANK-YOU on wide shoulders). With
        // skin contacts and avoidance both on, a contact frame is a fixed point of the elevation
        // choice and the orientation-dependent skin target, capped at 10 passes (evaluator.ts).
        expect(worst).toBeLessThan(2e-8);
        // The report plays the contacts as the evaluator does: measured at most 1.85e-5 mm.
        expect(report.worstMm).toBeLessThan(2e-5);
        for (const c of report.contacts) expect(c.afterMm).toBeLessThan(2e-5);
        expect(report.missing).toEqual([]);
      });
    }
  }

  it("the joint-space copy alone misses the contacts (what the new solve repairs): ≥ 5 mm on every target", () => {
    for (const target of retargetTargets()) {
      for (const name of SIGNS) {
        const { report } = retargetProject(sign(name), target.model);
        const before = Math.min(...report.contacts.map((c) => c.beforeMm));
        expect(before, `${name} on ${target.name}`).toBeGreaterThan(5);
      }
    }
  });

  it("FOOD on the child and the tall figure still taps the lips twice, ≈0.4 s apart (fingertips within 1 cm of the mouth)", () => {
    for (const target of retargetTargets().slice(0, 2)) {
      const { project } = retargetProject(sign("food"), target.model);
      const { model, animation } = project;
      const ev = createEvaluator(model), pose = createPose(model), fk = createFkData(model);
      const tips = ["rightIndexTip", "rightMiddleTip"].map((n) => model.landmarkIndex.get(n)!);
      const end = animationDuration(animation);
      const touching: boolean[] = [];
      const ts: number[] = [];
      for (let i = 0; i <= Math.round(end * FPS); i++) {
        const t = Math.min(end, i / FPS);
        evaluate(animation, t, pose, ev);
        forwardKinematics(model, pose, fk);
        touching.push(Math.min(...tips.map((l) => distance3(fk.landmarkPosition[l], skinGoalOn(model, pose, "mouth", createArticulator(model, "right", model.landmarks[l].name))))) < 0.01);
        ts.push(t);
      }
      const touches: [number, number][] = [];
      touching.forEach((on, f) => {
        if (!on) return;
        if (touches.length > 0 && touches[touches.length - 1][1] === f - 1) touches[touches.length - 1][1] = f;
        else touches.push([f, f]);
      });
      expect(touches.length, target.name).toBe(2);
      const mid = (e: [number, number]) => (ts[e[0]] + ts[e[1]]) / 2;
      expect(mid(touches[1]) - mid(touches[0])).toBeCloseTo(0.4, 1);
    }
  });

  it("a path keeps its shape relative to the body: IDEA's and CLOTHES's path segments within 5 mm of the source path carried onto the new body", () => {
    for (const target of retargetTargets()) {
      for (const name of ["idea", "clothes"]) {
        const { report } = retargetProject(sign(name), target.model);
        const paths = report.segments.filter((s) => s.mode === "path");
        expect(paths.length).toBeGreaterThan(0);
        // Measured: at most 2.9 mm (IDEA on the child: its path runs from a contact to a free key, with two anchors).
        for (const s of paths) expect(s.afterMm, `${name} ${s.from}→${s.to} on ${target.name}`).toBeLessThan(5);
        expect(Math.max(...paths.map((s) => s.beforeMm))).toBeGreaterThan(50);
      }
    }
  });

  it("the retargeted project saves with its proportions and reads back to the same poses (1e-9 rad)", () => {
    const target = retargetTargets()[0];
    const { project } = retargetProject(sign("clothes"), target.model);
    const again = parseProject(serializeProject(project));
    expect(again.model.joints.map((j) => Array.from(j.offset))).toEqual(project.model.joints.map((j) => Array.from(j.offset)));
    const ev1 = createEvaluator(project.model), ev2 = createEvaluator(again.model);
    const p1 = createPose(project.model), p2 = createPose(again.model);
    for (let t = 0; t <= 1.1; t += 0.05) {
      evaluate(project.animation, t, p1, ev1);
      evaluate(again.animation, t, p2, ev2);
      for (let i = 0; i < p1.angles.length; i++) expect(Math.abs(p1.angles[i] - p2.angles[i])).toBeLessThan(1e-9);
    }
  });

  it("retargeting onto the same model changes nothing: every key error 0 before and after, poses equal (1e-12 rad)", () => {
    const source = sign("idea");
    const { project, report } = retargetProject(source, source.model);
    for (const k of report.keys) {
      expect(k.beforeMm).toBeLessThan(1e-9);
      expect(k.afterMm).toBeLessThan(1e-9);
    }
    expect(report.needsLook).toEqual([]);
    const ev1 = createEvaluator(source.model), ev2 = createEvaluator(project.model);
    const p1 = createPose(source.model), p2 = createPose(project.model);
    for (let t = 0; t <= 0.7; t += 0.05) {
      evaluate(source.animation, t, p1, ev1);
      evaluate(project.animation, t, p2, ev2);
      for (let i = 0; i < p1.angles.length; i++) expect(Math.abs(p1.angles[i] - p2.angles[i])).toBeLessThan(1e-12);
    }
  });
});

/** `model` without the named landmarks (as an avatar whose mesh gave no mouth would be). */
function withoutLandmarks(model: BodyModel, names: string[]): BodyModel {
  const landmarks = model.landmarks.filter((l) => !names.includes(l.name)).map((l, index) => ({ ...l, index }));
  const landmarkIndex = new Map(landmarks.map((l) => [l.name, l.index]));
  for (const l of landmarks) (l as { mirror: number }).mirror = landmarkIndex.get(model.landmarks[model.landmarkIndex.get(l.name)!].name) ?? l.index;
  return { ...model, landmarks, landmarkIndex };
}

describe("retarget: what the new model lacks is reported, nothing dropped", () => {
  it("a target without the mouth landmark: FOOD's contact keys keep a contact beside the nearest head landmark, listed under missing and needing a look", () => {
    const target = withoutLandmarks(createBodyModel({ stature: 1.5 }), ["mouth"]);
    const { project, report } = retargetProject(sign("food"), target);
    const contactKeys = project.animation.tracks.rightArm.keys.filter((k) => k.arm!.contact);
    expect(contactKeys.length).toBe(2);
    const missing = report.missing.filter((m) => m.name === "mouth");
    expect(missing.map((m) => m.key).sort()).toEqual(contactKeys.map((k) => k.id).sort());
    expect(missing.every((m) => m.what === "landmark" && m.field === "ik.contact" && /beside \w+ on head/.test(m.action))).toBe(true);
    for (const k of contactKeys) {
      expect(report.needsLook).toContain(k.id);
      expect(k.arm!.contact!.landmark).toBeUndefined();
    }
    // Still solved onto that point.
    expect(contactError(project).worst).toBeLessThan(1e-9);
  });

  it("a target without the articulator's landmark (rightThumbTip): MOTHER is carried with the point on the thumb, reported", () => {
    const target = withoutLandmarks(createBodyModel({ stature: 1.6 }), ["rightThumbTip"]);
    const { report } = retargetProject(sign("mother"), target);
    const missing = report.missing.filter((m) => m.name === "rightThumbTip");
    expect(missing.length).toBe(sign("mother").animation.tracks.rightArm.keys.length);
    expect(missing.every((m) => m.field === "ik.articulator")).toBe(true);
    for (const c of report.contacts) expect(c.afterMm).toBeLessThan(1e-6);
  });
});
