import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { createBodyModel } from "../src/core/index.ts";
import { parseProject, projectFromJson } from "../src/formats/projectDocument.ts";
import { openOnFigure, sameBody } from "../src/app/timeline/retargetOnOpen.ts";
import { retargetTargets } from "./support/retargetTargets.ts";

const food = () => parseProject(readFileSync(new URL("../examples/signs/food.json", import.meta.url), "utf8"));

describe("the app opening a project made on another body", () => {
  it("a project of the figure's own body opens unchanged, with no message", () => {
    const opened = openOnFigure(food(), createBodyModel(), "food.json");
    expect(opened.report).toBeNull();
    expect(opened.message).toBeNull();
    expect(sameBody(createBodyModel(), createBodyModel({ stature: 1.75 }))).toBe(true);
    expect(sameBody(createBodyModel(), createBodyModel({ stature: 1.6 }))).toBe(false);
  });

  it("onto another figure: retargeted (the contacts on the figure's mouth) and the report summed up", () => {
    const figure = retargetTargets()[0].model;
    const opened = openOnFigure(food(), figure, "food.json");
    expect(opened.report).not.toBeNull();
    expect(opened.report!.contacts.every((c) => c.worstActiveMm < 1e-6)).toBe(true);
    expect(opened.message).toMatch(/^food\.json was made on a 1\.75 m figure and has been retargeted onto this 1\.20 m one\. 2 contacts kept: off by up to \d+\.\d mm with the angles alone, 0\.000 mm after solving again\./);
    expect(projectFromJson(opened.json).model.stature).toBe(1.2);
  });

  it("names the keys needing a look and what the figure lacks", () => {
    const model = createBodyModel({ stature: 1.5 });
    const landmarks = model.landmarks.filter((l) => l.name !== "mouth").map((l, index) => ({ ...l, index }));
    const figure = { ...model, landmarks, landmarkIndex: new Map(landmarks.map((l) => [l.name, l.index])) };
    const opened = openOnFigure(food(), figure, "food.json");
    expect(opened.message).toMatch(/Keys needing a look: k\d+ at 0\.2 s \(missing on the new model: mouth/);
    expect(opened.message).toMatch(/This figure lacks mouth; see the keys above\.$/);
  });
});
