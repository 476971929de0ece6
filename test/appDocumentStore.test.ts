// The app's document layer without a browser: named edits, transactions, undo/redo, recovery
// after FK edits, targets that follow the body, mirroring and handshapes.
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { createBodyModel, createFkData, distance3, dofIndex } from "../src/core/index.ts";
import { handshapes, writeHandshape } from "../src/animation/handshapes.ts";
import { createAppDocument } from "../src/app/state/appDocument.ts";
import { DocumentStore } from "../src/app/state/documentStore.ts";
import { findEdit } from "../src/app/state/editRegistry.ts";
import { bindTarget, setArticulator, setElevation, setIkWrist, setTarget } from "../src/app/state/ikEdits.ts";
import { copyArm, mirrorPose, setAngle } from "../src/app/state/poseEdits.ts";
import { Rig } from "../src/app/state/rig.ts";
import { createContact } from "../src/animation/index.ts";
import { contactTarget } from "../src/animation/skinContact.ts";

const model = createBodyModel();
const deg = Math.PI / 180;

function freshStore(): DocumentStore {
  return new DocumentStore(model, new Rig(model), createAppDocument(model));
}

const elbowOf = (s: DocumentStore) => s.rig.fk.worldPosition[s.rig.chains.right.elbow].slice();
const artOf = (s: DocumentStore) => s.rig.articulatorPosition.right.slice();
/** Where the right articulator's skin is on `landmark` at the store's pose (contacts land on the skin, as keying and playback put them). */
const skinOn = (s: DocumentStore, landmark: string) =>
  contactTarget(model, s.doc.pose, createFkData(model), createContact(model, { landmark }, "contact", "right"), s.rig.ik.right.articulator, new Float64Array(3));

