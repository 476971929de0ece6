/**
 * The frame count of a project runs to its last key, body or face: the bounds that `sample` and
 * `export` check before the work, and the streamed BVH export, count the frames that are made.
 */
import { readFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { commands } from "../src/cli/commands/index.ts";
import { clipFromProject, projectFrames } from "../src/formats/bvh/projectClip.ts";
import { projectFromJson } from "../src/formats/projectDocument.ts";
import { projectFrameCount } from "../src/formats/sampleProject.ts";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const question = JSON.parse(readFileSync(path.join(root, "examples/signs/yes-no-question.json"), "utf8"));

/** The yes/no question with one more brow key `at` seconds, long after its last body key (1.45 s). */
function withLateFaceKey(at: number) {
  const json = structuredClone(question);
  json.face.expressions[0].keys.push({ id: "late", time: at, weight: 0.5, interpolation: { mode: "blend", ease: "linear" } });
  return json;
}

describe("a project's frame count", () => {
  it("runs to the last face key when the face outlasts the body, and streamed BVH export makes as many frames as the clip", () => {
    const project = projectFromJson(withLateFaceKey(3));
    expect(projectFrameCount(project)).toBe(91); // 0 … 3 s at 30 fps
    expect(projectFrames(project).count).toBe(clipFromProject(project).frames.length);
  });

  it("is what sample's frame bound checks: a face key 100 s out at 240 fps is refused before sampling", () => {
    expect(() => commands.sample.run({ project: withLateFaceKey(100), fps: 240 })).toThrow(/^fps: .*24001 frames/);
  });
});
