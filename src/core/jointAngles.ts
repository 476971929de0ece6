/**
 * A joint's angles from a local rotation — the inverse of `jointRotation` for every joint kind,
 * for rotations that come from outside the model (a BVH file, a three.js skeleton):
 * - one DOF (elbow, finger hinges): the angle about the axis of the nearest rotation about it;
 * - `euler` with three orthonormal axes (spine, neck, head, collar, wrist): Tait–Bryan
 *   extraction in the basis of the axes, exact;
 * - `euler` with two axes, or with axes that are not orthonormal (finger knuckles, the thumb's
 *   carpometacarpal joint): damped Gauss–Newton on the rotation-vector residual, started from
 *   the Tait–Bryan angles where they exist, so it is exact where the rotation is representable;
 * - `swingTwist` (the shoulder): `swingTwistAngles`, exact.
 *
 * A joint with fewer DOFs than the rotation needs gets the angles of a nearest representable
 * rotation (a projection: least squares on the rotation vector of R(angles)⁻¹·q, a local
 * minimum for the thumb); the return value is the angle left over, so callers can report it.
 * Angles are not clamped to the joint's range: a round trip must give back what it was given.
 * Creates no objects (module scratch).
 */
import type { JointDef } from "./bodyModel.ts";
import { jointRotation, swingTwistAngles, twistAngle } from "./jointRotation.ts";
import {
  type ReadonlyQuat,
  angleBetweenQuat,
  axisAngleQuat,
  multiplyQuat,
  multiplyQuatConj,
  normalizeQuat,
  quat,
  rotateVec3,
  toRotationVector,
} from "./math/quat.ts";
import { type ReadonlyVec3, cross3, dot3, vec3 } from "./math/vec3.ts";
import { FieldError } from "./fieldError.ts";

const _q = quat();
const _unit = quat();
const _prefix = quat();
const _err = quat();
const _r = vec3();
const _v = vec3();
const _c = vec3();
const _cols = [vec3(), vec3(), vec3()];

const _angles = new Float64Array(3);
const _jtj = new Float64Array(9);
const _jtr = new Float64Array(3);

const ORTHO_TOLERANCE = 1e-9;
const MAX_ITERATIONS = 50;

/**
 * Writes the angles of `joint` that make (or come nearest to) local rotation `rotation` (a
 * quaternion, normalised here) into `out[outOffset…]`; returns the angle in radians between it
 * and the rotation they make (0 when it is representable). A joint without DOFs writes nothing
 * and returns the angle of `rotation`. Throws a TypeError for a non-finite or zero quaternion.
 */
export function jointAngles(out: Float64Array | number[], joint: JointDef, rotation: ReadonlyQuat, outOffset = joint.dofOffset): number {
  // The length only decides whether the quaternion is usable: hypot4 written out (Math.hypot
  // allocates ~64 bytes a call on Node 20, and this runs for every joint of a getPose), the same
  // verdict — outside the plain sum's safe range (and for all zeros) Math.hypot still decides.
  const r0 = rotation[0], r1 = rotation[1], r2 = rotation[2], r3 = rotation[3];
  const ss = r0 * r0 + r1 * r1 + r2 * r2 + r3 * r3;
  const len = ss > 1e-280 && ss < 1e280 ? Math.sqrt(ss) : Math.hypot(r0, r1, r2, r3);
  if (!(len > 0) || !Number.isFinite(len)) throw new FieldError("rotation", `expected a finite, non-zero quaternion for ${joint.name}`);
  const q = normalizeQuat(_unit, rotation);
  const dofs = joint.dofs;
  if (dofs.length === 0) return angleBetweenQuat(q, IDENTITY);
  if (joint.rotation === "swingTwist") {
    swingTwistAngles(out, joint, q, outOffset);
  } else if (dofs.length === 1) {
    out[outOffset] = twistAngle(q, dofs[0].axis);
  } else {
    const exact = taitBryan(_angles, dofs[0].axis, dofs[1].axis, dofs.length === 3 ? dofs[2].axis : null, q);
    if (!exact) refine(_angles, joint, q);
    for (let k = 0; k < dofs.length; k++) out[outOffset + k] = _angles[k];
  }
  jointRotation(_q, joint, out, outOffset);
  return angleBetweenQuat(_q, q);
}

const IDENTITY = quat();

/**
 * Angles (θ0, θ1, θ2) with q = R(a0, θ0)·R(a1, θ1)·R(a2, θ2) for orthonormal a0, a1, a2 (either
 * handedness); with `a2` null, a2 = a0 × a1 and θ2 is dropped. Returns whether the result is
 * exact (three orthonormal axes); otherwise `out` holds a starting point (zeros if a0 ⊥̸ a1).
 */
