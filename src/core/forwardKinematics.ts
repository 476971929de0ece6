/**
 * Forward kinematics: one parent-first loop over the joints. `FkData` is allocated once per
 * model and reused; a call allocates nothing.
 *
 * Naming follows the frame convention oXj: the placement of joint j in the world frame o.
 */
import type { BodyModel } from "./bodyModel.ts";
import { jointRotation } from "./jointRotation.ts";
import type { Quat } from "./math/quat.ts";
import type { Vec3 } from "./math/vec3.ts";
import type { Pose } from "./pose.ts";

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
  /**
   * The same storage as `localRotation`, `worldRotation`, `worldPosition` and `landmarkPosition`
   * (those are views into these), 4 or 3 numbers per joint or landmark: what FK's loop reads and
   * writes, so that a joint costs one array's loads rather than an element lookup per view.
   */
  readonly localFlat: Float64Array;
  readonly worldRotationFlat: Float64Array;
  readonly worldPositionFlat: Float64Array;
  readonly landmarkFlat: Float64Array;
  /** The model's joint tree as flat arrays (FK's loop reads these, not the JointDef objects). */
  readonly layout: FkLayout;
}

/** Per-model constants of FK, derived once by `createFkData`. */
export interface FkLayout {
  /** Parent index per joint (−1: the root). */
  readonly parent: Int32Array;
  /** First angle index and angle count per joint. */
  readonly dofFirst: Int32Array;
  readonly dofCount: Int32Array;
  /** Rest offset per joint, 3 numbers each. */
  readonly offset: Float64Array;
  /** Joint per landmark, and its offset (3 numbers each). */
  readonly landmarkJoint: Int32Array;
  readonly landmarkOffset: Float64Array;
  /** Per DOF (by angle index): its axis, 3 numbers each. */
  readonly axis: Float64Array;
  /** Per joint: 1 for a `swingTwist` joint, 0 for `euler`. */
  readonly swingTwist: Uint8Array;
}

function createFkLayout(model: BodyModel): FkLayout {
  const joints = model.joints, landmarks = model.landmarks;
  const offset = new Float64Array(3 * joints.length);
  joints.forEach((j, i) => offset.set(j.offset, 3 * i));
  const landmarkOffset = new Float64Array(3 * landmarks.length);
  landmarks.forEach((l, i) => landmarkOffset.set(l.offset, 3 * i));
  const axis = new Float64Array(3 * model.dofCount);
  for (const j of joints) j.dofs.forEach((d, k) => axis.set(d.axis, 3 * (j.dofOffset + k)));
  return {
    axis,
    swingTwist: Uint8Array.from(joints, (j) => (j.rotation === "swingTwist" ? 1 : 0)),
    parent: Int32Array.from(joints, (j) => j.parent),
    dofFirst: Int32Array.from(joints, (j) => j.dofOffset),
    dofCount: Int32Array.from(joints, (j) => j.dofs.length),
    offset,
    landmarkJoint: Int32Array.from(landmarks, (l) => l.joint),
    landmarkOffset,
  };
}

function views(buffer: Float64Array, size: number): Float64Array[] {
  return Array.from({ length: buffer.length / size }, (_, i) => buffer.subarray(i * size, (i + 1) * size));
}

export function createFkData(model: BodyModel): FkData {
  const n = model.joints.length;
  const localFlat = new Float64Array(4 * n), worldRotationFlat = new Float64Array(4 * n);
  const worldPositionFlat = new Float64Array(3 * n), landmarkFlat = new Float64Array(3 * model.landmarks.length);
  const data: FkData = {
    localRotation: views(localFlat, 4),
    worldRotation: views(worldRotationFlat, 4),
    worldPosition: views(worldPositionFlat, 3),
    landmarkPosition: views(landmarkFlat, 3),
    localAngles: new Float64Array(model.dofCount).fill(Number.NaN),
    localFlat,
    worldRotationFlat,
    worldPositionFlat,
    landmarkFlat,
    layout: createFkLayout(model),
  };
  for (const q of [...data.localRotation, ...data.worldRotation]) q[3] = 1;
  return data;
}

/** Joint `j`'s local rotation for `pose`, recomputed only if its angles changed since the last call. */
export function localRotation(model: BodyModel, pose: Pose, data: FkData, j: number): Quat {
  updateLocalRotation(model, pose, data, j);
  return data.localRotation[j];
}

/**
 * `localRotation` without the view it returns: brings `data.localFlat` at 4·j up to date for
 * `pose` (for loops that read the flat array).
 */
export function updateLocalRotation(model: BodyModel, pose: Pose, data: FkData, j: number): void {
  const { dofFirst, dofCount } = data.layout;
  const angles = pose.angles, cached = data.localAngles;
  const first = dofFirst[j], end = first + dofCount[j];
  let same = true;
  for (let i = first; i < end; i++) {
    const v = angles[i];
    if (v !== cached[i]) {
      same = false;
      cached[i] = v;
    }
  }
  if (!same) jointRotation(data.localRotation[j], model.joints[j], angles);
}

/**
 * World placement of every joint and landmark for `pose`: `updateJoints` over every joint in
 * order, then the landmarks, over the flat arrays of `data`.
 */
export function forwardKinematics(model: BodyModel, pose: Pose, data: FkData): FkData {
  updateJoints(model, pose, data, null, model.joints.length);
  updateLandmarks(model, data);
  return data;
}

/**
 * Computes joint `j` from its parent's already-computed world placement (its local rotation
 * memoised by its angles): `updateJoints` for a path of one joint.
 */
