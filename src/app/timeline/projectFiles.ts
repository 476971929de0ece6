/**
 * Project files in the app: save (a download), open (file picker or a file dropped on the page),
 * and the Examples menu. Opening checks the file's size before reading it and validates the whole
 * file; a bad file shows what is wrong and where, and leaves the current work untouched. Opening
 * over work that is not saved to a file asks first, and an open is one undo step (Ctrl+Z brings
 * the work back).
 */
import clothes from "../../../examples/signs/clothes.json";
import father from "../../../examples/signs/father.json";
import food from "../../../examples/signs/food.json";
import idea from "../../../examples/signs/idea.json";
import mother from "../../../examples/signs/mother.json";
import thankYou from "../../../examples/signs/thank-you.json";
import whQuestion from "../../../examples/signs/wh-question.json";
import yesNoQuestion from "../../../examples/signs/yes-no-question.json";
import { type ProjectJson, projectFromJson, parseProject, serializeProject } from "../../formats/projectDocument.ts";
import type { RetargetReport } from "../../animation/retarget.ts";
import type { OpenedProject } from "./retargetOnOpen.ts";
import type { Pose } from "../../core/pose.ts";
import type { App } from "../app.ts";
import { askUser } from "../ui/confirmDialog.ts";
import { button, el } from "../ui/dom.ts";
import { reportError } from "../ui/statusBar.ts";
import { openProjectEdit } from "./openProjectEdit.ts";
import { UnsavedWork } from "./unsavedWork.ts";
import type { Playback } from "./playback.ts";
import type { TimelineState } from "./timelineState.ts";

export const EXAMPLES: readonly { readonly name: string; readonly json: unknown }[] = [
  { name: "FOOD", json: food },
  { name: "IDEA", json: idea },
  { name: "CLOTHES", json: clothes },
  { name: "MOTHER", json: mother },
  { name: "FATHER", json: father },
  { name: "THANK-YOU", json: thankYou },
  { name: "FOOD? (yes/no question)", json: yesNoQuestion },
  { name: "WHO? (wh-question)", json: whQuestion },
];

/** The largest project file the app reads (checked before reading): 64 MiB. */
export const MAX_PROJECT_FILE_BYTES = 64 * 1024 * 1024;

/** A size in MB (MiB) for messages. */
export function megabytes(bytes: number): string {
  const mb = bytes / (1024 * 1024);
  return `${mb >= 10 ? Math.round(mb) : mb.toFixed(1)} MB`;
}

export interface OpenOptions {
  /** The pose to show (an autosave restores its pose; files start from the first frame). */
  readonly pose?: Pose;
  /** True when what is opened comes from a file (so the work on screen is then saved). */
  readonly fromFile?: boolean;
}

export class ProjectFiles {
  /** Whether the work on screen is saved to a file (the question before an open). */
  readonly unsaved: UnsavedWork;
  private readonly message = el("div", { class: "file-message", role: "alert", hidden: "" });
  private readonly notice = el("div", { class: "open-notice", role: "status", hidden: "" });
  private readonly input = el("input", { type: "file", accept: ".json,application/json", "aria-label": "open project file", hidden: "" });
  private fileName = "project.elbowroom.json";
  /** The report of the last opened project that had to be retargeted onto the figure (null: none). */
  lastRetarget: RetargetReport | null = null;

  constructor(
    private readonly app: App,
    private readonly state: TimelineState,
    private readonly playback: Playback,
  ) {
    this.unsaved = new UnsavedWork(app);
    app.layout.overlays.append(this.message, this.notice);
    app.layout.root.append(this.input);
    const file = app.menuBar.menu("File");
    file.add("Save project", () => this.save());
    file.add("Open project…", () => this.input.click());
    this.input.addEventListener("change", () => {
      const f = this.input.files?.[0];
      if (f) void this.openFile(f);
      this.input.value = "";
    });
    window.addEventListener("dragover", (e) => {
      if (e.dataTransfer?.types.includes("Files")) e.preventDefault();
    });
    window.addEventListener("drop", (e) => {
      const f = e.dataTransfer?.files[0];
      if (!f) return;
      e.preventDefault();
      void this.openFile(f);
    });
    const examples = app.menuBar.menu("Examples");
    for (const ex of EXAMPLES) examples.add(ex.name, () => void this.open(app.avatars.place(projectFromJson(ex.json), `example ${ex.name}`, app.store.doc.project).json, `example ${ex.name}`, { fromFile: true }));
  }

