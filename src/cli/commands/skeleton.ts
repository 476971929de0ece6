/**
 * `skeleton`: the static model — joints parent-first with their rest offsets (in the parent's
 * frame) and DOFs (axes in the joint's frame, ranges in degrees), and the landmarks. On an
 * avatar also `avatar` (the file, its format and facing, the bones it lacks, the landmarks
 * measured from its mesh) and `restPose`: the pose document whose FK puts every joint the file
 * has at its bone's world position (the file's scene frame, a −Z-facing file turned to face +Z).
 */
import { toDegrees } from "../../formats/jsonValues.ts";
import { poseToDocument } from "../../formats/poseDocument.ts";
import { avatarContext } from "../avatarContext.ts";
import { vecJson } from "../bodyJson.ts";
import { modelContext } from "../modelContext.ts";
import { avatarField, parseRequest, statureField } from "../requestFields.ts";
import type { Command } from "./command.ts";

export const skeletonCommand: Command = {
  summary: '{ "stature"?: m, "avatar"?: path } → the joints, DOFs and landmarks of the model (and an avatar\'s "restPose")',
  run(request) {
    const { stature, avatar } = parseRequest({ stature: statureField, avatar: avatarField }, `a skeleton request { "stature"?: m, "avatar"?: path }`, request);
    const { model } = modelContext(stature, avatar);
    const out = {
      stature: model.stature,
      joints: model.joints.map((j) => ({
        name: j.name,
        parent: j.parent < 0 ? null : model.joints[j.parent].name,
        offset: vecJson(j.offset),
        rotation: j.rotation,
        dofs: j.dofs.map((d) => ({ name: d.name, axis: vecJson(d.axis), min: toDegrees(d.min), max: toDegrees(d.max) })),
      })),
      landmarks: model.landmarks.map((l) => ({ name: l.name, joint: model.joints[l.joint].name, offset: vecJson(l.offset) })),
    };
    if (avatar === undefined) return out;
    const { file } = avatarContext(avatar);
    return {
      ...out,
      avatar: {
        file: file.name,
        format: file.format,
        turnedToFaceZ: file.facing[1] !== 0 || file.facing[0] !== 0 || file.facing[2] !== 0,
        facing: [...file.facing],
        missing: file.avatar.missing,
        measuredLandmarks: file.avatar.measured,
        restProjection: toDegrees(file.avatar.restProjection),
      },
      restPose: poseToDocument(model, file.avatar.restPose),
    };
  },
};
