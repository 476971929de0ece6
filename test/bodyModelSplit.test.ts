import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { type BodyModel, buildBodyModel, createBodyModel, defaultBodySpec } from "../src/core/index.ts";

/** Every field of a model as plain JSON (numbers exact: JSON keeps every double). */
function plain(m: BodyModel): unknown {
  return JSON.parse(
    JSON.stringify({
      ...m,
      landmarkIndex: [...m.landmarkIndex],
      dofMirrorIndex: [...m.dofMirrorIndex],
      dofMirrorSign: [...m.dofMirrorSign],
      joints: m.joints.map((j) => ({ ...j, offset: [...j.offset], dofs: j.dofs.map((d) => ({ ...d, axis: [...d.axis] })) })),
      landmarks: m.landmarks.map((l) => ({ ...l, offset: [...l.offset] })),
    }),
  );
}

// Written by the monolithic createBodyModel before its data and builder were split apart.
const before = JSON.parse(readFileSync(new URL("./fixtures/defaultBodyModel.json", import.meta.url), "utf8")) as Record<string, unknown>;

describe("default proportions as data + the generic builder", () => {
  for (const stature of Object.keys(before)) {
    it(`createBodyModel({ stature: ${stature} }) is bit for bit the model the pre-split code built`, () => {
      expect(plain(createBodyModel({ stature: Number(stature) }))).toEqual(before[stature]);
    });
  }
  it("buildBodyModel(defaultBodySpec(H)) is createBodyModel({ stature: H })", () => {
    expect(plain(buildBodyModel(defaultBodySpec(1.6)))).toEqual(plain(createBodyModel({ stature: 1.6 })));
  });
  it("the builder names what is wrong with a spec", () => {
    const spec = defaultBodySpec();
    expect(() => buildBodyModel({ ...spec, joints: spec.joints.filter((j) => j.name !== "neck" && j.name !== "head") })).toThrow(/head|neck/);
    expect(() => buildBodyModel({ ...spec, mirror: false })).toThrow(/bone left\w+ is missing/);
  });
});
