/**
 * The timeline's named edits. Each parses the document's project, changes it through the
 * animation library and writes it back as a new JSON object, so undo and redo (whole-document
 * snapshots) cover every timeline change with nothing extra.
 */
import type { BodyModel } from "../../core/bodyModel.ts";
import { createArticulator } from "../../core/articulator.ts";
import type { Side } from "../../core/boneNames.ts";
import {
  type BodyPart,
  type Contact,
  type Interpolation,
  cloneKey,
  createContact,
  findKey,
  insertKey,
  isArmTrack,
  keyPose,
  newKeyId,
  removeKey,
} from "../../animation/index.ts";
import { type Project, type ReferenceClip, projectFromJson, projectToJson } from "../../formats/projectDocument.ts";
import type { ArmSettings } from "../state/appDocument.ts";
import { type EditContext, defineEdit } from "../state/editRegistry.ts";
import { FieldError } from "../../core/fieldError.ts";

export function editProject(ctx: EditContext, change: (project: Project) => void): void {
  const project = projectFromJson(ctx.doc.project);
  change(project);
  ctx.doc.project = projectToJson(project);
}

/** Seconds rounded to the nearest frame: keys sit on frames, so sampling hits them exactly. */
export function snapToFrame(time: number, fps: number): number {
  return Math.max(0, Math.round(time * fps) / fps);
}

/**
 * A target bound to a torso or head point, or to a point of the other hand, becomes the key's
 * contact; other bindings (a point of the arm's own side) are not contacts.
 */
function contactOf(model: BodyModel, side: Side, settings: ArmSettings): Contact | null {
  const b = settings.binding;
  if (b.kind === "free") return null;
  try {
    return createContact(model, b.kind === "landmark" ? { landmark: b.name } : { joint: b.joint, offset: b.offset }, "contact", side);
  } catch {
    return null;
  }
}

export const addKeyEdit = defineEdit<{ part: BodyPart; time: number }>({
  name: "timeline.addKey",
  label: "Add key",
  apply(ctx, { part, time }) {
    editProject(ctx, (project) => {
      const arms: Partial<Record<Side, { articulator: ReturnType<typeof createArticulator>; mode: ArmSettings["mode"]; contact: Contact | null }>> = {};
      for (const side of ["left", "right"] as const) {
        const s = ctx.doc.arms[side];
        const ref = s.articulator;
        const articulator = createArticulator(project.model, side, ref.kind === "landmark" ? ref.name : { joint: ref.joint, offset: ref.offset });
        arms[side] = { articulator, mode: s.mode, contact: contactOf(project.model, side, s) };
      }
      keyPose(project.animation, { part, time: snapToFrame(time, project.fps), pose: ctx.doc.pose, arms });
    });
  },
});

export const deleteKeysEdit = defineEdit<{ ids: readonly string[] }>({
  name: "timeline.deleteKeys",
  label: "Delete keys",
  apply(ctx, { ids }) {
    editProject(ctx, (project) => {
      for (const id of ids) removeKey(project.animation, id);
    });
  },
});

/** Pastes copies of `keys` (key JSON of a project document) with the earliest at `time`. */
export const pasteKeysEdit = defineEdit<{ keys: readonly unknown[]; time: number }>({
  name: "timeline.pasteKeys",
  label: "Paste keys",
  apply(ctx, { keys, time }) {
    editProject(ctx, (project) => {
      const source = projectFromJson({ version: 1, model: { stature: project.model.stature }, keys });
      const copies = [...Object.values(source.animation.tracks).flatMap((t) => t.keys)];
      const start = Math.min(...copies.map((k) => k.time));
      for (const key of copies) insertKey(project.animation, cloneKey(key, newKeyId(project.animation), snapToFrame(time + key.time - start, project.fps)));
    });
  },
});

export const setInterpolationEdit = defineEdit<{ ids: readonly string[]; change: Partial<Interpolation> }>({
  name: "timeline.setInterpolation",
  label: "Set interpolation",
  apply(ctx, { ids, change }) {
    editProject(ctx, (project) => {
      for (const id of ids) {
        const key = findKey(project.animation, id);
        if (!key) continue;
        Object.assign(key.interpolation, change);
        if (key.interpolation.mode === "path" && !isArmTrack(key.track)) key.interpolation.mode = "joint";
      }
    });
  },
});

export const setFpsEdit = defineEdit<{ fps: number }>({
  name: "timeline.setFps",
  label: "Set frame rate",
  apply(ctx, { fps }) {
    if (!Number.isInteger(fps) || fps < 1 || fps > 240) throw new FieldError(`fps`, `expected a whole number from 1 to 240, got ${fps}`);
    editProject(ctx, (project) => {
      project.fps = fps;
    });
  },
});

export const setReferenceEdit = defineEdit<{ view: "front" | "side"; clip: ReferenceClip | null }>({
  name: "timeline.setReference",
  label: "Set reference footage",
  apply(ctx, { view, clip }) {
    editProject(ctx, (project) => {
      project.reference[view] = clip;
    });
  },
});
