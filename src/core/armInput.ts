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
  // Checked here first, and the shared assertFiniteVec3 called only to throw: it is called with
  // plain arrays and typed arrays alike across the code, so its element loads go megamorphic and
  // box every double they read (48 bytes per solve in the full bench process, where the
  // project/animation code has called it too); this check only ever sees the IK's Float64Arrays.
  if (!isFinite3(ik.target)) assertFiniteVec3(ik.target, "target");
  if (!isFinite3(ik.wrist)) assertFiniteVec3(ik.wrist, "wrist");
  // Checked here first, so that the double reaches the call (where V8 may box it) only to fail.
  if (withElevation && !Number.isFinite(ik.elevation)) assertFiniteNumber(ik.elevation, "elevation");
}

/** Whether `v` holds three finite numbers (a boolean result: nothing crosses the call boxed). */
function isFinite3(v: ArrayLike<number>): boolean {
  return v.length === 3 && Number.isFinite(v[0]) && Number.isFinite(v[1]) && Number.isFinite(v[2]);
}

/** Throws a FieldError on `ik.side` unless the IK state is for the chain's arm. */
export function assertArmSide(chain: ArmChain, ik: ArmIk): void {
  if (ik.side !== chain.side) throw new FieldError("ik.side", `the IK state is for the ${String(ik.side)} arm, the chain is the ${chain.side} arm`);
}
