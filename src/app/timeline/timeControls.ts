/**
 * The bar's time fields: the frame field (type a frame number to jump there) and the play range
 * (start and end frames: playback loops within it, Home / End jump to its ends; Clear goes back
 * to 0 … the last key). UI state only: not saved, not undone.
 */
import type { App } from "../app.ts";
import { button, el } from "../ui/dom.ts";
import { guarded } from "../ui/statusBar.ts";
import { FieldError } from "../../core/fieldError.ts";
import { MAX_KEY_TIME } from "../../animation/index.ts";
import type { Playback } from "./playback.ts";
import { playableProject } from "./playableProject.ts";
import { rangeFromFrames } from "./playRange.ts";
import type { TimelineState } from "./timelineState.ts";

const frameInput = (label: string) => el("input", { type: "number", min: "0", step: "1", "aria-label": label, class: "frame-field" });

export class TimeControls {
  readonly element: HTMLElement;
  private readonly frame = frameInput("frame");
  private readonly start = frameInput("range start");
  private readonly end = frameInput("range end");

  constructor(
    private readonly app: App,
    private readonly state: TimelineState,
    private readonly playback: Playback,
  ) {
    this.frame.title = "Type a frame number to jump there";
    this.start.title = "Play range start (frame): playback loops within the range; Home jumps here";
    this.end.title = "Play range end (frame); End jumps here";
    this.frame.addEventListener("change", () => guarded(() => this.jump()));
    for (const f of [this.start, this.end]) f.addEventListener("change", () => guarded(() => this.setRange()));
    const clear = button("Clear", () => state.update({ range: null }), { "aria-label": "clear range", title: "Play range back to 0 … the last key" });
    this.element = el("span", { class: "time-controls" }, [el("label", {}, ["frame ", this.frame]), el("label", { title: this.start.title }, ["range ", this.start]), el("label", {}, ["– ", this.end]), clear]);
    state.subscribe(() => this.sync());
    app.store.subscribe((c) => {
      if (!c.temporary) this.sync();
    });
    this.sync();
  }

  private get fps(): number {
    return playableProject(this.app.store.doc.project).project.fps;
  }

  private jump(): void {
    const f = Number(this.frame.value);
    const max = Math.round(MAX_KEY_TIME * this.fps);
    if (this.frame.value.trim() === "" || !Number.isInteger(f) || f < 0 || f > max) {
      this.sync(true);
      throw new FieldError("frame", `expected a whole frame from 0 to ${max}, got ${this.frame.value}`);
    }
    this.state.update({ time: f / this.fps, playing: false });
    this.sync(true);
  }

  private setRange(): void {
    const fps = this.fps;
    const r = this.playback.range;
    const start = this.start.value.trim() === "" ? Math.round(r.start * fps) : Number(this.start.value);
    const end = this.end.value.trim() === "" ? Math.round(r.end * fps) : Number(this.end.value);
    try {
      this.state.update({ range: rangeFromFrames(start, end, fps) });
    } finally {
      this.sync(true);
    }
  }

  /** Shows the current frame and range (not over a field being typed in, unless `force`). */
  private sync(force = false): void {
    const fps = this.fps;
    const r = this.playback.range;
    const set = (f: HTMLInputElement, v: number) => {
      if (force || document.activeElement !== f) f.value = String(v);
    };
    set(this.frame, Math.round(this.state.value.time * fps));
    set(this.start, Math.round(r.start * fps));
    set(this.end, Math.round(r.end * fps));
    this.element.dataset.range = this.state.value.range ? "set" : "keys";
  }
}
