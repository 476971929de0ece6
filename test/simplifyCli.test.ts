import { PassThrough, Readable } from "node:stream";
import { describe, expect, it } from "vitest";
import { allKeys } from "../src/animation/index.ts";
import { main } from "../src/cli/main.ts";
import { createBodyModel } from "../src/core/index.ts";
import { exportBvh } from "../src/formats/bvh/bvhExport.ts";
import { projectFromClip } from "../src/formats/bvh/projectClip.ts";
import { parseProject, serializeProject } from "../src/formats/projectDocument.ts";
import { smoothClip } from "./support/conventionBvh.ts";

const model = createBodyModel();
const clip = smoothClip(model, 9, 40);
const projectText = serializeProject(projectFromClip(clip, model.stature));

async function cli(args: string[], input: string) {
  const stdout = new PassThrough(), stderr = new PassThrough();
  const out: Buffer[] = [], err: Buffer[] = [];
  stdout.on("data", (c: Buffer) => out.push(c));
  stderr.on("data", (c: Buffer) => err.push(c));
  const code = await main(args, { stdin: Readable.from([Buffer.from(input)]), stdout, stderr });
  return { code, stdout: Buffer.concat(out).toString("utf8"), stderr: Buffer.concat(err).toString("utf8") };
}

describe("elbowroom simplify", () => {
  it("takes a project on stdin and writes it back with fewer keys", async () => {
    const r = await cli(["simplify"], projectText);
    expect(r.stderr).toBe("");
    expect(r.code).toBe(0);
    const keys = allKeys(parseProject(r.stdout).animation).length;
    expect(keys).toBeLessThanOrEqual(90); // 86 measured
    const loose = await cli(["simplify", "--mm", "5", "--degrees", "2"], projectText);
    expect(loose.code).toBe(0);
    expect(allKeys(parseProject(loose.stdout).animation).length).toBeLessThan(keys);
  });

  it("answers a JSON request with the counts and the reached error", async () => {
    const r = await cli(["simplify"], JSON.stringify({ project: JSON.parse(projectText), jointDegrees: 0.5 }));
    expect(r.code).toBe(0);
    const out = JSON.parse(r.stdout);
    expect(out.before).toBe(200);
    expect(out.after).toBe(allKeys(parseProject(JSON.stringify(out.project)).animation).length);
    expect(out.error.jointDegrees).toBeLessThanOrEqual(0.5);
    expect(out.error.fingertipMm).toBeLessThanOrEqual(0.5);
  });

  it("refuses a bad tolerance with exit code 2 naming the option", async () => {
    const r = await cli(["simplify", "--degrees", "-1"], projectText);
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(/--degrees/);
    expect(r.stdout).toBe("");
  });

  it("import --format bvh reduces the keys; --simplify off keeps every frame", async () => {
    const bvh = exportBvh(model, clip);
    const reduced = await cli(["import", "--format", "bvh"], bvh);
    const every = await cli(["import", "--format", "bvh", "--simplify", "off"], bvh);
    expect(allKeys(parseProject(every.stdout).animation).length).toBe(200);
    expect(allKeys(parseProject(reduced.stdout).animation).length).toBeLessThanOrEqual(90); // 86 measured
    const json = JSON.parse((await cli(["import"], JSON.stringify({ bvh }))).stdout);
    expect(json.keys.before).toBe(200);
    expect(json.keys.error.fingertipMm).toBeLessThanOrEqual(0.5);
  });
});
