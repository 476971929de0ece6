// FROZEN ORACLE — do not edit. A verbatim copy of src/core/math/vec3.ts at commit 7aaf815 (before the
// issue 17 optimisation), imports redirected: test/armOracle.test.ts checks that the live solver and
// recovery agree with it within 1e-12. Delete this folder once issue 17's rewrite has landed.
/**
 * Three-component vectors as Float64Array, gl-matrix style: the output comes first, every input
 * is read into locals before the output is written, so `out` may alias any input.
 */
import { hypot3 } from "./hypot.ts";

export type Vec3 = Float64Array;
export type ReadonlyVec3 = Readonly<ArrayLike<number>>;

export function vec3(x = 0, y = 0, z = 0): Vec3 {
  const out = new Float64Array(3);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

export function set3(out: Vec3, x: number, y: number, z: number): Vec3 {
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

export function copy3(out: Vec3, a: ReadonlyVec3): Vec3 {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  return out;
}

export function add3(out: Vec3, a: ReadonlyVec3, b: ReadonlyVec3): Vec3 {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  return out;
}

export function sub3(out: Vec3, a: ReadonlyVec3, b: ReadonlyVec3): Vec3 {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
  return out;
}

export function scale3(out: Vec3, a: ReadonlyVec3, s: number): Vec3 {
  out[0] = a[0] * s;
  out[1] = a[1] * s;
  out[2] = a[2] * s;
  return out;
}

export function dot3(a: ReadonlyVec3, b: ReadonlyVec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

export function cross3(out: Vec3, a: ReadonlyVec3, b: ReadonlyVec3): Vec3 {
  const ax = a[0], ay = a[1], az = a[2];
  const bx = b[0], by = b[1], bz = b[2];
  out[0] = ay * bz - az * by;
  out[1] = az * bx - ax * bz;
  out[2] = ax * by - ay * bx;
  return out;
}

export function length3(a: ReadonlyVec3): number {
  return hypot3(a[0], a[1], a[2]);
}

export function distance3(a: ReadonlyVec3, b: ReadonlyVec3): number {
  return hypot3(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/** Unit vector along `a`; the zero vector stays zero (never NaN). */
export function normalize3(out: Vec3, a: ReadonlyVec3): Vec3 {
  const len = length3(a);
  const s = len > 0 ? 1 / len : 0;
  return scale3(out, a, s);
}

/** Reflection through the sagittal plane x = 0 (the left/right mirror). */
export function mirror3(out: Vec3, a: ReadonlyVec3): Vec3 {
  return set3(out, -a[0], a[1], a[2]);
}
