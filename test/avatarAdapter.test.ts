/**
 * The avatar's skinned mesh follows its model: the three.js adapter on each code-made avatar
 * file (read back with GLTFLoader + three-vrm) puts every bone where the model's FK puts its
 * joint, and reads the pose back.
 */
import fc from "fast-check";
import { Quaternion, type SkinnedMesh, Vector3 } from "three";
import { beforeAll, describe, expect, it } from "vitest";
import { createFkData, distance3, forwardKinematics, maxAngleDifference, type BoneName } from "../src/core/index.ts";
import { createAvatarPoseAdapter } from "../src/adapters/three/index.ts";
import { type AvatarFile, readAvatar } from "../src/formats/avatar/index.ts";
import { AVATAR_FIXTURES, type AvatarFixtureKey, writeAvatarFile } from "./fixtures/avatars.ts";
import { poseArb } from "./support/arbitraries.ts";

const keys = Object.keys(AVATAR_FIXTURES) as AvatarFixtureKey[];
const files = new Map<AvatarFixtureKey, AvatarFile>();
beforeAll(async () => {
  for (const key of keys) files.set(key, await readAvatar(await writeAvatarFile(AVATAR_FIXTURES[key]), key));
});

describe.each(keys)("adapter on avatar %s", (key) => {
  it("setPose puts every bone of the file where FK puts its joint (1e-6 m), for random poses; getPose reads the pose back (1e-6 rad) (seed 1101)", () => {
    const file = files.get(key)!;
    const model = file.avatar.model;
    const adapter = createAvatarPoseAdapter(file);
    expect([...adapter.missing].sort()).toEqual([...file.avatar.missing].sort());
    const fk = createFkData(model);
    const facing = new Quaternion(...file.facing);
    let worst = 0, worstAngle = 0;
    // Poses of the joints the avatar has (a missing joint is rigid: its range is [0, 0]).
    fc.assert(
      fc.property(poseArb(model), (pose) => {
        adapter.setPose(pose);
        forwardKinematics(model, pose, fk);
        for (const [name, node] of Object.entries(file.bones)) {
          const p = node!.getWorldPosition(new Vector3()).applyQuaternion(facing);
          worst = Math.max(worst, distance3(p.toArray(), fk.worldPosition[model.jointIndex[name as BoneName]]));
        }
        const back = adapter.getPose();
        forwardKinematics(model, back, fk);
        worstAngle = Math.max(worstAngle, maxAngleDifference(back, pose));
      }),
      { seed: 1101, numRuns: 40 },
    );
    expect(worst).toBeLessThan(1e-6);
    expect(worstAngle).toBeLessThan(1e-6);
    adapter.resetPose();
  });

  it("at restPose the skinned mesh is as the file has it (every vertex within 1e-5 m)", () => {
    const file = files.get(key)!;
    const adapter = createAvatarPoseAdapter(file);
    let mesh: SkinnedMesh | undefined;
    file.gltf.scene.traverse((o) => {
      if ((o as SkinnedMesh).isSkinnedMesh) mesh = o as SkinnedMesh;
    });
    const rest = (i: number) => mesh!.getVertexPosition(i, new Vector3()).applyMatrix4(mesh!.matrixWorld);
    const count = mesh!.geometry.getAttribute("position").count;
    const before = Array.from({ length: count }, (_, i) => rest(i));
    adapter.setPose(file.avatar.restPose);
    file.gltf.scene.updateMatrixWorld(true);
    let worst = 0;
    for (let i = 0; i < count; i++) worst = Math.max(worst, rest(i).distanceTo(before[i]));
    expect(worst).toBeLessThan(1e-5);
  });
});
