import { VRMHumanoid, type VRMHumanBones } from "@pixiv/three-vrm";
import { Bone, Group, Quaternion, Vector3 } from "three";
import { describe, expect, it } from "vitest";
import { type BoneName, type Pose, boneNames, createBodyModel, createFkData, distance3, forwardKinematics, maxAngleDifference } from "../src/core/index.ts";
import { HumanoidPoseAdapter } from "../src/adapters/three/humanoidPoseAdapter.ts";
import { poseFromVrmPose, vrmPoseFromPose } from "../src/adapters/three/vrmPose.ts";
import { createVrmPoseAdapter } from "../src/adapters/three/vrmPoseAdapter.ts";
import { bvhExportName } from "../src/formats/bvh/bvhNames.ts";
import { createAPoseCharacter } from "../examples/adapter/aPoseCharacter.ts";
import { randomClip } from "./support/interchange.ts";

const model = createBodyModel();
const clip = randomClip(model, 31, 20);
const fk = createFkData(model);
const hands: BoneName[] = ["leftHand", "rightHand", "leftIndexDistal", "rightThumbDistal"];

/** Where the model's FK puts joint `j`, in a character's world that is `s` times larger, turned `facing`, hips at `hips`. */
function expected(j: number, s: number, facing: number, hipsAtRest: Vector3): Vector3 {
  const p = fk.worldPosition[j], r = model.joints[0].offset;
  return new Vector3(p[0] - r[0], p[1] - r[1], p[2] - r[2]).applyAxisAngle(new Vector3(0, 1, 0), facing).multiplyScalar(s).add(hipsAtRest);
}

