/**
 * The JSON pose document, in degrees and metres:
 *
 *   { "root": { "position": [x, y, z], "rotation": [x, y, z, w] },
 *     "joints": { "<bone name>": { "angles": [deg, …] } } }
 *
 * and its conversion to and from the core's `Pose` (radians). Missing joints are at rest; a
 * missing root is the rest placement (hips at their rest height, no rotation). Angles outside a
 * DOF's anatomical range are accepted — the limits report them — but beyond ±360° they are an
 * error. Written documents list every joint with its angles and also its `rotation`, the local
 * rotation relative to rest (world_j = world_parent · T(offset_j) · R(rotation_j)); on reading,
 * `rotation` is allowed (so a written document reads back) and ignored: the angles define it.
 */
import type { z } from "zod";
import { type BodyModel, type BoneName, type Pose, createBodyModel, createPose, jointRotation, quat } from "../core/index.ts";
import { parseDocument } from "./documentError.ts";
import { DEG, closedObject, degreeList, point3, toDegrees, unitQuaternion } from "./jsonValues.ts";

export type Vec3Json = [number, number, number];
export type QuatJson = [number, number, number, number];

/** A pose document as read (every part optional). */
export interface PoseDocument {
  root?: { position?: Vec3Json; rotation?: QuatJson };
  joints?: Partial<Record<BoneName, { angles: number[]; rotation?: QuatJson }>>;
}

/** A pose document as written: the root and every joint, each with its rotation. */
export interface WrittenPoseDocument {
  root: { position: Vec3Json; rotation: QuatJson };
  joints: Record<BoneName, { angles: number[]; rotation: QuatJson }>;
}

function buildSchema(model: BodyModel): z.ZodType<PoseDocument> {
  const jointShape: Record<string, z.ZodType> = {};
  for (const joint of model.joints) {
    jointShape[joint.name] = closedObject(
      { angles: degreeList(joint.dofs.map((d) => d.name)), rotation: unitQuaternion().optional() },
      `a joint entry { "angles": [deg, …] }`,
    ).optional();
  }
  const root = closedObject(
    { position: point3("[x, y, z]: the hips' world position in metres").optional(), rotation: unitQuaternion().optional() },
    `a root { "position": [x, y, z], "rotation": [x, y, z, w] }`,
  );
  return closedObject(
    { root: root.optional(), joints: closedObject(jointShape, "an object of joints by bone name", "joint").optional() },
    `a pose { "root"?, "joints"? }`,
  ) as unknown as z.ZodType<PoseDocument>;
}

/**
 * The zod schema of a pose document, for embedding in other documents. Joint names and DOFs do
 * not depend on stature, so one schema serves every model.
 */
export const poseDocumentSchema: z.ZodType<PoseDocument> = buildSchema(createBodyModel());

/** Validates a pose document; throws a DocumentError naming the field under `path`. */
export function parsePoseDocument(value: unknown, path = "pose"): PoseDocument {
  return parseDocument(poseDocumentSchema, value, path);
}

/** A validated document as a core pose (radians), written into `out`. */
export function poseFromDocument(model: BodyModel, doc: PoseDocument, out: Pose = createPose(model)): Pose {
  const rest = model.joints[0].offset;
  const position = doc.root?.position ?? rest;
  const rotation = doc.root?.rotation ?? [0, 0, 0, 1];
  out.rootPosition.set(position);
  out.rootRotation.set(rotation);
  out.angles.fill(0);
  const joints = doc.joints ?? {};
  for (const joint of model.joints) {
    const entry = joints[joint.name];
    if (!entry) continue;
    for (let k = 0; k < joint.dofs.length; k++) out.angles[joint.dofOffset + k] = entry.angles[k] * DEG;
  }
  return out;
}

/** Validates and converts in one step: JSON value → core pose. */
export function readPose(model: BodyModel, value: unknown, path = "pose", out?: Pose): Pose {
  return poseFromDocument(model, parsePoseDocument(value, path), out);
}

const _q = quat();

/** A core pose as a document: the root and every joint, angles in degrees and local rotations. */
export function poseToDocument(model: BodyModel, pose: Pose): WrittenPoseDocument {
  const joints = {} as WrittenPoseDocument["joints"];
  for (const joint of model.joints) {
    jointRotation(_q, joint, pose.angles);
    const angles: number[] = [];
    for (let k = 0; k < joint.dofs.length; k++) angles.push(toDegrees(pose.angles[joint.dofOffset + k]));
    joints[joint.name] = { angles, rotation: [_q[0], _q[1], _q[2], _q[3]] };
  }
  const p = pose.rootPosition, r = pose.rootRotation;
  return { root: { position: [p[0], p[1], p[2]], rotation: [r[0], r[1], r[2], r[3]] }, joints };
}
