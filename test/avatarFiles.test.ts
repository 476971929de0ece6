/**
 * The user's avatar: test avatars written as real .vrm/.glb files (test/fixtures/avatars.ts,
 * GLTFExporter) and read back with GLTFLoader + @pixiv/three-vrm (`readAvatar`), on each of
 * which the body model built from the file must reproduce the file's rest, reach, recover and
 * keep the meaning of angles and limits.
 */
import fc from "fast-check";
import { type Mesh, Quaternion, Triangle, Vector3 } from "three";
import { beforeAll, describe, expect, it } from "vitest";
import {
  type BodyModel,
  type BoneName,
  type Pose,
  type Side,
  angleBetweenQuat,
  clonePose,
  createArmChain,
  createArmIk,
  createArticulator,
  createBodyModel,
  createFkData,
  createPose,
  distance3,
  forwardKinematics,
  recoverArm,
  rotateVec3,
  rotateVec3Inverse,
  solveArm,
  sub3,
  vec3,
} from "../src/core/index.ts";
import { type AvatarFile, readAvatar } from "../src/formats/avatar/index.ts";
import { AVATAR_FIXTURES, type AvatarFixtureKey, type AvatarTruth, createAvatarScene, writeAvatarFile } from "./fixtures/avatars.ts";
import { anglesArb, articulatorArb, modeArb, poseArb, sideArb } from "./support/arbitraries.ts";

const keys = Object.keys(AVATAR_FIXTURES) as AvatarFixtureKey[];
const files = new Map<AvatarFixtureKey, { file: AvatarFile; truth: AvatarTruth }>();

beforeAll(async () => {
  for (const key of keys) {
    const fixture = AVATAR_FIXTURES[key];
    const file = await readAvatar(await writeAvatarFile(fixture), `${fixture.name}.${fixture.format === "glb" ? "glb" : "vrm"}`);
    files.set(key, { file, truth: createAvatarScene(fixture).truth });
  }
});

const armJoints = (model: BodyModel, side: Side) => (["UpperArm", "LowerArm", "Hand"] as const).map((s) => model.jointIndex[`${side}${s}`]);

