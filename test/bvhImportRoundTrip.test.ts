/**
 * `import` writes only what the readers accept (issue 14). Before the fix, Frame Time 0.0333667
 * gave `fps 29.970000029970002`, which export and the app rejected; `--scale 1e308` wrote null
 * into positions; a root beyond ±10 km was accepted at import and refused later.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { FieldError } from "../src/core/index.ts";
import { commands } from "../src/cli/commands/index.ts";
import { assertFiniteJson } from "../src/cli/finiteJson.ts";
import { importBvhProject } from "../src/formats/bvh/projectClip.ts";
import { parseProject, projectToJson, serializeProject } from "../src/formats/projectDocument.ts";

const BONES = ["Hips", "Spine", "Chest", "Neck", "Head", "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand", "RightShoulder", "RightArm", "RightForeArm", "RightHand", "LeftHandIndex1", "Tail", "Prop"];
const CHANNELS = ["Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"];

interface JointSpec { name: string; parent: number; offset: number[]; channels: string[] }

function bvhText(joints: JointSpec[], frameTime: number, frames: number[][]): string {
  const out: string[] = ["HIERARCHY"];
  const write = (j: number, depth: number) => {
    const pad = "  ".repeat(depth);
    out.push(`${pad}${j === 0 ? "ROOT" : "JOINT"} ${joints[j].name}`, `${pad}{`, `${pad}  OFFSET ${joints[j].offset.join(" ")}`, `${pad}  CHANNELS ${joints[j].channels.length} ${joints[j].channels.join(" ")}`.trimEnd());
    const kids = joints.map((c, i) => [c, i] as const).filter(([c, i]) => i > 0 && c.parent === j);
    for (const [, i] of kids) write(i, depth + 1);
    if (kids.length === 0) out.push(`${pad}  End Site`, `${pad}  {`, `${pad}    OFFSET 0 ${joints[j].offset[1] || 1} 0`, `${pad}  }`);
    out.push(`${pad}}`);
  };
  write(0, 0);
  out.push("MOTION", `Frames: ${frames.length}`, `Frame Time: ${frameTime}`, ...frames.map((f) => f.join(" ")));
  return out.join("\n") + "\n";
}

const magnitude = fc.oneof(
  { weight: 4, arbitrary: fc.double({ min: -50, max: 50, noNaN: true }) },
  fc.double({ min: -1e6, max: 1e6, noNaN: true }),
  fc.constantFrom(0, 1e-300, 1e5, -1e5, 1e300, -1e300),
);

const bvhArb = fc
  .array(
    fc.record({
      name: fc.oneof({ weight: 5, arbitrary: fc.constantFrom(...BONES) }, fc.string({ minLength: 1, maxLength: 12 }).filter((s) => /^[A-Za-z_][A-Za-z0-9_]*$/.test(s))),
      parentPick: fc.nat(),
      offset: fc.tuple(magnitude, magnitude, magnitude),
      channels: fc.subarray(CHANNELS).chain((cs) => fc.shuffledSubarray(cs, { minLength: cs.length, maxLength: cs.length })),
    }),
    { minLength: 1, maxLength: 10 },
  )
  .chain((raw) => {
    const joints: JointSpec[] = raw.map((r, i) => ({ name: r.name, parent: i === 0 ? -1 : r.parentPick % i, offset: r.offset, channels: r.channels }));
    const channelCount = joints.reduce((n, j) => n + j.channels.length, 0);
    // BVH writes frames in the hierarchy's depth-first order; the generator's joints are already parent-first, and values are all alike.
    return fc.record({
      joints: fc.constant(joints),
      frameTime: fc.constantFrom(0.0333667, 0.0166833, 0.0417083, 1 / 30, 0.008333333, 0.04, 0.5, 2, 1e-5),
      frames: fc.array(fc.array(magnitude, { minLength: channelCount, maxLength: channelCount }), { minLength: 1, maxLength: 3 }),
    });
  });

/** Reorders joints depth-first (the order the parser numbers them), parents remapped. */
function depthFirst(joints: JointSpec[]): JointSpec[] {
  const order: number[] = [];
  const visit = (j: number) => {
    order.push(j);
    joints.forEach((c, i) => i > 0 && c.parent === j && visit(i));
  };
  visit(0);
  const at = new Map(order.map((j, k) => [j, k]));
  return order.map((j) => ({ ...joints[j], parent: joints[j].parent < 0 ? -1 : at.get(joints[j].parent)! }));
}