function taitBryan(out: Float64Array, a0: ReadonlyVec3, a1: ReadonlyVec3, a2: ReadonlyVec3 | null, q: ReadonlyQuat): boolean {
  out[0] = out[1] = out[2] = 0;
  if (Math.abs(dot3(a0, a1)) > ORTHO_TOLERANCE) return false;
  const c = cross3(_c, a0, a1);
  let sign = 1;
  if (a2) {
    const d = dot3(c, a2);
    if (Math.abs(Math.abs(d) - 1) > ORTHO_TOLERANCE) return false;
    sign = d > 0 ? 1 : -1; // a left-handed triple: R(a2, θ) = R(−a2, −θ) and −a2 completes a right-handed one
  }
  // In the basis (a0, a1, c) the rotation is Rx(θ0)·Ry(θ1)·Rz(sign·θ2); m_ij = b_i · (q · b_j).
  const m00 = dot3(a0, rotateVec3(_v, q, a0));
  const m01 = dot3(a0, rotateVec3(_v, q, a1));
  const m02 = dot3(a0, rotateVec3(_v, q, c));
  const m12 = dot3(a1, _v);
  const m22 = dot3(c, _v);
  const cosB = Math.hypot(m00, m01);
  out[1] = Math.atan2(m02, cosB);
  if (cosB > 1e-12) {
    out[0] = Math.atan2(-m12, m22);
    out[2] = sign * Math.atan2(-m01, m00);
  } else {
    // Gimbal lock: only θ0 ± θ2 is defined; put it all in θ0.
    rotateVec3(_v, q, a1);
    out[0] = Math.atan2(dot3(c, _v), dot3(a1, _v));
  }
  return a2 !== null;
}

/** Damped Gauss–Newton on r(θ) = rotvec(q · R(θ)⁻¹), from the angles already in `angles`. */
function refine(angles: Float64Array, joint: JointDef, q: ReadonlyQuat): void {
  const dofs = joint.dofs;
  const n = dofs.length;
  for (let iteration = 0; iteration < MAX_ITERATIONS; iteration++) {
    jointRotation(_q, joint, angles, 0);
    multiplyQuatConj(_err, q, _q);
    toRotationVector(_r, _err);
    // Columns of the spatial Jacobian: each DOF's axis carried through the DOFs before it.
    _prefix.set(IDENTITY);
    for (let k = 0; k < n; k++) {
      rotateVec3(_cols[k], _prefix, dofs[k].axis);
      axisAngleQuat(_err, dofs[k].axis, angles[k]);
      multiplyQuat(_prefix, _prefix, _err);
    }
    _jtj.fill(0);
    for (let i = 0; i < n; i++) {
      _jtr[i] = dot3(_cols[i], _r);
      for (let j = 0; j < n; j++) _jtj[i * 3 + j] = dot3(_cols[i], _cols[j]) + (i === j ? 1e-12 : 0);
    }
    const step = solveSymmetric(_jtj, _jtr, n, _v);
    let size = 0;
    for (let k = 0; k < n; k++) if (!Number.isFinite(step[k])) return;
    for (let k = 0; k < n; k++) {
      angles[k] += step[k];
      size = Math.max(size, Math.abs(step[k]));
    }
    // Near a solution the steps shrink quadratically: one below 1e-12 rad leaves nothing to gain.
    if (size < 1e-12) break;
  }
}

/** Solves the n×n (n ≤ 3) symmetric positive definite system A·x = b by Cramer's rule. */
function solveSymmetric(a: Float64Array, b: Float64Array, n: number, x: Float64Array): Float64Array {
  if (n === 2) {
    const det = a[0] * a[4] - a[1] * a[3];
    x[0] = (b[0] * a[4] - a[1] * b[1]) / det;
    x[1] = (a[0] * b[1] - a[3] * b[0]) / det;
    x[2] = 0;
    return x;
  }
  const det = a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) + a[2] * (a[3] * a[7] - a[4] * a[6]);
  x[0] = (b[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (b[1] * a[8] - a[5] * b[2]) + a[2] * (b[1] * a[7] - a[4] * b[2])) / det;
  x[1] = (a[0] * (b[1] * a[8] - a[5] * b[2]) - b[0] * (a[3] * a[8] - a[5] * a[6]) + a[2] * (a[3] * b[2] - b[1] * a[6])) / det;
  x[2] = (a[0] * (a[4] * b[2] - b[1] * a[7]) - a[1] * (a[3] * b[2] - b[1] * a[6]) + b[0] * (a[3] * a[7] - a[4] * a[6])) / det;
  return x;
}
