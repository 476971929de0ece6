/**
 * The figure as a three.js scene: one bone per model joint (VRM names, rest frames aligned with
 * the world like the model's, so a bone's local rotation is the joint's rotation relative to
 * rest), a skinned mesh of one box per bone, and a clip as an AnimationClip of the bones' local
 * rotations and the hips' position. What glTF export writes, and usable on its own.
 */
import {
  AnimationClip,
  Bone,
  BoxGeometry,
  Group,
  Matrix4,
  MeshStandardMaterial,
  Quaternion,
  QuaternionKeyframeTrack,
  Skeleton,
  SkinnedMesh,
  Uint16BufferAttribute,
  Float32BufferAttribute,
  Vector3,
  VectorKeyframeTrack,
} from "three";
import { mergeGeometries } from "three/examples/jsm/utils/BufferGeometryUtils.js";
import { type BodyModel, jointRotation, multiplyQuat, quat } from "../../core/index.ts";
import { directionTarget, modelRestPositions } from "../bvh/restAlignment.ts";
import { type MotionClip, assertClip } from "../bvh/motionClip.ts";

export interface FigureScene {
  readonly root: Group;
  readonly mesh: SkinnedMesh;
  /** One per model joint, in the model's order. */
  readonly bones: readonly Bone[];
}

const FINGER = /Proximal|Intermediate|Distal|Metacarpal/;

export function createFigureScene(model: BodyModel): FigureScene {
  const bones: Bone[] = [];
  for (const j of model.joints) {
    const bone = new Bone();
    bone.name = j.name;
    bone.position.fromArray(j.offset);
    if (j.parent >= 0) bones[j.parent].add(bone);
    bones.push(bone);
  }
  const root = new Group();
  root.name = "elbowroom";
  root.add(bones[0]);

  // A box along each bone, in the rest pose's world frame (= every bone's frame, translated).
  const rest = modelRestPositions(model);
  const up = new Vector3(0, 1, 0);
  const parts = model.joints.map((j) => {
    const target = directionTarget(model, j.index);
    const d = new Vector3();
    if (target && "joint" in target) d.fromArray(rest[target.joint]).sub(new Vector3().fromArray(rest[j.index]));
    else if (target) d.fromArray(model.landmarks[target.landmark].offset);
    else d.set(0, 0.1 * model.stature, 0);
    const length = d.length();
    const thick = (j.name === "head" ? 0.1 : FINGER.test(j.name) ? 0.01 : j.name === "hips" ? 0.14 : 0.045) * (model.stature / 1.75);
    const box = new BoxGeometry(thick, length, thick).translate(0, length / 2, 0);
    const turn = new Quaternion().setFromUnitVectors(up, d.normalize());
    box.applyMatrix4(new Matrix4().compose(new Vector3().fromArray(rest[j.index]), turn, new Vector3(1, 1, 1)));
    const n = box.getAttribute("position").count;
    const index = new Uint16Array(n * 4);
    const weight = new Float32Array(n * 4);
    for (let v = 0; v < n; v++) {
      index[v * 4] = j.index;
      weight[v * 4] = 1;
    }
    box.setAttribute("skinIndex", new Uint16BufferAttribute(index, 4));
    box.setAttribute("skinWeight", new Float32BufferAttribute(weight, 4));
    return box;
  });
  const mesh = new SkinnedMesh(mergeGeometries(parts)!, new MeshStandardMaterial({ color: 0xb89a7a, roughness: 0.8 }));
  mesh.name = "figure";
  root.add(mesh);
  root.updateMatrixWorld(true);
  mesh.bind(new Skeleton(bones));
  return { root, mesh, bones };
}

/** The clip as keyframe tracks on bones named as the model's joints (one key per frame, linear). */
export function animationClip(model: BodyModel, clip: MotionClip, name = "elbowroom"): AnimationClip {
  assertClip(clip, model.dofCount);
  const n = clip.frames.length;
  const times = Float32Array.from({ length: n }, (_, i) => i / clip.fps);
  const rotations = model.joints.map(() => new Float32Array(n * 4));
  const hips = new Float32Array(n * 3);
  const q = quat();
  clip.frames.forEach((pose, f) => {
    hips.set(pose.rootPosition, f * 3);
    for (const j of model.joints) {
      jointRotation(q, j, pose.angles);
      if (j.parent < 0) multiplyQuat(q, pose.rootRotation, q);
      rotations[j.index].set(q, f * 4);
    }
  });
  const tracks = [
    new VectorKeyframeTrack(`${model.joints[0].name}.position`, times, hips),
    ...model.joints.map((j) => new QuaternionKeyframeTrack(`${j.name}.quaternion`, times, rotations[j.index])),
  ];
  return new AnimationClip(name, n > 1 ? (n - 1) / clip.fps : 0, tracks);
}
