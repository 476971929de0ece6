// VRM Animation export and import, read back by the real loader (@pixiv/three-vrm-animation in three.js's GLTFLoader).
import { VRMHumanoid, type VRMHumanBones, type VRM } from "@pixiv/three-vrm";
import { type VRMAnimation, VRMAnimationLoaderPlugin, createVRMAnimationClip } from "@pixiv/three-vrm-animation";
import { AnimationMixer, Bone, Group, Quaternion, Vector3 } from "three";
import { type GLTF, GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { describe, expect, it } from "vitest";
import { readFileSync } from "node:fs";
import { boneNames, createBodyModel, createFkData, forwardKinematics, maxAngleDifference, distance3 } from "../src/core/index.ts";
import { exportVrma } from "../src/formats/vrma/vrmaExport.ts";
import { importGltfAnimation, importVrma } from "../src/adapters/three/animationImport.ts";
import { exportGlb } from "../src/formats/gltf/glbExport.ts";
import { clipFromProject, projectFromClip } from "../src/formats/bvh/projectClip.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { DocumentError } from "../src/formats/documentError.ts";
import { randomClip } from "./support/interchange.ts";

const model = createBodyModel();
const clip = randomClip(model, 77, 12);

function load(buffer: ArrayBuffer): Promise<GLTF> {
  const loader = new GLTFLoader();
  loader.register((parser) => new VRMAnimationLoaderPlugin(parser));
  return new Promise((resolve, reject) => loader.parse(buffer, "", resolve, reject));
}

/** A VRM humanoid built from raw bones in T-pose with rolled axes (as real files have), facing `yaw`. */
function rawVrm(yaw: number) {
  const root = new Group();
  const raw: Record<string, Bone> = {};
  const rest = model.joints.map(() => new Vector3());
  const up = new Vector3(0, 1, 0);
  for (const j of model.joints) {
    const bone = new Bone();
    bone.name = `raw_${j.name}`;
    const o = new Vector3().fromArray(j.offset).applyAxisAngle(up, yaw);
    if (j.parent >= 0) rest[j.index].copy(rest[j.parent]).add(o);
    else rest[j.index].copy(o);
    const parent = j.parent >= 0 ? raw[model.joints[j.parent].name] : null;
    const parentWorld = parent ? parent.getWorldQuaternion(new Quaternion()) : new Quaternion();
    const world = new Quaternion().setFromAxisAngle(new Vector3(3, -1, 2).normalize(), 0.7 * j.index);
    bone.quaternion.copy(parentWorld.clone().invert().multiply(world));
    bone.position.copy(parent ? rest[j.index].clone().sub(rest[j.parent]).applyQuaternion(parentWorld.clone().invert()) : o);
    (parent ?? root).add(bone);
    bone.updateMatrixWorld(true);
    raw[j.name] = bone;
  }
  const humanBones = Object.fromEntries(boneNames.map((b) => [b, { node: raw[b] }])) as unknown as VRMHumanBones;
  const humanoid = new VRMHumanoid(humanBones);
  root.add(humanoid.normalizedHumanBonesRoot);
  root.updateMatrixWorld(true);
  return { root, raw, humanoid };
}

describe("VRMA export, read by @pixiv/three-vrm-animation", () => {
  for (const [version, yaw] of [["1", 0], ["0", Math.PI]] as const) {
    it(`applied to a VRM ${version === "1" ? "1.0 (facing +Z)" : "0.x (facing −Z)"} with rolled bone axes, every bone is where elbowroom's FK puts it at every frame (1e-5 m)`, async () => {
      const buffer = await exportVrma(model, clip);
      const gltf = await load(buffer);
      expect((gltf.parser.json as { extensionsUsed: string[] }).extensionsUsed).toContain("VRMC_vrm_animation");
      const animations = gltf.userData.vrmAnimations as VRMAnimation[];
      expect(animations).toHaveLength(1);
      const { root, raw, humanoid } = rawVrm(yaw);
      const vrm = { humanoid, meta: { metaVersion: version }, scene: root, expressionManager: undefined, lookAt: undefined } as unknown as VRM;
      const animationClip = createVRMAnimationClip(animations[0], vrm);
      expect(animationClip.tracks.length).toBe(model.joints.length + 1);
      const mixer = new AnimationMixer(root);
      mixer.clipAction(animationClip).play();
      const fk = createFkData(model);
      const turn = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), yaw);
      let worst = 0;
      clip.frames.forEach((pose, f) => {
        mixer.setTime(f / clip.fps);
        humanoid.update();
        root.updateMatrixWorld(true);
        forwardKinematics(model, pose, fk);
        for (const j of model.joints) {
          const expected = new Vector3().fromArray(fk.worldPosition[j.index]).applyQuaternion(turn);
          worst = Math.max(worst, raw[j.name].getWorldPosition(new Vector3()).distanceTo(expected));
        }
      });
      // Measured: about 1e-6 m (float32 keys).
      expect(worst).toBeLessThan(1e-5);
    });
  }

  it("carries expression weights as the spec's expression nodes (preset and custom), read back by the loader (1e-7)", async () => {
    const aa = clip.frames.map((_, i) => i / (clip.frames.length - 1));
    const squint = clip.frames.map((_, i) => (i % 2) * 0.5);
    const gltf = await load(await exportVrma(model, clip, { expressions: { aa, squint } }));
    const anim = (gltf.userData.vrmAnimations as VRMAnimation[])[0];
    const preset = anim.expressionTracks.preset.get("aa")!;
    const custom = anim.expressionTracks.custom.get("squint")!;
    expect(Array.from(preset.values).every((v, i) => Math.abs(v - aa[i]) < 1e-7)).toBe(true);
    expect(Array.from(custom.values).every((v, i) => Math.abs(v - squint[i]) < 1e-7)).toBe(true);
  });

  it("refuses expression weights out of range or of the wrong count, naming the field", async () => {
    await expect(exportVrma(model, clip, { expressions: { aa: [2, ...clip.frames.slice(1).map(() => 0)] } })).rejects.toThrow(/^expressions\.aa\[0\]: expected a weight from 0 to 1, got 2/);
    await expect(exportVrma(model, clip, { expressions: { aa: [0] } })).rejects.toThrow(/^expressions\.aa: expected 12 weights/);
  });
});

