/**
 * Opening a project made on another body (another stature or proportions, or the default figure
 * while an avatar is open): the project is retargeted onto the app's figure (contacts kept,
 * every arm key solved again, src/animation/retarget.ts) and the report is summed up for the
 * user — how far the contacts were off before and after, and the keys needing a look.
 */
import type { BodyModel } from "../../core/bodyModel.ts";
import type { RetargetReport } from "../../animation/retarget.ts";
import { type Project, type ProjectJson, projectToJson } from "../../formats/projectDocument.ts";
import { retargetProject } from "../../formats/retargetProject.ts";

/** Whether two models are the same body: same joints at the same offsets, same landmarks (1e-12 m). */
export function sameBody(a: BodyModel, b: BodyModel): boolean {
  if (a === b) return true;
  if (a.joints.length !== b.joints.length || a.landmarks.length !== b.landmarks.length) return false;
  const close = (p: ArrayLike<number>, q: ArrayLike<number>) => Math.abs(p[0] - q[0]) + Math.abs(p[1] - q[1]) + Math.abs(p[2] - q[2]) < 1e-12;
  return a.joints.every((j, i) => j.name === b.joints[i].name && close(j.offset, b.joints[i].offset)) && a.landmarks.every((l, i) => l.name === b.landmarks[i].name && l.joint === b.landmarks[i].joint && close(l.offset, b.landmarks[i].offset));
}

export interface OpenedProject {
  readonly json: ProjectJson;
  /** The retargeting report when the project was made on another body, else null. */
  readonly report: RetargetReport | null;
  /** What to tell the user, or null when nothing was changed. */
  readonly message: string | null;
}

/** One paragraph on a retarget report, for the app's message line. */
export function reportSummary(report: RetargetReport, name: string, from: BodyModel, to: BodyModel): string {
  const contacts = report.contacts;
  const before = contacts.length ? Math.max(...contacts.map((c) => c.beforeMm)) : 0;
  const after = contacts.length ? Math.max(...contacts.map((c) => c.worstActiveMm)) : 0;
  const parts = [`${name} was made on a ${from.stature.toFixed(2)} m figure and has been retargeted onto this ${to.stature.toFixed(2)} m one.`];
  if (contacts.length > 0) parts.push(`${contacts.length} contact${contacts.length === 1 ? "" : "s"} kept: off by up to ${before.toFixed(1)} mm with the angles alone, ${after.toFixed(3)} mm after solving again.`);
  const look = report.keys.filter((k) => k.look.length > 0);
  if (look.length > 0) parts.push(`Keys needing a look: ${look.map((k) => `${k.id} at ${k.time} s (${k.look[0]})`).join("; ")}.`);
  else parts.push("No key needs a look.");
  const missing = report.missing.filter((m) => m.key !== undefined);
  if (missing.length > 0) parts.push(`This figure lacks ${[...new Set(missing.map((m) => m.name))].join(", ")}; see the keys above.`);
  return parts.join(" ");
}

/** The project as the app opens it onto `figure`: as it is when made on that body, else retargeted. */
export function openOnFigure(project: Project, figure: BodyModel, name: string): OpenedProject {
  if (sameBody(project.model, figure)) return { json: projectToJson(project), report: null, message: null };
  const { project: onFigure, report } = retargetProject(project, figure);
  return { json: projectToJson(onFigure), report, message: reportSummary(report, name, project.model, figure) };
}
