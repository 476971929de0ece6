/**
 * The face tracks in the timeline: a bar to key an expression weight (a VRM preset, the figure's
 * own shapes or any custom name), to key the gaze (ahead, the viewer, a hand, a landmark), to apply
 * a named non-manual marker over a span from the current time, and to edit that marker's mapping
 * for this avatar; below it one lane per expression track and one for the gaze, with the same time
 * scale as the body lanes. Click a key to select it (Shift adds), Delete removes it; clicking a lane
 * scrubs, dragging on a lane box-selects (body and face keys together); Ctrl+C / Ctrl+V copy and
 * paste (with the body keys selected). The selection is the timeline's, shared with the body
 * lanes. Every change is an undoable store edit.
 */
import { type GazeTargetSpec, type MarkerName, figureExpressions, markerLabels, markerNames, resolveMarkerMappings, vrmExpressionPresets } from "../../animation/index.ts";
import type { App } from "../app.ts";
import { button, el, fixed } from "../ui/dom.ts";
import { guarded } from "../ui/statusBar.ts";
import { applyMarkerEdit, keyExpressionEdit, keyGazeEdit, markerNotices, setFaceInterpolationEdit, setMarkerMappingEdit } from "./faceEdits.ts";
import type { FaceView } from "./faceView.ts";
import type { Playback } from "./playback.ts";
import { playableProject } from "./playableProject.ts";
import type { TimelineState } from "./timelineState.ts";
import type { KeyBoxSelect } from "./keyBoxSelect.ts";
import type { KeyRetimeDrag } from "./keyRetimeDrag.ts";
import { snapToFrame } from "./timelineEdits.ts";

/** What the face lanes share with the body lanes: selection tools and the selection's actions. */
export interface FaceLaneTools {
  readonly boxSelect: KeyBoxSelect;
  readonly retimeDrag: KeyRetimeDrag;
  readonly copy: () => void;
  readonly paste: () => void;
  readonly delete: () => void;
}

/** The avatar name the default figure's mappings are saved under. */
export const FIGURE_AVATAR = "figure";

const GAZE_TARGETS: Record<string, GazeTargetSpec> = {
  ahead: { kind: "ahead" },
  viewer: { kind: "viewer" },
  "right hand": { kind: "articulator", side: "right" },
  "left hand": { kind: "articulator", side: "left" },
  "right palm": { kind: "landmark", landmark: "rightPalm" },
  "left palm": { kind: "landmark", landmark: "leftPalm" },
  chest: { kind: "landmark", landmark: "sternum" },
};

export class FacePanel {
  readonly element: HTMLElement;
  private readonly expression = el("input", { "aria-label": "expression", list: "face-expressions", value: "browRaise", maxlength: "64", class: "face-expression" });
  private readonly weight = el("input", { type: "range", min: "0", max: "1", step: "0.05", value: "1", "aria-label": "expression weight" });
  private readonly weightText = el("span", { class: "timeline-muted" });
  private readonly gaze = el("select", { "aria-label": "gaze target" });
  private readonly marker = el("select", { "aria-label": "marker" });
  private readonly markerLength = el("input", { type: "number", min: "0.1", max: "10", step: "0.1", value: "1", "aria-label": "marker length", class: "fps" });
  private readonly mapping = el("textarea", { "aria-label": "marker mapping", rows: "3", cols: "60", hidden: "", class: "face-mapping" });
  private readonly noticeLine = el("div", { class: "face-notice", role: "status" });
  private readonly lanes = el("div", { class: "face-lanes" });
  private shownProject: unknown = null;
  /** A press on a key of a larger selection: released without a drag, that key alone is selected. */
  private pressedAlone: string | null = null;

