/**
 * The timeline's keys, from anywhere on the page (not only with the timeline focused), added to
 * the app's shortcut table so the help overlay lists them: Space plays or pauses, ← / → step one
 * frame, Home / End jump to the play range's ends (without a range: the start / the last key),
 * I or K keys the chosen part.
 */
import type { App } from "../app.ts";
import type { Shortcut } from "../ui/shortcuts.ts";
import type { Playback } from "./playback.ts";
import { playableProject } from "./playableProject.ts";
import type { TimelinePanel } from "./timelinePanel.ts";
import type { TimelineState } from "./timelineState.ts";
import { snapToFrame } from "./timelineEdits.ts";

const bare = (e: KeyboardEvent) => !e.ctrlKey && !e.metaKey && !e.altKey;
/** A focused slider or field keeps its arrow, Home and End keys. */
const notInControl = (e: KeyboardEvent) => !(e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement);

export function addTimelineShortcuts(app: App, state: TimelineState, playback: Playback, panel: TimelinePanel): Shortcut[] {
  const fps = () => playableProject(app.store.doc.project).project.fps;
  const seek = (time: number) => {
    if (app.pointer.dragging) return;
    state.update({ time: Math.max(0, time), playing: false });
  };
  const step = (frames: number) => seek(snapToFrame(state.value.time, fps()) + frames / fps());
  const key = (e: KeyboardEvent, name: string) => bare(e) && notInControl(e) && e.key === name;
  const added: Shortcut[] = [
    { keys: "Space", description: "Play / pause (from anywhere)", match: (e) => bare(e) && e.key === " ", run: () => playback.toggle() },
    { keys: "←", description: "Step one frame back", match: (e) => key(e, "ArrowLeft"), run: () => step(-1) },
    { keys: "→", description: "Step one frame forward", match: (e) => key(e, "ArrowRight"), run: () => step(1) },
    { keys: "Home", description: "Jump to the play range's start (no range: the start)", match: (e) => key(e, "Home"), run: () => seek(playback.range.start) },
    { keys: "End", description: "Jump to the play range's end (no range: the last key)", match: (e) => key(e, "End"), run: () => seek(playback.range.end) },
    { keys: "I or K", description: "Key the part chosen in the timeline bar at the playhead", match: (e) => bare(e) && !e.shiftKey && (e.key.toLowerCase() === "i" || e.key.toLowerCase() === "k"), run: () => panel.keySelected() },
  ];
  app.shortcuts.push(...added);
  return added;
}
