/**
 * The timeline panel: a bar (key part, Key, Delete, Copy, Paste, Play, Loop, fps, time and frame,
 * the selected segments' interpolation) above one lane per track with its key markers and a
 * playhead. Click or drag the ruler or a lane to scrub; click a marker to select it (Shift adds),
 * drag it to retime (snapped to frames; Escape cancels). Every change to keys is a store edit.
 */
import { type BodyPart, type TrackName, bodyParts, easings, findKey, interpolationModes, pathCurves, trackNames } from "../../animation/index.ts";
import type { App } from "../app.ts";
import { button, el, fixed } from "../ui/dom.ts";
import { guarded } from "../ui/statusBar.ts";
import type { Playback } from "./playback.ts";
import { playableProject } from "./playableProject.ts";
import { simplifyButton } from "./simplifyButton.ts";
import { addKeyEdit, deleteKeysEdit, moveKeysEdit, pasteKeysEdit, setFpsEdit, setInterpolationEdit, snapToFrame } from "./timelineEdits.ts";
import type { TimelineState } from "./timelineState.ts";

const TRACK_LABELS: Record<TrackName, string> = { torso: "Torso + head", leftArm: "Left arm", rightArm: "Right arm", leftHand: "Left hand", rightHand: "Right hand" };
const PART_LABELS: Record<BodyPart, string> = { body: "Whole body", ...TRACK_LABELS };

function select<T extends string>(label: string, options: readonly T[], names: Partial<Record<T, string>> = {}): HTMLSelectElement {
  const s = el("select", { "aria-label": label });
  for (const o of options) s.append(el("option", { value: o, text: names[o] ?? o }));
  return s;
}

interface Drag {
  readonly startX: number;
  readonly ids: readonly string[];
  moved: boolean;
}

export class TimelinePanel {
  readonly element: HTMLElement;
  private readonly part = select("key part", bodyParts, PART_LABELS);
  private readonly playButton: HTMLButtonElement;
  private readonly loopBox = el("input", { type: "checkbox", "aria-label": "loop" });
  private readonly fpsInput = el("input", { type: "number", min: "1", max: "240", step: "1", "aria-label": "frames per second", class: "fps" });
  private readonly clock = el("span", { class: "timeline-clock", "aria-label": "current time" });
  private readonly mode = select("segment mode", interpolationModes);
  private readonly curve = select("segment path", pathCurves);
  private readonly ease = select("segment ease", easings);
  private readonly lanes = new Map<TrackName, HTMLElement>();
  private readonly ruler = el("div", { class: "timeline-ruler", "aria-label": "scrub" });
  private readonly playhead = el("div", { class: "timeline-playhead" });
  private readonly body: HTMLElement;
  private drag: Drag | null = null;
  private shownProject: unknown = null;

