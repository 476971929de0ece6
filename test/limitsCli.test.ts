import { describe, expect, it } from "vitest";
import { commands } from "../src/cli/commands/index.ts";
import { RequestError } from "../src/cli/requestError.ts";

type Json = Record<string, unknown> & { [key: string]: any }; // eslint-disable-line @typescript-eslint/no-explicit-any
const run = (name: string, request: unknown): Json => commands[name].run(JSON.parse(JSON.stringify(request))) as Json;
const inside = (set: [number, number][], e: number) => set.some(([a, b]) => e >= a - 1e-9 && e <= b + 1e-9);

describe("CLI: limits", () => {
  it("fk lists the limits a pose breaks, by how much in degrees, and none for the rest pose", () => {
    expect(run("fk", { pose: {} }).violations).toEqual([]);
    const res = run("fk", { pose: { joints: { rightLowerArm: { angles: [160] }, leftHand: { angles: [0, 0, 25] } } } });
    expect(res.violations.map((v: Json) => [v.joint, v.limit])).toEqual([
      ["rightLowerArm", "flexion.max"],
      ["leftHand", "deviation.max"],
    ]);
    expect(res.violations[0].by).toBeCloseTo(10, 9);
    expect(res.violations[1].by).toBeCloseTo(5, 9);
  });

  it("solve reports the feasible elevations; clamp moves an infeasible elevation to the nearest end", () => {
    const request = { arm: "right", articulator: "rightIndexTip", target: [-0.3, 1.2, 0.35], elevation: -100 };
    const free = run("solve", request);
    const set: [number, number][] = free.ik.feasibleElevation;
    expect(set.length).toBeGreaterThan(0);
    expect(inside(set, -100)).toBe(false);
    expect(free.violations.length).toBeGreaterThan(0);
    const clamped = run("solve", { ...request, limits: "clamp" });
    expect(clamped.status).toBe("ok");
    expect(clamped.violations).toEqual([]);
    expect(inside(set, clamped.ik.elevation)).toBe(true);
    const ends = set.flat();
    expect(ends.some((e) => Math.abs(e - clamped.ik.elevation) < 1e-9)).toBe(true);
    expect(clamped.ik.feasibleElevation).toEqual(set);
  });

  it("solve with clamp stops short of a target no elevation reaches within limits: status limited", () => {
    const res = run("solve", { arm: "right", articulator: "rightIndexTip", target: [0.3, 1.2, -0.35], limits: "clamp" });
    expect(res.status).toBe("limited");
    expect(res.ik.status).toBe("limited");
    expect(res.ik.feasibleElevation).toEqual([]);
    expect(res.distance).toBeGreaterThan(0.01);
    expect(res.violations).toEqual([]);
    const dx = res.articulator.map((x: number, i: number) => x - [0.3, 1.2, -0.35][i]);
    expect(Math.abs(Math.hypot(...dx) - res.distance)).toBeLessThan(1e-9);
  });

  it("recover reports the pose's feasible elevations, which hold its own elevation when it is within limits", () => {
    const pose = { joints: { rightUpperArm: { angles: [30, -40, 0] }, rightLowerArm: { angles: [50] }, rightHand: { angles: [10, 20, 0] } } };
    const res = run("recover", { pose, arm: "right", articulator: "rightIndexTip" });
    expect(res.violations).toEqual([]);
    expect(inside(res.ik.feasibleElevation, res.ik.elevation)).toBe(true);
  });

  it("names the field of a bad limits value", () => {
    expect(() => run("solve", { arm: "right", articulator: "rightIndexTip", target: [0, 1, 0], limits: "on" })).toThrow(RequestError);
    try {
      run("solve", { arm: "right", articulator: "rightIndexTip", target: [0, 1, 0], limits: "on" });
    } catch (e) {
      expect((e as RequestError).field).toBe("limits");
    }
  });
});
