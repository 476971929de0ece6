/**
 * Auto-key and unkeyed changes. A part (a track: torso, an arm, a hand) is *changed* when an edit
 * of the pose changed it since the animation was last shown, it has keys, and the pose on screen
 * differs from what its keys give at the playhead (so a timeline edit that changes keys under the
 * pose — a marker, a paste — does not count as the user's change); the timeline marks
 * such a part's lane. Moving the playhead or starting playback would overwrite it, so that asks
 * first: Key (key the changed parts at the playhead, then go on), Discard (go on, the change is
 * dropped) or Cancel (stay). With auto-key on, every edit of a part keys the parts it changed at
 * the playhead, as its own undo step right after the edit ("Auto-key").
 */
import { type TrackName, evaluate, trackNames } from "../../animation/index.ts";
import { type Pose, clonePose, copyPose } from "../../core/pose.ts";
import type { App } from "../app.ts";
import { askUser } from "../ui/confirmDialog.ts";
import { guarded } from "../ui/statusBar.ts";
import { playableProject } from "./playableProject.ts";
import type { Playback } from "./playback.ts";
import { keyTracksEdit } from "./selectionEdits.ts";
import type { TimelineState, TimelineValue } from "./timelineState.ts";

const ANGLE_TOLERANCE = 1e-9; // rad: the shown pose is evaluated exactly; any edit moves more
/** The edits that key parts at the playhead (their labels). */
const KEYING_EDITS = new Set(["Add key", "Key changed parts", "Auto-key"]);
const TRACK_WORDS: Record<TrackName, string> = { torso: "torso + head", leftArm: "left arm", rightArm: "right arm", leftHand: "left hand", rightHand: "right hand" };

/** The tracks of `tracks` on which `a` and `b` differ (the torso includes the root placement). */
export function differingTracks(app: App, a: Pose, b: Pose, tracks: readonly TrackName[]): TrackName[] {
  const { project } = playableProject(app.store.doc.project);
  return tracks.filter((t) => {
    const dofs = project.animation.tracks[t].dofs;
    for (let i = 0; i < dofs.length; i++) if (Math.abs(a.angles[dofs[i]] - b.angles[dofs[i]]) > ANGLE_TOLERANCE) return true;
    if (t !== "torso") return false;
    for (let i = 0; i < 3; i++) if (Math.abs(a.rootPosition[i] - b.rootPosition[i]) > ANGLE_TOLERANCE) return true;
    for (let i = 0; i < 4; i++) if (Math.abs(a.rootRotation[i] - b.rootRotation[i]) > ANGLE_TOLERANCE) return true;
    return false;
  });
}

export class AutoKey {
  private readonly scratch: Pose;
  /** The pose after the last change that was not a pose edit (what an edit is compared with). */
  private readonly before: Pose;
  private asking = false;
  /** Parts edited since the animation's pose was last shown. */
  private readonly edited = new Set<TrackName>();
  private readonly listeners: ((changed: readonly TrackName[]) => void)[] = [];
  private shown: readonly TrackName[] = [];

  constructor(
    private readonly app: App,
    private readonly state: TimelineState,
    playback: Playback,
  ) {
    this.scratch = clonePose(app.store.doc.pose);
    this.before = clonePose(app.store.doc.pose);
    state.guard = (change) => this.allow(change);
    app.store.subscribe((c) => {
      if (c.temporary) return;
      if (c.kind === "load" || c.label.startsWith("Open")) this.edited.clear();
      else if (c.kind === "commit") {
        const touched = differingTracks(app, app.store.doc.pose, this.before, trackNames);
        for (const t of touched) this.edited.add(t);
        // A part keyed at the playhead holds the user's pose in its key: what playback shows of
        // it may still differ (the elevation avoidance picks when the keyed one is in the body),
        // which is not an unkeyed change.
        if (KEYING_EDITS.has(c.label)) for (const t of [...this.edited]) if (this.keyedAtPlayhead(t)) this.edited.delete(t);
        // After the edit's own notice has reached every listener: one undo step of its own.
        if (touched.length > 0 && state.value.autoKey) queueMicrotask(() => this.keyAt(touched, state.value.time, "auto"));
      }
      copyPose(this.before, app.store.doc.pose);
      this.refresh();
    });
    playback.onShow(() => {
      copyPose(this.before, app.store.doc.pose);
      this.edited.clear();
    });
    // Playback's listener (registered first) has shown the new time's pose by now.
    state.subscribe(() => {
      copyPose(this.before, app.store.doc.pose);
      this.refresh();
    });
  }

  private keyedAtPlayhead(track: TrackName): boolean {
    const { project } = playableProject(this.app.store.doc.project);
    const half = 0.5 / project.fps, time = this.state.value.time;
    return project.animation.tracks[track].keys.some((k) => Math.abs(k.time - time) < half);
  }

  /** The parts edited since the animation was shown whose pose differs from their keys at the playhead. */
  changedTracks(): TrackName[] {
    const { store } = this.app;
    if (store.inTransaction || this.state.value.playing) return [];
    const playable = playableProject(store.doc.project);
    if (playable.keyCount === 0) return [];
    const keyed = trackNames.filter((t) => this.edited.has(t) && playable.project.animation.tracks[t].keys.length > 0);
    if (keyed.length === 0) return [];
    copyPose(this.scratch, store.doc.pose);
    evaluate(playable.project.animation, this.state.value.time, this.scratch, playable.evaluator);
    return differingTracks(this.app, store.doc.pose, this.scratch, keyed);
  }

  /** Called with the changed parts whenever they may have changed. */
  onChange(listener: (changed: readonly TrackName[]) => void): void {
    this.listeners.push(listener);
  }

  toggle(): void {
    this.state.update({ autoKey: !this.state.value.autoKey });
  }

  private refresh(): void {
    const changed = this.changedTracks();
    if (changed.join() === this.shown.join()) return;
    this.shown = changed;
    for (const l of this.listeners) l(changed);
  }

  private keyAt(tracks: readonly TrackName[], time: number, why: "auto" | "asked"): void {
    guarded(() => {
      const tx = this.app.store.begin(why === "auto" ? "Auto-key" : "Key changed parts");
      try {
        tx.apply(keyTracksEdit, { tracks, time });
      } catch (e) {
        tx.discard();
        throw e;
      }
      tx.commit();
    });
  }

  /** The state's guard: lets a playhead move through unless it would drop unkeyed changes. */
  private allow(change: Partial<TimelineValue>): boolean {
    if (this.asking) return false;
    const changed = this.changedTracks();
    if (changed.length === 0) return true;
    this.asking = true;
    const names = changed.map((t) => TRACK_WORDS[t]).join(", ");
    void askUser(this.app.layout.overlays, "Unkeyed changes", `The ${names} ${changed.length > 1 ? "were" : "was"} changed since ${changed.length > 1 ? "their keys" : "its key"}. Moving the playhead shows the keyed pose instead.`, [
      { id: "key", label: "Key, then go on" },
      { id: "discard", label: "Discard changes" },
    ]).then((answer) => {
      this.asking = false;
      if (answer === "cancel") return;
      if (answer === "key") this.keyAt(changed, this.state.value.time, "asked");
      this.state.update(change, { force: true });
    });
    return false;
  }
}
