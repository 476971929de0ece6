import { spawnSync } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import type { SkinnedMesh } from "three";
import { type GLTF, GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { describe, expect, it } from "vitest";
import { AVATAR_FIXTURES, writeAvatarFile } from "./fixtures/avatars.ts";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const bin = path.join(root, "bin", "elbowroom.mjs");
const food = readFileSync(path.join(root, "examples/signs/food.json"), "utf8");

function cli(args: string[], input: string) {
  const r = spawnSync(process.execPath, [bin, ...args], { input, cwd: root, maxBuffer: 256 * 1024 * 1024 });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr.toString("utf8") };
}

describe("elbowroom export --avatar", () => {
  it("glb: the avatar's skinned mesh with the sign on its bones; bvh: its bone names (Unreal's here); a missing file is named", async () => {
    const dir = mkdtempSync(path.join(tmpdir(), "elbowroom-avatar-export-"));
    const avatar = path.join(dir, "tall.glb");
    writeFileSync(avatar, Buffer.from(await writeAvatarFile(AVATAR_FIXTURES.tall)));
    const glb = cli(["export", "--format", "glb", "--avatar", avatar], food);
    expect(glb.code, glb.stderr).toBe(0);
    const buffer = glb.stdout.buffer.slice(glb.stdout.byteOffset, glb.stdout.byteOffset + glb.stdout.byteLength) as ArrayBuffer;
    const gltf: GLTF = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, "", resolve, reject));
    let skinned = 0;
    gltf.scene.traverse((o) => void ((o as SkinnedMesh).isSkinnedMesh && skinned++));
    expect(skinned).toBeGreaterThan(0);
    expect(gltf.animations[0].duration).toBeCloseTo(0.8, 3);
    const bvh = cli(["export", "--format", "bvh", "--avatar", avatar], food);
    expect(bvh.code, bvh.stderr).toBe(0);
    const text = bvh.stdout.toString("utf8");
    expect(text).toMatch(/^HIERARCHY\nROOT pelvis\n/);
    expect(text).toMatch(/JOINT upperarm_r\n/);
    const missing = cli(["export", "--format", "glb", "--avatar", path.join(dir, "nope.vrm")], food);
    expect(missing.code).toBe(2);
    expect(missing.stdout.length).toBe(0);
    expect(missing.stderr).toMatch(/^--avatar: cannot read .*nope\.vrm \(ENOENT\)\n$/);
  }, 120_000);
});