describe.each(keys)("avatar %s", (key) => {
  const get = () => files.get(key)!;

  it("is read as the format it was written in, with the bones it has", () => {
    const { file, truth } = get();
    const fixture = AVATAR_FIXTURES[key];
    expect(file.format).toBe(fixture.format === "glb" ? "gltf" : fixture.format);
    expect(Object.keys(file.bones).sort()).toEqual(Object.keys(truth.bones).sort());
    expect([...file.avatar.missing].sort()).toEqual([...fixture.omit].sort());
    expect(file.avatar.model.stature).toBeCloseTo(fixture.stature, 2);
  });

  it("FK of restPose puts every joint at the file's bone as GLTFLoader reads it, turned to face +Z (1e-6 m)", () => {
    const { file, truth } = get();
    const model = file.avatar.model;
    const fk = forwardKinematics(model, file.avatar.restPose, createFkData(model));
    const facing = file.facing;
    let worst = 0;
    for (const [name, node] of Object.entries(file.bones)) {
      const read = node!.getWorldPosition(new Vector3()).applyQuaternion({ x: facing[0], y: facing[1], z: facing[2], w: facing[3] } as never);
      const at = fk.worldPosition[model.jointIndex[name as BoneName]];
      worst = Math.max(worst, distance3(at, read.toArray()), distance3(at, truth.bonesFacingZ[name as BoneName]!.toArray()));
    }
    expect(worst).toBeLessThan(1e-6);
  });

  it("the rest pose's angles are the ones the file was posed with on the default figure (anatomical meaning kept)", () => {
    const { file, truth } = get();
    const model = file.avatar.model;
    let worst = 0;
    for (const j of truth.model.joints) {
      if (file.avatar.missing.includes(j.name) || j.name === "head") continue;
      // A hand without finger bones takes its direction from the mesh (fingers as drawn).
      if (key === "noFingers" && /Hand$/.test(j.name)) continue;
      const m = model.joints[model.jointIndex[j.name]];
      for (let k = 0; k < j.dofs.length; k++) worst = Math.max(worst, Math.abs(truth.restPose.angles[j.dofOffset + k] - file.avatar.restPose.angles[m.dofOffset + k]));
    }
    expect(worst).toBeLessThan(1e-6);
  });

  it("IK puts the articulator on random reachable targets within 1e-9 m, and recover → solve changes nothing (1e-9 rad) (seed 1001)", () => {
    const { file } = get();
    const model = file.avatar.model;
    const fk = createFkData(model);
    const chains = { left: createArmChain(model, "left"), right: createArmChain(model, "right") };
    const world = (pose: Pose, joint: number, offset: Float64Array) => {
      forwardKinematics(model, pose, fk);
      const p = rotateVec3(vec3(), fk.worldRotation[joint], offset);
      return p.map((v, c) => v + fk.worldPosition[joint][c]);
    };
    let worstReach = 0, worstRecover = 0;
    const scenario = fc
      .record({ side: sideArb, mode: modeArb, source: poseArb(model), start: anglesArb(model, () => true), elevation: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }) })
      .chain((s) => articulatorArb(model, s.side).map((articulator) => ({ ...s, articulator })));
    fc.assert(
      fc.property(scenario, (s) => {
        const art = createArticulator(model, s.side, s.articulator);
        const ik = createArmIk(s.side, art, s.mode);
        const target = world(s.source, art.joint, art.offset);
        const wrist = model.joints[chains[s.side].wrist].dofOffset;
        ik.target.set(target);
        ik.wrist.set(s.source.angles.subarray(wrist, wrist + 3));
        const pose = clonePose(s.source);
        for (const j of armJoints(model, s.side)) for (let k = 0; k < model.joints[j].dofs.length; k++) pose.angles[model.joints[j].dofOffset + k] = s.start[model.joints[j].dofOffset + k];
        ik.elevation = s.elevation;
        solveArm(model, chains[s.side], pose, fk, ik);
        expect(ik.status).toBe("ok");
        const reach = distance3(world(pose, art.joint, art.offset), target);
        worstReach = Math.max(worstReach, reach);
        expect(reach).toBeLessThan(1e-9);

        // Recover from the source pose, solve, compare the arm's rotations.
        const again = clonePose(s.source);
        recoverArm(model, chains[s.side], again, fk, ik);
        const before = clonePose(again);
        solveArm(model, chains[s.side], again, fk, ik);
        const a = createFkData(model), b = createFkData(model);
        forwardKinematics(model, before, a);
        forwardKinematics(model, again, b);
        const diff = Math.max(...armJoints(model, s.side).map((j) => angleBetweenQuat(a.localRotation[j], b.localRotation[j])));
        worstRecover = Math.max(worstRecover, diff);
        expect(diff).toBeLessThan(1e-9);
      }),
      { seed: 1001, numRuns: 300 },
    );
    console.log(`${key}: worst reach ${worstReach.toExponential(2)} m, worst recover→solve ${worstRecover.toExponential(2)} rad over 300`);
  });

  it("an angle means the same as on the default figure: each arm bone's direction in its parent's frame, for random angles in range (seed 1002)", () => {
    const { file } = get();
    const model = file.avatar.model;
    const reference = createBodyModel({ stature: model.stature });
    const fa = createFkData(model), fr = createFkData(reference);
    // The bone from joint j to its child c, in the frame of j's parent (the collar for the upper arm).
    const direction = (m: BodyModel, fk: ReturnType<typeof createFkData>, j: number, c: number) => {
      const d = sub3(vec3(), fk.worldPosition[c], fk.worldPosition[j]);
      rotateVec3Inverse(d, fk.worldRotation[m.joints[j].parent], d);
      const n = Math.hypot(d[0], d[1], d[2]);
      return d.map((v) => v / n);
    };
    const bones: [BoneName, BoneName][] = [["rightUpperArm", "rightLowerArm"], ["rightLowerArm", "rightHand"], ["leftUpperArm", "leftLowerArm"], ["leftLowerArm", "leftHand"]];
    let worst = 0;
    fc.assert(
      fc.property(anglesArb(reference, () => true), (angles) => {
        const pa = createPose(model), pr = createPose(reference);
        pa.angles.set(angles);
        pr.angles.set(angles);
        forwardKinematics(model, pa, fa);
        forwardKinematics(reference, pr, fr);
        for (const [j, c] of bones) {
          const d = distance3(direction(model, fa, model.jointIndex[j], model.jointIndex[c]), direction(reference, fr, reference.jointIndex[j], reference.jointIndex[c]));
          worst = Math.max(worst, d);
        }
      }),
      { seed: 1002, numRuns: 200 },
    );
    expect(worst).toBeLessThan(1e-9);
    // Same DOFs, axes and ranges wherever the avatar has the bone.
    for (const j of model.joints) {
      const r = reference.joints[reference.jointIndex[j.name]];
      expect(j.dofs.map((d) => d.name)).toEqual(r.dofs.map((d) => d.name));
      if (!file.avatar.missing.includes(j.name)) {
        j.dofs.forEach((d, k) => {
          expect([d.min, d.max]).toEqual([r.dofs[k].min, r.dofs[k].max]);
          expect(distance3(d.axis, r.dofs[k].axis)).toBeLessThan(1e-15);
        });
      }
      else expect(j.dofs.every((d) => d.min === 0 && d.max === 0)).toBe(true);
    }
  });

  it("landmarks measured from the mesh lie on its drawn surface: face (ears included), torso and fingertips within 2 mm of a triangle", () => {
    const { file } = get();
    const model = file.avatar.model;
    const fk = forwardKinematics(model, file.avatar.restPose, createFkData(model));
    const facing = new Quaternion(...file.facing);
    const triangles: Triangle[] = [];
    file.gltf.scene.updateMatrixWorld(true);
    file.gltf.scene.traverse((o) => {
      const mesh = o as Mesh;
      if (!mesh.isMesh) return;
      const index = mesh.geometry.index, count = index ? index.count : mesh.geometry.getAttribute("position").count;
      const at = (i: number) => mesh.getVertexPosition(index ? index.getX(i) : i, new Vector3()).applyMatrix4(mesh.matrixWorld).applyQuaternion(facing);
      for (let i = 0; i + 2 < count; i += 3) triangles.push(new Triangle(at(i), at(i + 1), at(i + 2)));
    });
    const toSurface = (p: ArrayLike<number>) => {
      const q = new Vector3(p[0], p[1], p[2]), c = new Vector3();
      let best = Infinity;
      for (const t of triangles) best = Math.min(best, t.closestPointToPoint(q, c).distanceTo(q));
      return best;
    };
    const names = ["mouth", "chin", "nose", "forehead", "rightEye", "leftCheek", "leftEar", "rightEar", "sternum", "navel", "rightIndexTip", "leftMiddleTip", "rightThumbTip"];
    // A rigid hand (no finger bones) has its four fingertips from the mesh; the thumb is the default's.
    for (const name of names.filter((n) => !(key === "noFingers" && n === "rightThumbTip"))) {
      expect(file.avatar.measured, name).toContain(name);
      expect(toSurface(fk.landmarkPosition[model.landmarkIndex.get(name)!]), name).toBeLessThan(0.002);
    }
    // The face is in front of the head joint, the mouth below the nose below the eyes.
    const at = (n: string) => fk.landmarkPosition[model.landmarkIndex.get(n)!];
    expect(at("mouth")[1]).toBeLessThan(at("nose")[1]);
    expect(at("nose")[1]).toBeLessThan(at("rightEye")[1]);
    expect(at("mouth")[2]).toBeGreaterThan(fk.worldPosition[model.jointIndex.head][2]);
    expect(at("leftEye")[0]).toBeGreaterThan(at("rightEye")[0]);
    // The ears are the sides of the head: beyond the eyes and temples on their side, below the eyes, behind the nose.
    for (const [side, sign] of [["left", 1], ["right", -1]] as const) {
      expect(sign * at(`${side}Ear`)[0]).toBeGreaterThan(sign * at(`${side}Temple`)[0]);
      expect(at(`${side}Ear`)[1]).toBeLessThan(at(`${side}Eye`)[1]);
      expect(at(`${side}Ear`)[2]).toBeLessThan(at("nose")[2] - 0.05);
    }
  });
});

