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

export class Playback {
  private lastClock = 0;
  private frame = 0;
  private keepPose = false;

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

  /** Writes the pose at the current time (an animation without keys leaves the pose alone). */
  show(): void {
    const { store } = this.app;
    if (store.inTransaction) return;
    const playable = playableProject(store.doc.project);
    if (playable.keyCount === 0) return;
    evaluate(playable.project.animation, this.state.value.time, store.doc.pose, playable.evaluator);
    store.rig.evaluate(store.doc);
    this.app.requestSync();
  }

  /** Moves the playhead without writing the animation's pose (undo/redo bring their own). */
  seekKeepingPose(time: number): void {
    this.keepPose = true;
    try {
      this.state.update({ time });
    } finally {
      this.keepPose = false;
    }
  }

  toggle(): void {
    this.state.update({ playing: !this.state.value.playing && this.duration > 0 });
  }

  private start(): void {
    const duration = this.duration;
    if (this.state.value.time >= duration) this.state.update({ time: 0 });
    this.lastClock = performance.now();
    const tick = (now: number) => {
      if (!this.state.value.playing) return;
      let time = this.state.value.time + (now - this.lastClock) / 1000;
      this.lastClock = now;
      const end = this.duration;
      if (time >= end) {
        if (this.state.value.loop && end > 0) time %= end;
        else {
          this.state.update({ time: end, playing: false });
          return;
        }
      }
      this.state.update({ time });
      this.frame = requestAnimationFrame(tick);
    };
    this.frame = requestAnimationFrame(tick);
  }
}
