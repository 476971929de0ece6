// The timeline's selection edits, run headless through the app's document store: retime of a
// body+face selection (and its refusal), paste and delete of body and face keys together, mirror
// of a range, keying several parts — each one undo step.
import { describe, expect, it } from "vitest";
import { createBodyModel } from "../src/core/index.ts";
import { copyFaceKeys } from "../src/animation/index.ts";
import { projectFromJson } from "../src/formats/projectDocument.ts";
import { createAppDocument } from "../src/app/state/appDocument.ts";
import { DocumentStore } from "../src/app/state/documentStore.ts";
import { setJointAngles } from "../src/app/state/poseEdits.ts";
import { Rig } from "../src/app/state/rig.ts";
import { addKeyEdit } from "../src/app/timeline/timelineEdits.ts";
import { keyExpressionEdit } from "../src/app/timeline/faceEdits.ts";
import { deleteSelectionEdit, keyTracksEdit, mirrorRangeEdit, pasteSelectionEdit, retimeSelectionEdit } from "../src/app/timeline/selectionEdits.ts";

function newStore(): DocumentStore {
  const model = createBodyModel();
  return new DocumentStore(model, new Rig(model), createAppDocument(model));
}

const bodyKeys = (s: DocumentStore) => s.doc.project.keys.map((k) => [k.part, k.time]);
const face = (s: DocumentStore) => projectFromJson(s.doc.project).face;

describe("selection edits", () => {
  it("retimes body and face keys as one step; a collision changes nothing", () => {
    const s = newStore();
    s.apply(addKeyEdit, { part: "rightArm", time: 0 });
    s.apply(addKeyEdit, { part: "rightArm", time: 0.5 });
    s.apply(keyExpressionEdit, { expression: "browRaise", time: 0.5, weight: 1 });
    const arm = s.doc.project.keys[1].id;
    const brow = face(s).expressions[0].keys[0].id;
    s.apply(retimeSelectionEdit, { ids: [arm, brow], retime: { delta: 0.5 } });
    expect(bodyKeys(s)).toEqual([["rightArm", 0], ["rightArm", 1]]);
    expect(face(s).expressions[0].keys[0].time).toBe(1);
    s.apply(retimeSelectionEdit, { ids: [arm, brow], retime: { pivot: 0, factor: 0.5 } });
    expect(bodyKeys(s)).toEqual([["rightArm", 0], ["rightArm", 0.5]]);
    const before = structuredClone(s.doc.project);
    expect(() => s.apply(retimeSelectionEdit, { ids: [arm], retime: { delta: -0.5 } })).toThrow(/^keys: two rightArm keys would land at 0\.000 s \(frame 0\); nothing moved/);
    expect(s.doc.project).toEqual(before);
    s.undo();
    s.undo();
    expect(bodyKeys(s)).toEqual([["rightArm", 0], ["rightArm", 0.5]]);
    expect(face(s).expressions[0].keys[0].time).toBe(0.5);
  });

  it("pastes and deletes body and face keys together", () => {
    const s = newStore();
    s.apply(addKeyEdit, { part: "leftHand", time: 0.2 });
    s.apply(keyExpressionEdit, { expression: "mouthRound", time: 0.3, weight: 0.4 });
    const copies = copyFaceKeys(face(s), [face(s).expressions[0].keys[0].id]);
    s.apply(pasteSelectionEdit, { keys: s.doc.project.keys, face: copies, time: 1 });
    expect(bodyKeys(s)).toEqual([["leftHand", 0.2], ["leftHand", 1]]);
    expect(face(s).expressions[0].keys.map((k) => [k.time, k.weight])).toEqual([[0.3, 0.4], [1.1, 0.4]]);
    const ids = [s.doc.project.keys[1].id, face(s).expressions[0].keys[1].id];
    s.apply(deleteSelectionEdit, { ids });
    expect(bodyKeys(s)).toEqual([["leftHand", 0.2]]);
    expect(face(s).expressions[0].keys.map((k) => k.time)).toEqual([0.3]);
    s.undo();
    expect(bodyKeys(s).length).toBe(2);
  });

  it("mirrors a range and keys several parts, undoably", () => {
    const s = newStore();
    const elbow = s.model.jointIndex.rightLowerArm;
    s.apply(setJointAngles, { joint: elbow, values: [1.2] });
    s.apply(keyTracksEdit, { tracks: ["rightArm", "torso"], time: 0.5 });
    expect(bodyKeys(s)).toEqual([["torso", 0.5], ["rightArm", 0.5]]);
    s.apply(mirrorRangeEdit, { start: 0, end: 1 });
    expect(bodyKeys(s)).toEqual([["torso", 0.5], ["leftArm", 0.5]]);
    expect(s.doc.project.keys[1].pose.joints.leftLowerArm.angles[0]).toBeCloseTo(1.2 * (180 / Math.PI), 9);
    s.undo();
    expect(bodyKeys(s)).toEqual([["torso", 0.5], ["rightArm", 0.5]]);
  });
});
