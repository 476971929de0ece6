/**
 * A posed body as JSON: the pose document, every joint's world position and every landmark's,
 * in metres in the world frame (Y up, the figure facing +Z, its left +X).
 */
import { type BodyModel, type BoneName, type FkData, type Pose, type ReadonlyVec3, forwardKinematics } from "../core/index.ts";
import { type Vec3Json, type WrittenPoseDocument, poseToDocument } from "../formats/poseDocument.ts";
import type { ModelContext } from "./modelContext.ts";

export interface BodyJson {
  pose: WrittenPoseDocument;
  positions: Record<BoneName, Vec3Json>;
  landmarks: Record<string, Vec3Json>;
}

export function vecJson(v: ReadonlyVec3): Vec3Json {
  return [v[0], v[1], v[2]];
}

export function positionsJson(model: BodyModel, fk: FkData): Record<BoneName, Vec3Json> {
  const out = {} as Record<BoneName, Vec3Json>;
  for (const joint of model.joints) out[joint.name] = vecJson(fk.worldPosition[joint.index]);
  return out;
}

export function landmarksJson(model: BodyModel, fk: FkData): Record<string, Vec3Json> {
  const out: Record<string, Vec3Json> = {};
  for (const l of model.landmarks) out[l.name] = vecJson(fk.landmarkPosition[l.index]);
  return out;
}

/** Runs FK of `pose` into the context's scratch data and describes the result. */
export function bodyJson(context: ModelContext, pose: Pose): BodyJson {
  const { model, fk } = context;
  forwardKinematics(model, pose, fk);
  return { pose: poseToDocument(model, pose), positions: positionsJson(model, fk), landmarks: landmarksJson(model, fk) };
}