export function updateJoint(model: BodyModel, pose: Pose, data: FkData, j: number): void {
  _one[0] = j;
  updateJoints(model, pose, data, _one, 1);
}

const _one = new Int32Array(1);

/** World positions of the landmarks from already-computed joint placements. */
export function updateLandmarks(_model: BodyModel, data: FkData): void {
  const { landmarkJoint, landmarkOffset } = data.layout;
  const W = data.worldRotationFlat, P = data.worldPositionFlat, out = data.landmarkFlat;
  const count = landmarkJoint.length;
  for (let i = 0; i < count; i++) {
    const j = landmarkJoint[i], j4 = 4 * j, j3 = 3 * j, i3 = 3 * i;
    const qx = W[j4], qy = W[j4 + 1], qz = W[j4 + 2], qw = W[j4 + 3];
    const vx = landmarkOffset[i3], vy = landmarkOffset[i3 + 1], vz = landmarkOffset[i3 + 2];
    // rotateVec3, then add3 of the joint's position
    const tx = 2 * (qy * vz - qz * vy), ty = 2 * (qz * vx - qx * vz), tz = 2 * (qx * vy - qy * vx);
    out[i3] = vx + qw * tx + (qy * tz - qz * ty) + P[j3];
    out[i3 + 1] = vy + qw * ty + (qz * tx - qx * tz) + P[j3 + 1];
    out[i3 + 2] = vz + qw * tz + (qx * ty - qy * tx) + P[j3 + 2];
  }
}

/** Recomputes only the listed joints, which must be listed parent-first from the root. */
export function updateJointPath(model: BodyModel, pose: Pose, data: FkData, path: ArrayLike<number>): void {
  updateJoints(model, pose, data, path, path.length);
}

/**
 * Each joint of path[0 … count) (or 0 … count with no path), in that order, placed from its
 * parent's world placement and its local rotation (memoised by its angles), written out as one loop: the layout's arrays, the pose's and the data's are loaded once, not once per
 * joint as the calls load them (V8 does not hoist those loads out of the loop). Same arithmetic
 * in the same order as the calls it replaces (jointRotation, multiplyQuat, rotateVec3), so the same values.
 */
function updateJoints(model: BodyModel, pose: Pose, data: FkData, path: ArrayLike<number> | null, count: number): void {
  const { parent, dofFirst, dofCount, offset, axis, swingTwist } = data.layout;
  const angles = pose.angles, cached = data.localAngles;
  const L = data.localFlat, W = data.worldRotationFlat, P = data.worldPositionFlat;
  const r = pose.rootRotation, t = pose.rootPosition;
  for (let i = 0; i < count; i++) {
    const j = path === null ? i : path[i];
    const first = dofFirst[j], end = first + dofCount[j];
    let same = true;
    for (let k = first; k < end; k++) {
      const a = angles[k];
      if (a !== cached[k]) {
        same = false;
        cached[k] = a;
      }
    }
    const j4 = 4 * j, j3 = 3 * j;
    if (!same) {
      if (swingTwist[j] === 1) jointRotation(data.localRotation[j], model.joints[j], angles);
      else {
        // jointRotation of an euler joint over the layout's axes (the same operations: the
        // product of the DOFs' half-angle factors in DOF order), without the per-DOF hops through
        // the joint's objects
        let ox = 0, oy = 0, oz = 0, ow = 1;
        for (let k = first; k < end; k++) {
          const h = 0.5 * angles[k];
          const sn = Math.sin(h);
          const k3 = 3 * k;
          const ex = axis[k3] * sn, ey = axis[k3 + 1] * sn, ez = axis[k3 + 2] * sn, ew = Math.cos(h);
          const x = ow * ex + ox * ew + oy * ez - oz * ey;
          const y = ow * ey - ox * ez + oy * ew + oz * ex;
          const z = ow * ez + ox * ey - oy * ex + oz * ew;
          const w = ow * ew - ox * ex - oy * ey - oz * ez;
          ox = x;
          oy = y;
          oz = z;
          ow = w;
        }
        L[j4] = ox;
        L[j4 + 1] = oy;
        L[j4 + 2] = oz;
        L[j4 + 3] = ow;
      }
    }
    const bx = L[j4], by = L[j4 + 1], bz = L[j4 + 2], bw = L[j4 + 3];
    const p = parent[j];
    let ax: number, ay: number, az: number, aw: number;
    if (p < 0) {
      P[j3] = t[0];
      P[j3 + 1] = t[1];
      P[j3 + 2] = t[2];
      ax = r[0];
      ay = r[1];
      az = r[2];
      aw = r[3];
    } else {
      const p4 = 4 * p, p3 = 3 * p;
      ax = W[p4];
      ay = W[p4 + 1];
      az = W[p4 + 2];
      aw = W[p4 + 3];
      const vx = offset[j3], vy = offset[j3 + 1], vz = offset[j3 + 2];
      const tx = 2 * (ay * vz - az * vy), ty = 2 * (az * vx - ax * vz), tz = 2 * (ax * vy - ay * vx);
      P[j3] = P[p3] + (vx + aw * tx + (ay * tz - az * ty));
      P[j3 + 1] = P[p3 + 1] + (vy + aw * ty + (az * tx - ax * tz));
      P[j3 + 2] = P[p3 + 2] + (vz + aw * tz + (ax * ty - ay * tx));
    }
    W[j4] = aw * bx + ax * bw + ay * bz - az * by;
    W[j4 + 1] = aw * by - ax * bz + ay * bw + az * bx;
    W[j4 + 2] = aw * bz + ax * by - ay * bx + az * bw;
    W[j4 + 3] = aw * bw - ax * bx - ay * by - az * bz;
  }
}
