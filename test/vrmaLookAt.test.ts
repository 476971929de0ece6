// VRMA's look-at channel: written from the project's gaze, read by the real loader (@pixiv/three-vrm-animation's
// VRMLookAtQuaternionProxy driving three-vrm's VRMLookAt and its bone applier), and read back on import into the gaze track.
import { VRMHumanoid, VRMLookAt, VRMLookAtBoneApplier, VRMLookAtRangeMap, type VRMHumanBones, type VRM } from "@pixiv/three-vrm";
import { type VRMAnimation, VRMAnimationLoaderPlugin, VRMLookAtQuaternionProxy, createVRMAnimationClip } from "@pixiv/three-vrm-animation";
import { AnimationMixer, Bone, Group, Quaternion, Vector3 } from "three";
import { type GLTF, GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { describe, expect, it } from "vitest";
import { readFileSync } from "node:fs";
import { boneNames, createFkData, forwardKinematics, gazeDirection, quat } from "../src/core/index.ts";
import { commands } from "../src/cli/commands/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { clipFromProject } from "../src/formats/bvh/projectClip.ts";
import { createFaceSampler } from "../src/formats/sampleFace.ts";
import { lookAtOrigin } from "../src/formats/vrma/vrmaGaze.ts";
import { exportVrma } from "../src/formats/vrma/vrmaExport.ts";
import { importAnimationProject } from "../src/adapters/three/animationProject.ts";

const DEG = Math.PI / 180;

/** FOOD with the head turned and a gaze held down-left, then up and to the left (beyond the eyes' range), then moving from the viewer to up-right. */
function gazeProject() {
  const json = JSON.parse(readFileSync(new URL("../examples/signs/food.json", import.meta.url), "utf8"));
  json.keys[0].pose.joints.head.angles = [8, 12, -6];
  json.face.gaze = [
    { id: "g1", time: 0, target: { kind: "point", point: [0.5, 1.2, 1.4] }, interpolation: { mode: "hold", ease: "inOut" } },
    { id: "g2", time: 0.3, target: { kind: "point", point: [1.5, 2.4, 0.9] }, interpolation: { mode: "hold", ease: "linear" } },
    { id: "g3", time: 0.45, target: { kind: "viewer" }, interpolation: { mode: "blend", ease: "linear" } },
    { id: "g4", time: 0.8, target: { kind: "point", point: [-0.4, 1.7, 1.5] }, interpolation: { mode: "blend", ease: "linear" } },
  ];
  return json;
}

async function exportThroughCli(json: unknown): Promise<Uint8Array> {
  return (await commands.export.stream!(JSON.stringify(json), { format: "vrma" })) as Uint8Array;
}

function load(bytes: Uint8Array): Promise<GLTF> {
  const loader = new GLTFLoader();
  loader.register((parser) => new VRMAnimationLoaderPlugin(parser));
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  return new Promise((resolve, reject) => loader.parse(buffer, "", resolve, reject));
}

/**
 * A VRM humanoid of `model`'s proportions from raw bones with rolled axes, with eye bones and a bone-type
 * VRMLookAt whose range maps pass angles through unchanged (inputMaxValue = outputScale = 90°), facing `yaw`.
 */
function vrmWithEyes(model: ReturnType<typeof parseProject>["model"], yaw: number) {
  const root = new Group();
  const raw: Record<string, Bone> = {};
  const up = new Vector3(0, 1, 0);
  const rest = new Map<string, Vector3>();
  const origin = lookAtOrigin(model);
  const specs = [
    ...model.joints.map((j) => ({ name: j.name, parent: j.parent >= 0 ? model.joints[j.parent].name : null, offset: Array.from(j.offset), index: j.index })),
    // Eye bones at the eyes' centres of rotation, beside the look-at origin (head frame = world at the T-pose rest).
    { name: "leftEye", parent: "head", offset: [origin[0] + 0.031, origin[1], origin[2]], index: 90 },
    { name: "rightEye", parent: "head", offset: [origin[0] - 0.031, origin[1], origin[2]], index: 91 },
  ];
  for (const s of specs) {
    const bone = new Bone();
    bone.name = `raw_${s.name}`;
    const o = new Vector3().fromArray(s.offset).applyAxisAngle(up, yaw);
    const parent = s.parent ? raw[s.parent] : null;
    rest.set(s.name, parent ? rest.get(s.parent!)!.clone().add(o) : o);
    const parentWorld = parent ? parent.getWorldQuaternion(new Quaternion()) : new Quaternion();
    const world = new Quaternion().setFromAxisAngle(new Vector3(3, -1, 2).normalize(), 0.7 * s.index);
    bone.quaternion.copy(parentWorld.clone().invert().multiply(world));
    bone.position.copy(parent ? rest.get(s.name)!.clone().sub(rest.get(s.parent!)!).applyQuaternion(parentWorld.clone().invert()) : o);
    (parent ?? root).add(bone);
    bone.updateMatrixWorld(true);
    raw[s.name] = bone;
  }
  const humanBones = Object.fromEntries([...boneNames, "leftEye", "rightEye"].map((b) => [b, { node: raw[b] }])) as unknown as VRMHumanBones;
  const humanoid = new VRMHumanoid(humanBones);
  root.add(humanoid.normalizedHumanBonesRoot);
  root.updateMatrixWorld(true);
  const map = () => new VRMLookAtRangeMap(90, 90);
  const applier = new VRMLookAtBoneApplier(humanoid, map(), map(), map(), map());
  const lookAt = new VRMLookAt(humanoid, applier);
  lookAt.offsetFromHeadBone.fromArray(origin);
  const front = new Vector3(0, 0, 1).applyAxisAngle(up, yaw);
  applier.faceFront.copy(front);
  lookAt.faceFront.copy(front);
  const proxy = new VRMLookAtQuaternionProxy(lookAt);
  proxy.name = "VRMLookAtQuaternionProxy";
  root.add(proxy);
  const eyeRest = { left: raw.leftEye.getWorldQuaternion(new Quaternion()), right: raw.rightEye.getWorldQuaternion(new Quaternion()) };
  return { root, raw, humanoid, lookAt, eyeRest, front };
}

describe("VRMA look-at from the gaze track", () => {
  it("writes the spec's lookAt node (a child of the head at the eyes' midpoint) with a rotation channel, and no look-at without gaze keys", async () => {
    const bytes = await exportThroughCli(gazeProject());
    const gltf = await load(bytes);
    const json = gltf.parser.json as { nodes: { name: string; children?: number[]; translation?: number[] }[]; extensions: Record<string, { lookAt?: { node: number; offsetFromHeadBone: number[] } }> };
    const ext = json.extensions.VRMC_vrm_animation.lookAt!;
    expect(json.nodes[ext.node].name).toBe("lookAt");
    expect(json.nodes.find((n) => n.name === "head")!.children).toContain(ext.node);
    const project = parseProject(JSON.stringify(gazeProject()));
    ext.offsetFromHeadBone.forEach((v, c) => expect(Math.abs(v - lookAtOrigin(project.model)[c])).toBeLessThan(1e-12));
    const anim = (gltf.userData.vrmAnimations as VRMAnimation[])[0];
    expect(anim.lookAtTrack!.values.length).toBe(4 * clipFromProject(project).frames.length);

    const plain = JSON.parse(readFileSync(new URL("../examples/signs/food.json", import.meta.url), "utf8"));
    delete plain.face;
    const none = (await load(await exportThroughCli(plain))).parser.json as { extensions: Record<string, { lookAt?: unknown }> };
    expect(none.extensions.VRMC_vrm_animation.lookAt).toBeUndefined();
  });

  for (const [version, facing] of [["1", 0], ["0", Math.PI]] as const) {
    it(`applied by three-vrm-animation to a VRM ${version === "1" ? "1.0 (facing +Z)" : "0.x (facing −Z)"}, the eyes look where elbowroom's gaze (the two eyes' mean) points at every frame (5e-7 rad)`, async () => {
      const json = gazeProject();
      const project = parseProject(JSON.stringify(json));
      const model = project.model;
      const clip = clipFromProject(project);
      const anim = ((await load(await exportThroughCli(json))).userData.vrmAnimations as VRMAnimation[])[0];
      const { root, raw, humanoid, lookAt, eyeRest, front } = vrmWithEyes(model, facing);
      const vrm = { humanoid, meta: { metaVersion: version }, scene: root, expressionManager: undefined, lookAt } as unknown as VRM;
      const mixer = new AnimationMixer(root);
      mixer.clipAction(createVRMAnimationClip(anim, vrm)).play();
      const sample = createFaceSampler(project);
      const fk = createFkData(model);
      const turn = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), facing);
      const expected = new Float64Array(3), head = quat();
      let worstAngles = 0, worstDirection = 0, largest = 0;
      clip.frames.forEach((pose, f) => {
        mixer.setTime(f / clip.fps);
        humanoid.update();
        root.updateMatrixWorld(true);
        lookAt.update(0);
        root.updateMatrixWorld(true);
        const g = sample(f / clip.fps).gaze.lookAt;
        // The loader's yaw and pitch (VRM's pitch is positive down) are elbowroom's.
        worstAngles = Math.max(worstAngles, Math.abs(lookAt.yaw - g.yaw) * DEG, Math.abs(-lookAt.pitch - g.pitch) * DEG);
        largest = Math.max(largest, Math.abs(g.yaw), Math.abs(g.pitch));
        forwardKinematics(model, pose, fk);
        head.set(fk.worldRotation[model.jointIndex.head]);
        gazeDirection({ yaw: g.yaw * DEG, pitch: g.pitch * DEG, clamped: false }, head, expected);
        const want = new Vector3().fromArray(expected).applyQuaternion(turn);
        for (const side of ["left", "right"] as const) {
          const eye = raw[`${side}Eye`].getWorldQuaternion(new Quaternion()).multiply(eyeRest[side].clone().invert());
          worstDirection = Math.max(worstDirection, front.clone().applyQuaternion(eye).angleTo(want));
        }
      });
      // The gaze really turns (beyond 20°), so a sign or axis slip would show.
      expect(largest).toBeGreaterThan(20);
      // Measured: yaw/pitch 2.4e-7 rad, eye directions 2.6e-7 rad (float32 quaternions in the file).
      expect(worstAngles).toBeLessThan(5e-7);
      expect(worstDirection).toBeLessThan(5e-7);
    });
  }

  it("import --format vrma reads the look-at back into the gaze track: the eyes' mean angles within 2e-7 rad at every frame no eye's range clamps", async () => {
    const project = parseProject(JSON.stringify(gazeProject()));
    const bytes = await exportThroughCli(gazeProject());
    const { project: back, report } = await importAnimationProject("vrma", bytes);
    const clip = clipFromProject(project);
    expect(report.gaze!.keys).toBe(clip.frames.length);
    const a = createFaceSampler(project), b = createFaceSampler(back);
    let worst = 0, compared = 0, clamped = 0;
    for (let f = 0; f < clip.frames.length; f++) {
      const ga = a(f / clip.fps).gaze, gb = b(f / clip.fps).gaze;
      if (ga.left.clamped || ga.right.clamped || gb.left.clamped || gb.right.clamped) {
        clamped++;
        continue;
      }
      compared++;
      worst = Math.max(worst, Math.abs(ga.lookAt.yaw - gb.lookAt.yaw) * DEG, Math.abs(ga.lookAt.pitch - gb.lookAt.pitch) * DEG);
    }
    // The jump up and to the left is beyond the eyes' range: those frames are counted, the rest compared.
    expect(report.gaze!.clampedFrames).toBeGreaterThan(0);
    expect(clamped).toBeGreaterThanOrEqual(report.gaze!.clampedFrames);
    expect(compared).toBeGreaterThan(clip.frames.length / 2);
    // Measured 5.2e-8 rad (float32 in the file; the far gaze point's ±1e-4 rad per eye cancels in the mean).
    expect(worst).toBeLessThan(2e-7);
  });

  it("a file whose look-at stays straight ahead gives no gaze keys; bad look-at angles are refused naming the field", async () => {
    const project = parseProject(readFileSync(new URL("../examples/signs/food.json", import.meta.url), "utf8"));
    const clip = clipFromProject(project);
    const zero = new Float64Array(clip.frames.length);
    const bytes = new Uint8Array(await exportVrma(project.model, clip, { lookAt: { yaw: zero, pitch: zero, offsetFromHeadBone: lookAtOrigin(project.model) } }));
    const { project: back, report } = await importAnimationProject("vrma", bytes);
    expect(report.gaze).toEqual({ keys: 0, clampedFrames: 0 });
    expect(back.face.gaze).toEqual([]);
    await expect(exportVrma(project.model, clip, { lookAt: { yaw: [0], pitch: zero, offsetFromHeadBone: [0, 0, 0] } })).rejects.toThrow(/^lookAt\.yaw: expected \d+ angles/);
    const bad = Float64Array.from(zero);
    bad[2] = Number.NaN;
    await expect(exportVrma(project.model, clip, { lookAt: { yaw: zero, pitch: bad, offsetFromHeadBone: [0, 0, 0] } })).rejects.toThrow(/^lookAt\.pitch\[2\]: expected radians/);
  });
});
