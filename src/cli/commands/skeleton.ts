/**
 * `skeleton`: the static model — joints parent-first with their rest offsets (in the parent's
 * frame) and DOFs (axes in the joint's frame, ranges in degrees), and the landmarks.
 */
import { toDegrees } from "../../formats/jsonValues.ts";
import { vecJson } from "../bodyJson.ts";
import { modelContext } from "../modelContext.ts";
import { parseRequest, statureField } from "../requestFields.ts";
import type { Command } from "./command.ts";

export const skeletonCommand: Command = {
  summary: '{ "stature"?: m } → the joints, DOFs and landmarks of the model',
  run(request) {
    const { stature } = parseRequest({ stature: statureField }, `a skeleton request { "stature"?: m }`, request);
    const { model } = modelContext(stature);
    return {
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
  },
};
