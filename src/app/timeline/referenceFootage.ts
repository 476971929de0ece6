/**
 * Reference footage: a video or image of the sign from the front or the side, shown over that
 * view of the viewport at a chosen opacity (it lets pointer events through) and kept at the
 * timeline's time (clip time = offset + animation time): seeked while scrubbing, played at the
 * real rate during playback and re-seeked only when it drifts. The project stores the file's name,
 * kind, opacity and offset; the media itself stays on the user's disk and is loaded again.
 */
import type { ReferenceClip } from "../../formats/projectDocument.ts";
import type { App } from "../app.ts";
import { button, el, setAttr, setText } from "../ui/dom.ts";
import { guarded } from "../ui/statusBar.ts";
import { setReferenceEdit } from "./timelineEdits.ts";
import type { TimelineState } from "./timelineState.ts";

type View = "front" | "side";
const VIEWS: readonly View[] = ["front", "side"];

export class ReferenceFootage {
  readonly controls: HTMLElement;
  private readonly view = el("select", { "aria-label": "footage view" }, [el("option", { value: "front", text: "front" }), el("option", { value: "side", text: "side" })]);
  private readonly opacity = el("input", { type: "range", min: "0", max: "1", step: "0.05", "aria-label": "footage opacity" });
  private readonly input = el("input", { type: "file", accept: "video/*,image/*", "aria-label": "footage file", hidden: "" });
  private readonly note = el("span", { class: "timeline-muted" });
  private readonly layers = new Map<View, HTMLElement>();
  private readonly media = new Map<View, HTMLVideoElement | HTMLImageElement>();

  constructor(
    private readonly app: App,
    private readonly state: TimelineState,
  ) {
    for (const v of VIEWS) {
      const layer = el("div", { class: "footage", "data-view": v, hidden: "" });
      app.layout.viewportHost.append(layer);
      this.layers.set(v, layer);
    }
    this.controls = el("span", { class: "footage-controls" }, [
      el("span", { class: "timeline-muted", text: "Footage" }),
      this.view,
      button("Load…", () => this.input.click()),
      this.opacity,
      button("Clear", () => this.setClip(this.currentView, null)),
      this.note,
      this.input,
    ]);
    this.input.addEventListener("change", () => {
      const f = this.input.files?.[0];
      if (f) this.loadFile(this.currentView, f);
      this.input.value = "";
    });
    this.opacity.addEventListener("input", () => this.layout());
    this.opacity.addEventListener("change", () => {
      const clip = this.clip(this.currentView);
      if (clip) this.setClip(this.currentView, { ...clip, opacity: Number(this.opacity.value) });
    });
    this.view.addEventListener("change", () => this.layout());
    // A drag's edits change the pose only, never the footage: no DOM work on every pointer-move.
    app.store.subscribe((change) => {
      if (!change.temporary) this.layout();
    });
    app.ui.subscribe(() => this.layout());
    state.subscribe((changed) => {
      if (changed.has("playing")) this.playOrPause();
      if (changed.has("time")) this.sync();
    });
    this.layout();
  }

  private get currentView(): View {
    return this.view.value as View;
  }

  private clip(view: View): ReferenceClip | null {
    return this.app.store.doc.project.reference[view];
  }

  private setClip(view: View, clip: ReferenceClip | null): void {
    if (!clip) this.media.delete(view);
    guarded(() => this.app.store.apply(setReferenceEdit, { view, clip }));
  }

  loadFile(view: View, file: File): void {
    const url = URL.createObjectURL(file);
    const kind = file.type.startsWith("image/") ? "image" : "video";
    const m = kind === "image" ? el("img", { src: url, alt: `${view} reference` }) : el("video", { src: url, muted: "", playsinline: "", preload: "auto" });
    this.media.set(view, m);
    this.layers.get(view)!.replaceChildren(m);
    const previous = this.clip(view);
    this.setClip(view, { source: file.name, kind, opacity: previous?.opacity ?? 0.5, offset: previous?.offset ?? 0 });
    if (m instanceof HTMLVideoElement) m.addEventListener("loadedmetadata", () => this.sync(), { once: true });
  }

  /** Which layer shows where: both halves in the split view, else the one whose view the camera shows. */
  private layout(): void {
    const { camera, layout } = this.app.ui.value;
    for (const v of VIEWS) {
      const layer = this.layers.get(v)!;
      const clip = this.clip(v);
      const loaded = this.media.has(v) && clip !== null;
      const hidden = !loaded || (layout === "single" && camera !== v);
      if (layer.hidden !== hidden) layer.hidden = hidden;
      setAttr(layer, "data-half", layout === "split" ? (v === "front" ? "left" : "right") : "full");
      const live = v === this.currentView && document.activeElement === this.opacity;
      const opacity = String(live ? Number(this.opacity.value) : (clip?.opacity ?? 0.5));
      if (layer.style.opacity !== opacity) layer.style.opacity = opacity;
    }
    const clip = this.clip(this.currentView);
    const opacity = String(clip?.opacity ?? 0.5);
    if (document.activeElement !== this.opacity && this.opacity.value !== opacity) this.opacity.value = opacity;
    setText(this.note, clip ? `${clip.source}${this.media.has(this.currentView) ? "" : " (load the file again)"}` : "");
  }

  /** Playing videos drift from the clock a little; more than this and they are re-seeked (seconds). */
  private static readonly DRIFT = 0.1;

  private sync(): void {
    const { playing, time } = this.state.value;
    for (const v of VIEWS) {
      const m = this.media.get(v);
      const clip = this.clip(v);
      if (!(m instanceof HTMLVideoElement) || !clip || !(m.duration > 0)) continue;
      const want = Math.min(m.duration, Math.max(0, clip.offset + time));
      if (!playing || Math.abs(m.currentTime - want) > ReferenceFootage.DRIFT) m.currentTime = want;
    }
  }

  private playOrPause(): void {
    for (const m of this.media.values()) {
      if (!(m instanceof HTMLVideoElement)) continue;
      if (this.state.value.playing) void m.play().catch(() => undefined);
      else m.pause();
    }
    this.sync();
  }
}