describe("avatar files that cannot be used", () => {
  it("a corrupt file: one line naming the file and what is wrong", async () => {
    const good = new Uint8Array(await writeAvatarFile(AVATAR_FIXTURES.vrm1));
    await expect(readAvatar(good.slice(0, 5000), "cut.vrm")).rejects.toThrow(/^avatar cut\.vrm: corrupt: .*truncated/);
    await expect(readAvatar(new TextEncoder().encode("hello, not a model"), "text.glb")).rejects.toThrow(/^avatar text\.glb: corrupt: neither binary glTF/);
    const garbled = good.slice();
    for (let i = 20; i < 400; i++) garbled[i] = 0x41;
    const error = await readAvatar(garbled, "garbled.vrm").catch((e: Error) => e);
    expect(String(error)).toMatch(/^AvatarError: avatar garbled\.vrm: corrupt: /);
    expect(String(error)).not.toMatch(/\n/);
  });

  it("a glTF that is not a humanoid: names the bones it misses", async () => {
    const { Mesh, BoxGeometry, Scene } = await import("three");
    const { GLTFExporter } = await import("three/examples/jsm/exporters/GLTFExporter.js");
    const scene = new Scene();
    scene.add(new Mesh(new BoxGeometry(1, 1, 1)));
    const cube = (await new GLTFExporter().parseAsync(scene, { binary: true })) as ArrayBuffer;
    await expect(readAvatar(cube, "cube.glb")).rejects.toThrow(
      "avatar cube.glb: not a humanoid: missing hips, spine, head, leftUpperArm, leftLowerArm, leftHand, rightUpperArm, rightLowerArm, rightHand (0 bones recognised by VRM, Mixamo, Unreal or VRoid names)",
    );
  });

  it("a file over the size limit is refused before it is parsed", async () => {
    const big = new Uint8Array(100 * 1024 * 1024 + 1);
    await expect(readAvatar(big, "huge.vrm")).rejects.toThrow(/^avatar huge\.vrm: too large: 100\.0 MiB, the limit is 100 MiB$/);
  });

  it("an avatar in centimetres without a scale: the stature it would have, and a hint", async () => {
    const { createAvatarModel } = await import("../src/core/index.ts");
    const truth = createAvatarScene(AVATAR_FIXTURES.vrm1).truth;
    const bones = Object.fromEntries(Object.entries(truth.bonesFacingZ).map(([b, p]) => [b, [p.x * 100, p.y * 100, p.z * 100]]));
    expect(() => createAvatarModel({ bones, stature: 175 })).toThrow(/beyond 20 m from the origin \(wrong units\?\)/);
    expect(() => createAvatarModel({ bones: { hips: [0, 1, 0] } })).toThrow("bones: not a humanoid — missing spine, head, leftUpperArm, leftLowerArm, leftHand, rightUpperArm, rightLowerArm, rightHand");
  });
});


