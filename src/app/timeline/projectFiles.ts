/**
 * Project files in the app: save (a download), open (file picker or a file dropped on the page),
 * and the Examples menu. Opening validates the whole file first; a bad file shows what is wrong
 * and where, and leaves the current work untouched.
 */
import clothes from "../../../examples/signs/clothes.json";
import father from "../../../examples/signs/father.json";
import food from "../../../examples/signs/food.json";
import idea from "../../../examples/signs/idea.json";
import mother from "../../../examples/signs/mother.json";
import thankYou from "../../../examples/signs/thank-you.json";
import whQuestion from "../../../examples/signs/wh-question.json";
import yesNoQuestion from "../../../examples/signs/yes-no-question.json";
import { type ProjectJson, projectFromJson, projectToJson, parseProject, serializeProject } from "../../formats/projectDocument.ts";
import type { RetargetReport } from "../../animation/retarget.ts";
import { type OpenedProject, openOnFigure } from "./retargetOnOpen.ts";
import { type Pose, copyPose } from "../../core/pose.ts";
import type { App } from "../app.ts";
import { cloneDocument } from "../state/appDocument.ts";
import { button, el } from "../ui/dom.ts";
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

export class ProjectFiles {
  private readonly message = el("div", { class: "file-message", role: "alert", hidden: "" });
  private readonly input = el("input", { type: "file", accept: ".json,application/json", "aria-label": "open project file", hidden: "" });
  private fileName = "project.elbowroom.json";
  /** The report of the last opened project that had to be retargeted onto the figure (null: none). */
  lastRetarget: RetargetReport | null = null;

  constructor(
    private readonly app: App,
    private readonly state: TimelineState,
    private readonly playback: Playback,
  ) {
    app.layout.overlays.append(this.message);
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
    for (const ex of EXAMPLES) examples.add(ex.name, () => this.load(projectToJson(projectFromJson(ex.json)), `Open example ${ex.name}`));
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
  }

  async openFile(file: File): Promise<void> {
    this.openText(await file.text(), file.name);
  }

  /** Opens project text; on any problem shows it and changes nothing. */
  openText(text: string, name: string): void {
    let opened: OpenedProject;
    try {
      opened = openOnFigure(parseProject(text), this.app.store.model, name);
    } catch (e) {
      this.show(`Could not open ${name}: ${(e as Error).message}. Your work is unchanged.`);
      return;
    }
    this.fileName = name;
    this.load(opened.json, `Open ${name}`);
    this.lastRetarget = opened.report;
    if (opened.message) this.show(opened.message);
  }

  /**
   * Replaces the document's project (and pose, if given); history starts again, as after opening
   * any file. Then shows the first frame.
   */
  load(json: ProjectJson, label: string, pose?: Pose): void {
    const doc = cloneDocument(this.app.store.doc);
    doc.project = json;
    if (pose) copyPose(doc.pose, pose);
    this.app.store.load(doc, label);
    this.hide();
    this.state.update({ time: 0, selection: [], playing: false });
    this.playback.show();
    this.showCamera(json.camera);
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
