/**
 * `retarget`: `{ "project", "avatar"? | "model"? }` → `{ "project", "report" }`. The project's
 * animation is carried onto the new body in joint space and every arm key is solved again there
 * onto its contact or its body-relative goal (src/animation/retarget.ts). The new body is an
 * avatar file's measured model (`avatar`: a path to a .vrm, .glb or .gltf, or `--avatar`; `main`
 * reads it before the command runs, once per process) or a described one (`model`:
 * `{ "stature"?, "proportions"? }`, as in a project's `model`). `--lines` retargets a stream.
 */
import { basename } from "node:path";
import { z } from "zod";
import type { BodyModel } from "../../core/index.ts";
import { projectFromJson, projectToJson } from "../../formats/projectDocument.ts";
import { retargetProject } from "../../formats/retargetProject.ts";
import { avatarRecord } from "../../formats/avatarRecord.ts";
import { avatarContext } from "../avatarContext.ts";
import { RequestError } from "../requestError.ts";
import { avatarField, parseRequest, requirePresent } from "../requestFields.ts";
import type { Command } from "./command.ts";
import { readProject } from "./export.ts";

/** The body described by a request's `model` field, checked as a project's `model` is. */
function describedModel(spec: unknown): BodyModel {
  // A project document with only a model validates the field with the project's own schema.
  return readProject(() => projectFromJson({ version: 1, model: spec }), "").model;
}

const NO_BODY = 'the new body: "avatar" (a .vrm/.glb file) or "model" { "stature"?, "proportions"? }';

export const retargetCommand: Command = {
  summary: '{ "project", "avatar" | "model" } → { "project", "report" }: the animation solved again on another body, contacts kept',
  run(request) {
    const req = parseRequest(
      { project: z.unknown().optional(), avatar: avatarField, model: z.unknown().optional() },
      'a retarget request { "project", "avatar" | "model" }',
      request,
    );
    if (req.avatar !== undefined && req.model !== undefined) throw new RequestError("avatar", 'give either "avatar" (a file) or "model" (a described body), not both');
    const project = readProject(() => projectFromJson(requirePresent(req.project, "project", "a project document")), "project");
    if (req.avatar !== undefined) {
      // The result records the avatar (file name, content hash, measured model), so it reopens on it.
      const { file } = avatarContext(req.avatar);
      const record = avatarRecord(basename(file.name), file.sha256, file.avatar.model, file.avatar.missing);
      const out = retargetProject(project, file.avatar.model, {}, { avatar: record });
      return { project: projectToJson(out.project), report: out.report };
    }
    const out = retargetProject(project, describedModel(requirePresent(req.model, "model", NO_BODY)));
    return { project: projectToJson(out.project), report: out.report };
  },
};
