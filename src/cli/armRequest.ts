/**
 * What `solve` and `recover` share: the arm, its articulator, the elevation reference, and the
 * IK parameters recovered from the given pose.
 */
import { type ArmIk, type Articulator, type ElevationMode, type Pose, type Side, createArmIk, recoverArm } from "../core/index.ts";
import type { ModelContext } from "./modelContext.ts";
import { resolveArticulator } from "./requestFields.ts";

export interface RecoveredArm {
  readonly side: Side;
  readonly articulator: Articulator;
  /** The pose's own IK parameters (the context's FK scratch then holds the torso and collar). */
  readonly ik: ArmIk;
}

export function recoverRequestArm(context: ModelContext, pose: Pose, side: Side, articulator: unknown, mode: ElevationMode = "swing"): RecoveredArm {
  const a = resolveArticulator(context, side, articulator);
  const ik = createArmIk(side, a, mode);
  recoverArm(context.model, context.chains[side], pose, context.fk, ik);
  return { side, articulator: a, ik };
}
