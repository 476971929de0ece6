/**
 * Streaming BVH export (issue 14): `export --format bvh` writes the file a chunk at a time from
 * one pose at a time, so a legitimate 1-hour project at 240 fps (864 001 frames, 1.05 GB of
 * text) is written by a process whose V8 heap is capped at 64 MB. Before, it died with
 * "Invalid string length" after 2.5 GB.
 */
import { spawn } from "node:child_process";
import { readFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { bvhChunks, exportBvh } from "../src/formats/bvh/bvhExport.ts";
import { clipFromProject, projectFrames } from "../src/formats/bvh/projectClip.ts";
import { parseProject } from "../src/formats/projectDocument.ts";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");

describe("streaming BVH export", () => {
  it("the chunks of a project's frames, joined, are exportBvh's text of its sampled clip (every sign)", () => {
    for (const name of ["food", "idea", "clothes"]) {
      const project = parseProject(readFileSync(path.join(root, "examples", "signs", `${name}.json`), "utf8"));
      const chunks = Array.from(bvhChunks(project.model, projectFrames(project, 240)));
      expect(chunks.length).toBeGreaterThan(1);
      for (const c of chunks) expect(c.endsWith("\n")).toBe(true);
      expect(chunks.join("")).toBe(exportBvh(project.model, clipFromProject(project, 240)));
    }
  });

  it("a 1-hour project at 240 fps exports through a process with a 64 MB heap (every frame line there)", async () => {
    const project = {
      version: 1,
      fps: 240,
      keys: [
        { id: "k0", time: 0, part: "torso", pose: { joints: { head: { angles: [0, 0, 0] } } } },
        { id: "k1", time: 3600, part: "torso", pose: { joints: { head: { angles: [30, 0, 0] } } } },
      ],
    };
    const child = spawn(process.execPath, ["--max-old-space-size=64", path.join(root, "bin", "elbowroom.mjs"), "export", "--format", "bvh"], { cwd: root });
    child.stdin.end(JSON.stringify(project));
    let bytes = 0, newlines = 0, head = "", stderr = "";
    child.stdout.on("data", (c: Buffer) => {
      if (head.length < 20_000) head += c.toString("utf8");
      bytes += c.length;
      for (let i = c.indexOf(10); i >= 0; i = c.indexOf(10, i + 1)) newlines++;
    });
    child.stderr.on("data", (c: Buffer) => (stderr += c.toString("utf8")));
    const code = await new Promise<number | null>((resolve) => child.on("close", resolve));
    expect(stderr).toBe("");
    expect(code).toBe(0);
    const headerLines = head.slice(0, head.indexOf("Frame Time:")).split("\n").length;
    expect(head).toMatch(/\nFrames: 864001\nFrame Time: 0\.004166666666666667\n/);
    expect(newlines).toBe(headerLines + 864_001);
    expect(bytes).toBeGreaterThan(1e9);
  }, 120_000);
});
