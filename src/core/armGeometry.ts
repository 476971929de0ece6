/**
 * The pieces of the paper's decomposition M = R_t · R_y(δ) · R_s that the solve and the recovery
 * share, in the canonical shoulder frame and the right arm's form (see `armChain.ts`).
 * Module-level scratch keeps them allocation-free; none of them is re-entrant.
 */
import type { ArmChain } from "./armChain.ts";
import type { ArmIk, ElevationMode } from "./armIk.ts";
import { articulatorInHand } from "./articulator.ts";
import type { BodyModel } from "./bodyModel.ts";
import { type FkData, localRotation, updateJointPath, updateLocalRotation } from "./forwardKinematics.ts";
import { jointRotation } from "./jointRotation.ts";
import {
  type Quat,
  copyQuat,
  mirrorQuat,
  multiplyQuat,
  quat,
  rotateVec3,
  rotateVec3Inverse,
  rotationXQuat,
  rotationZQuat,
  setQuat,
  swingQuat,
} from "./math/quat.ts";
import { type ReadonlyVec3, type Vec3, add3, dot3, vec3 } from "./math/vec3.ts";
import type { Pose } from "./pose.ts";
import { hypot2 } from "./math/hypot.ts";

/** Below this a length counts as zero (metres) — far under any tolerance a user sees. */
export const TINY = 1e-12;

const _q = quat();
const _q2 = quat();
const _v = vec3();
const _hand = vec3();
const _dirS = vec3(); // aimRotationScaled's direction (aimRotation uses _v)
const Y_AXIS = vec3(0, 1, 0);

/**
 * Places the collar through FK and writes the shoulder's world position and the collar's world
 * rotation. The target is expressed through them, so the solve follows torso and collar.
 */
export function shoulderFrame(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, outPosition: Vec3): Quat {
  // Memoised by the angles and root it depends on (chain.frameMemo): repeated solves with the
  // same torso and collar — an IK drag, the recovery and the solve after an FK edit, the limits'
  // and the intervals' own calls — skip the path's placement. A hit also needs `data` to hold the
  // memo's collar placement (it may have been placed for another pose since), so `data` is as
  // up to date after a hit as after the computation.
  const memo = chain.frameMemo, dofs = chain.pathDofs, angles = pose.angles;
  const n = dofs.length;
  const collar = chain.collar, c4 = 4 * collar, c3 = 3 * collar;
  const W = data.worldRotationFlat, P = data.worldPositionFlat;
  const rp = pose.rootPosition, rr = pose.rootRotation;
  let hit =
    memo[n] === rp[0] && memo[n + 1] === rp[1] && memo[n + 2] === rp[2] &&
    memo[n + 3] === rr[0] && memo[n + 4] === rr[1] && memo[n + 5] === rr[2] && memo[n + 6] === rr[3] &&
    memo[n + 7] === W[c4] && memo[n + 8] === W[c4 + 1] && memo[n + 9] === W[c4 + 2] && memo[n + 10] === W[c4 + 3] &&
    memo[n + 11] === P[c3] && memo[n + 12] === P[c3 + 1] && memo[n + 13] === P[c3 + 2];
  for (let i = 0; hit && i < n; i++) hit = memo[i] === angles[dofs[i]];
  if (hit) {
    outPosition[0] = memo[n + 14];
    outPosition[1] = memo[n + 15];
    outPosition[2] = memo[n + 16];
    return data.worldRotation[collar];
  }
  updateJointPath(model, pose, data, chain.pathToCollar);
  const collarRotation = data.worldRotation[collar];
  rotateVec3(outPosition, collarRotation, model.joints[chain.shoulder].offset);
  add3(outPosition, outPosition, data.worldPosition[collar]);
  for (let i = 0; i < n; i++) memo[i] = angles[dofs[i]];
  memo[n] = rp[0];
  memo[n + 1] = rp[1];
  memo[n + 2] = rp[2];
  memo[n + 3] = rr[0];
  memo[n + 4] = rr[1];
  memo[n + 5] = rr[2];
  memo[n + 6] = rr[3];
  memo[n + 7] = W[c4];
  memo[n + 8] = W[c4 + 1];
  memo[n + 9] = W[c4 + 2];
  memo[n + 10] = W[c4 + 3];
  memo[n + 11] = P[c3];
  memo[n + 12] = P[c3 + 1];
  memo[n + 13] = P[c3 + 2];
  memo[n + 14] = outPosition[0];
  memo[n + 15] = outPosition[1];
  memo[n + 16] = outPosition[2];
  return collarRotation;
}

