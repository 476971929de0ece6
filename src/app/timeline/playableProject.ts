/**
 * The document holds the project as plain JSON (what is saved, and what undo snapshots); playing
 * it needs the parsed animation and an evaluator. Edits always replace `doc.project` with a new
 * object, so a parse is cached per object and reused for every frame until the next edit.
 */
import { type AnimationEvaluator, allKeys, createEvaluator } from "../../animation/index.ts";
import { type Project, type ProjectJson, projectFromJson } from "../../formats/projectDocument.ts";

export interface PlayableProject {
  readonly project: Project;
  readonly evaluator: AnimationEvaluator;
  readonly keyCount: number;
}

const cache = new WeakMap<ProjectJson, PlayableProject>();

export function playableProject(json: ProjectJson): PlayableProject {
  let p = cache.get(json);
  if (!p) {
    const project = projectFromJson(json);
    p = { project, evaluator: createEvaluator(project.model), keyCount: allKeys(project.animation).length };
    cache.set(json, p);
  }
  return p;
}