  constructor(
    private readonly app: App,
    private readonly state: TimelineState,
    private readonly playback: Playback,
    private readonly view: FaceView,
    private readonly tools: FaceLaneTools,
  ) {
    const store = app.store;
    const names = el("datalist", { id: "face-expressions" }, [...new Set([...figureExpressions, ...vrmExpressionPresets])].map((n) => el("option", { value: n })));
    for (const name of Object.keys(GAZE_TARGETS)) this.gaze.append(el("option", { value: name, text: name }));
    this.gaze.value = "viewer";
    for (const m of markerNames) this.marker.append(el("option", { value: m, text: markerLabels[m] }));
    this.weight.addEventListener("input", () => (this.weightText.textContent = fixed(Number(this.weight.value), 2)));
    this.weightText.textContent = fixed(1, 2);
    const bar = el("div", { class: "timeline-bar" }, [
      el("span", { class: "timeline-muted", text: "Face" }),
      this.expression,
      names,
      this.weight,
      this.weightText,
      button("Key expression", () => guarded(() => store.apply(keyExpressionEdit, { expression: this.expression.value, time: state.value.time, weight: Number(this.weight.value) }))),
      el("span", { class: "timeline-sep" }),
      el("span", { class: "timeline-muted", text: "Gaze" }),
      this.gaze,
      button("Key gaze", () => guarded(() => store.apply(keyGazeEdit, { time: state.value.time, target: GAZE_TARGETS[this.gaze.value] }))),
      el("span", { class: "timeline-sep" }),
      this.marker,
      el("label", {}, ["for ", this.markerLength, " s"]),
      button("Apply marker", () => this.applyMarker()),
      button("Edit mapping", () => this.toggleMapping()),
      el("span", { class: "timeline-sep" }),
      button("Hold", () => guarded(() => store.apply(setFaceInterpolationEdit, { ids: state.value.selection, mode: "hold" })), { "aria-label": "face segment hold" }),
      button("Blend", () => guarded(() => store.apply(setFaceInterpolationEdit, { ids: state.value.selection, mode: "blend" })), { "aria-label": "face segment blend" }),
      button("Delete face key", () => tools.delete()),
    ]);
    this.mapping.addEventListener("change", () => this.saveMapping());
    this.marker.addEventListener("change", () => this.fillMapping());
    this.element = el("div", { class: "face-timeline", "aria-label": "Face tracks", tabindex: "0" }, [bar, this.mapping, this.noticeLine, this.lanes]);
    this.lanes.addEventListener("pointerdown", (e) => this.pointerDown(e));
    this.lanes.addEventListener("pointermove", (e) => this.pointerMove(e));
    this.lanes.addEventListener("pointerup", (e) => this.pointerUp(e));
    this.element.addEventListener("keydown", (e) => {
      if ((e.target as HTMLElement).matches("input, select, textarea")) return;
      const ctrl = e.ctrlKey || e.metaKey;
      if (e.key === "Delete" || e.key === "Backspace") tools.delete();
      else if (ctrl && e.key.toLowerCase() === "c") tools.copy();
      else if (ctrl && e.key.toLowerCase() === "v") tools.paste();
      else if (e.key === "Escape" && tools.retimeDrag.cancel()) this.render();
      else return;
      e.preventDefault();
      e.stopPropagation();
    });
    store.subscribe((change) => {
      if (!change.temporary) this.render();
    });
    state.subscribe((changed) => {
      if (changed.has("selection")) this.showSelection();
      this.render();
    });
    view.onShow(() => this.showWeights());
    this.render();
  }

  private get span(): number {
    return Math.max(2, Math.ceil((this.playback.duration + 0.5) * 2) / 2);
  }

  private mappings() {
    const { project } = playableProject(this.app.store.doc.project);
    return resolveMarkerMappings(project.markers[FIGURE_AVATAR], this.view.available);
  }

  private applyMarker(): void {
    const marker = this.marker.value as MarkerName;
    const start = this.state.value.time;
    const end = start + Number(this.markerLength.value);
    guarded(() => {
      markerNotices.last = [];
      this.app.store.apply(applyMarkerEdit, { marker, start, end, mapping: this.mappings()[marker], available: this.view.available });
      this.showNotice(markerNotices.last.join(" "));
    });
  }

  private toggleMapping(): void {
    this.mapping.hidden = !this.mapping.hidden;
    if (!this.mapping.hidden) this.fillMapping();
  }

  private fillMapping(): void {
    this.mapping.value = JSON.stringify(this.mappings()[this.marker.value as MarkerName]);
  }

  private saveMapping(): void {
    guarded(() => {
      let mapping;
      try {
        mapping = JSON.parse(this.mapping.value);
      } catch (e) {
        throw new SyntaxError(`mapping: not JSON (${(e as Error).message})`, { cause: e });
      }
      this.app.store.apply(setMarkerMappingEdit, { avatar: FIGURE_AVATAR, marker: this.marker.value as MarkerName, mapping: { expressions: {}, head: null, motion: null, ...mapping } });
    });
  }

  private showNotice(extra = ""): void {
    this.noticeLine.textContent = [this.view.notice ?? "", extra].filter((s) => s).join(" ");
  }

