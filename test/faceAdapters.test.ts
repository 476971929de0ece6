import { VRMExpression, VRMExpressionManager } from "@pixiv/three-vrm-core";
import { Group, type Mesh, Object3D, Vector3 } from "three";
import { type GLTF, GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { describe, expect, it } from "vitest";
import { MorphFaceDriver, applyFaceToVrm } from "../src/adapters/three/index.ts";
import { createBodyModel, createPose, gazeDirection } from "../src/core/index.ts";
import { faceClipFromSamples } from "../src/formats/gltf/faceMorphs.ts";
import { exportGlb } from "../src/formats/gltf/glbExport.ts";
import { singleFrameClip } from "../src/formats/bvh/motionClip.ts";

const DEG = Math.PI / 180;

function load(buffer: ArrayBuffer): Promise<GLTF> {
  return new Promise((resolve, reject) => new GLTFLoader().parse(buffer, "", resolve, reject));
}

describe("three.js face adapters", () => {
  it("MorphFaceDriver sets morph targets by name on a face read by GLTFLoader, and 0 for names not given", async () => {
    const model = createBodyModel();
    const names = ["browRaise", "mouthOpen", "cheekPuff"];
    const clip = singleFrameClip(createPose(model));
    const face = faceClipFromSamples([{ time: 0, expressions: { browRaise: 0, mouthOpen: 0, cheekPuff: 0 }, gaze: null as never }], clip.fps);
    const gltf = await load(await exportGlb(model, clip, face));
    const driver = new MorphFaceDriver(gltf.scene);
    expect([...driver.expressions].sort()).toEqual([...names].sort());
    let mesh: Mesh | undefined;
    gltf.scene.traverse((o) => {
      if (o.name === "face") mesh = o as Mesh;
    });
    driver.apply({ browRaise: 0.75, mouthOpen: 0.25, notOnThisFace: 1 }, null);
    const at = (n: string) => mesh!.morphTargetInfluences![mesh!.morphTargetDictionary![n]];
    expect([at("browRaise"), at("mouthOpen"), at("cheekPuff")]).toEqual([0.75, 0.25, 0]);
    driver.apply({}, null);
    expect(at("browRaise")).toBe(0);
  });

  it("turns eyeLeft / eyeRight so that +z points where the core's gaze direction does (1e-9)", () => {
    const head = new Group();
    head.quaternion.set(0.1, 0.2, -0.05, 0.97).normalize();
    const left = new Object3D();
    left.name = "eyeLeft";
    const right = new Object3D();
    right.name = "eyeRight";
    right.quaternion.set(0, 0.3, 0, 0.95).normalize(); // a rest rotation of its own, kept under the turn
    const restRight = right.quaternion.clone();
    head.add(left, right);
    const driver = new MorphFaceDriver(head);
    expect(driver.hasEyes).toBe(true);
    const turn = { left: { yaw: 20 * DEG, pitch: -10 * DEG }, right: { yaw: -35 * DEG, pitch: 15 * DEG } };
    driver.apply({}, turn);
    head.updateMatrixWorld(true);
    const hq = [head.quaternion.x, head.quaternion.y, head.quaternion.z, head.quaternion.w];
    const want = gazeDirection({ ...turn.left, clamped: false }, Float64Array.from(hq), new Float64Array(3));
    const got = new Vector3(0, 0, 1).applyQuaternion(left.getWorldQuaternion(left.quaternion.clone()));
    expect(got.distanceTo(new Vector3(want[0], want[1], want[2]))).toBeLessThan(1e-9);
    driver.apply({}, null);
    expect(right.quaternion.angleTo(restRight)).toBeLessThan(1e-12);
  });

  it("applyFaceToVrm sets three-vrm's expressions by name, reports the ones the avatar lacks, and sets look-at yaw/pitch (pitch negated)", () => {
    const manager = new VRMExpressionManager();
    for (const name of ["happy", "aa", "blink"]) manager.registerExpression(new VRMExpression(name));
    const lookAt = { autoUpdate: true, target: new Object3D() as unknown, yaw: 0, pitch: 0 };
    const missing = applyFaceToVrm({ expressionManager: manager, lookAt }, { expressions: { happy: 0.4, aa: 1, browRaise: 1 }, lookAt: { yaw: 12, pitch: 5 } });
    expect(missing).toEqual(["browRaise"]);
    expect(manager.getValue("happy")).toBe(0.4);
    expect(manager.getValue("aa")).toBe(1);
    expect(lookAt).toEqual({ autoUpdate: false, target: undefined, yaw: 12, pitch: -5 });
  });
});

describe("applyFaceToVrm on three-vrm's own look-at", () => {
  it("turns a VRM's eye bones to the core's gaze direction (yaw and pitch signs, identity range maps, 1e-6)", async () => {
    const { VRMHumanoid, VRMLookAt, VRMLookAtBoneApplier, VRMLookAtRangeMap } = await import("@pixiv/three-vrm-core");
    const root = new Group();
    const hips = new Object3D(), head = new Object3D(), leftEye = new Object3D(), rightEye = new Object3D();
    hips.name = "hips";
    head.position.set(0, 1.5, 0);
    leftEye.position.set(0.03, 0.05, 0.08);
    rightEye.position.set(-0.03, 0.05, 0.08);
    root.add(hips);
    hips.add(head);
    head.add(leftEye, rightEye);
    root.updateMatrixWorld(true);
    const humanoid = new VRMHumanoid({ hips: { node: hips }, head: { node: head }, leftEye: { node: leftEye }, rightEye: { node: rightEye } } as never, { autoUpdateHumanBones: true });
    root.add(humanoid.normalizedHumanBonesRoot);
    const id = () => new VRMLookAtRangeMap(90, 90);
    const lookAt = new VRMLookAt(humanoid, new VRMLookAtBoneApplier(humanoid, id(), id(), id(), id()));
    // Core convention: 10° to the figure's left (towards the left eye's outer side) and 8° up.
    const yaw = 10, pitch = 8;
    applyFaceToVrm({ lookAt }, { expressions: {}, lookAt: { yaw, pitch } });
    lookAt.update(0);
    humanoid.update();
    root.updateMatrixWorld(true);
    const want = gazeDirection({ yaw: yaw * DEG, pitch: pitch * DEG, clamped: false }, Float64Array.of(0, 0, 0, 1), new Float64Array(3));
    for (const eye of [leftEye, rightEye]) {
      const got = new Vector3(0, 0, 1).applyQuaternion(eye.getWorldQuaternion(eye.quaternion.clone()));
      expect(got.distanceTo(new Vector3(want[0], want[1], want[2]))).toBeLessThan(1e-6);
    }
  });
});
