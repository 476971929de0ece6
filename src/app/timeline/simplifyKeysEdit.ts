/**
 * "Simplify keys": the project's keys reduced to the fewest that reproduce its motion within
 * 0.5 mm at the fingertips and 0.2° at every joint (animation/simplifyKeys.ts), as one undoable
 * edit. The last result is kept for the status line.
 */
import { type SimplifyResult, simplifyKeys } from "../../animation/index.ts";
import { projectFromJson, projectToJson } from "../../formats/projectDocument.ts";
import { defineEdit } from "../state/editRegistry.ts";

let last: SimplifyResult | null = null;

/** The result of the last Simplify keys, or null. */
export function lastSimplify(): SimplifyResult | null {
  return last;
}

export const simplifyKeysEdit = defineEdit<Record<string, never>>({
  name: "timeline.simplifyKeys",
  label: "Simplify keys",
  apply(ctx) {
    const project = projectFromJson(ctx.doc.project);
    last = simplifyKeys(project.animation, project.fps);
    ctx.doc.project = projectToJson(project);
  },
});

/** One line on what the last Simplify keys did. */
export function simplifySummary(r: SimplifyResult): string {
  return `Simplify keys: ${r.before} → ${r.after} keys, within ${(r.error.fingertipMetres * 1000).toFixed(2)} mm and ${((r.error.jointRadians * 180) / Math.PI).toFixed(2)}°`;
}
