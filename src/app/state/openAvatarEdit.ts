/**
 * Opening an avatar as one undoable edit: the project becomes the one carried onto the avatar
 * (retargeted, recording the avatar), so the rig switches to the avatar's model (Rig.modelOf →
 * AvatarSession; `Rig.settle` keeps the pose's angles and moves the hips to the new body's rest).
 * Undo brings the project, the pose and so the body from before back.
 */
import type { ProjectJson } from "../../formats/projectDocument.ts";
import { defineEdit } from "./editRegistry.ts";

export interface OpenAvatarPayload {
  /** The project carried onto the avatar (with its `avatar` record). */
  readonly project: ProjectJson;
}

export const openAvatarEdit = defineEdit<OpenAvatarPayload>({
  name: "avatar.open",
  label: "Open avatar",
  apply({ doc }, { project }) {
    doc.project = project;
  },
});