  private showWeights(): void {
    this.element.dataset.weights = JSON.stringify(this.view.frame.weights);
    const g = this.view.frame.gaze;
    this.element.dataset.gaze = JSON.stringify({ active: g.active, left: [g.left.yaw, g.left.pitch], right: [g.right.yaw, g.right.pitch] });
  }

  render(): void {
    const doc = this.app.store.doc;
    const { project } = playableProject(doc.project);
    if (this.shownProject === doc.project && this.lanes.childElementCount > 0) return this.playheadOnly();
    this.shownProject = doc.project;
    const left = (t: number) => `${(100 * t) / this.span}%`;
    const selected = new Set(this.state.value.selection);
    const marker = (id: string, time: number, track: string, mode: string, label: string) =>
      el("button", { type: "button", class: "face-key-marker", "data-key-id": id, "data-time": String(time), "data-track": track, "data-mode": mode, "aria-pressed": String(selected.has(id)), "aria-label": label, style: `left: ${left(time)}`, title: label });
    const row = (label: string, track: string, keys: HTMLElement[]) =>
      el("div", { class: "timeline-row" }, [el("span", { class: "track-label", text: label, title: label }), el("div", { class: "track-lane face-lane", "data-track": track, "aria-label": `${label} keys` }, keys)]);
    const rows = project.face.expressions.map((t) => row(t.name, `face:${t.name}`, t.keys.map((k) => marker(k.id, k.time, `face:${t.name}`, k.interpolation.mode === "hold" ? "hold" : "joint", `${t.name} ${fixed(k.weight, 2)} at ${fixed(k.time, 2)} s`))));
    rows.push(row("Gaze", "gaze", project.face.gaze.map((k) => marker(k.id, k.time, "gaze", k.interpolation.mode === "hold" ? "hold" : "joint", `gaze ${k.target.kind} at ${fixed(k.time, 2)} s`))));
    this.lanes.replaceChildren(...rows, el("div", { class: "timeline-playhead face-playhead" }));
    this.element.dataset.faceKeys = String(project.face.gaze.length + project.face.expressions.reduce((n, t) => n + t.keys.length, 0));
    this.showNotice();
    this.playheadOnly();
  }

  private showSelection(): void {
    const selected = new Set(this.state.value.selection);
    for (const m of this.lanes.querySelectorAll<HTMLElement>(".face-key-marker")) m.setAttribute("aria-pressed", String(selected.has(m.dataset.keyId!)));
  }

  private playheadOnly(): void {
    const head = this.lanes.querySelector<HTMLElement>(".face-playhead");
    if (head) head.style.left = `calc(var(--label-width) + (100% - var(--label-width)) * ${this.state.value.time / this.span})`;
  }

  private pointerDown(e: PointerEvent): void {
    const m = (e.target as HTMLElement).closest<HTMLElement>(".face-key-marker");
    if (m) {
      const id = m.dataset.keyId!;
      const current = this.state.value.selection;
      const selection = e.shiftKey ? (current.includes(id) ? current.filter((s) => s !== id) : [...current, id]) : current.includes(id) ? current : [id];
      this.pressedAlone = !e.shiftKey && current.includes(id) && current.length > 1 ? id : null;
      this.state.update({ selection });
      this.element.focus();
      this.lanes.setPointerCapture(e.pointerId);
      const lane = this.lanes.querySelector<HTMLElement>(".face-lane")!;
      if (selection.includes(id)) this.tools.retimeDrag.begin(e, Number(m.dataset.time), lane.getBoundingClientRect().width / this.span);
      return;
    }
    const lane = (e.target as HTMLElement).closest<HTMLElement>(".face-lane");
    if (!lane) return;
    const r = lane.getBoundingClientRect();
    const fps = playableProject(this.app.store.doc.project).project.fps;
    const time = Math.min(this.span, snapToFrame(((e.clientX - r.left) / r.width) * this.span, fps));
    this.tools.boxSelect.start(e, () => this.state.update({ time }));
  }

  private pointerMove(e: PointerEvent): void {
    if (this.lanes.hasPointerCapture(e.pointerId)) this.tools.retimeDrag.move(e);
  }

  /** Drag selected keys to move them (Alt: scale), with the body keys selected; one undo step. */
  private pointerUp(e: PointerEvent): void {
    if (this.lanes.hasPointerCapture(e.pointerId)) this.lanes.releasePointerCapture(e.pointerId);
    if (this.tools.retimeDrag.end(e)) this.shownProject = null;
    else if (this.pressedAlone) this.state.update({ selection: [this.pressedAlone] });
    this.pressedAlone = null;
    this.render();
  }
}
