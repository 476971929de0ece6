/**
 * BASELINE, deliberately wrong, not part of elbowroom: recovery through the inversion formula as
 * printed in McDonald et al. (WSCG 2005), R_δ' = R_θa'⁻¹ R_φa'⁻¹ R_D⁻¹ M' R_θs'⁻¹ R_φs'⁻¹. In column
 * form that is R' = R_x(φs)⁻¹·R_z(θs)⁻¹·M·R_x(φa)⁻¹·R_z(θa)⁻¹ — the s- and a-factors on the wrong
 * sides of M (the decomposition M = R_t·R_y(δ)·R_s gives R_y(δ) = R_t⁻¹·M·R_s⁻¹) — and
 * δ = atan2(R'[0][2], R'[0][0]), with the spherical aim angles. See docs/arm-ik.md in shared docs.
 *
 * Every other parameter (target, elbow, wrist, φs, θs, φa, θa) is recovered correctly by the core;
 * only δ comes from the printed formula, so the jump it causes is the formula's alone.
 */
import {
  type ArmChain,
  type ArmIk,
  type BodyModel,
  type FkData,
  type Pose,
  jointRotation,
  mirrorQuat,
  multiplyConjQuat,
  multiplyQuatConj,
  quat,
  recoverArm,
  rotationXQuat,
  rotationZQuat,
} from "../../src/core/index.ts";

const _q = quat();
const _m = quat();
const _r = quat();
const _a = quat();

/** M, the shoulder rotation in the canonical frame (right-arm form): M = K⁻¹·q·G⁻¹. */
export function canonicalShoulder(model: BodyModel, chain: ArmChain, pose: Pose, out: Float64Array): Float64Array {
  jointRotation(_q, model.joints[chain.shoulder], pose.angles);
  if (chain.mirrored) mirrorQuat(_q, _q);
  multiplyConjQuat(out, chain.canonical, _q);
  return multiplyQuatConj(out, out, chain.childToCanonical);
}

/** The internal δ (radians) by the printed formula, from M and the four angles. */
export function printedDelta(m: Float64Array, phiS: number, thetaS: number, phiA: number, thetaA: number): number {
  multiplyConjQuat(_r, rotationZQuat(_a, thetaS), m); // R_z(θs)⁻¹·M
  multiplyConjQuat(_r, rotationXQuat(_a, phiS), _r); // R_x(φs)⁻¹·R_z(θs)⁻¹·M
  multiplyQuatConj(_r, _r, rotationXQuat(_a, phiA)); // …·R_x(φa)⁻¹
  multiplyQuatConj(_r, _r, rotationZQuat(_a, thetaA)); // …·R_z(θa)⁻¹
  const x = _r[0], y = _r[1], z = _r[2], w = _r[3];
  const r00 = 1 - 2 * (y * y + z * z);
  const r02 = 2 * (x * z + y * w);
  return Math.atan2(r02, r00);
}

/**
 * Recovery with the printed inversion: the core's recovery in spherical mode for every parameter,
 * then the elevation replaced by the printed formula's (the user elevation is −δ in the core).
 */
export function recoverArmPrinted(model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, ik: ArmIk): ArmIk {
  ik.mode = "spherical";
  recoverArm(model, chain, pose, data, ik);
  canonicalShoulder(model, chain, pose, _m);
  ik.elevation = -printedDelta(_m, ik.phiS, ik.thetaS, ik.phiA, ik.thetaA);
  return ik;
}
