import { spawnSync } from "node:child_process";
import { readFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { maxAngleDifference } from "../src/core/index.ts";
import { clipFromProject } from "../src/formats/bvh/projectClip.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { sampleFace } from "../src/formats/sampleFace.ts";
import { type VRMAnimation, VRMAnimationLoaderPlugin } from "@pixiv/three-vrm-animation";
import { type GLTF, GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const bin = path.join(root, "bin", "elbowroom.mjs");

function cli(args: string[], input: string | Buffer) {
  const r = spawnSync(process.execPath, [bin, ...args], { input, cwd: root });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr.toString("utf8") };
}

describe("elbowroom export --format vrma, import --format vrma|glb", () => {
  it("a sign → .vrma on stdout → import → the same frames (1e-6 rad); .glb likewise", () => {
    const text = readFileSync(path.join(root, "examples/signs/mother.json"), "utf8");
    const frames = clipFromProject(parseProject(text)).frames;
    for (const format of ["vrma", "glb"]) {
      const file = cli(["export", "--format", format], text);
      expect(file.code, file.stderr).toBe(0);
      expect(file.stdout.subarray(0, 4).toString("latin1")).toBe("glTF");
      const back = cli(["import", "--format", format], file.stdout);
      expect(back.code, back.stderr).toBe(0);
      const again = clipFromProject(parseProject(back.stdout.toString("utf8"))).frames;
      expect(again.length).toBe(frames.length);
      let worst = 0;
      again.forEach((p, i) => (worst = Math.max(worst, maxAngleDifference(p, frames[i]))));
      expect(worst, format).toBeLessThan(1e-6);
    }
  });

  it("a file that is not glTF, or a BVH-only option, exits 2 with one line naming it", () => {
    const r = cli(["import", "--format", "vrma"], "not a file at all");
    expect(r.code).toBe(2);
    expect(r.stdout.length).toBe(0);
    expect(r.stderr).toMatch(/^vrma: not a readable glTF file/);
    const s = cli(["import", "--format", "glb", "--scale", "0.01"], "x");
    expect(s.code).toBe(2);
    expect(s.stderr).toMatch(/^--scale: is for BVH files/);
    const f = cli(["export", "--format", "fbx"], "{}");
    expect(f.stderr).toMatch(/^--format: expected bvh, glb or vrma, got "fbx"/);
  });

  it("a project's face keys become the .vrma's expression channels, read back by three-vrm-animation at every frame (1e-6)", async () => {
    const text = readFileSync(path.join(root, "examples/signs/yes-no-question.json"), "utf8");
    const project = parseProject(text);
    const file = cli(["export", "--format", "vrma"], text);
    expect(file.code, file.stderr).toBe(0);
    const loader = new GLTFLoader();
    loader.register((parser) => new VRMAnimationLoaderPlugin(parser));
    const bytes = file.stdout.buffer.slice(file.stdout.byteOffset, file.stdout.byteOffset + file.stdout.byteLength);
    const gltf = await new Promise<GLTF>((resolve, reject) => loader.parse(bytes, "", resolve, reject));
    const anim = (gltf.userData.vrmAnimations as VRMAnimation[])[0];
    const frames = clipFromProject(project).frames.length;
    const names = Object.keys(sampleFace(project, 0).expressions);
    expect(names).toContain("browRaise");
    let worst = 0, moved = 0;
    for (const name of names) {
      const track = anim.expressionTracks.custom.get(name) ?? anim.expressionTracks.preset.get(name as never);
      expect(track, name).toBeDefined();
      expect(track!.values.length).toBe(frames);
      for (let i = 0; i < frames; i++) {
        const want = sampleFace(project, i / project.fps).expressions[name];
        worst = Math.max(worst, Math.abs(track!.values[i] - want));
        moved = Math.max(moved, want);
      }
    }
    expect(moved).toBeGreaterThan(0.5); // the brows really rise in this example
    expect(worst).toBeLessThan(1e-6);
  });
});
