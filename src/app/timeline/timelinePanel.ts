/**
 * The timeline panel: a bar (key part, Key, Delete, Copy, Paste, Mirror range, Auto-key, Play,
 * Loop, fps, time, frame field and play range, the selected segments' interpolation) above a ruler
 * labelled in seconds and frames and one lane per track with its key markers and a playhead.
 * Click or drag the ruler to scrub, click a lane to jump there, drag on empty lane space to
 * box-select keys (body and face lanes); click a marker to select it (Shift adds), drag the
 * selection to move it, Alt+drag to scale it (snapped to frames; Escape cancels). A part changed
 * since its key is marked on its lane. Every change to keys is a store edit.
 */
import { type BodyPart, type TrackName, bodyParts, copyFaceKeys, easings, findKey, interpolationModes, pathCurves, trackNames } from "../../animation/index.ts";
import type { App } from "../app.ts";
import { button, el, fixed } from "../ui/dom.ts";
import { guarded } from "../ui/statusBar.ts";
import type { Playback } from "./playback.ts";
import { playableProject } from "./playableProject.ts";
import { PenetrationMarksLayer } from "./penetrationMarks.ts";
import { simplifyButton } from "./simplifyButton.ts";
import { addKeyEdit, setFpsEdit, setInterpolationEdit, snapToFrame } from "./timelineEdits.ts";
import type { TimelineState } from "./timelineState.ts";
import type { AutoKey } from "./autoKey.ts";
import type { KeyBoxSelect } from "./keyBoxSelect.ts";
import type { KeyRetimeDrag } from "./keyRetimeDrag.ts";
import { rulerTicks } from "./rulerTicks.ts";
import { deleteSelectionEdit, mirrorRangeEdit, pasteSelectionEdit } from "./selectionEdits.ts";
import type { TimeControls } from "./timeControls.ts";

/** The pieces the panel works with (made by mountTimeline). */
export interface TimelineTools {
  readonly autoKey: AutoKey;
  readonly boxSelect: KeyBoxSelect;
  readonly retimeDrag: KeyRetimeDrag;
  readonly timeControls: TimeControls;
}

const TRACK_LABELS: Record<TrackName, string> = { torso: "Torso + head", leftArm: "Left arm", rightArm: "Right arm", leftHand: "Left hand", rightHand: "Right hand" };
const PART_LABELS: Record<BodyPart, string> = { body: "Whole body", ...TRACK_LABELS };