describe("BVH import writes what the readers accept", () => {
  it("keeps the broadcast frame rates as the file states them, and export and sample read them", () => {
    for (const [frameTime, fps] of [[0.0333667, 29.97], [0.0166833, 59.94], [0.0417083, 23.976], [0.0333333, 30]] as const) {
      const joints = depthFirst([{ name: "Hips", parent: -1, offset: [0, 0, 0], channels: CHANNELS.slice() }, { name: "Spine", parent: 0, offset: [0, 10, 0], channels: CHANNELS.slice(3) }]);
      const { project } = importBvhProject(bvhText(joints, frameTime, [[0, 90, 0, 0, 0, 0, 0, 0, 0], [1, 90, 0, 10, 0, 0, 5, 0, 0]]));
      expect(project.fps).toBe(fps);
      const json = projectToJson(project);
      expect(parseProject(serializeProject(project)).fps).toBe(fps);
      expect(commands.export.run({ project: json })).toHaveProperty("bvh");
      expect((commands.sample.run({ project: json }) as { frames: unknown[] }).frames.length).toBe(2);
    }
  });

  it("refuses --scale 1e308 and a root beyond ±10 km at import, naming the scale or the frame's line", () => {
    const joints = [{ name: "Hips", parent: -1, offset: [0, 0, 0], channels: CHANNELS.slice() }, { name: "Spine", parent: 0, offset: [0, 10, 0], channels: CHANNELS.slice(3) }];
    const text = bvhText(joints, 1 / 30, [[0, 90, 0, 0, 0, 0, 0, 0, 0]]);
    expect(() => importBvhProject(text, { scale: 1e308 })).toThrow(/^scale: 1e\+308 m per unit puts the root at a non-finite position in frame 1, beyond ±9990 m/);
    const far = bvhText(joints, 1 / 30, [[0, 90, 0, 0, 0, 0, 0, 0, 0], [2e6, 90, 0, 0, 0, 0, 0, 0, 0]]);
    expect(() => importBvhProject(far, { scale: 0.01 })).toThrow(/^scale: 0\.01 m per unit puts the root at 2\.00e\+4 m in frame 2/);
    expect(() => importBvhProject(far)).toThrow(/^line 20: the root at .* in frame 2 \(at .* m per unit\), beyond ±9990 m/);
    // km-sized bones read at 1 m per unit put a root channel of 1e5 at 100 km; bones of 1e-300
    // units make the estimated scale 3e299 m per unit.
    const km = [{ name: "Hips", parent: -1, offset: [0, 0, 0], channels: CHANNELS.slice() }, { name: "Spine", parent: 0, offset: [0, 1e5, 0], channels: CHANNELS.slice(3) }];
    expect(() => importBvhProject(bvhText(km, 1 / 30, [[1e5, 1e5, 0, 0, 0, 0, 0, 0, 0]]), { scale: 1 })).toThrow(/^scale: 1 m per unit puts the root at 1\.00e\+5 m in frame 1, beyond ±9990 m$/);
    // (A trunk up to the head: the structural mapping places a lone spine joint only by the shoulders.)
    const tiny = [
      { name: "Hips", parent: -1, offset: [0, 0, 0], channels: CHANNELS.slice() },
      { name: "Spine", parent: 0, offset: [0, 1e-300, 0], channels: CHANNELS.slice(3) },
      { name: "Neck", parent: 1, offset: [0, 1e-300, 0], channels: CHANNELS.slice(3) },
      { name: "Head", parent: 2, offset: [0, 1e-300, 0], channels: CHANNELS.slice(3) },
    ];
    expect(() => importBvhProject(bvhText(tiny, 1 / 30, [[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]))).toThrow(/^line 29: the root at .* in frame 1 \(at .* m per unit\), beyond ±9990 m$/);
  });

  it("any BVH that import accepts gives a project that the project reader, export and sample accept (seed 1414)", () => {
    let accepted = 0;
    fc.assert(
      fc.property(bvhArb, ({ joints, frameTime, frames }) => {
        const text = bvhText(depthFirst(joints), frameTime, frames);
        let project;
        try {
          project = importBvhProject(text).project;
        } catch (e) {
          expect(e).toBeInstanceOf(FieldError);
          expect((e as Error).message).not.toMatch(/\n/);
          return;
        }
        accepted++;
        const reread = parseProject(serializeProject(project));
        const json = projectToJson(reread);
        assertFiniteJson(json); // no NaN or Infinity, which JSON would write as null
        expect(typeof (commands.export.run({ project: json }) as { bvh: string }).bvh).toBe("string");
        expect((commands.sample.run({ project: json }) as { frames: unknown[] }).frames.length).toBeGreaterThan(0);
      }),
      { seed: 1414, numRuns: 150 },
    );
    // The property means something only if import accepts a fair share of the files.
    expect(accepted).toBeGreaterThan(30);
  });
});
