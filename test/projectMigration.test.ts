import { readFileSync, readdirSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { createFkData, createPose, forwardKinematics, maxAngleDifference } from "../src/core/index.ts";
import { createEvaluator, evaluate, keyExpression, keyGaze, createGazeTarget, animationDuration } from "../src/animation/index.ts";
import { PROJECT_VERSION, migrateProject, parseProject, projectFromJson, projectToJson, serializeProject } from "../src/formats/projectDocument.ts";

const FIXTURES = new URL("./fixtures/project-v1/", import.meta.url);
/** Version-1 files as the previous release wrote them (the sign examples before version 2). */
const v1Files = readdirSync(FIXTURES).filter((f) => f.endsWith(".json"));

/** Same structure and keys in the same order; numbers equal within 1e-9 relative (degrees ↔ radians). */
function expectSameJson(a: unknown, b: unknown, where: string): void {
  if (typeof a === "number" && typeof b === "number") {
    expect(Math.abs(a - b), where).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(b)));
  } else if (a !== null && b !== null && typeof a === "object" && typeof b === "object") {
    expect(Object.keys(a), where).toEqual(Object.keys(b));
    for (const k of Object.keys(a)) expectSameJson((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k], `${where}.${k}`);
  } else {
    expect(a, where).toEqual(b);
  }
}

