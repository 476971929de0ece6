// The app's timeline edits, run headless through the app's document store (no DOM needed).
import { describe, expect, it } from "vitest";
import { createArticulator, createBodyModel, distance3, forwardKinematics } from "../src/core/index.ts";
import { createEvaluator, evaluate } from "../src/animation/index.ts";
import { projectFromJson } from "../src/formats/projectDocument.ts";
import { createAppDocument } from "../src/app/state/appDocument.ts";
import { DocumentStore } from "../src/app/state/documentStore.ts";
import { bindTarget } from "../src/app/state/ikEdits.ts";
import { setJointAngles } from "../src/app/state/poseEdits.ts";
import { Rig } from "../src/app/state/rig.ts";
import { addKeyEdit, deleteKeysEdit, pasteKeysEdit, setFpsEdit, setInterpolationEdit } from "../src/app/timeline/timelineEdits.ts";
import { retimeSelectionEdit } from "../src/app/timeline/selectionEdits.ts";
import { editNames } from "../src/app/state/editRegistry.ts";
import { skinGoalOn } from "./support/skinGoal.ts";

function newStore(): DocumentStore {
  const model = createBodyModel();
  return new DocumentStore(model, new Rig(model), createAppDocument(model));
}

const keysOf = (store: DocumentStore) => store.doc.project.keys.map((k) => ({ id: k.id, time: k.time, part: k.part }));

describe("timeline edits in the app's store", () => {
  it("keys the whole body on frames, and undo / redo step through every timeline edit", () => {
    const store = newStore();
    store.apply(addKeyEdit, { part: "body", time: 0 });
    store.apply(addKeyEdit, { part: "rightArm", time: 0.51 });
    expect(keysOf(store).filter((k) => k.part === "rightArm").map((k) => k.time)).toEqual([0, 0.5]); // snapped to 30 fps
    const two = keysOf(store);
    const armKey = two.find((k) => k.part === "rightArm" && k.time === 0.5)!;
    store.apply(setInterpolationEdit, { ids: [two[0].id], change: { mode: "path" } }); // a torso key: path is not for it
    expect(store.doc.project.keys[0].interpolation.mode).toBe("joint");
    store.apply(retimeSelectionEdit, { ids: [armKey.id], retime: { delta: 0.25 } });
    store.apply(pasteKeysEdit, { keys: store.doc.project.keys.filter((k) => k.id === armKey.id), time: 1.2 });
    store.apply(deleteKeysEdit, { ids: [two[0].id] });
    store.apply(setFpsEdit, { fps: 24 });
    const final = structuredClone(store.doc.project);
    for (let i = 0; i < 5; i++) store.undo();
    expect(keysOf(store)).toEqual(two);
    for (let i = 0; i < 5; i++) store.redo();
    expect(store.doc.project).toEqual(final);
    expect(store.doc.project.fps).toBe(24);
    expect(() => store.apply(setFpsEdit, { fps: 0 })).toThrow(/^fps:/);
  });

  it("keys moved together keep each other; a key moved onto an unmoved one is refused, naming track and frame, and nothing is lost", () => {
    const store = newStore();
    for (const time of [0, 0.2, 0.4]) store.apply(addKeyEdit, { part: "leftHand", time });
    const ids = store.doc.project.keys.map((k) => k.id);
    store.apply(retimeSelectionEdit, { ids, retime: { delta: 0.2 } });
    expect(keysOf(store)).toEqual([0.2, 0.4, 0.6].map((time, i) => ({ id: ids[i], time, part: "leftHand" })));
    const before = structuredClone(store.doc.project);
    expect(() => store.apply(retimeSelectionEdit, { ids: [ids[0]], retime: { delta: 0.2 } })).toThrow(
      /^keys: two leftHand keys would land at 0\.400 s \(frame 12\); nothing moved$/,
    );
    expect(store.doc.project).toEqual(before); // all three keys, each where it was
    expect(store.undoLabel).toBe("Retime keys"); // the refused move is no undo step: undo takes back the first move
    store.undo();
    expect(keysOf(store).map((k) => k.time)).toEqual([0, 0.2, 0.4]);
    // One retime edit serves the UI and scripts: the older replacing move is gone.
    expect(editNames()).toContain("timeline.retimeSelection");
    expect(editNames()).not.toContain("timeline.moveKeys");
    expect(editNames()).not.toContain("face.moveKeys");
  });

  it("a target snapped to the chin becomes the key's contact, which holds while the head turns", () => {
    const store = newStore();
    store.apply(bindTarget, { side: "right", binding: { kind: "landmark", name: "chin" } });
    store.apply(addKeyEdit, { part: "body", time: 0 });
    store.apply(setJointAngles, { joint: store.model.jointIndex.neck, values: [0.2, 0.1, 0.4] });
    store.apply(addKeyEdit, { part: "torso", time: 1 });
    const arm = store.doc.project.keys.find((k) => k.part === "rightArm")!;
    expect((arm.ik as { contact: unknown }).contact).toEqual({ landmark: "chin" });
    const { model, animation } = projectFromJson(store.doc.project);
    const ev = createEvaluator(model);
    const pose = store.doc.pose;
    const fk = store.rig.fk;
    const tip = model.landmarkIndex.get("rightIndexTip")!, chin = model.landmarkIndex.get("chin")!;
    const articulator = createArticulator(model, "right", "rightIndexTip");
    for (const t of [0, 0.3, 0.7, 1]) {
      evaluate(animation, t, pose, ev);
      forwardKinematics(model, pose, fk);
      // The index tip's skin on the chin (contactTarget at the played pose), not its point on the landmark.
      expect(distance3(fk.landmarkPosition[tip], skinGoalOn(model, pose, "chin", articulator))).toBeLessThan(1e-9);
      expect(distance3(fk.landmarkPosition[tip], fk.landmarkPosition[chin])).toBeGreaterThan(0.0023); // the chin lies 2.31 mm inside the head capsule
    }
  });
});
