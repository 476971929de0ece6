/**
 * Opening an avatar as one undoable edit: the project becomes the one carried onto the avatar
 * (retargeted, recording the avatar), so the rig switches to the avatar's model (Rig.modelOf →
 * AvatarSession), and the pose keeps its angles — they mean the same on every body — while the
 * hips move from the old body's rest height to the new one's. Undo brings the project, the pose
 * and so the body from before back.
 */
import type { BodyModel } from "../../core/bodyModel.ts";
import type { ProjectJson } from "../../formats/projectDocument.ts";
import { defineEdit } from "./editRegistry.ts";

export interface OpenAvatarPayload {
  /** The project carried onto the avatar (with its `avatar` record). */
  readonly project: ProjectJson;
  /** The avatar's model (the body the rig switches to). */
  readonly model: BodyModel;
}

export const openAvatarEdit = defineEdit<OpenAvatarPayload>({
  name: "avatar.open",
  label: "Open avatar",
  apply({ model: from, doc }, { project, model: to }) {
    const a = from.joints[0].offset, b = to.joints[0].offset;
    const r = doc.pose.rootPosition;
    for (let i = 0; i < 3; i++) r[i] = b[i] + (r[i] - a[i]);
    doc.project = project;
  },
});
