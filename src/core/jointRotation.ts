/**
 * A joint's local rotation from its angles, and back. The forward direction is what FK runs for
 * every joint; the inverse is what the arm solver uses to write a shoulder rotation as angles.
 */
import type { JointDef } from "./bodyModel.ts";
import {
  type Quat,
  type ReadonlyQuat,
  fromRotationVector,
  multiplyConjQuat,
  normalizeQuat,
  quat,
  rotateVec3,
  swingQuat,
  toRotationVector,
} from "./math/quat.ts";
import { type ReadonlyVec3, dot3, vec3 } from "./math/vec3.ts";
import { hypot2 } from "./math/hypot.ts";

const _v = vec3();
const _d = vec3();
const _swing = quat();
const _twist = quat();
const _n = quat();

/**
 * Writes the local rotation of `joint` for the angles starting at `angles[offset]`. The
 * quaternion factors and their products are written out here rather than called
 * (axisAngleQuat, fromRotationVector, multiplyQuat): a double handed to a call V8 does not
 * inline is boxed on the heap, and this runs for every joint FK has not memoised. Same
 * arithmetic, so the same values.
 */
export function jointRotation(out: Quat, joint: JointDef, angles: ArrayLike<number>, offset = joint.dofOffset): Quat {
  const dofs = joint.dofs;
  let ox: number, oy: number, oz: number, ow: number;
  let first: number;
  if (joint.rotation === "swingTwist") {
    const a0 = dofs[0].axis, a1 = dofs[1].axis;
    const s0 = angles[offset], s1 = angles[offset + 1];
    const vx = s0 * a0[0] + s1 * a1[0], vy = s0 * a0[1] + s1 * a1[1], vz = s0 * a0[2] + s1 * a1[2];
    // fromRotationVector: sin(h)/angle, written so that it stays exact as angle → 0.
    const ss = vx * vx + vy * vy + vz * vz;
    // (All zero — a joint at rest: +0, as Math.hypot gives, without that allocating call.)
    const angle = ss > 1e-280 && ss < 1e280 ? Math.sqrt(ss) : vx === 0 && vy === 0 && vz === 0 ? 0 : Math.hypot(vx, vy, vz);
    const h = 0.5 * angle;
    const k = angle > 1e-8 ? Math.sin(h) / angle : 0.5 - (angle * angle) / 48;
    ox = vx * k;
    oy = vy * k;
    oz = vz * k;
    ow = Math.cos(h);
    first = 2;
  } else {
    ox = 0;
    oy = 0;
    oz = 0;
    ow = 1;
    first = 0;
  }
  for (let k = first; k < dofs.length; k++) {
    const axis = dofs[k].axis;
    const h = 0.5 * angles[offset + k];
    const sn = Math.sin(h);
    const bx = axis[0] * sn, by = axis[1] * sn, bz = axis[2] * sn, bw = Math.cos(h);
    const x = ow * bx + ox * bw + oy * bz - oz * by;
    const y = ow * by - ox * bz + oy * bw + oz * bx;
    const z = ow * bz + ox * by - oy * bx + oz * bw;
    const w = ow * bw - ox * bx - oy * by - oz * bz;
    ox = x;
    oy = y;
    oz = z;
    ow = w;
  }
  out[0] = ox;
  out[1] = oy;
  out[2] = oz;
  out[3] = ow;
  return out;
}

/**
 * Swing–twist angles [swing about axis0, swing about axis1, twist about axis2] of rotation `q`,
 * for a `swingTwist` joint (axis0 and axis1 perpendicular to the twist axis). At the swing
 * singularity (the twist axis turned exactly around) it keeps `out`'s previous swing direction.
 *
 * `q` need not be normalised (the angles do not depend on its length). With q = (v, w) and
 * p = v·t, the twist is T ∝ (p·t, w) and the swing S = q·T⁻¹ ∝ (w·v − p·w·t − p·(v × t), w² + p²),
 * whose w part is positive: the shorter way, as the rotation-vector form takes it. So the twist
 * angle is 2·atan2(p, w) and the swing angle 2·atan2(|S_v|, S_w) — three calls, no sin or cos.
 * Within 1e-10 rad of the singular 180° swing it takes the geometric route below.
 */