/** World point → canonical shoulder coordinates (right-arm form). */
export function worldToCanonical(chain: ArmChain, collarRotation: Quat, shoulder: ReadonlyVec3, world: ReadonlyVec3, out: Vec3): Vec3 {
  out[0] = world[0] - shoulder[0];
  out[1] = world[1] - shoulder[1];
  out[2] = world[2] - shoulder[2];
  rotateVec3Inverse(out, collarRotation, out);
  if (chain.mirrored) out[0] = -out[0];
  return rotateVec3Inverse(out, chain.canonical, out);
}

/** Canonical shoulder coordinates (right-arm form) → world point. */
export function canonicalToWorld(chain: ArmChain, collarRotation: Quat, shoulder: ReadonlyVec3, canonical: ReadonlyVec3, out: Vec3): Vec3 {
  rotateVec3(out, chain.canonical, canonical);
  if (chain.mirrored) out[0] = -out[0];
  rotateVec3(out, collarRotation, out);
  return add3(out, out, shoulder);
}

/**
 * b: the articulator measured from the elbow in the forearm's canonical frame, with the wrist at
 * `wrist` and the fingers as posed — b = G·(forearm + W·a).
 */
export function forearmVector(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, ik: ArmIk, out: Vec3): Vec3 {
  articulatorInHand(model, pose, data, ik.articulator, chain.wrist, _hand);
  if (chain.mirrored) _hand[0] = -_hand[0];
  jointRotation(_q, chain.wristJoint, ik.wrist, 0);
  rotateVec3(out, _q, _hand);
  add3(out, out, chain.forearm);
  return rotateVec3(out, chain.childToCanonical, out);
}

/**
 * `forearmVector` for the wrist the pose holds (the solve writes `ik.wrist` into the pose first;
 * the recovery reads it from there): the wrist's rotation comes from FK's memo, so a wrist that
 * FK (or the previous solve) has seen costs no trigonometry. Same value as `forearmVector`.
 */
export function forearmVectorPosed(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, ik: ArmIk, out: Vec3): Vec3 {
  // Memoised by the articulator and the wrist and finger angles it depends on (chain.handMemo):
  // during an IK drag, and in the recovery and the solve after an FK edit of the shoulder or the
  // elbow, the hand is as before, and a hit is its 10 or so compares instead of the finger
  // chain's and the wrist's rotations (measured: see bench/compare-trees.ts). Unlike the shoulder
  // frame, b is a value of its own and not a placement in `data`, so `data` need not be checked.
  const memo = chain.handMemo, dofs = chain.handDofs, angles = pose.angles;
  const articulator = ik.articulator, offset = articulator.offset;
  const vals = 5, at = vals + dofs.length;
  if (memo[0] === articulator.joint && memo[1] === offset[0] && memo[2] === offset[1] && memo[3] === offset[2]) {
    const c = memo[4];
    let hit = true;
    for (let i = 0; hit && i < c; i++) hit = memo[vals + i] === angles[dofs[i]];
    if (hit) {
      out[0] = memo[at];
      out[1] = memo[at + 1];
      out[2] = memo[at + 2];
      return out;
    }
  }
  return forearmVectorPosedMiss(model, chain, pose, data, ik, out);
}

/**
 * `forearmVectorPosed` on a memo miss: computes b and stores it with its key. Kept out of the hit
 * path (which V8 then inlines into the solve and the recovery; with this in it, it did not).
 */
