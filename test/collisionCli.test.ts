import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { commands } from "../src/cli/commands/index.ts";
import { RequestError } from "../src/cli/requestError.ts";
import { playbackCollisionsOption } from "../src/cli/playbackCollisions.ts";
import { createFkData, forwardKinematics } from "../src/core/index.ts";
import { collisionModelOf, penetrations } from "../src/core/collision/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { sampleProject } from "../src/formats/sampleProject.ts";

type Json = Record<string, unknown> & { [key: string]: any }; // eslint-disable-line @typescript-eslint/no-explicit-any
const run = (name: string, request: unknown): Json => commands[name].run(JSON.parse(JSON.stringify(request))) as Json;

describe("CLI: penetrations", () => {
  it("fk lists which capsules enter which, in millimetres, and none for the rest pose", () => {
    expect(run("fk", { pose: {} }).penetrations).toEqual([]);
    // Swung forward 120° with the elbow fully bent: the hand goes into the chest.
    const res = run("fk", { pose: { joints: { rightUpperArm: { angles: [120, 0, 0] }, rightLowerArm: { angles: [150] } } } });
    expect(res.penetrations.length).toBeGreaterThan(0);
    expect(res.penetrations[0]).toEqual({ a: "rightForearm", b: "chest", depth: expect.any(Number) });
    expect(res.penetrations[0].depth).toBeGreaterThan(10);
  });

  it('solve with "collisions": "avoid" takes the arm out of the torso for a target behind the back', () => {
    const request = { arm: "right", articulator: "rightIndexTip", target: [-0.4, 0.85, -0.2], elevation: -40, limits: "clamp" };
    const plain = run("solve", request);
    expect(plain.penetrations.some((p: Json) => p.a === "rightForearm")).toBe(true);
    expect(plain.avoidance).toBeUndefined();
    const avoided = run("solve", { ...request, collisions: "avoid" });
    expect(avoided.status).toBe("ok");
    expect(avoided.penetrations).toEqual([]);
    expect(avoided.avoidance).toEqual({ free: true, depth: 0 });
    expect(avoided.violations).toEqual([]);
  });

  it("solve rejects an unknown collisions mode, naming the field", () => {
    expect(() => run("solve", { arm: "right", articulator: "rightIndexTip", target: [0, 1, 0], collisions: "dodge" })).toThrow(RequestError);
    expect(() => run("solve", { arm: "right", articulator: "rightIndexTip", target: [0, 1, 0], collisions: "dodge" })).toThrow(/^collisions: /);
  });

  it('sample reports penetrations per frame (FOOD with "collisions": "ignore": the middle finger 0.869 mm into the head at 2 frames; none with avoidance)', () => {
    const project = JSON.parse(readFileSync(new URL("../examples/signs/food.json", import.meta.url), "utf8"));
    const hit = run("sample", { project, fps: 30, collisions: "ignore" }).frames.filter((f: Json) => f.penetrations.length > 0);
    expect(hit.length).toBe(2);
    for (const f of hit) {
      expect(f.penetrations.length).toBe(1);
      expect(f.penetrations[0]).toMatchObject({ a: "rightMiddleIntermediate", b: "head" });
      expect(f.penetrations[0].depth).toBeCloseTo(0.869, 3);
    }
    expect(run("sample", { project, fps: 30 }).frames.filter((f: Json) => f.penetrations.length > 0).length).toBe(0);
  });

  it('sample plays with avoidance by default; "collisions": "ignore" plays the keyed elevations into the body (FATHER at 30 fps: no frame with a penetration, against 14)', () => {
    const project = JSON.parse(readFileSync(new URL("../examples/signs/father.json", import.meta.url), "utf8"));
    const hits = (res: Json) => res.frames.filter((f: Json) => f.penetrations.length > 0).length;
    const avoided = run("sample", { project, fps: 30 });
    const ignored = run("sample", { project, fps: 30, collisions: "ignore" });
    expect(hits(avoided)).toBe(0);
    expect(hits(ignored)).toBe(14);
    expect(run("sample", { project, fps: 30, collisions: "avoid" })).toEqual(avoided);
  });

  it("sample excuses the hand capsule resting on a contact, as the timeline marks do (FATHER at 30 fps: the thumb tip on the forehead, 0.191 mm in at 2 contact frames, is not reported)", () => {
    const project = parseProject(readFileSync(new URL("../examples/signs/father.json", import.meta.url), "utf8"));
    const fk = createFkData(project.model);
    const frames = sampleProject(project, 30);
    const tip = collisionModelOf(project.model).capsules.findIndex((c) => c.name === "rightThumbDistal");
    let unexcused = 0, deepest = 0, onContact = 0;
    for (const frame of frames) {
      forwardKinematics(project.model, frame.pose, fk);
      const all = penetrations(project.model, frame.pose, fk);
      if (all.length > 0) unexcused++;
      deepest = Math.max(deepest, all[0]?.depth ?? 0);
      if (frame.resting.length > 0) onContact++;
      expect(penetrations(project.model, frame.pose, fk, undefined, frame.resting)).toEqual([]);
    }
    expect(unexcused).toBe(2);
    expect(deepest).toBeCloseTo(0.191, 3);
    expect(onContact).toBe(2);
    expect(frames.find((f) => f.resting.length > 0)!.resting).toEqual([tip]);
    const reported = run("sample", { project: JSON.parse(readFileSync(new URL("../examples/signs/father.json", import.meta.url), "utf8")), fps: 30 });
    expect(reported.frames.every((f: Json) => f.penetrations.length === 0)).toBe(true);
  });

  it("sample and export reject an unknown collisions mode, and --collisions an unknown value, in one line naming the field", () => {
    const project = JSON.parse(readFileSync(new URL("../examples/signs/father.json", import.meta.url), "utf8"));
    expect(() => run("sample", { project, collisions: "dodge" })).toThrow(/^collisions: expected "avoid" or "ignore"/);
    expect(() => run("export", { project, collisions: true })).toThrow(/^collisions: expected "avoid" or "ignore"/);
    expect(() => playbackCollisionsOption("off")).toThrow(RequestError);
    expect(() => playbackCollisionsOption("off")).toThrow(/^--collisions: expected avoid or ignore, got "off"$/);
    expect(playbackCollisionsOption("ignore")).toBe("ignore");
    expect(playbackCollisionsOption(undefined)).toBeUndefined();
  });
});
