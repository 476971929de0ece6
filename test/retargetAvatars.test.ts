// The six signs retargeted onto the avatar issue's test avatars (made by code, read by readAvatar).
import { readFileSync } from "node:fs";
import { beforeAll, describe, expect, it } from "vitest";
import { type BodyModel, type FkData, createArticulator, createFkData, createPose, distance3, forwardKinematics, rotateVec3 } from "../src/core/index.ts";
import { type Key, activeContactKey, animationDuration, createContact, createEvaluator, evaluate } from "../src/animation/index.ts";
import { readAvatar } from "../src/formats/avatar/avatarFile.ts";
import { type Project, parseProject } from "../src/formats/projectDocument.ts";
import { retargetProject } from "../src/formats/retargetProject.ts";
import { skinGoal, skinGoalOn } from "./support/skinGoal.ts";
import { AVATAR_FIXTURES, type AvatarFixtureKey, writeAvatarFile } from "./fixtures/avatars.ts";

const SIGNS = ["food", "idea", "clothes", "mother", "father", "thank-you"];
const FPS = 120;
const models = new Map<AvatarFixtureKey, BodyModel>();

beforeAll(async () => {
  for (const key of Object.keys(AVATAR_FIXTURES) as AvatarFixtureKey[]) {
    const fixture = AVATAR_FIXTURES[key];
    const file = await readAvatar(await writeAvatarFile(fixture), `${fixture.name}.${fixture.format === "glb" ? "glb" : "vrm"}`);
    models.set(key, file.avatar.model);
  }
}, 120_000);

function sign(name: string): Project {
  return parseProject(readFileSync(new URL(`../examples/signs/${name}.json`, import.meta.url), "utf8"));
}

function pointAt(fk: FkData, joint: number, offset: Float64Array): Float64Array {
  const out = new Float64Array(3);
  rotateVec3(out, fk.worldRotation[joint], offset);
  for (let c = 0; c < 3; c++) out[c] += fk.worldPosition[joint][c];
  return out;
}

/** Largest articulator-to-contact distance (m) over the frames where a contact is active, by FK on the avatar's model. */
function contactError(project: Project): { worst: number; frames: number } {
  const { model, animation } = project;
  const ev = createEvaluator(model), pose = createPose(model), fk = createFkData(model);
  const end = animationDuration(animation);
  const times = Array.from({ length: Math.round(end * FPS) + 1 }, (_, i) => Math.min(end, i / FPS));
  for (const track of ["leftArm", "rightArm"] as const) for (const k of animation.tracks[track].keys) times.push(k.time);
  let worst = 0, frames = 0;
  for (const t of times) {
    evaluate(animation, t, pose, ev);
    forwardKinematics(model, pose, fk);
    for (const track of ["leftArm", "rightArm"] as const) {
      const key: Key | null = activeContactKey(animation.tracks[track].keys, t);
      if (!key) continue;
      const c = key.arm!.contact!, a = key.arm!.articulator;
      const li = c.landmark === undefined ? undefined : model.landmarkIndex.get(c.landmark);
      const ai = a.landmark === undefined ? undefined : model.landmarkIndex.get(a.landmark);
      const art = ai === undefined ? pointAt(fk, a.joint, a.offset) : fk.landmarkPosition[ai];
      // On the skin (the evaluator's default): the contact as that landmark of this model, through contactTarget.
      const own = c.landmark === undefined ? c : createContact(model, { landmark: c.landmark }, "contact", track === "leftArm" ? "left" : "right");
      worst = Math.max(worst, distance3(art, li === undefined ? skinGoal(model, pose, c, a) : skinGoal(model, pose, own, a)));
      frames++;
    }
  }
  return { worst, frames };
}