function forearmVectorPosedMiss(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, ik: ArmIk, out: Vec3): Vec3 {
  const memo = chain.handMemo, dofs = chain.handDofs, angles = pose.angles;
  const articulator = ik.articulator, offset = articulator.offset;
  const vals = 5, at = vals + dofs.length;
  forearmVectorPosedComputed(model, chain, pose, data, ik, out);
  if (!(memo[0] === articulator.joint && memo[1] === offset[0] && memo[2] === offset[1] && memo[3] === offset[2])) {
    // The key's angles (for this articulator): the wrist's, then the finger joints' from the
    // articulator up to the wrist.
    let c = 0;
    const wrist = model.joints[chain.wrist];
    for (let k = 0; k < wrist.dofs.length; k++) dofs[c++] = wrist.dofOffset + k;
    for (let j = articulator.joint; j !== chain.wrist; j = model.joints[j].parent) {
      const joint = model.joints[j];
      for (let k = 0; k < joint.dofs.length; k++) dofs[c++] = joint.dofOffset + k;
    }
    memo[0] = articulator.joint;
    memo[1] = offset[0];
    memo[2] = offset[1];
    memo[3] = offset[2];
    memo[4] = c;
  }
  const c = memo[4];
  for (let i = 0; i < c; i++) memo[vals + i] = angles[dofs[i]];
  memo[at] = out[0];
  memo[at + 1] = out[1];
  memo[at + 2] = out[2];
  return out;
}

/**
 * `forearmVectorPosed` computed (its memo missed): `articulatorInHand`, then the wrist's local
 * rotation from FK's memo (brought up to date) over the flat arrays of `data` — the same
 * arithmetic in the same order as the calls (rotateVec3, add3, mirrorQuat) it replaces, so the
 * same values, without a view lookup and a call per element.
 */
function forearmVectorPosedComputed(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, ik: ArmIk, out: Vec3): Vec3 {
  const hand = chain.wrist;
  articulatorInHand(model, pose, data, ik.articulator, hand, _hand);
  let px = _hand[0];
  const py = _hand[1], pz = _hand[2];
  updateLocalRotation(model, pose, data, hand);
  const L = data.localFlat, h4 = 4 * hand;
  const qx = L[h4], qw = L[h4 + 3];
  let qy = L[h4 + 1], qz = L[h4 + 2];
  if (chain.mirrored) {
    px = -px;
    qy = -qy; // the left wrist's own rotation in right-arm form: S·W·S (mirrorQuat)
    qz = -qz;
  }
  const tx = 2 * (qy * pz - qz * py), ty = 2 * (qz * px - qx * pz), tz = 2 * (qx * py - qy * px);
  const f = chain.forearm;
  out[0] = px + qw * tx + (qy * tz - qz * ty) + f[0];
  out[1] = py + qw * ty + (qz * tx - qx * tz) + f[1];
  out[2] = pz + qw * tz + (qx * ty - qy * tx) + f[2];
  return rotateVec3(out, chain.childToCanonical, out);
}

/**
 * The local rotation of an arm joint in the right arm's form: S·q·S for the left arm, whose
 * axes are the mirror image of the right's (so the same angles give this rotation).
 */
export function armLocalRotation(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, j: number, out: Quat): Quat {
  const q = localRotation(model, pose, data, j);
  return chain.mirrored ? mirrorQuat(out, q) : copyQuat(out, q);
}

/** A0(γ) = L1·ẑ + R_x(−γ)·b: the articulator with the shoulder at identity. */
export function articulatorAtRest(chain: ArmChain, b: ReadonlyVec3, gamma: number, out: Vec3): Vec3 {
  const c = Math.cos(gamma), s = Math.sin(gamma);
  const by = b[1], bz = b[2];
  out[0] = b[0];
  out[1] = c * by + s * bz;
  out[2] = chain.upperArm - s * by + c * bz;
  return out;
}

/**
 * R_s = R_z(θs)·R_x(φs), carrying A0 onto +y. Singular only for A0 on the x axis (a
 * pathological hand), where φs keeps its previous value.
 */
export function alignRotation(a0: ReadonlyVec3, ik: ArmIk, out: Quat): Quat {
  const h = hypot2(a0[1], a0[2]);
  if (h > TINY) ik.phiS = Math.atan2(-a0[2], a0[1]);
  ik.thetaS = Math.atan2(a0[0], h);
  rotationZQuat(out, ik.thetaS);
  return multiplyQuat(out, out, rotationXQuat(_q2, ik.phiS));
}