  /** Saves the project with the main view's camera (a view setting: recorded, not an edit). */
  save(): void {
    const project = projectFromJson(this.app.store.doc.project);
    const { camera, controls } = this.app.viewport;
    project.camera = { position: [camera.position.x, camera.position.y, camera.position.z], target: [controls.target.x, controls.target.y, controls.target.z], fov: camera.fov };
    const url = URL.createObjectURL(new Blob([serializeProject(project)], { type: "application/json" }));
    const a = el("a", { href: url, download: this.fileName });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
    this.unsaved.markSaved();
  }

  /** Opens a project file: the size is checked before reading; every failure shows a message. */
  async openFile(file: File): Promise<void> {
    if (file.size > MAX_PROJECT_FILE_BYTES) {
      this.show(`Could not open ${file.name}: the file is ${megabytes(file.size)}, more than the ${megabytes(MAX_PROJECT_FILE_BYTES)} a project file may have. Your work is unchanged.`);
      return;
    }
    let text: string;
    try {
      text = await file.text();
    } catch (e) {
      this.show(`Could not read ${file.name}: ${(e as Error).message || (e as Error).name}. Your work is unchanged.`);
      return;
    }
    await this.openText(text, file.name);
  }

  /** Opens project text; on any problem shows it and changes nothing. */
  async openText(text: string, name: string): Promise<boolean> {
    let opened: OpenedProject;
    try {
      opened = this.app.avatars.place(parseProject(text), name, this.app.store.doc.project);
    } catch (e) {
      this.show(`Could not open ${name}: ${(e as Error).message}. Your work is unchanged.`);
      return false;
    }
    const ok = await this.open(opened.json, name, { fromFile: true });
    if (ok) {
      this.fileName = name;
      this.lastRetarget = opened.report;
      if (opened.message) this.show(opened.message);
    }
    return ok;
  }

  /**
   * Replaces the document's project (and pose, if given) as one undo step, after asking when the
   * work on screen is not saved to a file. Then shows the first frame. Resolves false if the user
   * cancels.
   */
  async open(json: ProjectJson, what: string, options: OpenOptions = {}): Promise<boolean> {
    if (this.unsaved.dirty) {
      const answer = await askUser(
        this.app.layout.overlays,
        "Unsaved work",
        `Opening ${what} replaces the work on screen, which is not saved to a file. Undo (Ctrl+Z) brings it back.`,
        [
          { id: "save", label: "Save, then open" },
          { id: "open", label: "Open" },
        ],
      );
      if (answer === "cancel") return false;
      if (answer === "save") this.save();
    }
    const { store } = this.app;
    try {
      store.openTransaction?.discard();
      const tx = store.begin(`Open ${what}`);
      tx.apply(openProjectEdit, { project: json, pose: options.pose });
      tx.commit();
    } catch (e) {
      reportError(e);
      return false;
    }
    if (options.fromFile) this.unsaved.markSaved();
    this.hide();
    this.showNotice(`Opened ${what}.`);
    this.state.update({ time: 0, selection: [], playing: false, range: null }, { force: true }); // asked above; undoable
    this.playback.show();
    this.showCamera(json.camera);
    return true;
  }

  /** The older entry point, kept for callers: `open` (which asks first over unsaved work). */
  load(json: ProjectJson, label: string, pose?: Pose): void {
    void this.open(json, label.replace(/^Open /, ""), { pose });
  }

  private showNotice(text: string): void {
    this.notice.replaceChildren(
      el("span", { text }),
      button("Undo", () => {
        this.notice.hidden = true;
        this.app.store.undo();
      }),
      button("Dismiss", () => (this.notice.hidden = true)),
    );
    this.notice.hidden = false;
  }

  private showCamera(settings: ProjectJson["camera"]): void {
    const { camera, controls } = this.app.viewport;
    camera.position.set(settings.position[0], settings.position[1], settings.position[2]);
    camera.fov = settings.fov;
    camera.updateProjectionMatrix();
    controls.target.set(settings.target[0], settings.target[1], settings.target[2]);
    controls.update();
    this.app.viewport.requestRender();
  }

  private show(text: string): void {
    this.message.replaceChildren(el("span", { text }), button("Dismiss", () => this.hide()));
    this.message.hidden = false;
  }

  private hide(): void {
    this.message.hidden = true;
  }
}