function select<T extends string>(label: string, options: readonly T[], names: Partial<Record<T, string>> = {}): HTMLSelectElement {
  const s = el("select", { "aria-label": label });
  for (const o of options) s.append(el("option", { value: o, text: names[o] ?? o }));
  return s;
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
  private readonly rangeShade = el("div", { class: "play-range" });
  /** Red ticks where the played animation enters the body (penetrationMarks.ts). */
  readonly penetrationMarks = new PenetrationMarksLayer();
  private readonly autoKeyButton: HTMLButtonElement;
  private shownTicks = "";
  private scrubbing = false;
  /** A press on a key of a larger selection: released without a drag, that key alone is selected. */
  private pressedAlone: string | null = null;
  private readonly playhead = el("div", { class: "timeline-playhead" });
  private readonly body: HTMLElement;
  private shownProject: unknown = null;

  constructor(
    private readonly app: App,
    private readonly state: TimelineState,
    private readonly playback: Playback,
    private readonly tools: TimelineTools,
    extra: readonly HTMLElement[] = [],
  ) {
    const store = app.store;
    this.playButton = button("Play", () => playback.toggle(), { "aria-label": "play", class: "play-button", title: "Play / Pause (Space)" });
    this.autoKeyButton = button("Auto-key", () => tools.autoKey.toggle(), { "aria-pressed": "false", title: "Auto-key: every edit of a part keys it at the playhead" });
    const bar = el("div", { class: "timeline-bar" }, [
      this.part,
      button("Key", () => this.keySelected(), { title: "Key the chosen part at the playhead (I or K)" }),
      button("Delete", () => this.deleteSelected()),
      button("Copy", () => this.copySelected()),
      button("Paste", () => this.paste()),
      button("Mirror range L↔R", () => this.mirrorRange(), { title: "Mirror the animation in the play range (or all of it) left ↔ right" }),
      this.autoKeyButton,
      simplifyButton(store),
      el("span", { class: "timeline-sep" }),
      this.playButton,
      el("label", {}, [this.loopBox, " Loop"]),
      el("label", {}, ["fps ", this.fpsInput]),
      this.clock,
      tools.timeControls.element,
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

    this.ruler.append(this.rangeShade, this.penetrationMarks.element);
    const rows: HTMLElement[] = [el("div", { class: "timeline-row ruler-row" }, [el("span", { class: "track-label" }), this.ruler])];
    for (const track of trackNames) {
      const lane = el("div", { class: "track-lane", "data-track": track, "aria-label": `${TRACK_LABELS[track]} keys`, title: "Click: jump here · drag: box-select keys · drag a key: move the selection · Alt+drag: scale it" });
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
    tools.autoKey.onChange((changed) => this.markChanged(changed));
    this.render();
  }

  /** Marks the lanes of parts changed since their key (the pose on screen is not what the keys give). */
  private markChanged(changed: readonly TrackName[]): void {
    for (const [track, lane] of this.lanes) {
      const is = changed.includes(track);
      const row = lane.parentElement!;
      row.dataset.changed = String(is);
      row.title = is ? `${TRACK_LABELS[track]}: changed since its key — press K (or I) to key it` : "";
    }
  }

  private get pxPerSecond(): number {
    return this.ruler.getBoundingClientRect().width / this.span;
  }

  /** Seconds shown across the lanes: past the last key, so there is room to key after it. */
  private get span(): number {
    return Math.max(2, Math.ceil((this.playback.duration + 0.5) * 2) / 2);
  }

  private timeAt(clientX: number): number {
    const r = this.ruler.getBoundingClientRect();
    const fps = playableProject(this.app.store.doc.project).project.fps;
    // On frames: keys sit on frames, so keying at the playhead keys exactly what is shown.
    return Math.min(this.span, snapToFrame(((clientX - r.left) / r.width) * this.span, fps));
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
    this.autoKeyButton.setAttribute("aria-pressed", String(v.autoKey));
    this.renderRuler(fps);
    this.penetrationMarks.update(project.animation, project.model, this.app.store.model, doc.pose, this.playback.duration, fps, this.span);
    const range = this.playback.range;
    Object.assign(this.rangeShade.style, { left: this.leftOf(range.start), width: this.leftOf(range.end - range.start) });
    this.rangeShade.hidden = v.range === null;

    if (this.shownProject !== doc.project || !this.tools.retimeDrag.active) {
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

  /** The ruler's labels (seconds · frame), rebuilt when the span, the frame rate or the width change. */
  private renderRuler(fps: number): void {
    const width = this.ruler.getBoundingClientRect().width;
    const id = `${this.span}:${fps}:${Math.round(width)}`;
    if (id === this.shownTicks) return;
    this.shownTicks = id;
    for (const t of this.ruler.querySelectorAll(".ruler-tick")) t.remove();
    for (const t of rulerTicks(this.span, fps, width)) {
      this.ruler.append(el("span", { class: "ruler-tick", "data-frame": String(t.frame), style: `left: ${this.leftOf(t.time)}`, text: t.label }));
    }
  }

  private pointerDown(e: PointerEvent): void {
    const target = e.target as HTMLElement;
    const marker = target.closest<HTMLElement>(".key-marker");
    if (!marker) {
      if (target.closest(".track-lane")) {
        const time = this.timeAt(e.clientX);
        this.tools.boxSelect.start(e, () => this.state.update({ time }));
        return;
      }
      this.body.setPointerCapture(e.pointerId);
      this.scrubbing = true;
      this.state.update({ time: this.timeAt(e.clientX) });
      return;
    }
    this.body.setPointerCapture(e.pointerId);
    const id = marker.dataset.keyId!;
    const current = this.state.value.selection;
    const selection = e.shiftKey ? (current.includes(id) ? current.filter((s) => s !== id) : [...current, id]) : current.includes(id) ? current : [id];
    this.pressedAlone = !e.shiftKey && current.includes(id) && current.length > 1 ? id : null;
    this.state.update({ selection });
    if (selection.includes(id)) this.tools.retimeDrag.begin(e, Number(marker.dataset.time), this.pxPerSecond);
  }

  private pointerMove(e: PointerEvent): void {
    if (!this.body.hasPointerCapture(e.pointerId)) return;
    if (this.scrubbing) this.state.update({ time: this.timeAt(e.clientX) });
    else this.tools.retimeDrag.move(e);
  }

  private pointerUp(e: PointerEvent): void {
    if (this.body.hasPointerCapture(e.pointerId)) this.body.releasePointerCapture(e.pointerId);
    this.scrubbing = false;
    if (this.tools.retimeDrag.end(e)) this.shownProject = null;
    else if (this.pressedAlone) this.state.update({ selection: [this.pressedAlone] });
    this.pressedAlone = null;
    this.render();
  }

  private cancelDrag(): void {
    if (!this.tools.retimeDrag.cancel()) return;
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

  /** Deletes the selected keys, body and face (one undo step). */
  deleteSelected(): void {
    const ids = this.state.value.selection;
    if (ids.length === 0) return;
    guarded(() => this.app.store.apply(deleteSelectionEdit, { ids }));
    this.state.update({ selection: [] });
  }

  /** Copies the selected keys, body and face. */
  copySelected(): void {
    const ids = new Set(this.state.value.selection);
    const keys = this.app.store.doc.project.keys.filter((k) => ids.has(k.id));
    const face = copyFaceKeys(playableProject(this.app.store.doc.project).project.face, [...ids]);
    this.state.update({ clipboard: structuredClone(keys), faceClipboard: face });
  }

  /** Pastes the copied keys, body and face, with the earliest at the playhead (one undo step). */
  paste(): void {
    const { clipboard, faceClipboard, time } = this.state.value;
    if (clipboard.length === 0 && faceClipboard.length === 0) return;
    const ids = () => {
      const { project } = playableProject(this.app.store.doc.project);
      return [...project.animation.tracks.torso.keys, ...trackNames.slice(1).flatMap((t) => project.animation.tracks[t].keys), ...project.face.gaze, ...project.face.expressions.flatMap((t) => t.keys)].map((k) => k.id);
    };
    const before = new Set(ids());
    guarded(() => this.app.store.apply(pasteSelectionEdit, { keys: clipboard, face: faceClipboard, time: snapToFrame(time, playableProject(this.app.store.doc.project).project.fps) }));
    this.state.update({ selection: ids().filter((id) => !before.has(id)) });
    // The pasted key is at the playhead: show its pose, so what is on screen (and a Key after it) is the pasted pose.
    this.playback.show();
  }

  private mirrorRange(): void {
    const { start, end } = this.playback.range;
    guarded(() => this.app.store.apply(mirrorRangeEdit, { start, end }));
    this.playback.show();
  }
}
