// Contacts on the other hand: the dominant index on the base hand's palm, two hands meeting.
import { describe, expect, it } from "vitest";
import { type Side, createArmChain, createArmIk, createArticulator, createBodyModel, createFkData, createPose, distance3, forwardKinematics, setAngle, solveArm } from "../src/core/index.ts";
import { createContact, createEvaluator, evaluate, keyPose } from "../src/animation/index.ts";
import { contactTarget } from "../src/animation/skinContact.ts";
import { DocumentError } from "../src/formats/documentError.ts";
import { type Project, createProject, parseProject, projectToJson, serializeProject } from "../src/formats/projectDocument.ts";
import { retargetProject } from "../src/formats/retargetProject.ts";
import { createAppDocument } from "../src/app/state/appDocument.ts";
import { DocumentStore } from "../src/app/state/documentStore.ts";
import { bindTarget } from "../src/app/state/ikEdits.ts";
import { Rig } from "../src/app/state/rig.ts";
import { addKeyEdit } from "../src/app/timeline/timelineEdits.ts";
import { retargetTargets } from "./support/retargetTargets.ts";

const deg = Math.PI / 180;

/** The left (base) hand moves on a path in front of the body; the right index tip is pinned to its palm throughout. */
function palmProject(base: Side = "left"): Project {
  const dom: Side = base === "left" ? "right" : "left";
  const sx = base === "left" ? 1 : -1;
  const project = createProject();
  const { model, animation } = project;
  const fk = createFkData(model);
  const pose = createPose(model);
  for (const side of ["left", "right"] as const) {
    setAngle(model, pose, `${side}UpperArm`, "swingUp", -62 * deg);
    setAngle(model, pose, `${side}UpperArm`, "swingForward", 18 * deg);
    setAngle(model, pose, `${side}LowerArm`, "flexion", 75 * deg);
  }
  const left = createArmChain(model, base);
  const leftIk = createArmIk(base, createArticulator(model, base, `${base}Palm`));
  const palm = createContact(model, { landmark: `${base}Palm` }, "contact", dom);
  const tip = createArticulator(model, dom, `${dom}IndexTip`);
  const places = [[0.12, 1.05, 0.3], [0.05, 1.2, 0.35], [0.15, 1.15, 0.25]];
  places.forEach((p, i) => {
    forwardKinematics(model, pose, fk);
    leftIk.target.set([sx * p[0], p[1], p[2]]);
    leftIk.elevation = 0.2;
    leftIk.wrist.set([-80 * deg, 0, 0]);
    solveArm(model, left, pose, fk, leftIk);
    expect(leftIk.status).toBe("ok");
    keyPose(animation, {
      part: "body",
      time: i * 0.5,
      pose,
      arms: { [base]: { articulator: leftIk.articulator }, [dom]: { articulator: tip, contact: palm } },
      interpolation: { [`${base}Arm`]: { mode: "path", curve: "spline" } },
    });
  });
  return project;
}

/**
 * The worst distance of the dominant index tip from its skin target on the base palm (`contactTarget`:
 * the palm landmark moved along the palm capsule's normal by the tip's skin offset, 0 end-on, the
 * finger's radius across) at the played pose, over a second at 120 fps; and how far the palm travels.
 */
function worstOnPalm(project: Project, base: Side = "left"): { worst: number; travel: number } {
  const dom: Side = base === "left" ? "right" : "left";
  const { model, animation } = project;
  const ev = createEvaluator(model), pose = createPose(model), fk = createFkData(model);
  const contact = createContact(model, { landmark: `${base}Palm` }, "contact", dom);
  const articulator = createArticulator(model, dom, `${dom}IndexTip`);
  const goal = new Float64Array(3);
  const tip = model.landmarkIndex.get(`${dom}IndexTip`)!, palm = model.landmarkIndex.get(`${base}Palm`)!;
  let worst = 0;
  let first: Float64Array | null = null;
  let travel = 0;
  for (let f = 0; f <= 120; f++) {
    evaluate(animation, f / 120, pose, ev);
    expect(ev.status[dom]).toBe("ok");
    contactTarget(model, pose, fk, contact, articulator, goal);
    forwardKinematics(model, pose, fk);
    worst = Math.max(worst, distance3(fk.landmarkPosition[tip], goal));
    first ??= fk.landmarkPosition[palm].slice();
    travel = Math.max(travel, distance3(first, fk.landmarkPosition[palm]));
  }
  return { worst, travel };
}

