/**
 * Unit quaternions [x, y, z, w] as Float64Array, for rotations in a right-handed frame with
 * column vectors (p_parent = q · p_child). Output first; `out` may alias any input.
 */
import type { ReadonlyVec3, Vec3 } from "./vec3.ts";
import { hypot3, hypot4 } from "./hypot.ts";

export type Quat = Float64Array;
export type ReadonlyQuat = Readonly<ArrayLike<number>>;

export function quat(x = 0, y = 0, z = 0, w = 1): Quat {
  const out = new Float64Array(4);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = w;
  return out;
}

export function setQuat(out: Quat, x: number, y: number, z: number, w: number): Quat {
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = w;
  return out;
}

export function identityQuat(out: Quat): Quat {
  return setQuat(out, 0, 0, 0, 1);
}

export function copyQuat(out: Quat, a: ReadonlyQuat): Quat {
  // Written out, not setQuat: where V8 leaves setQuat out of line (its inlining budget spent, as
  // in forearmVectorPosed inside a large solve), each of the four doubles is boxed on the heap.
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  out[3] = a[3];
  return out;
}

/** out = a · b (apply b first, then a). */
export function multiplyQuat(out: Quat, a: ReadonlyQuat, b: ReadonlyQuat): Quat {
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  const bx = b[0], by = b[1], bz = b[2], bw = b[3];
  out[0] = aw * bx + ax * bw + ay * bz - az * by;
  out[1] = aw * by - ax * bz + ay * bw + az * bx;
  out[2] = aw * bz + ax * by - ay * bx + az * bw;
  out[3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

/** out = a⁻¹ · b for unit a (the rotation from a's frame to b's). */
export function multiplyConjQuat(out: Quat, a: ReadonlyQuat, b: ReadonlyQuat): Quat {
  const ax = -a[0], ay = -a[1], az = -a[2], aw = a[3];
  const bx = b[0], by = b[1], bz = b[2], bw = b[3];
  out[0] = aw * bx + ax * bw + ay * bz - az * by;
  out[1] = aw * by - ax * bz + ay * bw + az * bx;
  out[2] = aw * bz + ax * by - ay * bx + az * bw;
  out[3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

/** out = a · b⁻¹ for unit b. */
export function multiplyQuatConj(out: Quat, a: ReadonlyQuat, b: ReadonlyQuat): Quat {
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  const bx = -b[0], by = -b[1], bz = -b[2], bw = b[3];
  out[0] = aw * bx + ax * bw + ay * bz - az * by;
  out[1] = aw * by - ax * bz + ay * bw + az * bx;
  out[2] = aw * bz + ax * by - ay * bx + az * bw;
  out[3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

export function conjugateQuat(out: Quat, a: ReadonlyQuat): Quat {
  return setQuat(out, -a[0], -a[1], -a[2], a[3]);
}

/** Rotation by `angle` radians about the unit `axis`. */
export function axisAngleQuat(out: Quat, axis: ReadonlyVec3, angle: number): Quat {
  const h = 0.5 * angle;
  const s = Math.sin(h);
  return setQuat(out, axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(h));
}

export function rotationXQuat(out: Quat, angle: number): Quat {
  const h = 0.5 * angle;
  return setQuat(out, Math.sin(h), 0, 0, Math.cos(h));
}

export function rotationYQuat(out: Quat, angle: number): Quat {
  const h = 0.5 * angle;
  return setQuat(out, 0, Math.sin(h), 0, Math.cos(h));
}

export function rotationZQuat(out: Quat, angle: number): Quat {
  const h = 0.5 * angle;
  return setQuat(out, 0, 0, Math.sin(h), Math.cos(h));
}

/** Rotation vector (axis · angle, radians) to quaternion; exact near zero. */
export function fromRotationVector(out: Quat, vx: number, vy: number, vz: number): Quat {
  const angle = hypot3(vx, vy, vz);
  const h = 0.5 * angle;
  // sin(h)/angle, written so that it stays exact as angle → 0.
  const k = angle > 1e-8 ? Math.sin(h) / angle : 0.5 - (angle * angle) / 48;
  return setQuat(out, vx * k, vy * k, vz * k, Math.cos(h));
}

/** Rotation vector of a unit quaternion, taking the shorter way (angle in [0, π]). */
export function toRotationVector(out: Vec3, q: ReadonlyQuat): Vec3 {
  let x = q[0], y = q[1], z = q[2], w = q[3];
  if (w < 0) {
    x = -x;
    y = -y;
    z = -z;
    w = -w;
  }
  const s = hypot3(x, y, z);
  const angle = 2 * Math.atan2(s, w);
  const k = s > 0 ? angle / s : 2;
  out[0] = x * k;
  out[1] = y * k;
  out[2] = z * k;
  return out;
}

export function normalizeQuat(out: Quat, a: ReadonlyQuat): Quat {
  const len = hypot4(a[0], a[1], a[2], a[3]);
  if (!(len > 0)) return identityQuat(out);
  const s = 1 / len;
  return setQuat(out, a[0] * s, a[1] * s, a[2] * s, a[3] * s);
}

/** out = q · v · q⁻¹ (rotate a vector). */
export function rotateVec3(out: Vec3, q: ReadonlyQuat, v: ReadonlyVec3): Vec3 {
  const qx = q[0], qy = q[1], qz = q[2], qw = q[3];
  const vx = v[0], vy = v[1], vz = v[2];
  // t = 2 (q_xyz × v); v' = v + w t + q_xyz × t
  const tx = 2 * (qy * vz - qz * vy);
  const ty = 2 * (qz * vx - qx * vz);
  const tz = 2 * (qx * vy - qy * vx);
  out[0] = vx + qw * tx + (qy * tz - qz * ty);
  out[1] = vy + qw * ty + (qz * tx - qx * tz);
  out[2] = vz + qw * tz + (qx * ty - qy * tx);
  return out;
}

/** out = q⁻¹ · v · q (rotate a vector by the inverse). */
export function rotateVec3Inverse(out: Vec3, q: ReadonlyQuat, v: ReadonlyVec3): Vec3 {
  const qx = -q[0], qy = -q[1], qz = -q[2], qw = q[3];
  const vx = v[0], vy = v[1], vz = v[2];
  const tx = 2 * (qy * vz - qz * vy);
  const ty = 2 * (qz * vx - qx * vz);
  const tz = 2 * (qx * vy - qy * vx);
  out[0] = vx + qw * tx + (qy * tz - qz * ty);
  out[1] = vy + qw * ty + (qz * tx - qx * tz);
  out[2] = vz + qw * tz + (qx * ty - qy * tx);
  return out;
}

/**
 * The minimal rotation carrying unit `from` onto unit `to`. Singular only when they are exactly
 * opposite; there it returns false and leaves `out` unchanged, so the caller can keep its
 * previous value. The angle comes from atan2(|from × to|, from · to), which stays exact up to
 * the singular point (the half-angle form 1 + from · to loses half its digits near it).
 */
export function swingQuat(out: Quat, from: ReadonlyVec3, to: ReadonlyVec3): boolean {
  const fx = from[0], fy = from[1], fz = from[2];
  const tx = to[0], ty = to[1], tz = to[2];
  const cx = fy * tz - fz * ty;
  const cy = fz * tx - fx * tz;
  const cz = fx * ty - fy * tx;
  const s = hypot3(cx, cy, cz);
  const c = fx * tx + fy * ty + fz * tz;
  if (s === 0) {
    if (c < 0) return false;
    identityQuat(out);
    return true;
  }
  const half = 0.5 * Math.atan2(s, c);
  if (s < 1e-150) {
    // A subnormal |from × to| (inputs with subnormal components): 1/s would overflow to
    // Infinity, so take the axis direction from the cross product scaled up exactly by 2^600.
    const ux = cx * 2 ** 600, uy = cy * 2 ** 600, uz = cz * 2 ** 600;
    const k = Math.sin(half) / hypot3(ux, uy, uz);
    setQuat(out, ux * k, uy * k, uz * k, Math.cos(half));
    return true;
  }
  const k = Math.sin(half) / s;
  setQuat(out, cx * k, cy * k, cz * k, Math.cos(half));
  return true;
}

/** Angle in radians between two rotations (0 when equal; q and −q are the same rotation). */
export function angleBetweenQuat(a: ReadonlyQuat, b: ReadonlyQuat): number {
  const sign = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
  // 2·acos(dot) loses precision near 1; the chord form keeps it.
  const chord = hypot4(a[0] - sign * b[0], a[1] - sign * b[1], a[2] - sign * b[2], a[3] - sign * b[3]);
  return 4 * Math.asin(Math.min(1, chord / 2));
}

/** Reflection through the sagittal plane: the rotation S·R·S with S = diag(−1, 1, 1). */
export function mirrorQuat(out: Quat, a: ReadonlyQuat): Quat {
  // Written out, not setQuat (see copyQuat): the wrist's mirror runs in every left-arm solve.
  const x = a[0], y = -a[1], z = -a[2], w = a[3];
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = w;
  return out;
}

export function slerpQuat(out: Quat, a: ReadonlyQuat, b: ReadonlyQuat, t: number): Quat {
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  let bx = b[0], by = b[1], bz = b[2], bw = b[3];
  let cos = ax * bx + ay * by + az * bz + aw * bw;
  if (cos < 0) {
    cos = -cos;
    bx = -bx;
    by = -by;
    bz = -bz;
    bw = -bw;
  }
  let k0: number;
  let k1: number;
  if (cos > 1 - 1e-12) {
    k0 = 1 - t;
    k1 = t;
  } else {
    const sin = Math.sqrt(1 - cos * cos);
    const omega = Math.atan2(sin, cos);
    k0 = Math.sin((1 - t) * omega) / sin;
    k1 = Math.sin(t * omega) / sin;
  }
  out[0] = k0 * ax + k1 * bx;
  out[1] = k0 * ay + k1 * by;
  out[2] = k0 * az + k1 * bz;
  out[3] = k0 * aw + k1 * bw;
  return normalizeQuat(out, out);
}

/** The rotation whose matrix has the orthonormal columns a, b, c (a right-handed basis). */
export function quatFromBasis(out: Quat, a: ReadonlyVec3, b: ReadonlyVec3, c: ReadonlyVec3): Quat {
  const m00 = a[0], m10 = a[1], m20 = a[2];
  const m01 = b[0], m11 = b[1], m21 = b[2];
  const m02 = c[0], m12 = c[1], m22 = c[2];
  const trace = m00 + m11 + m22;
  if (trace > 0) {
    const s = 0.5 / Math.sqrt(trace + 1);
    setQuat(out, (m21 - m12) * s, (m02 - m20) * s, (m10 - m01) * s, 0.25 / s);
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    setQuat(out, 0.25 * s, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s);
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    setQuat(out, (m01 + m10) / s, 0.25 * s, (m12 + m21) / s, (m02 - m20) / s);
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    setQuat(out, (m02 + m20) / s, (m12 + m21) / s, 0.25 * s, (m10 - m01) / s);
  }
  return normalizeQuat(out, out);
}
