// `export --format vrma --avatar` played on that avatar's .vrm by the real loaders in Node (three-vrm's VRMLoaderPlugin,
// three-vrm-animation's createVRMAnimationClip, AnimationMixer): on a VRM whose rest is not an exact T-pose the rotations
// are written relative to its rest, so its bones land where the avatar model's FK puts them. (In Chromium: e2e/vrma-roundtrip.e2e.ts.)
import { VRMLoaderPlugin, type VRM } from "@pixiv/three-vrm";
import { type VRMAnimation, VRMAnimationLoaderPlugin, createVRMAnimationClip } from "@pixiv/three-vrm-animation";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { AnimationMixer, Quaternion, Vector3 } from "three";
import { type GLTF, GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { describe, expect, it } from "vitest";
import { commands } from "../src/cli/commands/index.ts";
import { loadAvatarContext } from "../src/cli/avatarContext.ts";
import { createFkData, forwardKinematics } from "../src/core/index.ts";
import { clipFromProject } from "../src/formats/bvh/projectClip.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { retargetProject } from "../src/formats/retargetProject.ts";
import { exportVrma } from "../src/formats/vrma/vrmaExport.ts";
import { createFaceSampler } from "../src/formats/sampleFace.ts";
import { AVATAR_FIXTURES, writeAvatarFile } from "./fixtures/avatars.ts";

const foodText = readFileSync(new URL("../examples/signs/food.json", import.meta.url), "utf8");
const dir = mkdtempSync(path.join(tmpdir(), "elbowroom-vrma-avatar-"));

function parse(bytes: ArrayBuffer | Uint8Array): Promise<GLTF> {
  const loader = new GLTFLoader();
  loader.register((parser) => new VRMLoaderPlugin(parser));
  loader.register((parser) => new VRMAnimationLoaderPlugin(parser));
  const b = bytes instanceof Uint8Array ? bytes.slice().buffer : bytes;
  return new Promise((resolve, reject) => loader.parse(b, "", resolve, reject));
}

async function worstOn(key: "vrm0" | "child", rest: boolean): Promise<number> {
  const fixture = AVATAR_FIXTURES[key];
  const vrmBytes = await writeAvatarFile(fixture);
  const file = path.join(dir, `${fixture.name}.vrm`);
  writeFileSync(file, Buffer.from(vrmBytes));
  const { file: avatar } = await loadAvatarContext(file);
  const model = avatar.avatar.model;
  const clip = clipFromProject(retargetProject(parseProject(foodText), model).project);
  const vrma = rest ? ((await commands.export.stream!(foodText, { format: "vrma", avatar: file })) as Uint8Array) : new Uint8Array(await exportVrma(model, clip));
  const vrm = (await parse(vrmBytes)).userData.vrm as VRM;
  const animation = ((await parse(vrma)).userData.vrmAnimations as VRMAnimation[])[0];
  const mixer = new AnimationMixer(vrm.scene);
  mixer.clipAction(createVRMAnimationClip(animation, { ...vrm, lookAt: null } as unknown as VRM)).play();
  const fk = createFkData(model);
  const facingInv = new Quaternion(...avatar.facing).invert();
  const bones = Object.keys(avatar.bones).filter((b) => b in model.jointIndex) as (keyof typeof model.jointIndex)[];
  let worst = 0;
  for (let f = 0; f < clip.frames.length; f += 3) {
    mixer.setTime(f / clip.fps);
    vrm.humanoid.update();
    vrm.scene.updateMatrixWorld(true);
    forwardKinematics(model, clip.frames[f], fk);
    for (const b of bones) {
      const want = new Vector3().fromArray(fk.worldPosition[model.jointIndex[b]]).applyQuaternion(facingInv);
      worst = Math.max(worst, vrm.humanoid.getRawBoneNode(b)!.getWorldPosition(new Vector3()).distanceTo(want));
    }
  }
  return worst;
}

describe("VRMA exported onto an avatar, played on it", () => {
  it("VRM 0.x with its arms 5° down at rest and a child with them 20° down: every bone within 1e-6 m of FK (measured 6.4e-8 / 3.3e-8 m); written relative to the T-pose instead, 5.7 / 16.9 cm off", async () => {
    for (const key of ["vrm0", "child"] as const) {
      expect(await worstOn(key, true), key).toBeLessThan(1e-6);
      expect(await worstOn(key, false), key).toBeGreaterThan(0.02);
    }
  }, 120_000);
});

describe("VRMA exported onto an avatar carries the face", () => {
  it("FOOD's mouthOpen key track reaches the avatar's file as an expression channel the loader reads, each frame within 1e-7 of the face sampler (float32)", async () => {
    const fixture = AVATAR_FIXTURES.vrm1;
    const file = path.join(dir, `${fixture.name}-face.vrm`);
    writeFileSync(file, Buffer.from(await writeAvatarFile(fixture)));
    const { file: avatar } = await loadAvatarContext(file);
    const project = retargetProject(parseProject(foodText), avatar.avatar.model).project;
    const clip = clipFromProject(project);
    const vrma = (await commands.export.stream!(foodText, { format: "vrma", avatar: file })) as Uint8Array;
    const animation = ((await parse(vrma)).userData.vrmAnimations as VRMAnimation[])[0];
    const track = animation.expressionTracks.custom.get("mouthOpen");
    expect(track, "mouthOpen channel").toBeDefined();
    const sample = createFaceSampler(project);
    const values = Array.from(track!.values);
    expect(values.length).toBe(clip.frames.length);
    const worst = Math.max(...values.map((v, i) => Math.abs(v - (sample(i / clip.fps).expressions.mouthOpen ?? 0))));
    expect(worst).toBeLessThan(1e-7);
    expect(Math.max(...values)).toBeGreaterThan(0.5); // the mouth opens as the hand arrives
  }, 120_000);
});
