/**
 * Which body the app shows, and so which body model the rig, the IK handles, the panels, the
 * timeline, picking and snapping work on. It follows the document: the project's `avatar` record
 * decides (so undo and redo of an avatar open bring the right body back with the work):
 *
 * - no record → the default figure's model;
 * - a record whose file was opened in this page (same SHA-256) → that avatar's model, and the
 *   avatar's own skinned mesh is drawn (scene/figureSlot.ts);
 * - a record whose file is not open → the recorded proportions (the model rebuilt from the record)
 *   drawn as the default figure, with a line saying so (`avatarRecordStatus`).
 *
 * Opening a project (file, example, autosave) places it on the body it will be shown on
 * (`place`): a project made on another body is retargeted onto it (contacts kept) and the report
 * is remembered for the project object, so the report panel can show it.
 */
import type { BodyModel } from "../../core/bodyModel.ts";
import type { RetargetReport } from "../../animation/retarget.ts";
import type { AvatarFile } from "../../formats/avatar/avatarFile.ts";
import { type AvatarRecord, avatarRecord, avatarRecordStatus, modelFromAvatarRecord } from "../../formats/avatarRecord.ts";
import { type Project, type ProjectJson, projectToJson } from "../../formats/projectDocument.ts";
import { type OpenedProject, openOnFigure } from "../timeline/retargetOnOpen.ts";
import type { AppDocument } from "./appDocument.ts";

/** The body shown for a project. Objects are reused while the body stays the same. */
export interface ShownBody {
  readonly model: BodyModel;
  /** The avatar file drawn, or null (the default figure of `model`'s proportions). */
  readonly file: AvatarFile | null;
  /** The project's avatar record, or null. */
  readonly record: AvatarRecord | null;
  /** A line for the user when the body is not what the project asks for (file not open), else null. */
  readonly status: string | null;
}

/** What opening a project onto the shown body did. */
export interface PlacedProject extends OpenedProject {
  /** The line about the avatar (its file not open), or null. */
  readonly status: string | null;
}

export class AvatarSession {
  private readonly files = new Map<string, AvatarFile>();
  private readonly recorded = new Map<string, BodyModel>();
  private readonly reports = new WeakMap<ProjectJson, { report: RetargetReport; message: string | null }>();
  private lastJson: ProjectJson | null = null;
  private last: ShownBody;

  constructor(readonly defaultModel: BodyModel) {
    this.last = { model: defaultModel, file: null, record: null, status: null };
  }

  /** The avatar files opened in this page, newest last. */
  get opened(): readonly AvatarFile[] {
    return [...this.files.values()];
  }

  /** Keeps an opened avatar file (by content) so projects recording it show it. */
  add(file: AvatarFile): void {
    this.files.delete(file.sha256);
    this.files.set(file.sha256, file);
    this.lastJson = null;
  }

  /** The body `json` is shown on (cheap when asked again for the same object). */
  bodyOf(json: ProjectJson): ShownBody {
    if (json === this.lastJson) return this.last;
    const record = (json.avatar as AvatarRecord | undefined) ?? null;
    let model = this.defaultModel;
    let file: AvatarFile | null = null;
    let status: string | null = null;
    if (record) {
      file = this.files.get(record.sha256) ?? null;
      if (file) model = file.avatar.model;
      else {
        model = this.recordedModel(record);
        status = avatarRecordStatus(record, null);
      }
    }
    const same = model === this.last.model && file === this.last.file && record?.sha256 === this.last.record?.sha256;
    this.lastJson = json;
    if (!same) this.last = { model, file, record, status };
    return this.last;
  }

  /** For `Rig.modelOf`: the model of the document's body. */
  readonly modelOf = (doc: AppDocument): BodyModel => this.bodyOf(doc.project).model;

  /** The avatar record the body of `json` carries, or null. */
  recordOf(json: ProjectJson): AvatarRecord | null {
    return this.bodyOf(json).record;
  }

  /**
   * `project` as it opens with `current` on screen: a project recording an avatar opens on it (the
   * file if open, else its recorded proportions); any other project opens on the body on screen
   * (retargeted when made on another one), keeping that body's avatar record.
   */
  place(project: Project, name: string, current: ProjectJson): PlacedProject {
    if (project.avatar) {
      const json = projectToJson(project);
      const body = this.bodyOf(json);
      const opened = openOnFigure(project, body.model, name);
      return this.remember({ ...opened, status: body.status });
    }
    const body = this.bodyOf(current);
    const opened = openOnFigure(project, body.model, name);
    if (!body.record) return this.remember({ ...opened, status: null });
    return this.remember({ ...opened, json: { ...opened.json, avatar: body.record }, status: body.status });
  }

  /** The current project carried onto an opened avatar file: retargeted, recording the avatar. */
  placeOnAvatar(project: Project, file: AvatarFile, name: string): PlacedProject {
    const opened = openOnFigure(project, file.avatar.model, name);
    const record = avatarRecord(file.name, file.sha256, file.avatar.model, file.avatar.missing);
    return this.remember({ ...opened, json: { ...opened.json, avatar: record }, status: null });
  }

  /** The retarget report of a project object opened through `place`, if it was retargeted. */
  reportOf(json: ProjectJson): { readonly report: RetargetReport; readonly message: string | null } | null {
    return this.reports.get(json) ?? null;
  }

  private remember(placed: PlacedProject): PlacedProject {
    if (placed.report) this.reports.set(placed.json, { report: placed.report, message: placed.message });
    return placed;
  }

  private recordedModel(record: AvatarRecord): BodyModel {
    // An older record of the same file, without the fitted capsules, rebuilds a model colliding differently.
    const key = record.collision ? record.sha256 : `${record.sha256} built`;
    let m = this.recorded.get(key);
    if (!m) {
      m = modelFromAvatarRecord(record);
      this.recorded.set(key, m);
    }
    return m;
  }
}