export function swingTwistAngles(out: Float64Array | number[], joint: JointDef, q: ReadonlyQuat, outOffset = 0): void {
  const a0 = joint.dofs[0].axis, a1 = joint.dofs[1].axis, t = joint.dofs[2].axis;
  const vx = q[0], vy = q[1], vz = q[2], w = q[3];
  const tx = t[0], ty = t[1], tz = t[2];
  const p = vx * tx + vy * ty + vz * tz;
  const m2 = p * p + w * w;
  if (!(m2 > 1e-20 * (vx * vx + vy * vy + vz * vz + w * w))) {
    swingTwistAnglesNearReversed(out, joint, q, outOffset);
    return;
  }
  const cx = vy * tz - vz * ty, cy = vz * tx - vx * tz, cz = vx * ty - vy * tx; // v × t
  const pw = p * w;
  const sx = w * vx - pw * tx - p * cx;
  const sy = w * vy - pw * ty - p * cy;
  const sz = w * vz - pw * tz - p * cz;
  const ss = sx * sx + sy * sy + sz * sz;
  const sn = ss > 1e-280 && ss < 1e280 ? Math.sqrt(ss) : sx === 0 && sy === 0 && sz === 0 ? 0 : Math.hypot(sx, sy, sz); // hypot3, written out
  const k = sn > 0 ? (2 * Math.atan2(sn, m2)) / sn : 0;
  out[outOffset] = k * (sx * a0[0] + sy * a0[1] + sz * a0[2]);
  out[outOffset + 1] = k * (sx * a1[0] + sy * a1[1] + sz * a1[2]);
  let a = 2 * Math.atan2(p, w);
  if (a > Math.PI) a -= 2 * Math.PI;
  else if (a <= -Math.PI) a += 2 * Math.PI;
  out[outOffset + 2] = a;
}

/** The geometric decomposition (swing from the turned twist axis), for swings near 180°. */
function swingTwistAnglesNearReversed(out: Float64Array | number[], joint: JointDef, q: ReadonlyQuat, outOffset: number): void {
  const a0 = joint.dofs[0].axis, a1 = joint.dofs[1].axis, t = joint.dofs[2].axis;
  normalizeQuat(_n, q);
  rotateVec3(_d, _n, t);
  if (!swingQuat(_swing, t, _d)) {
    // Exactly reversed: a 180° swing about the previous swing direction (or axis0).
    const p0 = out[outOffset], p1 = out[outOffset + 1];
    const n = hypot2(p0, p1);
    const u0 = n > 0 ? p0 / n : 1, u1 = n > 0 ? p1 / n : 0;
    fromRotationVector(_swing, Math.PI * (u0 * a0[0] + u1 * a1[0]), Math.PI * (u0 * a0[1] + u1 * a1[1]), Math.PI * (u0 * a0[2] + u1 * a1[2]));
  }
  multiplyConjQuat(_twist, _swing, _n); // twist = swing⁻¹ · q, a rotation about t
  toRotationVector(_v, _swing); // the shorter way: swings stay below 180° wherever the arm can go
  out[outOffset] = dot3(_v, a0);
  out[outOffset + 1] = dot3(_v, a1);
  out[outOffset + 2] = twistAngle(_twist, t);
}

/** The angle of a rotation about unit axis `t`, in (−π, π]. */
export function twistAngle(q: ReadonlyQuat, t: ReadonlyVec3): number {
  const p = q[0] * t[0] + q[1] * t[1] + q[2] * t[2];
  let a = 2 * Math.atan2(p, q[3]);
  if (a > Math.PI) a -= 2 * Math.PI;
  else if (a <= -Math.PI) a += 2 * Math.PI;
  return a;
}
