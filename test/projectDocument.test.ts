import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { createArticulator, createPose } from "../src/core/index.ts";
import { allKeys, createContact, keyPose } from "../src/animation/index.ts";
import { DocumentError } from "../src/formats/documentError.ts";
import { type Project, createProject, parseProject, projectToJson, serializeProject } from "../src/formats/projectDocument.ts";
import { anglesArb } from "./support/arbitraries.ts";

function sampleProject(): Project {
  const project = createProject(1.68);
  const { model, animation } = project;
  const pose = createPose(model);
  pose.angles[model.joints[model.jointIndex.rightLowerArm].dofOffset] = 1.9;
  pose.angles[model.joints[model.jointIndex.rightUpperArm].dofOffset] = 1.0;
  keyPose(animation, { part: "body", time: 0, pose, arms: { right: { articulator: createArticulator(model, "right", "rightThumbTip"), contact: createContact(model, { landmark: "chin" }) } } });
  pose.angles[model.joints[model.jointIndex.spine].dofOffset] = 0.1;
  keyPose(animation, { part: "torso", time: 0.5, pose });
  keyPose(animation, { part: "leftArm", time: 0.7, pose, arms: { left: { articulator: createArticulator(model, "left", { joint: "leftHand", offset: [-0.05, 0, 0.01] }), mode: "spherical" } }, interpolation: { leftArm: { mode: "path", curve: "spline", ease: "out" } } });
  project.fps = 24;
  project.reference.front = { source: "food-front.mp4", kind: "video", opacity: 0.4, offset: 1.5 };
  return project;
}

/** The project's JSON with `edit` applied, as text. */
function edited(edit: (doc: ReturnType<typeof projectToJson> & Record<string, unknown>) => void): string {
  const doc = JSON.parse(serializeProject(sampleProject()));
  edit(doc);
  return JSON.stringify(doc);
}

function errorOf(text: string): DocumentError {
  try {
    parseProject(text);
  } catch (e) {
    if (e instanceof DocumentError) return e;
    throw e;
  }
  throw new Error("expected a DocumentError");
}

describe("project document", () => {
  it("round trip save → parse → same keys, settings and interpolation", () => {
    const project = sampleProject();
    const back = parseProject(serializeProject(project));
    expect(back.model.stature).toBe(1.68);
    expect(back.fps).toBe(24);
    expect(back.reference).toEqual(project.reference);
    const a = allKeys(project.animation), b = allKeys(back.animation);
    expect(b.map((k) => [k.id, k.time, k.track])).toEqual(a.map((k) => [k.id, k.time, k.track]));
    a.forEach((k, i) => {
      const m = b[i];
      k.angles.forEach((v, d) => expect(Math.abs(m.angles[d] - v)).toBeLessThan(1e-12));
      expect(m.interpolation).toEqual(k.interpolation);
      if (k.arm) {
        expect(m.arm!.articulator.joint).toBe(k.arm.articulator.joint);
        expect(Array.from(m.arm!.target)).toEqual(Array.from(k.arm.target));
        expect(Math.abs(m.arm!.elevation - k.arm.elevation)).toBeLessThan(1e-12);
        expect(m.arm!.contact?.landmark).toBe(k.arm.contact?.landmark);
        expect(m.arm!.mode).toBe(k.arm.mode);
      }
    });
    expect(serializeProject(back)).toBe(serializeProject(project));
  });

  it("round trips random key angles within 1e-12 rad (seed 21)", () => {
    const project = createProject();
    fc.assert(
      fc.property(anglesArb(project.model, () => true), fc.double({ min: 0, max: 30, noNaN: true }), (angles, time) => {
        const p = createProject();
        const pose = createPose(p.model);
        pose.angles.set(angles);
        keyPose(p.animation, { part: "body", time, pose });
        const back = parseProject(serializeProject(p));
        allKeys(p.animation).forEach((k, i) => {
          const m = allKeys(back.animation)[i];
          expect(m.time).toBe(time);
          k.angles.forEach((v, d) => expect(Math.abs(m.angles[d] - v)).toBeLessThan(1e-12));
        });
      }),
      { seed: 21, numRuns: 40 },
    );
  });

  it("fills defaults for what a file leaves out", () => {
    const project = parseProject('{ "version": 1 }');
    expect(project.fps).toBe(30);
    expect(project.model.stature).toBe(1.75);
    expect(project.reference).toEqual({ front: null, side: null });
    expect(allKeys(project.animation)).toEqual([]);
  });

  it("names what is wrong and where", () => {
    expect(errorOf("{ not json").message).toMatch(/^project: not JSON/);
    expect(errorOf("[1, 2]").message).toBe("project: expected a project object, got an array of 2");
    expect(errorOf('{ "keys": [] }').message).toMatch(/^version: missing/);
    expect(errorOf('{ "version": 7 }').message).toBe("version: this file is version 7, written by a newer elbowroom; this one reads versions up to 2");
    expect(errorOf('{ "version": "1" }').message).toBe('version: expected a project format version (2), got "1"');
    const wrongType = errorOf(edited((d) => ((d.keys[2] as { pose: { joints: Record<string, { angles: unknown[] }> } }).pose.joints.leftHand.angles[1] = "12")));
    expect(wrongType.path).toBe("keys[2].pose.joints.leftHand.angles[1]");
    expect(wrongType.message).toBe('keys[2].pose.joints.leftHand.angles[1]: expected a finite number of degrees, got "12"');
    const unknownJoint = errorOf(edited((d) => {
      const joints = (d.keys[6] as { pose: { joints: Record<string, unknown> } }).pose.joints;
      joints.rightPinkyProximal = joints.rightLittleProximal;
    }));
    expect(unknownJoint.message).toMatch(/^keys\[6\]\.pose\.joints: unknown joint "rightPinkyProximal"/);
    const otherPart = errorOf(edited((d) => ((d.keys[2] as { pose: { joints: Record<string, unknown> } }).pose.joints.head = { angles: [0, 0, 0] })));
    expect(otherPart.message).toMatch(/^keys\[2\]\.pose\.joints\.head: joint "head" is not part of leftArm/);
    expect(errorOf(edited((d) => (d.fps = 0))).message).toBe("fps: expected 1 to 240 frames per second, got 0");
    expect(errorOf(edited((d) => ((d.keys[4] as { ik: { articulator: string } }).ik.articulator = "leftThumbTip"))).message).toMatch(
      /^keys\[4\]\.ik\.articulator: landmark "leftThumbTip" is not on the right hand/,
    );
    expect(errorOf(edited((d) => ((d.keys[4] as { ik: { contact: unknown } }).ik.contact = { landmark: "chn" }))).message).toMatch(
      /^keys\[4\]\.ik\.contact\.landmark: unknown landmark "chn"/,
    );
    expect(errorOf(edited((d) => ((d.keys[0] as { interpolation: { mode: string } }).interpolation.mode = "path"))).message).toMatch(
      /^keys\[0\]\.interpolation\.mode: "path" is for arm keys only/,
    );
    expect(errorOf(edited((d) => ((d.keys[1] as { id: string }).id = (d.keys[0] as { id: string }).id))).message).toMatch(/^keys\[1\]\.id: "k1" is already the id of keys\[0\]/);
    expect(errorOf(edited((d) => delete (d.keys[4] as { ik?: unknown }).ik)).message).toMatch(/^keys\[4\]\.ik: rightArm keys need/);
  });
});