describe("VRMA and glb import", () => {
  it("import of an exported .vrma gives the clip back (1e-6 rad, 1e-6 m) at its frame rate", async () => {
    const bytes = new Uint8Array(await exportVrma(model, clip));
    const back = await importVrma(model, bytes);
    expect(back.clip.fps).toBe(30);
    expect(back.clip.frames.length).toBe(clip.frames.length);
    expect(back.missing).toEqual([]);
    let worstAngle = 0, worstRoot = 0;
    back.clip.frames.forEach((pose, f) => {
      worstAngle = Math.max(worstAngle, maxAngleDifference(pose, clip.frames[f]));
      worstRoot = Math.max(worstRoot, distance3(pose.rootPosition, clip.frames[f].rootPosition));
      for (let c = 0; c < 4; c++) worstRoot = Math.max(worstRoot, Math.abs(pose.rootRotation[c] - clip.frames[f].rootRotation[c]));
    });
    expect(worstAngle).toBeLessThan(1e-6);
    expect(worstRoot).toBeLessThan(1e-6);
  });

  it("a sign exported as .vrma and imported is the project back: every sampled frame within 1e-6 rad, arm keys with recovered IK", async () => {
    const project = parseProject(readFileSync(new URL("../examples/signs/clothes.json", import.meta.url), "utf8"));
    const frames = clipFromProject(project);
    const back = await importVrma(project.model, new Uint8Array(await exportVrma(project.model, frames)));
    const imported = projectFromClip(back.clip, project.model.stature);
    const again = clipFromProject(imported);
    expect(again.frames.length).toBe(frames.frames.length);
    let worst = 0;
    again.frames.forEach((pose, f) => (worst = Math.max(worst, maxAngleDifference(pose, frames.frames[f]))));
    expect(worst).toBeLessThan(1e-6);
    const armKey = imported.animation.tracks.rightArm.keys[3];
    expect(armKey.arm!.articulator.landmark).toBe("rightMiddleTip");
    const fk = forwardKinematics(imported.model, again.frames[3], createFkData(imported.model));
    expect(distance3(armKey.arm!.target, fk.landmarkPosition[imported.model.landmarkIndex.get("rightMiddleTip")!])).toBeLessThan(1e-9);
  });

  it("import of a glTF humanoid's first animation (elbowroom's own .glb) gives the clip back (1e-6 rad)", async () => {
    const back = await importGltfAnimation(model, new Uint8Array(await exportGlb(model, clip)));
    expect(back.clip.frames.length).toBe(clip.frames.length);
    let worst = 0;
    back.clip.frames.forEach((pose, f) => (worst = Math.max(worst, maxAngleDifference(pose, clip.frames[f]))));
    expect(worst).toBeLessThan(1e-6);
  });

  it("bad files are DocumentErrors naming the format: not glTF, no VRM animation, no animation", async () => {
    await expect(importVrma(model, new TextEncoder().encode("hello, not a file"))).rejects.toThrow(/^vrma: not a readable glTF file/);
    const glb = new Uint8Array(await exportGlb(model, clip));
    await expect(importVrma(model, glb)).rejects.toThrow(/^vrma: no VRM animation in the file/);
    await expect(importVrma(model, new Uint8Array(4))).rejects.toBeInstanceOf(DocumentError);
  });
});
