// FROZEN ORACLE — do not edit. A verbatim copy of src/core/forwardKinematics.ts at commit 7aaf815 (before the
// issue 17 optimisation), imports redirected: test/armOracle.test.ts checks that the live solver and
// recovery agree with it within 1e-12. Delete this folder once issue 17's rewrite has landed.
/**
 * Forward kinematics: one parent-first loop over the joints. `FkData` is allocated once per
 * model and reused; a call allocates nothing.
 *
 * Naming follows the frame convention oXj: the placement of joint j in the world frame o.
 */
import type { BodyModel } from "../../src/core/bodyModel.ts";
import { jointRotation } from "./jointRotation.ts";
import { type Quat, multiplyQuat, rotateVec3 } from "./math/quat.ts";
import { type Vec3, add3, copy3 } from "./math/vec3.ts";
import type { Pose } from "../../src/core/pose.ts";

export interface FkData {
  /** Local rotation of each joint relative to rest (from its angles). */
  readonly localRotation: readonly Quat[];
  /** World rotation of each joint's frame. */
  readonly worldRotation: readonly Quat[];
  /** World position of each joint. */
  readonly worldPosition: readonly Vec3[];
  /** World position of each landmark. */
  readonly landmarkPosition: readonly Vec3[];
  /**
   * The angles each `localRotation` was computed from (NaN: not yet). A joint's trigonometry is
   * redone only when its angles change, so repeated solves during a drag, or FK after a single
   * slider move, cost little more than the quaternion products.
   */
  readonly localAngles: Float64Array;
}

function views(count: number, size: number): Float64Array[] {
  const buffer = new Float64Array(count * size);
  return Array.from({ length: count }, (_, i) => buffer.subarray(i * size, (i + 1) * size));
}

export function createFkData(model: BodyModel): FkData {
  const n = model.joints.length;
  const data: FkData = {
    localRotation: views(n, 4),
    worldRotation: views(n, 4),
    worldPosition: views(n, 3),
    landmarkPosition: views(model.landmarks.length, 3),
    localAngles: new Float64Array(model.dofCount).fill(Number.NaN),
  };
  for (const q of [...data.localRotation, ...data.worldRotation]) q[3] = 1;
  return data;
}

const _p = new Float64Array(3);

/** Joint `j`'s local rotation for `pose`, recomputed only if its angles changed since the last call. */
export function localRotation(model: BodyModel, pose: Pose, data: FkData, j: number): Quat {
  const joint = model.joints[j];
  const angles = pose.angles, cached = data.localAngles;
  const first = joint.dofOffset, end = first + joint.dofs.length;
  let same = true;
  for (let i = first; i < end; i++) {
    if (angles[i] !== cached[i]) {
      same = false;
      cached[i] = angles[i];
    }
  }
  if (!same) jointRotation(data.localRotation[j], joint, angles);
  return data.localRotation[j];
}

/** Computes joint `j` from its parent's already-computed world placement. */
export function updateJoint(model: BodyModel, pose: Pose, data: FkData, j: number): void {
  const joint = model.joints[j];
  const local = localRotation(model, pose, data, j);
  if (joint.parent < 0) {
    copy3(data.worldPosition[j], pose.rootPosition);
    multiplyQuat(data.worldRotation[j], pose.rootRotation, local);
    return;
  }
  const parentRotation = data.worldRotation[joint.parent];
  rotateVec3(_p, parentRotation, joint.offset);
  add3(data.worldPosition[j], data.worldPosition[joint.parent], _p);
  multiplyQuat(data.worldRotation[j], parentRotation, local);
}

/** World placement of every joint and landmark for `pose`. */
export function forwardKinematics(model: BodyModel, pose: Pose, data: FkData): FkData {
  const n = model.joints.length;
  for (let j = 0; j < n; j++) updateJoint(model, pose, data, j);
  updateLandmarks(model, data);
  return data;
}

/** World positions of the landmarks from already-computed joint placements. */
export function updateLandmarks(model: BodyModel, data: FkData): void {
  const landmarks = model.landmarks;
  for (let i = 0; i < landmarks.length; i++) {
    const l = landmarks[i];
    const out = data.landmarkPosition[i];
    rotateVec3(out, data.worldRotation[l.joint], l.offset);
    add3(out, out, data.worldPosition[l.joint]);
  }
}

/** Recomputes only the listed joints, which must be listed parent-first from the root. */
export function updateJointPath(model: BodyModel, pose: Pose, data: FkData, path: ArrayLike<number>): void {
  for (let i = 0; i < path.length; i++) updateJoint(model, pose, data, path[i]);
}