describe("three.js humanoid adapter", () => {
  for (const { scale, facing, names, palmTurn } of [
    { scale: 1, facing: 0, names: "VRM", palmTurn: 0 },
    { scale: 1.7, facing: Math.PI, names: "Mixamo", palmTurn: 0 },
    { scale: 0.8, facing: 0.5, names: "VRM", palmTurn: Math.PI / 2 },
  ] as const) {
    it(`puts the bones of an A-pose character with other bone axes where FK puts them (${names} names, scale ${scale}, palms turned ${palmTurn.toFixed(2)} rad, 1e-5 m scaled)`, () => {
      const name = names === "VRM" ? undefined : (b: BoneName) => `mixamorig:${bvhExportName[b]}`;
      const character = createAPoseCharacter(model, { scale, facing, name, palmTurn });
      const adapter = HumanoidPoseAdapter.fromObject(model, character.root);
      expect(adapter.missing).toEqual([]);
      expect(adapter.scale).toBeCloseTo(scale, 9);
      const hipsAtRest = character.bones.hips.getWorldPosition(new Vector3());
      let worst = 0, worstAngle = 0;
      for (const pose of clip.frames) {
        adapter.setPose(pose);
        forwardKinematics(model, pose, fk);
        for (const b of boneNames) {
          const got = character.bones[b].getWorldPosition(new Vector3());
          worst = Math.max(worst, got.distanceTo(expected(model.jointIndex[b], scale, facing, hipsAtRest)) / scale);
        }
        for (const b of hands) expect(character.bones[b].getWorldPosition(new Vector3()).distanceTo(expected(model.jointIndex[b], scale, facing, hipsAtRest))).toBeLessThan(1e-5 * scale);
        const back = adapter.getPose();
        worstAngle = Math.max(worstAngle, maxAngleDifference(back, pose));
        expect(back.rootPosition[1]).toBeCloseTo(pose.rootPosition[1], 9);
      }
      expect(worst).toBeLessThan(1e-5);
      expect(worstAngle).toBeLessThan(1e-9);
      expect(adapter.lastProjection).toBeLessThan(1e-9);
    });
  }

  it("drives a character that lacks some bones (no upperChest, no fingers) and reads them back at rest", () => {
    const character = createAPoseCharacter(model);
    const present = boneNames.filter((b) => b !== "upperChest" && !/Thumb|Index|Middle|Ring|Little/.test(b));
    const adapter = new HumanoidPoseAdapter(model, Object.fromEntries(present.map((b) => [b, character.bones[b]])));
    expect(adapter.missing).toHaveLength(boneNames.length - present.length);
    const hipsAtRest = character.bones.hips.getWorldPosition(new Vector3());
    const uc = model.joints[model.jointIndex.upperChest];
    for (const original of clip.frames) {
      // The character cannot bend where it has no joint, so the poses keep the upperChest straight.
      const pose = { ...original, angles: original.angles.slice().fill(0, uc.dofOffset, uc.dofOffset + uc.dofs.length) };
      adapter.setPose(pose);
      forwardKinematics(model, pose, fk);
      for (const b of ["leftHand", "rightHand", "head"] as const) {
        expect(character.bones[b].getWorldPosition(new Vector3()).distanceTo(expected(model.jointIndex[b], 1, 0, hipsAtRest))).toBeLessThan(1e-5);
      }
      const back = adapter.getPose();
      const finger = model.joints[model.jointIndex.leftIndexProximal].dofOffset;
      expect(back.angles[finger]).toBe(0);
      expect(Math.abs(back.angles[model.joints[model.jointIndex.rightLowerArm].dofOffset] - pose.angles[model.joints[model.jointIndex.rightLowerArm].dofOffset])).toBeLessThan(1e-9);
    }
  });

  it("resetPose puts the character back in its own rest (the A-pose)", () => {
    const character = createAPoseCharacter(model);
    const hand = character.bones.rightHand;
    const rest = hand.getWorldPosition(new Vector3());
    const adapter = new HumanoidPoseAdapter(model, character.bones);
    adapter.setPose(clip.frames[0]);
    expect(hand.getWorldPosition(new Vector3()).distanceTo(rest)).toBeGreaterThan(0.01);
    adapter.resetPose();
    expect(hand.getWorldPosition(new Vector3()).distanceTo(rest)).toBeLessThan(1e-12);
    // The model's rest (T-pose) read from the character's rest is the A-pose, not zero angles.
    expect(Math.abs(adapter.getPose().angles[model.joints[model.jointIndex.rightUpperArm].dofOffset + 1])).toBeGreaterThan(0.5);
  });

  for (const facing of ["+z", "-z"] as const) {
    const yaw = facing === "+z" ? 0 : Math.PI;

    /** A raw VRM rig in T-pose (VRM's rule) facing `facing`, with the bone axes rolled every which way. */
    function rawVrm() {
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
        const world = new Quaternion().setFromAxisAngle(new Vector3(1, 2, 3).normalize(), 0.5 * j.index);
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
      /** Largest distance of a raw bone from where the model's FK puts it (turned to the rig's facing). */
      const error = (pose: Pose) => {
        humanoid.update();
        root.updateMatrixWorld(true);
        forwardKinematics(model, pose, fk);
        return Math.max(...boneNames.map((b) => raw[b].getWorldPosition(new Vector3()).distanceTo(expected(model.jointIndex[b], 1, yaw, rest[0]))));
      };
      return { humanoid, error };
    }

    it(`drives a VRM avatar facing ${facing} through three-vrm's normalized bones (1e-5 m)`, () => {
      const { humanoid, error } = rawVrm();
      const adapter = createVrmPoseAdapter(model, { humanoid });
      let worst = 0;
      for (const pose of clip.frames.slice(0, 8)) {
        adapter.setPose(pose);
        worst = Math.max(worst, error(pose));
        expect(maxAngleDifference(adapter.getPose(), pose)).toBeLessThan(1e-9);
      }
      expect(worst).toBeLessThan(1e-5);
    });

    it(`writes poses as VRMPose objects for setNormalizedPose and reads them back (facing ${facing}, 1e-5 m, 1e-9 rad)`, () => {
      const { humanoid, error } = rawVrm();
      let worst = 0;
      for (const pose of clip.frames.slice(0, 8)) {
        humanoid.setNormalizedPose(vrmPoseFromPose(model, pose, { facing }));
        worst = Math.max(worst, error(pose));
        const back = poseFromVrmPose(model, humanoid.getNormalizedPose(), { facing });
        expect(back.projection).toBeLessThan(1e-9);
        expect(maxAngleDifference(back.pose, pose)).toBeLessThan(1e-9);
        expect(distance3(back.pose.rootPosition, pose.rootPosition)).toBeLessThan(1e-12);
      }
      expect(worst).toBeLessThan(1e-5);
    });
  }
});