/**
 * R_s = R_z(θs)·R_x(φs) as `alignRotation`, but without its trigonometry and up to a positive
 * factor (its callers only use it in products whose scale they drop). `a0` holds A0 and, at
 * index 3, |A0| (a scalar handed through the array: a double passed to a call V8 does not
 * inline is boxed on the heap). The half-angle factors are
 *   R_x(φs) ∝ (sin φs, 1 + cos φs)·h = (−A0z, h + A0y)   for A0y ≥ 0,
 *   R_x(φs) ∝ ±(1 − cos φs, sin φs)·h = ±(h − A0y, −A0z)  for A0y < 0 (no cancellation near φs = π),
 *   R_z(θs) ∝ (sin θs, 1 + cos θs)·|A0| = (A0x, |A0| + h)  (θs ∈ [−π/2, π/2], so cos θs ≥ 0),
 * with h = |(A0y, A0z)|: exact to rounding everywhere. Fills φs, θs. Three calls: h, two atan2.
 */
export function alignRotationScaled(a0: Float64Array, ik: ArmIk, out: Quat): Quat {
  const ax = a0[0], ay = a0[1], az = a0[2], len = a0[3];
  const hh = ay * ay + az * az;
  const h = hh > 1e-280 && hh < 1e280 ? Math.sqrt(hh) : ay === 0 && az === 0 ? 0 : Math.hypot(ay, az); // hypot2, written out
  let xs: number, xw: number;
  if (h > TINY) {
    ik.phiS = Math.atan2(-az, ay);
    if (ay >= 0) {
      xs = -az;
      xw = h + ay;
    } else {
      xs = az <= 0 ? h - ay : ay - h; // the sign of sin(φs/2), so that cos(φs/2) ≥ 0 as in rotationXQuat
      xw = Math.abs(az);
    }
  } else {
    const half = 0.5 * ik.phiS; // A0 on the x axis: keep the previous φs
    xs = Math.sin(half);
    xw = Math.cos(half);
  }
  ik.thetaS = Math.atan2(ax, h);
  let zs = ax, zw = len + h;
  if (!(zw > 0)) {
    zs = 0; // A0 = 0 (a pathological hand): θs = atan2(0, 0) = 0
    zw = 1;
  }
  out[0] = zw * xs;
  out[1] = zs * xs;
  out[2] = zs * xw;
  out[3] = zw * xw;
  return out;
}

/**
 * `aimRotation` from the undivided canonical target: `t` holds t and, at index 3, d = |t|. In the
 * swing mode without trigonometry beyond φa and θa: the minimal rotation from +y to t/d is
 *   ∝ (ŷ × t, d + t_y)                       for t_y ≥ 0,
 *   ∝ ((ŷ × t)·(d − t_y), |ŷ × t|²)           for t_y < 0,
 * normalised — the second form keeps full precision up to the singular direction −y, where the
 * plain half-angle form (1 + cos) loses half its digits. The spherical mode likewise builds
 * R_z(θa)·R_x(φa) from half-angle forms of t (see there). Four calls in either mode: ρ, φa, θa,
 * the norm. The swing mode's singular direction and a target at the shoulder go through
 * `aimRotation` as before.
 */
