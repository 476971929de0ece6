// Motion exported onto the avatar: its own mesh and skeleton (.glb), its own names and rest (BVH), read back by three.js.
import { readFileSync } from "node:fs";
import { type Bone, type Object3D, Quaternion, type SkinnedMesh, Vector3 } from "three";
import { BVHLoader } from "three/examples/jsm/loaders/BVHLoader.js";
import { type GLTF, GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { describe, expect, it } from "vitest";
import { createFkData, forwardKinematics } from "../src/core/index.ts";
import { exportAvatarBvh, exportAvatarGlb } from "../src/adapters/three/avatarAnimationExport.ts";
import { readAvatar } from "../src/formats/avatar/avatarFile.ts";
import { clipFromProject } from "../src/formats/bvh/projectClip.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { retargetProject } from "../src/formats/retargetProject.ts";
import { AVATAR_FIXTURES, writeAvatarFile } from "./fixtures/avatars.ts";
import { player } from "./support/interchange.ts";

const food = parseProject(readFileSync(new URL("../examples/signs/food.json", import.meta.url), "utf8"));

async function avatarAndClip(key: "mixamo" | "vrm0" | "tall") {
  const fixture = AVATAR_FIXTURES[key];
  const file = await readAvatar(await writeAvatarFile(fixture), `${fixture.name}.${fixture.format === "glb" ? "glb" : "vrm"}`);
  const { project } = retargetProject(food, file.avatar.model);
  const clip = clipFromProject(project);
  const model = file.avatar.model;
  const fk = createFkData(model);
  const facingInv = new Quaternion(...file.facing).invert();
  /** Where the model's FK puts `bone` at frame f, in the file's scene frame. */
  const expected = (f: number, bone: string) => {
    forwardKinematics(model, clip.frames[f], fk);
    return new Vector3().fromArray(fk.worldPosition[model.jointIndex[bone as keyof typeof model.jointIndex]]).applyQuaternion(facingInv);
  };
  return { file, clip, expected };
}

describe("export onto the avatar", () => {
  for (const key of ["mixamo", "vrm0", "tall"] as const) {
    it(`--format glb on ${AVATAR_FIXTURES[key].name}: its skinned mesh and skeleton, FOOD retargeted on its bones; GLTFLoader + AnimationMixer put every bone where FK does (1e-5 m, every frame)`, async () => {
      const { file, clip, expected } = await avatarAndClip(key);
      const names = Object.fromEntries(Object.entries(file.bones).map(([bone, node]) => [bone, node!.name]));
      const buffer = await exportAvatarGlb(file, clip);
      const loaded: GLTF = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, "", resolve, reject));
      let skinned = 0;
      const byName = new Map<string, Object3D>();
      loaded.scene.traverse((o) => {
        if ((o as SkinnedMesh).isSkinnedMesh) skinned++;
        byName.set(o.name, o);
      });
      expect(skinned).toBeGreaterThan(0);
      expect(loaded.animations).toHaveLength(1);
      const play = player(loaded.scene, loaded.animations[0]);
      let worst = 0;
      for (let f = 0; f < clip.frames.length; f++) {
        play.at(f / clip.fps);
        for (const [bone, name] of Object.entries(names)) {
          const node = byName.get(file.bones[bone as keyof typeof file.bones]!.name) ?? byName.get(name);
          expect(node, bone).toBeDefined();
          worst = Math.max(worst, node!.getWorldPosition(new Vector3()).distanceTo(expected(f, bone)));
        }
      }
      expect(worst).toBeLessThan(1e-5);
    }, 60_000);
  }

  for (const key of ["mixamo", "tall"] as const) {
    it(`--format bvh on ${AVATAR_FIXTURES[key].name}: its bone names and rest pose; three.js's BVHLoader plays every joint where FK puts it (1e-5 m, every frame)`, async () => {
      const { file, clip, expected } = await avatarAndClip(key);
      const text = exportAvatarBvh(file, clip);
      const bvh = new BVHLoader().parse(text);
      const rawNames = new Map(Object.entries(file.bones).map(([bone, node]) => [node!.name.replace(/[\s{}]/g, "_"), bone]));
      const joints = new Map<string, Bone>();
      for (const b of bvh.skeleton.bones) if (rawNames.has(b.name)) joints.set(rawNames.get(b.name)!, b);
      expect(joints.size).toBe(Object.keys(file.bones).length);
      const root = bvh.skeleton.bones[0];
      const play = player(root, bvh.clip);
      let worst = 0;
      for (let f = 0; f < clip.frames.length; f++) {
        play.at(f / clip.fps);
        for (const [bone, node] of joints) worst = Math.max(worst, node.getWorldPosition(new Vector3()).multiplyScalar(0.01).distanceTo(expected(f, bone)));
      }
      expect(worst).toBeLessThan(1e-5);
      // Channels at zero are the file's own rest (an A-pose here): a fresh parse, unplayed, has every joint where the file's bone is at rest.
      const rest = new BVHLoader().parse(text);
      rest.skeleton.bones[0].updateMatrixWorld(true);
      file.gltf.scene.updateMatrixWorld(true);
      let restWorst = 0;
      for (const b of rest.skeleton.bones) {
        const bone = rawNames.get(b.name);
        if (!bone) continue;
        const fileBone = file.bones[bone as keyof typeof file.bones]!;
        const offsetFromHips = fileBone.getWorldPosition(new Vector3()).sub(file.bones.hips!.getWorldPosition(new Vector3()));
        restWorst = Math.max(restWorst, b.getWorldPosition(new Vector3()).multiplyScalar(0.01).distanceTo(offsetFromHips));
      }
      expect(restWorst).toBeLessThan(1e-6);
    }, 60_000);
  }
});
