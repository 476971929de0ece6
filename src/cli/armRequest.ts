/**
 * What `solve` and `recover` share: the IK parameters of the requested arm and articulator,
 * recovered from the given pose.
 */
import { type ArmIk, type ElevationMode, type Pose, type Side, createArmIk, recoverArm } from "../core/index.ts";
import type { ModelContext } from "./modelContext.ts";
import { resolveArticulator } from "./requestFields.ts";

/** The pose's own IK parameters (the context's FK scratch then holds the torso and collar). */
export function recoveredArmIk(context: ModelContext, pose: Pose, side: Side, articulator: unknown, mode: ElevationMode = "swing"): ArmIk {
  const ik = createArmIk(side, resolveArticulator(context, side, articulator), mode);
  return recoverArm(context.model, context.chains[side], pose, context.fk, ik);
}
