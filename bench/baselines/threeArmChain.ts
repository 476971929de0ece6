/**
 * The same arm as the core's, as a three.js SkinnedMesh + Skeleton for three's own CCDIKSolver:
 * one bone per core joint on the path hips → … → collar → shoulder → elbow → wrist → index finger,
 * a bone at the fingertip, and a free bone for the target. CCD's effector is a bone on the
 * forearm placed at the fingertip for the held wrist (three's solver wants its links to be the
 * effector's parent chain, and the wrist is not solved): `setThreeWrist` places it. Bone positions are
 * the core's rest offsets and bone quaternions are the core's local joint rotations, so both FKs
 * agree exactly (the rest pose has every frame aligned with the world, like a three.js bone at
 * identity).
 */
import { Bone, BufferGeometry, MeshBasicMaterial, Quaternion, Skeleton, SkinnedMesh, Vector3 } from "three";
import { CCDIKSolver, type IK } from "three/examples/jsm/animation/CCDIKSolver.js";
import type { BodyModel, Pose, Side } from "../../src/core/index.ts";
import { jointRotation } from "../../src/core/index.ts";

export interface ThreeArmChain {
  readonly mesh: SkinnedMesh;
  /** Bone of each core joint on the path, by core joint index. */
  readonly boneOf: ReadonlyMap<number, Bone>;
  readonly shoulder: Bone;
  readonly elbow: Bone;
  readonly wrist: Bone;
  /** The fingertip, under the index finger's distal bone (what the error is measured on). */
  readonly tip: Bone;
  /** CCD's effector: a child of the forearm at the fingertip for the current wrist. */
  readonly effector: Bone;
  readonly target: Bone;
  readonly solver: CCDIKSolver;
  readonly ik: IK;
}

export interface CcdOptions {
  /** CCD sweeps per solve (three's `iteration`). */
  readonly iterations: number;
  /** Largest rotation per link step, radians (three's `maxAngle`; undefined = none). */
  readonly maxAngle?: number;
}

const _q = new Float64Array(4);
const _v = new Vector3();
const _w = new Vector3();

/** Builds the chain for `side`'s index fingertip, with the torso and collar at rest. */
export function createThreeArmChain(model: BodyModel, side: Side, options: CcdOptions): ThreeArmChain {
  const jointIndex = model.jointIndex;
  const distal = jointIndex[`${side}IndexDistal`];
  const path: number[] = [];
  for (let j = distal; j >= 0; j = model.joints[j].parent) path.unshift(j);

  const bones: Bone[] = [];
  const boneOf = new Map<number, Bone>();
  let parent: Bone | null = null;
  for (const j of path) {
    const bone = new Bone();
    bone.name = model.joints[j].name;
    const o = model.joints[j].offset;
    bone.position.set(o[0], o[1], o[2]);
    if (parent) parent.add(bone);
    bones.push(bone);
    boneOf.set(j, bone);
    parent = bone;
  }
  const tipLandmark = model.landmarks[model.landmarkIndex.get(`${side}IndexTip`)!];
  const tip = new Bone();
  tip.name = "indexTip";
  tip.position.set(tipLandmark.offset[0], tipLandmark.offset[1], tipLandmark.offset[2]);
  parent!.add(tip);
  bones.push(tip);
  const target = new Bone();
  target.name = "target";
  bones.push(target);
  const effector = new Bone();
  effector.name = "effector";
  bones.push(effector);

  const mesh = new SkinnedMesh(new BufferGeometry(), new MeshBasicMaterial());
  mesh.add(bones[0]);
  mesh.add(target);
  mesh.bind(new Skeleton(bones));

  const shoulder = boneOf.get(jointIndex[`${side}UpperArm`])!;
  const elbow = boneOf.get(jointIndex[`${side}LowerArm`])!;
  const wrist = boneOf.get(jointIndex[`${side}Hand`])!;
  elbow.add(effector);
  const elbowDof = model.joints[jointIndex[`${side}LowerArm`]].dofs[0];
  // The elbow: a hinge about its flexion axis, clamped to its range. Read as Y-first Euler angles
  // the hinge angle is the y component over its whole range (XYZ order folds it beyond 90°).
  elbow.rotation.order = "YXZ";
  const axis = new Vector3(elbowDof.axis[0], elbowDof.axis[1], elbowDof.axis[2]);
  const sign = axis.y >= 0 ? 1 : -1; // the left arm's axis is −Y: its positive flexion is a negative y angle
  const lo = sign > 0 ? elbowDof.min : -elbowDof.max;
  const hi = sign > 0 ? elbowDof.max : -elbowDof.min;
  const ik: IK = {
    target: bones.indexOf(target),
    effector: bones.indexOf(effector),
    links: [
      { index: bones.indexOf(elbow), limitation: axis, rotationMin: new Vector3(0, lo, 0), rotationMax: new Vector3(0, hi, 0) },
      { index: bones.indexOf(shoulder) },
    ],
    iteration: options.iterations,
    ...(options.maxAngle !== undefined ? { maxAngle: options.maxAngle } : {}),
  };
  const solver = new CCDIKSolver(mesh, [ik]);
  const chain = { mesh, boneOf, shoulder, elbow, wrist, tip, effector, target, solver, ik };
  mesh.updateMatrixWorld(true);
  placeEffector(chain);
  return chain;
}

/** Puts the effector on the fingertip, in the forearm's frame (the wrist and fingers are held). */
function placeEffector(chain: ThreeArmChain): void {
  chain.elbow.updateMatrixWorld(true);
  chain.tip.getWorldPosition(_v);
  chain.effector.position.copy(chain.elbow.worldToLocal(_v));
  chain.effector.updateMatrixWorld(true);
}

/** Sets the wrist bone to `q` (a core quaternion) and re-places the effector. */
export function setThreeWrist(chain: ThreeArmChain, q: ArrayLike<number>): void {
  chain.wrist.quaternion.set(q[0], q[1], q[2], q[3]);
  placeEffector(chain);
}

/** Copies the core pose's angles of the chain's joints onto the bones and updates world matrices. */
export function setThreePose(model: BodyModel, chain: ThreeArmChain, pose: Pose): void {
  for (const [j, bone] of chain.boneOf) {
    jointRotation(_q, model.joints[j], pose.angles);
    bone.quaternion.set(_q[0], _q[1], _q[2], _q[3]);
  }
  chain.mesh.updateMatrixWorld(true);
  placeEffector(chain);
}

export function setThreeTarget(chain: ThreeArmChain, x: number, y: number, z: number): void {
  chain.target.position.set(x, y, z);
  chain.target.updateMatrixWorld(true);
}

/** Distance from the effector (the fingertip bone) to the target bone, metres. */
export function threeError(chain: ThreeArmChain): number {
  _v.setFromMatrixPosition(chain.tip.matrixWorld);
  return _v.distanceTo(_w.setFromMatrixPosition(chain.target.matrixWorld));
}

/** A bone's quaternion as a core quaternion (for writing CCD's result into a core pose). */
export function boneQuat(bone: Bone, out: Float64Array): Float64Array {
  const q: Quaternion = bone.quaternion;
  out[0] = q.x;
  out[1] = q.y;
  out[2] = q.z;
  out[3] = q.w;
  return out;
}
