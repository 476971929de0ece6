// The app's swappable body without a browser: the avatar session picks the model from the
// project's avatar record, the rig and store follow it through edits, undo and redo, and the
// hips move to the new body's rest while every angle is kept.
import { describe, expect, it } from "vitest";
import { createBodyModel, distance3 } from "../src/core/index.ts";
import { collisionModelOf, createCollisionModel } from "../src/core/collision/index.ts";
import { readAvatar } from "../src/formats/avatar/avatarFile.ts";
import { avatarRecord } from "../src/formats/avatarRecord.ts";
import { createProject, projectFromJson, projectToJson } from "../src/formats/projectDocument.ts";
import { createAppDocument } from "../src/app/state/appDocument.ts";
import { AvatarSession } from "../src/app/state/avatarSession.ts";
import { DocumentStore } from "../src/app/state/documentStore.ts";
import { setTarget } from "../src/app/state/ikEdits.ts";
import { openAvatarEdit } from "../src/app/state/openAvatarEdit.ts";
import { Rig } from "../src/app/state/rig.ts";
import { openProjectEdit } from "../src/app/timeline/openProjectEdit.ts";
import { AVATAR_FIXTURES, writeAvatarFile } from "./fixtures/avatars.ts";
import foodJson from "../examples/signs/food.json";

const model = createBodyModel();
const child = await readAvatar(await writeAvatarFile(AVATAR_FIXTURES.child), "child.vrm");

function setup() {
  const session = new AvatarSession(model);
  const rig = new Rig(model);
  rig.modelOf = session.modelOf;
  const store = new DocumentStore(model, rig, createAppDocument(model));
  return { session, rig, store };
}

describe("avatar session", () => {
  it("opening an avatar switches the rig to its model in one undo step; angles kept, hips moved by the rest difference exactly; undo and redo switch back and forth", () => {
    const { session, store } = setup();
    const angles = store.doc.pose.angles.slice();
    const root = store.doc.pose.rootPosition.slice();
    const placed = session.placeOnAvatar(projectFromJson(store.doc.project), child, "the project");
    session.add(child);
    store.apply(openAvatarEdit, { project: placed.json });
    expect(store.model).toBe(child.avatar.model);
    expect(store.rig.model).toBe(child.avatar.model);
    expect(Array.from(store.doc.pose.angles)).toEqual(Array.from(angles));
    const a = model.joints[0].offset, b = child.avatar.model.joints[0].offset;
    for (let i = 0; i < 3; i++) expect(store.doc.pose.rootPosition[i]).toBe(b[i] + (root[i] - a[i]));
    expect(session.bodyOf(store.doc.project).file).toBe(child);
    // An IK edit on the avatar reaches within 1e-9 m on its model.
    const target = store.rig.articulatorPosition.right.slice();
    target[1] += 0.05;
    store.apply(setTarget, { side: "right", target });
    expect(distance3(store.rig.articulatorPosition.right, target)).toBeLessThan(1e-9);
    store.undo();
    store.undo();
    expect(store.model).toBe(model);
    expect(Array.from(store.doc.pose.rootPosition)).toEqual(Array.from(root));
    store.redo();
    expect(store.model).toBe(child.avatar.model);
    expect(Array.from(store.doc.pose.rootPosition)).toEqual([b[0] + (root[0] - a[0]), b[1] + (root[1] - a[1]), b[2] + (root[2] - a[2])]);
  });

  it("a project recording an avatar that is not open: the recorded model (bit for bit the avatar's offsets) and the status line; once the file is open, the file's model", () => {
    const { session, store } = setup();
    const json = { ...projectToJson(createProject(1.2)), avatar: avatarRecord(child.name, child.sha256, child.avatar.model, child.avatar.missing) };
    const placed = session.place(projectFromJson(json), "child project", store.doc.project);
    store.apply(openProjectEdit, { project: placed.json });
    const body = session.bodyOf(store.doc.project);
    expect(body.file).toBeNull();
    expect(body.status).toBe("avatar child.vrm is not loaded: showing its recorded proportions (1.20 m) on the default figure; open the file to see the avatar");
    expect(store.model).not.toBe(model);
    store.model.joints.forEach((j, i) => expect(Array.from(j.offset)).toEqual(Array.from(child.avatar.model.joints[i].offset)));
    // It collides with the avatar's fitted capsules (the record's `collision`), as the file's model does.
    expect(collisionModelOf(store.model)).toEqual(collisionModelOf(child.avatar.model));
    // Another edit (a new project object with the same record) keeps the same model object: no rebuild.
    const m = store.model;
    store.apply(openProjectEdit, { project: { ...store.doc.project } });
    expect(store.model).toBe(m);
    session.add(child);
    store.apply(openProjectEdit, { project: { ...store.doc.project } });
    expect(store.model).toBe(child.avatar.model);
    expect(session.bodyOf(store.doc.project).status).toBeNull();
  });

  it("an older record of the same file (no `collision`) is shown on its own model with the landmark-built capsules, not on the newer record's", () => {
    const { session } = setup();
    const record = avatarRecord(child.name, child.sha256, child.avatar.model, child.avatar.missing);
    const older = { ...record, collision: undefined };
    delete older.collision;
    const onNew = session.bodyOf({ ...projectToJson(createProject(1.2)), avatar: record }).model;
    const onOld = session.bodyOf({ ...projectToJson(createProject(1.2)), avatar: older }).model;
    expect(onOld).not.toBe(onNew);
    expect(collisionModelOf(onNew)).toEqual(collisionModelOf(child.avatar.model));
    expect(collisionModelOf(onOld)).toEqual(createCollisionModel(child.avatar.model, null));
  });

  it("a project without an avatar opened while the avatar is shown is retargeted onto it and records it; the report is kept for that project", () => {
    const { session, store } = setup();
    session.add(child);
    store.apply(openAvatarEdit, { project: session.placeOnAvatar(projectFromJson(store.doc.project), child, "p").json });
    const food = projectFromJson(foodJson);
    const placed = session.place(food, "FOOD", store.doc.project);
    expect(placed.json.avatar?.sha256).toBe(child.sha256);
    expect(placed.report).not.toBeNull();
    expect(session.reportOf(placed.json)?.report).toBe(placed.report);
    expect(Math.max(...placed.report!.contacts.map((c) => c.worstActiveMm))).toBeLessThan(1);
  });
});

describe("a whole pose opened with a project (an autosave)", () => {
  it("keeps its hips when the project's body differs from the one on screen (the pose was made on that body)", () => {
    const { session, store } = setup();
    session.add(child);
    const json = session.placeOnAvatar(projectFromJson(store.doc.project), child, "p").json;
    const pose = { rootPosition: Float64Array.from([0.01, 0.7, -0.02]), rootRotation: store.doc.pose.rootRotation.slice(), angles: store.doc.pose.angles.slice() };
    store.apply(openProjectEdit, { project: json, pose });
    expect(store.model).toBe(child.avatar.model);
    expect(Array.from(store.doc.pose.rootPosition)).toEqual([0.01, 0.7, -0.02]);
  });
});
