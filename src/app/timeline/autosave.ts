/**
 * Automatic save in browser storage: the project and the current pose, written shortly after
 * every change; after a reload (or a crash) the saved work is offered back, never applied
 * unasked. Nothing is written until the user changes something, so an ignored offer survives
 * until then.
 */
import { type PoseDocument, parsePoseDocument, poseFromDocument, poseToDocument } from "../../formats/poseDocument.ts";
import { type ProjectJson, projectFromJson, projectToJson } from "../../formats/projectDocument.ts";
import type { App } from "../app.ts";
import { button, el } from "../ui/dom.ts";
import type { ProjectFiles } from "./projectFiles.ts";

export const AUTOSAVE_KEY = "elbowroom.autosave";

interface Saved {
  savedAt: string;
  project: ProjectJson;
  pose: unknown;
}

export class Autosave {
  private timer = 0;
  readonly offer = el("div", { class: "autosave-offer", role: "alertdialog", "aria-label": "Restore autosaved work", hidden: "" });

  constructor(
    private readonly app: App,
    private readonly files: ProjectFiles,
  ) {
    app.layout.overlays.append(this.offer);
    this.offerSaved();
    app.store.subscribe((c) => {
      if (c.kind === "edit" || c.kind === "discard") return;
      clearTimeout(this.timer);
      this.timer = window.setTimeout(() => this.write(), 300);
    });
  }

  private write(): void {
    const doc = this.app.store.doc;
    const saved: Saved = { savedAt: new Date().toISOString(), project: doc.project, pose: poseToDocument(this.app.model, doc.pose) };
    try {
      localStorage.setItem(AUTOSAVE_KEY, JSON.stringify(saved));
    } catch {
      // Storage full or disabled: the work is still in the page; saving a file still works.
    }
  }

  private read(): { project: ProjectJson; pose: PoseDocument; savedAt: string } | null {
    try {
      const saved = JSON.parse(localStorage.getItem(AUTOSAVE_KEY) ?? "null") as Saved | null;
      if (!saved) return null;
      return { project: projectToJson(projectFromJson(saved.project)), pose: parsePoseDocument(saved.pose), savedAt: saved.savedAt };
    } catch {
      return null; // an autosave from an incompatible version is not offered
    }
  }

  private offerSaved(): void {
    const saved = this.read();
    if (!saved) return;
    const when = new Date(saved.savedAt).toLocaleString();
    const keys = saved.project.keys.length;
    const restore = () => {
      this.offer.hidden = true;
      this.files.load(saved.project, "Restore autosave", poseFromDocument(this.app.model, saved.pose));
    };
    this.offer.replaceChildren(
      el("span", { text: `Autosaved work from ${when} (${keys} keys) can be restored.` }),
      button("Restore", restore),
      button("Discard", () => {
        this.offer.hidden = true;
        localStorage.removeItem(AUTOSAVE_KEY);
      }),
    );
    this.offer.hidden = false;
  }
}
