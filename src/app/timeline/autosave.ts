/**
 * Automatic save in browser storage. Each session (page load) writes its own entry, shortly after
 * every committed change, so no session ever overwrites another's: the work offered after a
 * reload (or a crash) stays as it is until the user answers, however much is edited meanwhile.
 * The newest `AUTOSAVE_SESSIONS` entries are kept; older ones are removed when a session starts.
 *
 * An entry this version cannot open (a newer format, an unknown joint, damaged text) is kept and
 * offered with the reason, for download, never silently dropped. A failed write (storage full or
 * blocked) shows a warning that stays until a write succeeds.
 */
import { type PoseDocument, parsePoseDocument, poseFromDocument, poseToDocument } from "../../formats/poseDocument.ts";
import { type ProjectJson, projectFromJson, projectToJson } from "../../formats/projectDocument.ts";
import type { App } from "../app.ts";
import { button, el } from "../ui/dom.ts";
import { megabytes } from "./projectFiles.ts";
import type { ProjectFiles } from "./projectFiles.ts";

/** The entry of the versions before sessions (read, offered, never written). */
export const AUTOSAVE_KEY = "elbowroom.autosave";
/** Each session's entry is `elbowroom.autosave.<session id>`. */
export const AUTOSAVE_PREFIX = `${AUTOSAVE_KEY}.`;
/** How many sessions' autosaves are kept (this one included). */
export const AUTOSAVE_SESSIONS = 5;

interface Saved {
  savedAt: string;
  project: ProjectJson;
  pose: unknown;
}

/** One stored autosave, read or not. */
export interface AutosaveEntry {
  readonly key: string;
  readonly text: string;
  readonly savedAt: Date | null;
  /** The work, when this version can open it. */
  readonly work: { project: ProjectJson; pose: PoseDocument } | null;
  /** Why it cannot be opened, when it cannot. */
  readonly problem: string | null;
}

function readEntry(key: string, text: string): AutosaveEntry {
  let value: Partial<Saved>;
  try {
    value = JSON.parse(text) as Partial<Saved>;
    if (typeof value !== "object" || value === null) throw new Error("not an object");
  } catch {
    return { key, text, savedAt: null, work: null, problem: "the saved text is damaged (not JSON)" };
  }
  const date = typeof value.savedAt === "string" ? new Date(value.savedAt) : null;
  const savedAt = date && Number.isFinite(date.getTime()) ? date : null;
  try {
    const project = projectToJson(projectFromJson(value.project));
    const pose = parsePoseDocument(value.pose);
    return { key, text, savedAt, work: { project, pose }, problem: null };
  } catch (e) {
    return { key, text, savedAt, work: null, problem: (e as Error).message };
  }
}

/** Every autosave in storage, newest first (undated ones last). */
export function listAutosaves(storage: Storage, except?: string): AutosaveEntry[] {
  const out: AutosaveEntry[] = [];
  for (let i = 0; i < storage.length; i++) {
    const key = storage.key(i);
    if (key === null || key === except || !(key === AUTOSAVE_KEY || key.startsWith(AUTOSAVE_PREFIX))) continue;
    const text = storage.getItem(key);
    if (text !== null) out.push(readEntry(key, text));
  }
  return out.sort((a, b) => (b.savedAt?.getTime() ?? -Infinity) - (a.savedAt?.getTime() ?? -Infinity));
}

function describe(entry: AutosaveEntry): string {
  const when = entry.savedAt ? entry.savedAt.toLocaleString() : "an unknown time";
  if (entry.work) return `Autosaved work from ${when} (${entry.work.project.keys.length} keys) can be restored.`;
  return `Autosaved work from ${when} cannot be opened by this version of the app: ${entry.problem}. It is kept; download it to open it elsewhere.`;
}

