/**
 * Shows the animation at the timeline's time: the evaluated pose goes into the document's live
 * pose (like a scrub in any animation tool, this is not an edit and not undoable; keying it is),
 * and playback advances the time at the real rate from the clock, looping or stopping at the end.
 */
import { evaluate } from "../../animation/index.ts";
import { projectDuration } from "../../formats/sampleProject.ts";
import type { App } from "../app.ts";
import { playableProject } from "./playableProject.ts";
import type { TimelineState } from "./timelineState.ts";
import { advance, effectiveRange, type PlayRange } from "./playRange.ts";
import { snapToFrame } from "./timelineEdits.ts";

export class Playback {
  private lastClock = 0;
  private frame = 0;
  private keepPose = false;
  private readonly shownListeners: (() => void)[] = [];

  constructor(
    private readonly app: App,
    private readonly state: TimelineState,
  ) {
    state.subscribe((changed) => {
      if (changed.has("time") && !this.keepPose) this.show();
      if (changed.has("playing")) {
        if (state.value.playing) this.start();
        else cancelAnimationFrame(this.frame);
      }
    });
  }

  /** Seconds of the last key (body or face). */
  get duration(): number {
    return projectDuration(playableProject(this.app.store.doc.project).project);
  }

  /** The play range in effect: the one set in the bar, or 0 to the last key. */
  get range(): PlayRange {
    return effectiveRange(this.state.value.range, this.duration);
  }

  /** Called after the animation's pose has been written into the document (not an edit). */
  onShow(listener: () => void): void {
    this.shownListeners.push(listener);
  }

  /** Writes the pose at the current time (an animation without keys leaves the pose alone). */
  show(): void {
    const { store } = this.app;
    if (store.inTransaction) return;
    const playable = playableProject(store.doc.project);
    if (playable.keyCount === 0) return;
    evaluate(playable.project.animation, this.state.value.time, store.doc.pose, playable.evaluator);
    store.rig.evaluate(store.doc);
    this.app.requestSync();
    for (const l of this.shownListeners) l();
  }

  /** Moves the playhead without writing the animation's pose (undo/redo bring their own). */
  seekKeepingPose(time: number): void {
    this.keepPose = true;
    try {
      this.state.update({ time }, { force: true }); // nothing is overwritten
    } finally {
      this.keepPose = false;
    }
  }

  /** Plays, or pauses on the nearest frame (keys sit on frames, so a key made there is what shows). */
  toggle(): void {
    if (this.state.value.playing) {
      const fps = playableProject(this.app.store.doc.project).project.fps;
      this.state.update({ playing: false, time: snapToFrame(this.state.value.time, fps) });
    } else this.state.update({ playing: this.duration > 0 });
  }

  private start(): void {
    const { start, end } = this.range;
    const t = this.state.value.time;
    if (t < start || t >= end) this.state.update({ time: start });
    this.lastClock = performance.now();
    const tick = (now: number) => {
      if (!this.state.value.playing) return;
      const step = advance(this.state.value.time, (now - this.lastClock) / 1000, this.range, this.state.value.loop);
      this.lastClock = now;
      if (step.stopped) {
        this.state.update({ time: step.time, playing: false });
        return;
      }
      this.state.update({ time: step.time });
      this.frame = requestAnimationFrame(tick);
    };
    this.frame = requestAnimationFrame(tick);
  }
}
