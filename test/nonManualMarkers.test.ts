import { describe, expect, it } from "vitest";
import { createPose, getAngle } from "../src/core/index.ts";
import {
  applyMarker,
  createEvaluator,
  evaluate,
  expressionWeightAt,
  figureExpressions,
  findExpressionTrack,
  markerNames,
  resolveMarkerMappings,
  vrmExpressionPresets,
} from "../src/animation/index.ts";
import { createProject, parseProject, serializeProject } from "../src/formats/projectDocument.ts";

const DEG = Math.PI / 180;

function headAt(p: ReturnType<typeof createProject>, t: number) {
  const ev = createEvaluator(p.model);
  const pose = evaluate(p.animation, t, createPose(p.model), ev);
  const g = (joint: "neck" | "head", dof: "flexion" | "lateralBend" | "twist") => getAngle(p.model, pose, joint, dof) / DEG;
  return { neckFlex: g("neck", "flexion"), headFlex: g("head", "flexion"), headTwist: g("head", "twist"), headBend: g("head", "lateralBend") };
}

describe("non-manual marker presets", () => {
  it("yes/no question: brows raised and eyes wide held flat across the span, neck forward, ramps outside", () => {
    const p = createProject();
    const mappings = resolveMarkerMappings(undefined, figureExpressions);
    const r = applyMarker(p.animation, p.face, { marker: "yesNoQuestion", start: 0.5, end: 1.5, mapping: mappings.yesNoQuestion, available: figureExpressions });
    expect(r.notices).toEqual([]);
    const brow = findExpressionTrack(p.face, "browRaise")!.keys;
    for (const t of [0.5, 0.7, 1.0, 1.49, 1.5]) expect(expressionWeightAt(brow, t)).toBe(1);
    expect(expressionWeightAt(brow, 0.35)).toBe(0);
    expect(expressionWeightAt(brow, 1.65)).toBe(0);
    expect(expressionWeightAt(findExpressionTrack(p.face, "eyeWide")!.keys, 1)).toBe(0.5);
    for (const t of [0.5, 1.0, 1.5]) expect(headAt(p, t).neckFlex).toBeCloseTo(8, 9);
    expect(headAt(p, 0.35).neckFlex).toBeCloseTo(0, 9);
    expect(headAt(p, 1.65).neckFlex).toBeCloseTo(0, 9);
  });

  it("negation shakes the head left and right; affirmation nods it down", () => {
    const p = createProject();
    const m = resolveMarkerMappings(undefined, figureExpressions);
    applyMarker(p.animation, p.face, { marker: "negation", start: 0, end: 1, mapping: m.negation });
    // Two full swings over 1 s: +15° at 0.25, −15° at 0.5, +15° at 0.75, centred at the ends.
    expect([0, 0.25, 0.5, 0.75, 1].map((t) => Math.round(headAt(p, t).headTwist * 1e6) / 1e6)).toEqual([0, 15, -15, 15, 0]);
    const q = createProject();
    applyMarker(q.animation, q.face, { marker: "affirmation", start: 1, end: 2, mapping: m.affirmation });
    expect([1, 1.25, 1.5, 1.75, 2].map((t) => Math.round(headAt(q, t).headFlex * 1e6) / 1e6)).toEqual([0, 10, 0, 10, 0]);
  });

  it("keeps the body's own torso motion under the head offset", () => {
    const p = createProject();
    const m = resolveMarkerMappings(undefined, figureExpressions);
    applyMarker(p.animation, p.face, { marker: "whQuestion", start: 0.2, end: 0.8, mapping: m.whQuestion });
    expect(headAt(p, 0.5).headBend).toBeCloseTo(5, 9);
    expect(expressionWeightAt(findExpressionTrack(p.face, "browKnit")!.keys, 0.5)).toBe(1);
  });

  it("every preset maps onto the figure's own expressions; on a VRM the presets it lacks give a notice and the keys are kept", () => {
    const figure = resolveMarkerMappings(undefined, figureExpressions);
    for (const name of markerNames) for (const e of Object.keys(figure[name].expressions)) expect(figureExpressions).toContain(e);
    const vrm = resolveMarkerMappings(undefined, vrmExpressionPresets);
    expect(vrm.yesNoQuestion.expressions).toEqual({ surprised: 0.6 });
    const p = createProject();
    const r = applyMarker(p.animation, p.face, { marker: "puffedCheeks", start: 0, end: 0.5, mapping: vrm.puffedCheeks, available: vrmExpressionPresets });
    expect(r.notices).toEqual(['puffed cheeks: this avatar has no expression "cheekPuff", "mouthPress"; the keys are kept and play on avatars that have them']);
    expect(findExpressionTrack(p.face, "cheekPuff")!.keys.length).toBe(3);
    expect(expressionWeightAt(findExpressionTrack(p.face, "cheekPuff")!.keys, 0.25)).toBe(1);
  });

  it("an edited mapping is used for that avatar and saved with the project", () => {
    const p = createProject();
    p.markers = { "Alicia.vrm": { mm: { expressions: { happy: 0.3, "Lips Press (custom)": 1 }, head: null, motion: null } } };
    const q = parseProject(serializeProject(p));
    const m = resolveMarkerMappings(q.markers["Alicia.vrm"], vrmExpressionPresets);
    expect(m.mm.expressions).toEqual({ happy: 0.3, "Lips Press (custom)": 1 });
    expect(m.cha.expressions).toEqual({ aa: 1 });
    applyMarker(q.animation, q.face, { marker: "mm", start: 0.1, end: 0.4, mapping: m.mm, available: [...vrmExpressionPresets, "Lips Press (custom)"] });
    expect(expressionWeightAt(findExpressionTrack(q.face, "Lips Press (custom)")!.keys, 0.3)).toBe(1);
  });

  it("rejects bad spans and mappings with the field", () => {
    const p = createProject();
    const m = resolveMarkerMappings(undefined, figureExpressions);
    expect(() => applyMarker(p.animation, p.face, { marker: "mm", start: 1, end: 1, mapping: m.mm })).toThrow("end: expected seconds after start (1) and at most 3600, got 1");
    expect(() => applyMarker(p.animation, p.face, { marker: "mm", start: 0, end: 1, mapping: { expressions: { mouthPress: 3 }, head: null, motion: null } })).toThrow("markers.mm.expressions.mouthPress: expected a weight from 0 to 1, got 3");
    expect(() => applyMarker(p.animation, p.face, { marker: "shrug" as never, start: 0, end: 1, mapping: m.mm })).toThrow("marker: expected one of");
    expect(p.face.expressions).toEqual([]);
  });
});