export class Autosave {
  /** This session's storage key. */
  readonly key = `${AUTOSAVE_PREFIX}${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 8)}`;
  readonly offer = el("div", { class: "autosave-offer", role: "alertdialog", "aria-label": "Restore autosaved work", hidden: "" });
  readonly warning = el("div", { class: "storage-warning", role: "alert", hidden: "" });
  private timer = 0;
  private entries: AutosaveEntry[] = [];

  constructor(
    private readonly app: App,
    private readonly files: ProjectFiles,
    private readonly storage: Storage = window.localStorage,
  ) {
    app.layout.overlays.append(this.offer, this.warning);
    this.entries = this.prune(listAutosaves(storage, this.key));
    this.showOffer();
    app.store.subscribe((c) => {
      if (c.kind === "edit" || c.kind === "discard") return;
      clearTimeout(this.timer);
      this.timer = window.setTimeout(() => this.write(), 300);
    });
  }

  /** The entries still offered (unanswered). */
  get offered(): readonly AutosaveEntry[] {
    return this.entries;
  }

  /** Keeps the newest sessions (room for this one); removes older entries. */
  private prune(entries: AutosaveEntry[]): AutosaveEntry[] {
    for (const old of entries.slice(AUTOSAVE_SESSIONS - 1)) this.storage.removeItem(old.key);
    return entries.slice(0, AUTOSAVE_SESSIONS - 1);
  }

  /** Writes this session's entry now; on failure shows the warning. True if written. */
  write(): boolean {
    clearTimeout(this.timer);
    const doc = this.app.store.doc;
    const saved: Saved = { savedAt: new Date().toISOString(), project: doc.project, pose: poseToDocument(this.app.model, doc.pose) };
    const text = JSON.stringify(saved);
    try {
      this.storage.setItem(this.key, text);
    } catch (e) {
      const reason = (e as Error).name === "QuotaExceededError" ? `browser storage is full (this project needs ${megabytes(2 * text.length)})` : `browser storage refused it (${(e as Error).name})`;
      this.warning.replaceChildren(
        el("span", { text: `Autosave failed: ${reason}. Your work is only in this page: save it with File → Save project.` }),
        button("Save project", () => this.files.save()),
      );
      this.warning.hidden = false;
      return false;
    }
    this.warning.hidden = true;
    return true;
  }

  private answer(entry: AutosaveEntry, how: "restore" | "discard"): void {
    if (how === "discard") {
      this.storage.removeItem(entry.key);
      this.entries = this.entries.filter((e) => e !== entry);
      this.showOffer();
      return;
    }
    const work = entry.work!;
    void this.files.open(work.project, `the autosave from ${entry.savedAt?.toLocaleString() ?? "an unknown time"}`, { pose: poseFromDocument(this.app.model, work.pose) }).then((opened) => {
      if (!opened) return;
      // The restored work is this session's now; the old entry goes once this one holds it.
      if (this.write()) this.storage.removeItem(entry.key);
      this.entries = this.entries.filter((e) => e !== entry);
      this.showOffer();
    });
  }

  private download(entry: AutosaveEntry): void {
    const url = URL.createObjectURL(new Blob([entry.text], { type: "application/json" }));
    const a = el("a", { href: url, download: `autosave-${entry.savedAt?.toISOString().replace(/[:.]/g, "-") ?? "undated"}.json` });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
  }

  private showOffer(): void {
    const rows = this.entries.map((entry) => {
      const buttons = entry.work
        ? [button("Restore", () => this.answer(entry, "restore")), button("Discard", () => this.answer(entry, "discard"))]
        : [button("Download", () => this.download(entry)), button("Discard", () => this.answer(entry, "discard"))];
      return el("div", { class: "autosave-entry", role: "group", "aria-label": describe(entry), "data-key": entry.key, "data-openable": String(entry.work !== null) }, [el("span", { text: describe(entry) }), ...buttons]);
    });
    this.offer.replaceChildren(...rows, button("Not now", () => (this.offer.hidden = true)));
    this.offer.hidden = rows.length === 0;
  }
}
