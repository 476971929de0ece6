// FROZEN ORACLE — do not edit. A verbatim copy of src/core/armGeometry.ts at commit 7aaf815 (before the
// issue 17 optimisation), imports redirected: test/armOracle.test.ts checks that the live solver and
// recovery agree with it within 1e-12. Delete this folder once issue 17's rewrite has landed.
/**
 * The pieces of the paper's decomposition M = R_t · R_y(δ) · R_s that the solve and the recovery
 * share, in the canonical shoulder frame and the right arm's form (see `armChain.ts`).
 * Module-level scratch keeps them allocation-free; none of them is re-entrant.
 */
import type { ArmChain } from "../../src/core/armChain.ts";
import type { ArmIk, ElevationMode } from "../../src/core/armIk.ts";
import { articulatorInHand } from "./articulator.ts";
import type { BodyModel } from "../../src/core/bodyModel.ts";
import { type FkData, localRotation, updateJointPath } from "./forwardKinematics.ts";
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
import type { Pose } from "../../src/core/pose.ts";
import { hypot2 } from "./math/hypot.ts";

/** Below this a length counts as zero (metres) — far under any tolerance a user sees. */
export const TINY = 1e-12;

const _q = quat();
const _q2 = quat();
const _v = vec3();
const _hand = vec3();
const Y_AXIS = vec3(0, 1, 0);

/**
 * Places the collar through FK and writes the shoulder's world position and the collar's world
 * rotation. The target is expressed through them, so the solve follows torso and collar.
 */
export function shoulderFrame(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, outPosition: Vec3): Quat {
  updateJointPath(model, pose, data, chain.pathToCollar);
  const collarRotation = data.worldRotation[chain.collar];
  rotateVec3(outPosition, collarRotation, model.joints[chain.shoulder].offset);
  add3(outPosition, outPosition, data.worldPosition[chain.collar]);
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
