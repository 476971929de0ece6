/**
 * `retarget`: `{ "project", "avatar"? | "model"? }` → `{ "project", "report" }`. The project's
 * animation is carried onto the new body in joint space and every arm key is solved again there
 * onto its contact or its body-relative goal (src/animation/retarget.ts). The new body is an
 * avatar file's measured model (`avatar`: a path) or a described one (`model`: `{ "stature"?,
 * "proportions"? }`, as in a project's `model`). `--lines` retargets a stream of such requests.
 */
import { z } from "zod";
import type { BodyModel } from "../../core/index.ts";
import { projectFromJson, projectToJson } from "../../formats/projectDocument.ts";
import { retargetProject } from "../../formats/retargetProject.ts";
import { asRequestError, RequestError } from "../requestError.ts";
import { parseRequest, requirePresent } from "../requestFields.ts";
import type { Command } from "./command.ts";
import { readProject } from "./export.ts";

/** The body described by a request's `model` field, checked as a project's `model` is. */
function describedModel(spec: unknown): BodyModel {
  // A project document with only a model validates the field with the project's own schema.
  const p = readProject(() => projectFromJson({ version: 1, model: spec }), "");
  return p.model;
}

/** Avatar files are read by the avatar loader (issue 10); until it is present this says so. */
export let loadAvatarModel: ((path: string) => BodyModel) | null = null;

export function setAvatarModelLoader(loader: (path: string) => BodyModel): void {
  loadAvatarModel = loader;
}

function targetModel(req: { avatar?: string; model?: unknown }): BodyModel {
  if (req.avatar !== undefined && req.model !== undefined) throw new RequestError("avatar", 'give either "avatar" (a file) or "model" (a described body), not both');
  if (req.avatar !== undefined) {
    if (!loadAvatarModel) throw new RequestError("avatar", "this build cannot read avatar files yet; describe the body with \"model\": { \"stature\", \"proportions\" }");
    const load = loadAvatarModel;
    return asRequestError("avatar", () => load(req.avatar!));
  }
  const spec = requirePresent(req.model, "model", 'the new body: "avatar" (a .vrm/.glb file) or "model" { "stature"?, "proportions"? }');
  return describedModel(spec);
}

export const retargetCommand: Command = {
  summary: '{ "project", "avatar" | "model" } → { "project", "report" }: the animation solved again on another body, contacts kept',
  run(request) {
    const req = parseRequest(
      { project: z.unknown().optional(), avatar: z.string({ error: "expected the path of a .vrm, .glb or .gltf file" }).optional(), model: z.unknown().optional() },
      'a retarget request { "project", "avatar" | "model" }',
      request,
    );
    const project = readProject(() => projectFromJson(requirePresent(req.project, "project", "a project document")), "project");
    const target = targetModel(req);
    const out = retargetProject(project, target);
    return { project: projectToJson(out.project), report: out.report };
  },
};
