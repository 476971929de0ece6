/**
 * The one check of an arm IK request before any work: the IK state belongs to the chain's side,
 * and its target, wrist (and elevation, for a solve) are finite. Throws a FieldError naming the
 * field. Allocation-free.
 */
import type { ArmChain } from "./armChain.ts";
import type { ArmIk } from "./armIk.ts";
import { FieldError, assertFiniteNumber, assertFiniteVec3 } from "./fieldError.ts";

export function assertArmInput(chain: ArmChain, ik: ArmIk, withElevation: boolean): void {
  assertArmSide(chain, ik);
  assertFiniteVec3(ik.target, "target");
  assertFiniteVec3(ik.wrist, "wrist");
  // Checked here first, so that the double reaches the call (where V8 may box it) only to fail.
  if (withElevation && !Number.isFinite(ik.elevation)) assertFiniteNumber(ik.elevation, "elevation");
}

/** Throws a FieldError on `ik.side` unless the IK state is for the chain's arm. */
export function assertArmSide(chain: ArmChain, ik: ArmIk): void {
  if (ik.side !== chain.side) throw new FieldError("ik.side", `the IK state is for the ${String(ik.side)} arm, the chain is the ${chain.side} arm`);
}
