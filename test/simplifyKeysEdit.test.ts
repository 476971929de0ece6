// The app's "Simplify keys" edit, run headless through the app's document store.
import { describe, expect, it } from "vitest";
import { createBodyModel } from "../src/core/index.ts";
import { projectFromClip } from "../src/formats/bvh/projectClip.ts";
import { projectToJson } from "../src/formats/projectDocument.ts";
import { createAppDocument } from "../src/app/state/appDocument.ts";
import { DocumentStore } from "../src/app/state/documentStore.ts";
import { Rig } from "../src/app/state/rig.ts";
import { lastSimplify, simplifyKeysEdit, simplifySummary } from "../src/app/timeline/simplifyKeysEdit.ts";
import { smoothClip } from "./support/conventionBvh.ts";

describe("Simplify keys in the app's store", () => {
  it("reduces the keys as one undoable edit", () => {
    const model = createBodyModel();
    const store = new DocumentStore(model, new Rig(model), createAppDocument(model));
    const doc = createAppDocument(model);
    doc.project = projectToJson(projectFromClip(smoothClip(model, 4, 30), model.stature));
    store.load(doc);
    const before = structuredClone(store.doc.project);
    store.apply(simplifyKeysEdit, {});
    const r = lastSimplify()!;
    expect(r.before).toBe(150);
    expect(store.doc.project.keys.length).toBe(r.after);
    expect(r.after).toBeLessThanOrEqual(80); // 76 measured
    expect(store.undoLabel).toBe("Simplify keys");
    expect(simplifySummary(r)).toMatch(/^Simplify keys: 150 → \d+ keys, within 0\.\d\d mm and 0\.\d\d°$/);
    store.undo();
    expect(store.doc.project).toEqual(before);
  });
});
