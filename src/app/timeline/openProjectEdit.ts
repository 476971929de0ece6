/**
 * Opening a project file, an example or an autosave as an undoable edit: the document's project
 * (and, from an autosave, its pose) is replaced in one step, so Ctrl+Z brings the work from
 * before the open back. (`store.load` — which clears the history — is no longer used for this.)
 */
import type { Pose } from "../../core/pose.ts";
import { copyPose } from "../../core/pose.ts";
import type { ProjectJson } from "../../formats/projectDocument.ts";
import { defineEdit } from "../state/editRegistry.ts";

export interface OpenPayload {
  readonly project: ProjectJson;
  readonly pose?: Pose;
}

export const openProjectEdit = defineEdit<OpenPayload>({
  name: "project.open",
  label: "Open project",
  apply({ doc, rig }, { project, pose }) {
    doc.project = project;
    if (pose) {
      copyPose(doc.pose, pose);
      rig.poseOnNewBody = true; // the pose was made on the project's body: its hips stay
    }
  },
});
