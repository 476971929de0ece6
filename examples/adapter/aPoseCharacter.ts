/**
 * A skinned three.js character built in code that is deliberately unlike the model's rest: arms
 * in an A-pose (hands optionally turned about the forearm), every bone's local +Y along the bone with its own roll (the Blender/Mixamo habit,
 * where the model's frames are world-aligned), any size, turned to face any way. The adapter
 * example poses it; the adapter test checks its bones against the model's FK.
 */
import {
  Bone,
  BoxGeometry,
  Float32BufferAttribute,
  Group,
  Matrix4,
  MeshStandardMaterial,
  Quaternion,
  Skeleton,
  SkinnedMesh,
  Vector3,
} from "three";
import { mergeGeometries } from "three/examples/jsm/utils/BufferGeometryUtils.js";
import { type BodyModel, type BoneName, boneNames } from "../../src/core/index.ts";
import { directionTarget } from "../../src/formats/bvh/restAlignment.ts";

export interface APoseCharacterOptions {
  /** Size relative to the model (default 1). */
  readonly scale?: number;
  /** How far the arms hang below horizontal, radians (default 40°). */
  readonly armDown?: number;
  /** Turn of each hand about its forearm from palms-down, radians (default 0; positive turns the palms forward). */
  readonly palmTurn?: number;
  /** Turn of the whole character about the vertical, radians (default 0: facing +Z). */
  readonly facing?: number;
  /** Name of each bone (default: the VRM name). */
  readonly name?: (bone: BoneName) => string;
}

export interface APoseCharacter {
  readonly root: Group;
  readonly mesh: SkinnedMesh;
  readonly bones: Readonly<Record<BoneName, Bone>>;
}

export function createAPoseCharacter(model: BodyModel, options: APoseCharacterOptions = {}): APoseCharacter {
  const scale = options.scale ?? 1;
  const armDown = options.armDown ?? (40 * Math.PI) / 180;
  const palmTurn = options.palmTurn ?? 0;
  const name = options.name ?? ((b: BoneName) => b);

  // The rest: the model's T-pose with each arm swung down about its shoulder and each hand turned
  // about its forearm. turn(j) is how bone j (from joint j onwards) is turned from the T-pose.
  const armTurn = (side: "left" | "right") => new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), side === "left" ? -armDown : armDown);
  const handTurn = (side: "left" | "right") => {
    const forearm = new Vector3(side === "left" ? 1 : -1, 0, 0).applyQuaternion(armTurn(side));
    return new Quaternion().setFromAxisAngle(forearm, side === "left" ? -palmTurn : palmTurn).multiply(armTurn(side));
  };
  const within = (j: number, ancestor: string) => {
    for (let k = j; k >= 0; k = model.joints[k].parent) if (model.joints[k].name === ancestor) return true;
    return false;
  };
  const turn = model.joints.map((j) => {
    for (const side of ["left", "right"] as const) {
      if (within(j.index, `${side}Hand`)) return handTurn(side);
      if (within(j.index, `${side}UpperArm`)) return armTurn(side);
    }
    return new Quaternion();
  });
  const position: Vector3[] = [];
  for (const j of model.joints) {
    const offset = new Vector3().fromArray(j.offset).multiplyScalar(scale);
    position.push(j.parent < 0 ? offset : offset.applyQuaternion(turn[j.parent]).add(position[j.parent]));
  }

  // Bone frames: local +Y along the bone, rolled by a different angle for every bone.
  const rotation = model.joints.map((j) => {
    const target = directionTarget(model, j.index);
    const d =
      target === null
        ? new Vector3(0, 1, 0)
        : "joint" in target
          ? position[target.joint].clone().sub(position[j.index])
          : new Vector3().fromArray(model.landmarks[target.landmark].offset).applyQuaternion(turn[j.index]);
    const along = new Quaternion().setFromUnitVectors(new Vector3(0, 1, 0), d.normalize());
    return along.multiply(new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), 0.37 * (j.index + 1)));
  });

  const bones = {} as Record<BoneName, Bone>;
  const list: Bone[] = [];
  for (const j of model.joints) {
    const bone = new Bone();
    bone.name = name(j.name);
    if (j.parent < 0) {
      bone.position.copy(position[j.index]);
      bone.quaternion.copy(rotation[j.index]);
    } else {
      const inverseParent = rotation[j.parent].clone().invert();
      bone.position.copy(position[j.index]).sub(position[j.parent]).applyQuaternion(inverseParent);
      bone.quaternion.copy(inverseParent).multiply(rotation[j.index]);
      list[j.parent].add(bone);
    }
    list.push(bone);
    bones[j.name] = bone;
  }

  const root = new Group();
  root.name = "character";
  root.rotation.y = options.facing ?? 0;
  root.add(list[0]);
  root.updateMatrixWorld(true);

  // One box per bone, from the joint to its child (or a short stub at the leaves), skinned to it;
  // built in the root's frame, where the mesh sits.
  const parts = model.joints.map((j) => {
    const child = model.joints.find((c) => c.parent === j.index && !c.name.includes("Thumb"));
    const length = child ? position[child.index].distanceTo(position[j.index]) : 0.02 * scale;
    const thick = (j.name.match(/Proximal|Intermediate|Distal|Metacarpal/) ? 0.012 : 0.05) * scale;
    const box = new BoxGeometry(thick, Math.max(length, 0.01 * scale), thick).translate(0, length / 2, 0);
    box.applyMatrix4(new Matrix4().compose(position[j.index], rotation[j.index], new Vector3(1, 1, 1)));
    const n = box.getAttribute("position").count;
    box.setAttribute("skinIndex", new Float32BufferAttribute(new Array(n * 4).fill(0).map((_, i) => (i % 4 === 0 ? j.index : 0)), 4));
    box.setAttribute("skinWeight", new Float32BufferAttribute(new Array(n * 4).fill(0).map((_, i) => (i % 4 === 0 ? 1 : 0)), 4));
    return box;
  });
  const geometry = mergeGeometries(parts)!;
  const mesh = new SkinnedMesh(geometry, new MeshStandardMaterial({ color: 0xc8a27a, roughness: 0.7 }));
  mesh.name = "characterMesh";
  root.add(mesh);
  root.updateMatrixWorld(true);
  mesh.bind(new Skeleton(list));
  if (boneNames.some((b) => !bones[b])) throw new Error("character: a bone is missing");
  return { root, mesh, bones };
}
