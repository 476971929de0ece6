/**
 * The document: what the animator makes, what undo/redo steps through and what gets saved —
 * the pose and each arm's IK settings. Everything derived from it (world positions, the IK
 * parameters) lives in `Rig`; UI state (selection, camera, panels) lives in `UiState`.
 *
 * It is plain data (typed arrays, strings, numbers), so `structuredClone` snapshots it whole:
 * new fields added here (keyframes, footage) are snapshotted and undone with no extra code.
 */
import type { ElevationMode } from "../../core/armIk.ts";
import type { BodyModel } from "../../core/bodyModel.ts";
import type { BoneName, Side } from "../../core/boneNames.ts";
import { type Pose, createPose } from "../../core/pose.ts";
import { type ProjectJson, createProject, projectToJson } from "../../formats/projectDocument.ts";
import { defaultPose } from "./defaultPose.ts";

/** The point of the hand that IK puts on the target: a named hand landmark or a clicked point. */
export type ArticulatorRef =
  | { readonly kind: "landmark"; readonly name: string }
  | { readonly kind: "point"; readonly joint: BoneName; readonly offset: readonly [number, number, number] };

/**
 * What the target follows: nothing (a free point, wherever the articulator is), a body landmark,
 * or a clicked body point fixed in a joint's frame. A bound target re-solves when the body moves.
 */
export type TargetBinding =
  | { readonly kind: "free" }
  | { readonly kind: "landmark"; readonly name: string }
  | { readonly kind: "bodyPoint"; readonly joint: BoneName; readonly offset: readonly [number, number, number] };

export interface ArmSettings {
  articulator: ArticulatorRef;
  binding: TargetBinding;
  mode: ElevationMode;
}

export interface AppDocument {
  readonly pose: Pose;
  readonly arms: Record<Side, ArmSettings>;
  /** The animation and its settings, as the project document it is saved as (src/app/timeline). */
  project: ProjectJson;
}

export const FREE_TARGET: TargetBinding = Object.freeze({ kind: "free" });

export const sides: readonly Side[] = ["left", "right"];

export function createArmSettings(side: Side): ArmSettings {
  return { articulator: { kind: "landmark", name: `${side}IndexTip` }, binding: FREE_TARGET, mode: "swing" };
}

export function createAppDocument(model: BodyModel): AppDocument {
  const pose = createPose(model);
  defaultPose(model, pose);
  return { pose, arms: { left: createArmSettings("left"), right: createArmSettings("right") }, project: projectToJson(createProject(model.stature)) };
}

export function cloneDocument(doc: AppDocument): AppDocument {
  return structuredClone(doc);
}