describe("app document store", () => {
  it("registers every edit by name", () => {
    for (const e of [setAngle, setTarget, setElevation, setIkWrist, setArticulator, bindTarget, mirrorPose, copyArm]) expect(findEdit(e.name)).toBe(e);
  });

  it("a target that is not three finite numbers is refused naming the field, and nothing changes", () => {
    const store = freshStore();
    const before = structuredClone(store.doc);
    for (const target of [[Number.NaN, 1, 0], [0, 1], [0, 1, Infinity]]) {
      expect(() => store.apply(setTarget, { side: "right", target })).toThrow(/^target: expected three finite numbers \(metres\)$/);
    }
    expect(store.doc).toEqual(before);
    expect(store.canUndo).toBe(false);
  });

  it("FK edit → IK edit with the recovered target moves nothing (1e-9 m), seed 11", () => {
    fc.assert(
      fc.property(fc.double({ min: 10, max: 140, noNaN: true }), fc.double({ min: -60, max: 60, noNaN: true }), fc.double({ min: -8, max: 18, noNaN: true }), (elbow, wrist, spine) => {
        const s = freshStore();
        s.apply(setAngle, { dof: dofIndex(model, "rightLowerArm", "flexion"), value: elbow * deg });
        s.apply(setAngle, { dof: dofIndex(model, "rightHand", "flexion"), value: wrist * deg });
        s.apply(setAngle, { dof: dofIndex(model, "spine", "flexion"), value: spine * deg });
        const a = artOf(s), e = elbowOf(s);
        s.apply(setTarget, { side: "right", target: s.rig.ik.right.target.slice() });
        expect(distance3(artOf(s), a)).toBeLessThan(1e-9);
        expect(distance3(elbowOf(s), e)).toBeLessThan(1e-9);
        s.apply(setElevation, { side: "right", elevation: s.rig.ik.right.elevation });
        expect(distance3(elbowOf(s), e)).toBeLessThan(1e-9);
      }),
      { seed: 11, numRuns: 40 },
    );
  });

  it("the elevation and the IK wrist keep the articulator on its target (1e-9 m)", () => {
    const s = freshStore();
    const a = artOf(s), e = elbowOf(s);
    s.apply(setElevation, { side: "right", elevation: s.rig.ik.right.elevation + 0.6 });
    expect(distance3(artOf(s), a)).toBeLessThan(1e-9);
    expect(distance3(elbowOf(s), e)).toBeGreaterThan(0.05);
    const hand = s.rig.fk.worldRotation[s.rig.chains.right.wrist].slice();
    s.apply(setIkWrist, { side: "right", index: 1, value: 30 * deg });
    expect(distance3(artOf(s), a)).toBeLessThan(1e-9);
    expect(Math.abs(s.rig.fk.worldRotation[s.rig.chains.right.wrist][3] - hand[3]) + Math.abs(s.rig.fk.worldRotation[s.rig.chains.right.wrist][0] - hand[0])).toBeGreaterThan(1e-3);
  });

  it("a drag is one undo step; discard restores the pose exactly; undo/redo are bit-exact", () => {
    const s = freshStore();
    const start = s.doc.pose.angles.slice();
    const tx = s.begin("drag");
    const t = s.rig.ik.right.target.slice();
    for (let i = 0; i < 10; i++) tx.apply(setTarget, { side: "right", target: [t[0] + i * 0.005, t[1] + i * 0.003, t[2]] });
    tx.discard();
    expect(s.doc.pose.angles).toEqual(start);
    expect(s.canUndo).toBe(false);
    const tx2 = s.begin("drag");
    for (let i = 0; i < 10; i++) tx2.apply(setTarget, { side: "right", target: [t[0] - i * 0.005, t[1], t[2] + i * 0.002] });
    tx2.commit();
    const after = s.doc.pose.angles.slice();
    expect(s.undo()).toBe(true);
    expect(s.doc.pose.angles).toEqual(start);
    expect(s.canUndo).toBe(false);
    expect(s.redo()).toBe(true);
    expect(s.doc.pose.angles).toEqual(after);
  });

  it("a target bound to the chin follows the spine and neck, the articulator's skin on it (1e-9 m); an FK edit of that elbow frees it", () => {
    const s = freshStore();
    s.apply(bindTarget, { side: "right", binding: { kind: "landmark", name: "chin" } });
    expect(distance3(artOf(s), skinOn(s, "chin"))).toBeLessThan(1e-9);
    s.apply(setAngle, { dof: dofIndex(model, "chest", "flexion"), value: 15 * deg });
    s.apply(setAngle, { dof: dofIndex(model, "head", "twist"), value: 20 * deg });
    expect(distance3(artOf(s), skinOn(s, "chin"))).toBeLessThan(1e-9);
    s.apply(setAngle, { dof: dofIndex(model, "rightLowerArm", "flexion"), value: 40 * deg });
    expect(s.doc.arms.right.binding.kind).toBe("free");
  });

  it("a hand bound to the other hand follows it when that arm is dragged, its skin on it (1e-9 m)", () => {
    const s = freshStore();
    s.apply(bindTarget, { side: "right", binding: { kind: "landmark", name: "leftHandBack" } });
    expect(distance3(artOf(s), skinOn(s, "leftHandBack"))).toBeLessThan(1e-9);
    const t = s.rig.ik.left.target.slice();
    s.apply(setTarget, { side: "left", target: [t[0] + 0.04, t[1] + 0.05, t[2] - 0.02] });
    expect(s.rig.reach.left.status).toBe("ok");
    expect(distance3(artOf(s), skinOn(s, "leftHandBack"))).toBeLessThan(1e-9);
    expect(s.doc.arms.right.binding.kind).toBe("landmark");
  });

  it("refuses a target on its own arm and two hands following each other, naming the field", () => {
    const s = freshStore();
    expect(() => s.apply(bindTarget, { side: "right", binding: { kind: "landmark", name: "rightThumbTip" } })).toThrow(/^binding:/);
    s.apply(bindTarget, { side: "right", binding: { kind: "landmark", name: "leftPalm" } });
    expect(() => s.apply(bindTarget, { side: "left", binding: { kind: "landmark", name: "rightPalm" } })).toThrow(/^binding:/);
    expect(s.canUndo).toBe(true);
    expect(() => s.apply(setAngle, { dof: 9999, value: 0 })).toThrow(/^dof:/);
  });

  it("changing the articulator moves nothing", () => {
    const s = freshStore();
    const before = s.doc.pose.angles.slice();
    s.apply(setArticulator, { side: "right", articulator: { kind: "landmark", name: "rightThumbPad" } });
    expect(s.doc.pose.angles).toEqual(before);
    expect(s.rig.ik.right.articulator.landmark).toBe("rightThumbPad");
  });

  it("mirroring twice gives the pose back; copying an arm gives mirrored world positions (1e-12 m)", () => {
    const s = freshStore();
    s.apply(setAngle, { dof: dofIndex(model, "rightUpperArm", "swingForward"), value: 50 * deg });
    s.apply(setAngle, { dof: dofIndex(model, "spine", "twist"), value: 10 * deg });
    const a = s.doc.pose.angles.slice();
    s.apply(mirrorPose, {});
    expect(s.doc.pose.angles).not.toEqual(a);
    s.apply(mirrorPose, {});
    for (let i = 0; i < a.length; i++) expect(s.doc.pose.angles[i]).toBeCloseTo(a[i], 14);
    const t = freshStore();
    t.apply(setAngle, { dof: dofIndex(model, "rightUpperArm", "swingForward"), value: 50 * deg });
    t.apply(setAngle, { dof: dofIndex(model, "rightIndexProximal", "flexion"), value: 40 * deg });
    t.apply(copyArm, { from: "right" });
    const l = model.landmarkIndex.get("leftIndexTip")!, r = model.landmarkIndex.get("rightIndexTip")!;
    const lp = t.rig.fk.landmarkPosition[l], rp = t.rig.fk.landmarkPosition[r];
    expect(Math.abs(lp[0] + rp[0]) + Math.abs(lp[1] - rp[1]) + Math.abs(lp[2] - rp[2])).toBeLessThan(1e-12);
  });

  it("every handshape preset is inside the model's DOF ranges", () => {
    for (const h of handshapes) {
      const angles = new Float64Array(model.dofCount);
      writeHandshape(model, "right", h, angles);
      for (const j of model.joints) {
        j.dofs.forEach((d, k) => {
          const v = angles[j.dofOffset + k];
          expect(v, `${h.name}: ${j.name} ${d.name}`).toBeGreaterThanOrEqual(d.min - 1e-12);
          expect(v, `${h.name}: ${j.name} ${d.name}`).toBeLessThanOrEqual(d.max + 1e-12);
        });
      }
    }
  });
});
