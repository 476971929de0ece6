/**
 * `simplify [--mm 0.5] [--degrees 0.2]`: a project on stdin → the same project with
 * the fewest keys that reproduce it within the tolerance at every frame (see
 * animation/simplifyKeys.ts), on stdout. A project document given as the JSON request (no
 * options) also comes back as one. As a JSON request:
 * `{ "project", "fingertipMm"?, "jointDegrees"? }` → `{ "project", "before", "after",
 * "pathSegments", "error": { "fingertipMm", "jointDegrees" } }`.
 */
import { z } from "zod";
import { simplifyKeys } from "../../animation/simplifyKeys.ts";
import { type Project, parseProject, projectFromJson, projectToJson, serializeProject } from "../../formats/projectDocument.ts";
import { RequestError } from "../requestError.ts";
import { parseRequest, requirePresent } from "../requestFields.ts";
import type { Command } from "./command.ts";
import { readProject } from "./export.ts";

const MAX_MM = 1000, MAX_DEG = 180;

function tolerance(text: string | undefined, field: string, max: number, what: string): number | undefined {
  if (text === undefined) return undefined;
  const v = Number(text);
  if (!(v >= 0 && v <= max) || text.trim() === "") throw new RequestError(field, `expected ${what} from 0 to ${max}, got "${text}"`);
  return v;
}

function simplify(project: Project, mm: number | undefined, degrees: number | undefined) {
  return simplifyKeys(project.animation, project.fps, {
    ...(mm === undefined ? {} : { fingertipMetres: mm / 1000 }),
    ...(degrees === undefined ? {} : { jointRadians: (degrees * Math.PI) / 180 }),
  });
}

export const simplifyCommand: Command = {
  summary: '[--mm 0.5] [--degrees 0.2] (fingertips, joints): project on stdin → the fewest keys within the tolerance ({ "project" } → { "project", "before", "after", … } as JSON)',
  options: ["mm", "degrees"],
  run(request) {
    if (request !== null && typeof request === "object" && !Array.isArray(request) && "version" in request && !("project" in request)) {
      const project = readProject(() => projectFromJson(request), "");
      simplify(project, undefined, undefined);
      return projectToJson(project);
    }
    const req = parseRequest(
      { project: z.unknown().optional(), fingertipMm: z.number().min(0).max(MAX_MM).optional(), jointDegrees: z.number().min(0).max(MAX_DEG).optional() },
      'a simplify request { "project", "fingertipMm"?, "jointDegrees"? }',
      request,
    );
    const project = readProject(() => projectFromJson(requirePresent(req.project, "project", "a project document")), "project");
    const r = simplify(project, req.fingertipMm, req.jointDegrees);
    return {
      project: projectToJson(project),
      before: r.before,
      after: r.after,
      pathSegments: r.pathSegments,
      error: { fingertipMm: r.error.fingertipMetres * 1000, jointDegrees: (r.error.jointRadians * 180) / Math.PI },
    };
  },
  async stream(input, options) {
    const mm = tolerance(options["mm"], "--mm", MAX_MM, "millimetres");
    const degrees = tolerance(options["degrees"], "--degrees", MAX_DEG, "degrees");
    const project = readProject(() => parseProject(input), "");
    simplify(project, mm, degrees);
    return serializeProject(project);
  },
};