describe("retarget onto the test avatars", () => {
  for (const key of Object.keys(AVATAR_FIXTURES) as AvatarFixtureKey[]) {
    it(`${AVATAR_FIXTURES[key].name}: the six signs keep every contact within 1 mm of its landmark at every active frame (FK on the avatar's model, ${FPS} fps)`, () => {
      const model = models.get(key)!;
      for (const name of SIGNS) {
        const { project, report } = retargetProject(sign(name), model);
        const { worst, frames } = contactError(project);
        expect(frames, name).toBeGreaterThan(0);
        // Measured: at most 2.96e-5 m (THANK-YOU on the VRM 0.x and no-fingers avatars; IDEA 5e-9,
        // the rest below 1e-9): with skin contacts and avoidance both on, a contact frame is a fixed
        // point of the elevation choice and the skin target, capped at 10 passes (evaluator.ts).
        // The bound is 1 mm.
        expect(worst, `${name}: ${report.needsLook.join(",")}`).toBeLessThan(3e-5);
      }
    });
  }

  it("FOOD on the child and the tall avatar still taps the lips twice, ≈0.4 s apart", () => {
    for (const key of ["child", "tall"] as const) {
      const { project } = retargetProject(sign("food"), models.get(key)!);
      const { model, animation } = project;
      const ev = createEvaluator(model), pose = createPose(model), fk = createFkData(model);
      const tips = ["rightIndexTip", "rightMiddleTip"].map((n) => model.landmarkIndex.get(n)!);
      const end = animationDuration(animation);
      const on: number[] = [];
      for (let i = 0; i <= Math.round(end * FPS); i++) {
        evaluate(animation, i / FPS, pose, ev);
        forwardKinematics(model, pose, fk);
        if (Math.min(...tips.map((l) => distance3(fk.landmarkPosition[l], skinGoalOn(model, pose, "mouth", createArticulator(model, "right", model.landmarks[l].name))))) < 0.01) on.push(i);
      }
      const touches: number[][] = [];
      for (const f of on) {
        if (touches.length > 0 && touches[touches.length - 1].at(-1) === f - 1) touches[touches.length - 1].push(f);
        else touches.push([f]);
      }
      expect(touches.length, key).toBe(2);
      const mid = (t: number[]) => (t[0] + t[t.length - 1]) / 2 / FPS;
      expect(mid(touches[1]) - mid(touches[0])).toBeCloseTo(0.4, 1);
    }
  });

  it("what an avatar lacks is in the report: the fingerless avatar's finger bones and collars, the VRM 0.x avatar's upperChest under CLOTHES's chest contacts", () => {
    const noFingers = retargetProject(sign("food"), models.get("noFingers")!).report;
    const lacking = new Set(noFingers.missing.filter((m) => m.field === "model").map((m) => m.name));
    for (const b of ["rightIndexProximal", "rightThumbDistal", "leftLittleDistal", "rightShoulder"]) expect(lacking.has(b), b).toBe(true);
    expect(noFingers.missing.some((m) => m.field === "ik.articulator" && m.what === "bone")).toBe(true);
    const vrm0 = retargetProject(sign("clothes"), models.get("vrm0")!).report;
    const chest = vrm0.missing.filter((m) => m.field === "ik.contact" && m.name === "upperChest");
    expect(chest.length).toBe(8);
    expect(chest[0].action).toMatch(/rides rigidly on chest/);
    for (const m of chest) expect(vrm0.needsLook).toContain(m.key);
  });

  it("CLOTHES on every avatar: each thumb brushes its own side of the chest (left thumb at +x, right at −x of the sternum, at every contact key)", () => {
    for (const key of Object.keys(AVATAR_FIXTURES) as AvatarFixtureKey[]) {
      const { project } = retargetProject(sign("clothes"), models.get(key)!);
      const { model, animation } = project;
      const ev = createEvaluator(model), pose = createPose(model), fk = createFkData(model);
      const sternum = model.landmarkIndex.get("sternum")!;
      for (const side of ["left", "right"] as const) {
        const tip = model.landmarkIndex.get(`${side}ThumbTip`)!;
        for (const k of animation.tracks[`${side}Arm`].keys.filter((x) => x.arm!.contact)) {
          evaluate(animation, k.time, pose, ev);
          forwardKinematics(model, pose, fk);
          const dx = fk.landmarkPosition[tip][0] - fk.landmarkPosition[sternum][0];
          expect(side === "left" ? dx : -dx, `${key} ${side} ${k.id}`).toBeGreaterThan(0.03);
        }
      }
    }
  });
});
