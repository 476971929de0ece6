import type { Bone, SkinnedMesh } from "three";
import { type GLTF, GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { describe, expect, it } from "vitest";
import { createBodyModel, distance3 } from "../src/core/index.ts";
import { exportGlb } from "../src/formats/gltf/glbExport.ts";
import { fkFrames, player, randomClip } from "./support/interchange.ts";

const model = createBodyModel();
const clip = randomClip(model, 41, 16);
const fk = fkFrames(model, clip);

function load(buffer: ArrayBuffer): Promise<GLTF> {
  return new Promise((resolve, reject) => new GLTFLoader().parse(buffer, "", resolve, reject));
}

describe("glTF export", () => {
  it("opens in three.js's GLTFLoader and plays in its AnimationMixer as a skinned figure with the bones where FK puts them, every frame (1e-5 m)", async () => {
    const buffer = await exportGlb(model, clip);
    expect(new TextDecoder().decode(new Uint8Array(buffer, 0, 4))).toBe("glTF");
    const gltf = await load(buffer);
    const bones = new Map<string, Bone>();
    let mesh: SkinnedMesh | undefined;
    gltf.scene.traverse((o) => {
      if ((o as Bone).isBone) bones.set(o.name, o as Bone);
      if ((o as SkinnedMesh).isSkinnedMesh) mesh = o as SkinnedMesh;
    });
    expect(mesh?.skeleton.bones.length).toBe(model.joints.length);
    expect(gltf.animations).toHaveLength(1);
    const animation = gltf.animations[0];
    expect(animation.duration).toBeCloseTo((clip.frames.length - 1) / clip.fps, 5);
    const play = player(gltf.scene, animation);
    let worst = 0;
    for (let f = 0; f < clip.frames.length; f++) {
      play.at(f / clip.fps);
      for (const joint of model.joints) {
        const bone = bones.get(joint.name);
        expect(bone, joint.name).toBeDefined();
        worst = Math.max(worst, distance3(bone!.getWorldPosition(bone!.position.clone()).toArray(), fk[f].joints[joint.index]));
      }
    }
    expect(worst).toBeLessThan(1e-5);
  });
});