export function aimRotationScaled(t: Float64Array, ik: ArmIk, out: Quat): Quat {
  const tx = t[0], ty = t[1], tz = t[2], d = t[3];
  if (!(d > TINY)) {
    rotateVec3(_dirS, ik.aim, Y_AXIS); // the target is at the shoulder: keep the previous aim
    return aimRotation(_dirS, ik.mode, ik, out);
  }
  if (ik.mode === "spherical") {
    // R_z(θa)·R_x(φa) from half-angle forms of t itself, up to a positive factor then normalised
    // (no sin or cos; the doubles stay in this function, so none is boxed). With ρ = |(t_x, t_y)|:
    //   R_x(φa) ∝ (sin φa/2, cos φa/2)·… = (t_z, d + ρ)               (φa ∈ [−π/2, π/2]),
    //   R_z(θa) ∝ (−t_x, ρ + t_y)                                       for t_y ≥ 0,
    //   R_z(θa) ∝ ±(ρ − t_y, −t_x), the sign of sin(θa/2) = sign(−t_x)  for t_y < 0
    // (cos θa/2 ≥ 0 as rotationZQuat gives it for θa ∈ (−π, π]; the second form has no
    // cancellation near θa = ±π). At the pole (ρ ≤ TINY·d) θa keeps its previous value.
    const rr = tx * tx + ty * ty;
    const rho = rr > 1e-280 && rr < 1e280 ? Math.sqrt(rr) : tx === 0 && ty === 0 ? 0 : Math.hypot(tx, ty); // hypot2, written out
    ik.phiA = Math.atan2(tz, rho);
    let zs: number, zw: number;
    if (rho > TINY * d) {
      ik.thetaA = Math.atan2(-tx, ty);
      if (ty >= 0) {
        zs = -tx;
        zw = rho + ty;
      } else {
        zs = tx < 0 || 1 / tx < 0 ? rho - ty : ty - rho; // θa > 0 iff −t_x > 0 (t_x = −0 too, as atan2 takes it)
        zw = Math.abs(tx);
      }
    } else {
      const hz = 0.5 * ik.thetaA; // (nearly) straight above or below the shoulder (rare)
      zs = Math.sin(hz);
      zw = Math.cos(hz);
    }
    const xs = tz, xw = d + rho;
    // multiplyQuat(R_z, R_x) of (0, 0, zs, zw) and (xs, 0, 0, xw)
    const qx = zw * xs, qy = zs * xs, qz = zs * xw, qw = zw * xw;
    const nn = qx * qx + qy * qy + qz * qz + qw * qw;
    const n = nn > 1e-280 && nn < 1e280 ? Math.sqrt(nn) : qx === 0 && qy === 0 && qz === 0 && qw === 0 ? 0 : Math.hypot(qx, qy, qz, qw);
    out[0] = qx / n;
    out[1] = qy / n;
    out[2] = qz / n;
    out[3] = qw / n;
    copyQuat(ik.aim, out);
    return out;
  }
  let x: number, z: number, w: number;
  if (ty >= 0) {
    x = tz;
    z = -tx;
    w = d + ty;
  } else {
    const s2 = tx * tx + tz * tz;
    if (!(s2 > 1e-200 * d * d)) {
      _dirS[0] = tx / d; // (within 1e-100 rad of) straight behind the shoulder
      _dirS[1] = ty / d;
      _dirS[2] = tz / d;
      return aimRotation(_dirS, ik.mode, ik, out);
    }
    const k = d - ty;
    x = tz * k;
    z = -tx * k;
    w = s2;
  }
  const rr = tx * tx + ty * ty;
  const rho = rr > 1e-280 && rr < 1e280 ? Math.sqrt(rr) : tx === 0 && ty === 0 ? 0 : Math.hypot(tx, ty); // hypot2, written out
  ik.phiA = Math.atan2(tz, rho);
  if (rho > TINY * d) ik.thetaA = Math.atan2(-tx, ty);
  const nn = x * x + z * z + w * w;
  const n = nn > 1e-280 && nn < 1e280 ? Math.sqrt(nn) : x === 0 && z === 0 && w === 0 ? 0 : Math.hypot(x, z, w); // hypot3, written out
  out[0] = x / n;
  out[1] = 0;
  out[2] = z / n;
  out[3] = w / n;
  copyQuat(ik.aim, out);
  return out;
}

/**
 * R_t, carrying +y onto the unit direction `dir`, by the elevation reference `mode`; at a
 * reference's singular direction it keeps the previous aim (`ik.aim`). Also fills φa, θa.
 */
export function aimRotation(dir: ReadonlyVec3, mode: ElevationMode, ik: ArmIk, out: Quat): Quat {
  const rho = hypot2(dir[0], dir[1]);
  // φa = asin(t_z/d), written as atan2 so that it stays exact near the poles.
  ik.phiA = Math.atan2(dir[2], rho);
  if (rho > TINY) ik.thetaA = Math.atan2(-dir[0], dir[1]);
  if (mode === "spherical") {
    rotationZQuat(out, ik.thetaA);
    multiplyQuat(out, out, rotationXQuat(_q2, ik.phiA));
  } else if (!swingQuat(out, Y_AXIS, dir)) {
    // Exactly behind the shoulder: keep the previous aim (a half turn about z if it points
    // elsewhere), turned by the small swing that makes it point exactly at `dir`.
    rotateVec3(_v, ik.aim, Y_AXIS);
    if (dot3(_v, dir) > 0) _q.set(ik.aim);
    else setQuat(_q, 0, 0, 1, 0);
    rotateVec3(_v, _q, Y_AXIS);
    if (!swingQuat(_q2, _v, dir)) setQuat(_q2, 0, 0, 0, 1);
    multiplyQuat(out, _q2, _q);
  }
  ik.aim.set(out);
  return out;
}
