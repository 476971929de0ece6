/**
 * Undo and redo take the playhead back to the time at which the step was made. A snapshot's pose
 * is the pose of that moment (keyed or not), so showing it at any other time would show a pose
 * that does not belong to the playhead. The pose itself comes from the snapshot, bit-exact.
 */
import type { App } from "../app.ts";
import type { Playback } from "./playback.ts";
import type { TimelineState } from "./timelineState.ts";

export function followUndoTime(app: App, state: TimelineState, playback: Playback): void {
  const undoTimes: number[] = [];
  const redoTimes: number[] = [];
  app.store.subscribe((c) => {
    if (c.kind === "commit") {
      undoTimes.push(state.value.time);
      redoTimes.length = 0;
    } else if (c.kind === "load") {
      undoTimes.length = 0;
      redoTimes.length = 0;
    } else if (c.kind === "undo" || c.kind === "redo") {
      const t = (c.kind === "undo" ? undoTimes : redoTimes).pop();
      if (t === undefined) return;
      (c.kind === "undo" ? redoTimes : undoTimes).push(t);
      if (state.value.playing) state.update({ playing: false });
      playback.seekKeepingPose(t);
    }
  });
}