  constructor(
    private readonly app: App,
    private readonly state: TimelineState,
    private readonly playback: Playback,
    extra: readonly HTMLElement[] = [],
  ) {
    const store = app.store;
    this.playButton = button("Play", () => playback.toggle(), { "aria-label": "play", class: "play-button", title: "Play / Pause (Space)" });
    const bar = el("div", { class: "timeline-bar" }, [
      this.part,
      button("Key", () => this.keySelected(), { title: "Key the chosen part at the playhead (I or K)" }),
      button("Delete", () => this.deleteSelected()),
      button("Copy", () => this.copySelected()),
      button("Paste", () => this.paste()),
      simplifyButton(store),
      el("span", { class: "timeline-sep" }),
      this.playButton,
      el("label", {}, [this.loopBox, " Loop"]),
      el("label", {}, ["fps ", this.fpsInput]),
      this.clock,
      el("span", { class: "timeline-sep" }),
      el("span", { class: "timeline-muted", text: "Segment" }),
      this.mode,
      this.curve,
      this.ease,
      ...extra,
    ]);
    for (const [field, s] of [["mode", this.mode], ["curve", this.curve], ["ease", this.ease]] as const) {
      s.addEventListener("change", () => guarded(() => store.apply(setInterpolationEdit, { ids: state.value.selection, change: { [field]: s.value } })));
    }
    this.loopBox.addEventListener("change", () => state.update({ loop: this.loopBox.checked }));
    this.fpsInput.addEventListener("change", () => guarded(() => store.apply(setFpsEdit, { fps: Number(this.fpsInput.value) })));

    const rows: HTMLElement[] = [el("div", { class: "timeline-row" }, [el("span", { class: "track-label" }), this.ruler])];
    for (const track of trackNames) {
      const lane = el("div", { class: "track-lane", "data-track": track, "aria-label": `${TRACK_LABELS[track]} keys` });
      this.lanes.set(track, lane);
      rows.push(el("div", { class: "timeline-row" }, [el("span", { class: "track-label", text: TRACK_LABELS[track] }), lane]));
    }
    this.body = el("div", { class: "timeline-body" }, [...rows, this.playhead]);
    this.element = el("div", { class: "timeline", tabindex: "0", "aria-label": "Timeline" }, [bar, this.body]);

    this.body.addEventListener("pointerdown", (e) => this.pointerDown(e));
    this.body.addEventListener("pointermove", (e) => this.pointerMove(e));
    this.body.addEventListener("pointerup", (e) => this.pointerUp(e));
    this.element.addEventListener("keydown", (e) => this.keyDown(e));
    // Edits inside a drag (temporary) change the pose, never the keys: redraw when it ends.
    store.subscribe((change) => {
      if (!change.temporary) this.render();
    });
    state.subscribe(() => this.render());
    this.render();
  }

  /** Seconds shown across the lanes: past the last key, so there is room to key after it. */
  private get span(): number {
    return Math.max(2, Math.ceil((this.playback.duration + 0.5) * 2) / 2);
  }

  private timeAt(clientX: number): number {
    const r = this.ruler.getBoundingClientRect();
    return Math.min(this.span, Math.max(0, ((clientX - r.left) / r.width) * this.span));
  }

  private leftOf(time: number): string {
    return `${(100 * time) / this.span}%`;
  }

  render(): void {
    const doc = this.app.store.doc;
    const { project, keyCount } = playableProject(doc.project);
    const v = this.state.value;
    const fps = project.fps;
    this.playButton.textContent = v.playing ? "Pause" : "Play";
    this.playButton.setAttribute("aria-pressed", String(v.playing));
    this.loopBox.checked = v.loop;
    if (document.activeElement !== this.fpsInput) this.fpsInput.value = String(fps);
    const frames = Math.round(this.playback.duration * fps);
    // "frame 6 / 0" read as nonsense: with no keys there is no end frame to show.
    this.clock.textContent = `${fixed(v.time, 2)} s · frame ${Math.round(v.time * fps)}${keyCount > 0 ? ` / ${frames}` : " · no keys yet"}`;
    this.playhead.style.left = `calc(var(--label-width) + (100% - var(--label-width)) * ${v.time / this.span})`;
    this.element.dataset.keys = String(keyCount);

    if (this.shownProject !== doc.project || this.drag === null) {
      this.shownProject = doc.project;
      const selected = new Set(v.selection);
      for (const track of trackNames) {
        const lane = this.lanes.get(track)!;
        lane.replaceChildren(
          ...project.animation.tracks[track].keys.map((k) =>
            el("button", {
              type: "button",
              class: "key-marker",
              "data-key-id": k.id,
              "data-time": String(k.time),
              "data-track": track,
              "data-mode": k.interpolation.mode,
              "aria-pressed": String(selected.has(k.id)),
              "aria-label": `${TRACK_LABELS[track]} key at ${fixed(k.time, 2)} s`,
              style: `left: ${this.leftOf(k.time)}`,
              title: `${k.id} · ${fixed(k.time, 3)} s · ${k.interpolation.mode}${k.arm?.contact ? " · contact" : ""}`,
            }),
          ),
        );
      }
      const first = v.selection.length > 0 ? (findKey(project.animation, v.selection[0])?.interpolation ?? null) : null;
      for (const s of [this.mode, this.curve, this.ease]) s.disabled = first === null;
      if (first) {
        this.mode.value = first.mode;
        this.curve.value = first.curve;
        this.ease.value = first.ease;
      }
    }
  }

