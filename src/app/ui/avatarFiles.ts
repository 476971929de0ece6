/**
 * File → Open avatar… and a `.vrm` / `.glb` / `.gltf` dropped on the page: the file is checked
 * for size before it is read, read and measured (`readAvatar`: three.js GLTFLoader and
 * @pixiv/three-vrm), and the work on screen is carried onto it as one undo step (`avatar.open`:
 * the project retargeted onto the avatar's model and recording it, the pose's angles kept). The
 * avatar's skinned mesh then replaces the figure and every tool works on its model. A file that
 * is too large, corrupt or not a humanoid shows one line naming the file, what is wrong and what
 * is missing; nothing else changes.
 *
 * Also shown here: the line for a project whose avatar file is not open (its recorded proportions
 * on the default figure), and the retarget report when a project was carried onto another body.
 */
import { AvatarError, MAX_AVATAR_BYTES, readAvatar } from "../../formats/avatar/avatarFile.ts";
import type { AvatarFile } from "../../formats/avatar/avatarFile.ts";
import { projectFromJson } from "../../formats/projectDocument.ts";
import type { App } from "../app.ts";
import { openAvatarEdit } from "../state/openAvatarEdit.ts";
import { button, el } from "./dom.ts";
import { RetargetReportPanel } from "./retargetReportPanel.ts";
import "./avatarFiles.css";

/** File names opened as avatars (anything else dropped is left to the project files). */
export const AVATAR_FILE = /\.(vrm|glb|gltf)$/i;

const FORMAT_NAMES = { vrm1: "VRM 1.0", vrm0: "VRM 0.x", gltf: "glTF" } as const;

export class AvatarFiles {
  readonly report = new RetargetReportPanel();
  private readonly message = el("div", { class: "avatar-message", role: "alert", hidden: "" });
  private readonly status = el("div", { class: "avatar-status", role: "status", hidden: "" });
  private readonly input = el("input", { type: "file", accept: ".vrm,.glb,.gltf,model/gltf-binary,model/gltf+json", "aria-label": "open avatar file", hidden: "" });
  private reported: unknown = null;
  /** Resolves when the last open has finished (for tests and callers that wait). */
  pending: Promise<boolean> = Promise.resolve(false);

  constructor(private readonly app: App) {
    app.layout.overlays.append(this.message, this.status, this.report.element);
    app.layout.root.append(this.input);
    app.menuBar.menu("File").add("Open avatar…", () => this.input.click());
    this.input.addEventListener("change", () => {
      const f = this.input.files?.[0];
      if (f) this.pending = this.openFile(f);
      this.input.value = "";
    });
    // Registered before the project files' drop handler: an avatar file stops here.
    window.addEventListener("dragover", (e) => {
      if (e.dataTransfer?.types.includes("Files")) e.preventDefault();
    });
    window.addEventListener("drop", (e) => {
      const f = e.dataTransfer?.files[0];
      if (!f || !AVATAR_FILE.test(f.name)) return;
      e.preventDefault();
      e.stopImmediatePropagation();
      this.pending = this.openFile(f);
    });
    app.store.subscribe((change) => {
      if (!change.temporary) this.follow();
    });
    this.follow();
  }

  /** Opens an avatar file; every failure shows its message and leaves the work as it was. */
  async openFile(file: File): Promise<boolean> {
    if (file.size > MAX_AVATAR_BYTES) {
      return this.fail(`Could not open avatar ${file.name}: too large: ${(file.size / 2 ** 20).toFixed(1)} MiB, the limit is ${MAX_AVATAR_BYTES / 2 ** 20} MiB (refused before reading it). Your work is unchanged.`);
    }
    let bytes: ArrayBuffer;
    try {
      bytes = await file.arrayBuffer();
    } catch (e) {
      return this.fail(`Could not read avatar ${file.name}: ${(e as Error).message || (e as Error).name}. Your work is unchanged.`);
    }
    return this.openBytes(bytes, file.name);
  }

  async openBytes(bytes: ArrayBuffer, name: string): Promise<boolean> {
    let avatar: AvatarFile;
    try {
      avatar = await readAvatar(bytes, name);
    } catch (e) {
      const text = e instanceof AvatarError ? e.message : `avatar ${name}: corrupt: ${(e as Error).message}`;
      return this.fail(`Could not open ${text}. Your work is unchanged.`);
    }
    const { store, avatars } = this.app;
    try {
      const placed = avatars.placeOnAvatar(projectFromJson(store.doc.project), avatar, "The project");
      avatars.add(avatar);
      store.openTransaction?.discard();
      store.apply(openAvatarEdit, { project: placed.json });
    } catch (e) {
      return this.fail(`Could not open avatar ${name}: ${(e as Error).message}. Your work is unchanged.`);
    }
    this.message.hidden = true;
    const missing = avatar.avatar.missing;
    this.showStatus(
      `Avatar ${name} (${FORMAT_NAMES[avatar.format]}, ${avatar.avatar.model.stature.toFixed(2)} m${missing.length ? `; without ${missing.join(", ")}` : ""}). Undo (Ctrl+Z) brings the previous figure back.`,
    );
    return true;
  }

  /** Keeps the status line and the report panel in step with the project on screen. */
  private follow(): void {
    const { store, avatars } = this.app;
    const body = avatars.bodyOf(store.doc.project);
    if (body.status) this.showStatus(body.status[0].toUpperCase() + body.status.slice(1) + ".");
    else if (!body.record) this.status.hidden = true;
    const r = avatars.reportOf(store.doc.project);
    if (r && r !== this.reported) {
      this.reported = r;
      if (r.report.keys.length > 0 || r.report.contacts.length > 0) this.report.show(r.report, r.message);
    }
  }

  private showStatus(text: string): void {
    this.status.replaceChildren(el("span", { text }), button("Dismiss", () => (this.status.hidden = true)));
    this.status.hidden = false;
  }

  private fail(text: string): false {
    this.message.replaceChildren(el("span", { text }), button("Dismiss", () => (this.message.hidden = true)));
    this.message.hidden = false;
    return false;
  }
}