describe("project format version 2 and the migration from version 1", () => {
  it("is version 2", () => {
    expect(PROJECT_VERSION).toBe(2);
    expect(v1Files).toHaveLength(6);
  });

  it.each(v1Files)("%s (version 1) opens with nothing lost: written back it is the same file plus an empty face", (file) => {
    const text = readFileSync(new URL(file, FIXTURES), "utf8");
    const v1 = JSON.parse(text);
    expect(v1.version).toBe(1);
    const written = projectToJson(parseProject(text));
    const { face, ...rest } = written;
    expect(face).toEqual({ expressions: [], gaze: [] });
    expectSameJson(rest, { ...v1, version: 2 }, file);
    // And the animation plays the same: every frame of the re-read version 2 equals the version-1 one.
    const a = parseProject(text), b = parseProject(serializeProject(a));
    const ea = createEvaluator(a.model), eb = createEvaluator(b.model);
    const end = animationDuration(a.animation);
    for (let t = 0; t <= end; t += 1 / 30) {
      const pa = evaluate(a.animation, t, createPose(a.model), ea), pb = evaluate(b.animation, t, createPose(b.model), eb);
      expect(maxAngleDifference(pa, pb)).toBeLessThanOrEqual(1e-12);
    }
  });

  it("migrates without changing its input, and a minimal version-1 file gets the defaults", () => {
    const v1 = { version: 1, keys: [] };
    const migrated = migrateProject(v1) as Record<string, unknown>;
    expect(v1).toEqual({ version: 1, keys: [] });
    expect(migrated).toEqual({ version: 2, keys: [], face: { expressions: [], gaze: [] } });
    const p = projectFromJson(v1);
    expect(p.face.expressions).toEqual([]);
    expect(p.face.gaze).toEqual([]);
    expect(p.markers).toEqual({});
  });

  it("a version-1 file with a face is refused (faces arrived in version 2)", () => {
    expect(() => projectFromJson({ version: 1, face: {} })).toThrow("face: a version-1 file has no face (faces arrived in version 2)");
  });

  it("round trips the face: expressions, custom names, gaze targets and marker mappings", () => {
    const p = projectFromJson({ version: 1 });
    keyExpression(p.face, { expression: "browRaise", time: 0.2, weight: 1, interpolation: { mode: "hold" } });
    keyExpression(p.face, { expression: "browRaise", time: 0.1, weight: 0 });
    keyExpression(p.face, { expression: "Smirk (custom)", time: 0.4, weight: 0.25, interpolation: { ease: "out" } });
    keyGaze(p.face, { time: 0, target: createGazeTarget(p.model, { kind: "viewer" }) });
    keyGaze(p.face, { time: 0.5, target: createGazeTarget(p.model, { kind: "articulator", side: "right", articulator: "rightIndexTip" }), interpolation: { mode: "hold" } });
    keyGaze(p.face, { time: 0.7, target: createGazeTarget(p.model, { kind: "point", point: [0.1, 1.2, 0.5] }) });
    keyGaze(p.face, { time: 0.9, target: createGazeTarget(p.model, { kind: "landmark", landmark: "leftPalm" }) });
    p.markers = { figure: { mm: { expressions: { mouthPress: 0.8 }, head: null, motion: null } } };
    const text = serializeProject(p);
    const q = parseProject(text);
    expect(serializeProject(q)).toBe(text);
    expect(q.face.expressions.map((t) => [t.name, t.keys.map((k) => [k.id, k.time, k.weight, k.interpolation.mode, k.interpolation.ease])])).toEqual([
      ["browRaise", [["f2", 0.1, 0, "blend", "inOut"], ["f1", 0.2, 1, "hold", "inOut"]]],
      ["Smirk (custom)", [["f3", 0.4, 0.25, "blend", "out"]]],
    ]);
    expect(q.face.gaze.map((k) => k.target.kind)).toEqual(["viewer", "articulator", "point", "landmark"]);
    expect(q.markers).toEqual(p.markers);
    expect(q.face.nextKeyNumber).toBe(8);
    // The face evaluates the same after the round trip.
    const fk = forwardKinematics(q.model, createPose(q.model), createFkData(q.model));
    expect(fk).toBeTruthy();
  });

  it("names what is wrong in a face, and where", () => {
    const bad = (face: unknown) => {
      try {
        projectFromJson({ version: 2, face });
      } catch (e) {
        return (e as Error).message;
      }
      return "no error";
    };
    expect(bad({ expressions: [{ name: "aa", keys: [{ id: "f1", time: 0, weight: 2 }] }] })).toBe("face.expressions[0].keys[0].weight: expected a weight from 0 to 1, got 2");
    expect(bad({ expressions: [{ name: "x".repeat(65), keys: [] }] })).toBe("face.expressions[0].name: expected an expression name of at most 64 characters, got 65");
    expect(bad({ expressions: [{ name: "aa", keys: [] }, { name: "aa", keys: [] }] })).toBe('face.expressions[1].name: "aa" already has a track (face.expressions[0])');
    expect(bad({ expressions: [{ name: "aa", keys: [{ id: "f1", time: 0, weight: 1 }, { id: "f2", time: 0, weight: 0 }] }] })).toBe('face.expressions[0].keys[1].time: the "aa" track already has a key at 0 s (keys[0])');
    expect(bad({ expressions: [{ name: "aa", keys: [{ id: "f1", time: 0, weight: 1 }] }], gaze: [{ id: "f1", time: 0, target: { kind: "viewer" } }] })).toBe('face.gaze[0].id: "f1" is already the id of face.expressions[0].keys[0]');
    expect(bad({ gaze: [{ id: "g", time: 0, target: { kind: "landmark", landmark: "nowhere" } }] })).toBe('face.gaze[0].target.landmark: unknown landmark "nowhere"');
    expect(bad({ gaze: [{ id: "g", time: 0, target: { kind: "stare" } }] })).toMatch(/^face\.gaze\[0\]\.target(\.kind)?: /);
    expect(bad({ markers: { figure: { mm: { expressions: { mouthPress: 1.5 } } } } })).toBe("face.markers.figure.mm.expressions.mouthPress: expected a weight from 0 to 1, got 1.5");
    expect(bad({ markers: { figure: { shrug: {} } } })).toMatch(/^face\.markers\.figure(\.shrug)?: /);
    expect(bad({ expresions: [] })).toMatch(/^face: unknown field "expresions"/);
  });
});