describe("contacts on the other hand", () => {
  it("the right index tip pinned to the left palm follows it along the left hand's spline path, on its skin target (1e-9 m, 120 fps; measured 1e-10)", () => {
    const { worst, travel } = worstOnPalm(palmProject());
    expect(travel).toBeGreaterThan(0.1);
    console.log(`index tip from its skin target on the palm: ${worst} m`);
    expect(worst).toBeLessThan(1e-9);
  });

  it("the mirror image: the left index on the right palm (the right arm is then evaluated first)", () => {
    const { worst, travel } = worstOnPalm(palmProject("right"), "right");
    expect(travel).toBeGreaterThan(0.1);
    console.log(`index tip from its skin target on the palm: ${worst} m`);
    expect(worst).toBeLessThan(1e-9);
  });

  it("is saved as { landmark } on the other hand and read back the same", () => {
    const project = palmProject();
    const json = projectToJson(project);
    const right = json.keys.filter((k) => k.part === "rightArm");
    expect(right.every((k) => JSON.stringify(k.ik!.contact) === '{"landmark":"leftPalm"}')).toBe(true);
    const again = parseProject(serializeProject(project));
    expect(again.animation.tracks.rightArm.keys[0].arm!.contact!.hand).toBe("left");
    expect(worstOnPalm(again).worst).toBeLessThan(1e-9);
  });

  it("is kept in retargeting: on every other body the tip stays on that body's palm", () => {
    for (const target of retargetTargets()) {
      const { project, report } = retargetProject(palmProject(), target.model);
      expect(report.contacts.length).toBe(3);
      expect(worstOnPalm(project).worst, target.name).toBeLessThan(1e-9);
    }
  });

  it("refuses a point of the arm's own hand, of an upper or lower arm, and a hand point with no arm given", () => {
    const model = createBodyModel();
    expect(() => createContact(model, { landmark: "leftPalm" })).toThrow(/^contact\.landmark: "leftPalm" is not on the torso or head/);
    expect(() => createContact(model, { landmark: "rightPalm" }, "contact", "right")).toThrow(/^contact\.landmark: "rightPalm" is not on the torso, the head or the left hand/);
    expect(() => createContact(model, { joint: "leftLowerArm", offset: [0, 0, 0] }, "contact", "right")).toThrow(/^contact\.joint: "leftLowerArm" is not a joint of/);
    expect(createContact(model, { joint: "leftIndexDistal", offset: [0, 0, 0] }, "c", "right").hand).toBe("left");
    expect(createContact(model, { landmark: "chin" }, "c", "right").hand).toBeUndefined();
  });

  it("both hands pinned to each other at one time is refused, naming the key", () => {
    const doc = projectToJson(palmProject());
    const leftKey = doc.keys.find((k) => k.part === "leftArm" && k.time === 0)!;
    leftKey.ik!.contact = { landmark: "rightPalm" };
    let error: unknown;
    try {
      parseProject(JSON.stringify(doc));
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(DocumentError);
    expect((error as Error).message).toMatch(/^keys\[\d+\]\.ik\.contact: both hands are pinned to each other at 0 s/);
  });

  it("in the app: a target snapped to the other hand's palm becomes the key's contact", () => {
    const model = createBodyModel();
    const store = new DocumentStore(model, new Rig(model), createAppDocument(model));
    store.apply(bindTarget, { side: "right", binding: { kind: "landmark", name: "leftPalm" } });
    store.apply(addKeyEdit, { part: "body", time: 0 });
    const arm = store.doc.project.keys.find((k) => k.part === "rightArm")!;
    expect((arm.ik as { contact: unknown }).contact).toEqual({ landmark: "leftPalm" });
    const left = store.doc.project.keys.find((k) => k.part === "leftArm")!;
    expect((left.ik as { contact: unknown }).contact).toBeNull();
  });
});