  private pointerDown(e: PointerEvent): void {
    const marker = (e.target as HTMLElement).closest<HTMLElement>(".key-marker");
    this.body.setPointerCapture(e.pointerId);
    if (!marker) {
      this.state.update({ time: this.timeAt(e.clientX) });
      return;
    }
    const id = marker.dataset.keyId!;
    const current = this.state.value.selection;
    const selection = e.shiftKey ? (current.includes(id) ? current.filter((s) => s !== id) : [...current, id]) : current.includes(id) ? current : [id];
    this.state.update({ selection });
    this.drag = { startX: e.clientX, ids: selection, moved: false };
  }

  private pointerMove(e: PointerEvent): void {
    if (!this.body.hasPointerCapture(e.pointerId)) return;
    if (!this.drag) {
      this.state.update({ time: this.timeAt(e.clientX) });
      return;
    }
    const dx = e.clientX - this.drag.startX;
    if (Math.abs(dx) > 2) this.drag.moved = true;
    if (!this.drag.moved) return;
    for (const id of this.drag.ids) {
      const m = this.body.querySelector<HTMLElement>(`.key-marker[data-key-id="${id}"]`);
      if (m) m.style.transform = `translateX(${dx}px)`;
    }
  }

  private pointerUp(e: PointerEvent): void {
    this.body.releasePointerCapture(e.pointerId);
    const drag = this.drag;
    this.drag = null;
    if (!drag || !drag.moved) return this.render();
    const width = this.ruler.getBoundingClientRect().width;
    const delta = ((e.clientX - drag.startX) / width) * this.span;
    guarded(() => this.app.store.apply(moveKeysEdit, { ids: drag.ids, delta }));
    this.shownProject = null;
    this.render();
  }

  private cancelDrag(): void {
    if (!this.drag) return;
    this.drag = null;
    this.shownProject = null;
    this.render();
  }

  private keyDown(e: KeyboardEvent): void {
    if ((e.target as HTMLElement).matches("input, select")) return;
    const ctrl = e.ctrlKey || e.metaKey;
    if (e.key === "Delete" || e.key === "Backspace") this.deleteSelected();
    else if (ctrl && e.key.toLowerCase() === "c") this.copySelected();
    else if (ctrl && e.key.toLowerCase() === "v") this.paste();
    else if (e.key === " ") this.playback.toggle();
    else if (e.key === "Escape") this.cancelDrag();
    else return;
    e.preventDefault();
    e.stopPropagation();
  }

  /** Keys the part chosen in the bar at the playhead (the Key button, I and K). */
  keySelected(): void {
    guarded(() => this.app.store.apply(addKeyEdit, { part: this.part.value as BodyPart, time: this.state.value.time }));
  }

  private deleteSelected(): void {
    const ids = this.state.value.selection;
    if (ids.length === 0) return;
    guarded(() => this.app.store.apply(deleteKeysEdit, { ids }));
    this.state.update({ selection: [] });
  }

  private copySelected(): void {
    const ids = new Set(this.state.value.selection);
    const keys = this.app.store.doc.project.keys.filter((k) => ids.has(k.id));
    this.state.update({ clipboard: structuredClone(keys) });
  }

  private paste(): void {
    const { clipboard, time } = this.state.value;
    if (clipboard.length === 0) return;
    const before = new Set(this.app.store.doc.project.keys.map((k) => k.id));
    guarded(() => this.app.store.apply(pasteKeysEdit, { keys: clipboard, time: snapToFrame(time, playableProject(this.app.store.doc.project).project.fps) }));
    this.state.update({ selection: this.app.store.doc.project.keys.map((k) => k.id).filter((id) => !before.has(id)) });
    // The pasted key is at the playhead: show its pose, so what is on screen (and a Key after it) is the pasted pose.
    this.playback.show();
  }
}
