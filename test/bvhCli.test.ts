import { PassThrough, Readable } from "node:stream";
import { describe, expect, it } from "vitest";
import { main } from "../src/cli/main.ts";
import { createBodyModel, maxAngleDifference } from "../src/core/index.ts";
import { importBvh } from "../src/formats/bvh/bvhImport.ts";
import { parseBvh } from "../src/formats/bvh/bvhParse.ts";
import { clipFromProject, projectFromClip } from "../src/formats/bvh/projectClip.ts";
import { parseProject, serializeProject } from "../src/formats/projectDocument.ts";
import { randomClip } from "./support/interchange.ts";

const model = createBodyModel();
const clip = randomClip(model, 61, 4);
const projectText = serializeProject(projectFromClip(clip));

/** Runs the CLI with `input` on stdin; stdout as bytes, stderr as text. */
async function cli(args: string[], input: string | Uint8Array) {
  const stdout = new PassThrough(), stderr = new PassThrough();
  const out: Buffer[] = [], err: Buffer[] = [];
  stdout.on("data", (c: Buffer) => out.push(c));
  stderr.on("data", (c: Buffer) => err.push(c));
  const code = await main(args, { stdin: Readable.from([Buffer.from(input)]), stdout, stderr });
  return { code, stdout: Buffer.concat(out), stderr: Buffer.concat(err).toString("utf8") };
}

describe("elbowroom export / import", () => {
  it("export --format bvh, then import --format bvh, gives back the project's poses", async () => {
    // The random poses go into the body: played without avoidance both ways, so the file carries them as keyed.
    const exported = await cli(["export", "--format", "bvh", "--collisions", "ignore"], projectText);
    expect(exported.code).toBe(0);
    expect(exported.stdout.toString("utf8")).toMatch(/^HIERARCHY\nROOT Hips/);
    const imported = await cli(["import", "--format=bvh"], exported.stdout);
    expect(imported.code).toBe(0);
    const frames = clipFromProject(parseProject(imported.stdout.toString("utf8")), undefined, { collisions: "ignore" }).frames;
    expect(frames).toHaveLength(clip.frames.length);
    frames.forEach((pose, f) => expect(maxAngleDifference(pose, clip.frames[f])).toBeLessThan(1e-6));
  });

  it("export --format bvh --fps 60 resamples; a pose document exports as one frame", async () => {
    const resampled = parseBvh((await cli(["export", "--format", "bvh", "--fps", "60"], projectText)).stdout.toString("utf8"));
    expect(resampled.frameTime).toBeCloseTo(1 / 60, 12);
    expect(resampled.frameCount).toBe(2 * (clip.frames.length - 1) + 1);
    const one = await cli(["export", "--format", "bvh"], JSON.stringify({ joints: { rightLowerArm: { angles: [45] } } }));
    expect(one.code).toBe(0);
    const pose = importBvh(model, parseBvh(one.stdout.toString("utf8"))).clip.frames;
    expect(pose).toHaveLength(1);
    expect(pose[0].angles[model.joints[model.jointIndex.rightLowerArm].dofOffset]).toBeCloseTo(Math.PI / 4, 9);
  });

  it("export --format glb writes a binary glTF", async () => {
    const exported = await cli(["export", "--format", "glb"], projectText);
    expect(exported.code).toBe(0);
    expect(exported.stdout.subarray(0, 4).toString("latin1")).toBe("glTF");
    expect(exported.stdout.readUInt32LE(8)).toBe(exported.stdout.length);
  });

  it("a malformed BVH exits 2 with its line on stderr and nothing on stdout", async () => {
    const bvh = (await cli(["export", "--format", "bvh"], projectText)).stdout.toString("utf8").replace("CHANNELS 3", "CHANNELS three");
    const line = bvh.split("\n").findIndex((l) => l.includes("CHANNELS three")) + 1;
    const imported = await cli(["import", "--format", "bvh"], bvh);
    expect(imported.code).toBe(2);
    expect(imported.stdout.length).toBe(0);
    expect(imported.stderr).toBe(`line ${line}: expected the number of channels, got "three"\n`);
  });

  it("names a bad option", async () => {
    expect((await cli(["export", "--format", "fbx"], projectText)).stderr).toMatch(/^--format: expected bvh, glb or vrma, got "fbx"/);
    expect((await cli(["fk", "--format", "bvh"], "{}")).code).toBe(2);
  });
});
