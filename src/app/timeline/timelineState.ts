/**
 * The timeline's UI state: current time, playback, play range, selection, clipboard and auto-key.
 * Saved with nothing and never undone (Theatre.js's split: document state apart from UI state).
 * A guard may hold back a change that would move the playhead or start playback (the unkeyed
 * changes question, autoKey.ts); `force` passes it.
 */
import type { FaceKeyCopy } from "../../animation/index.ts";
import type { PlayRange } from "./playRange.ts";

export interface TimelineValue {
  /** Seconds. */
  time: number;
  playing: boolean;
  loop: boolean;
  /** Playback loops within it; Home / End jump to its ends. Null: from 0 to the last key. */
  range: PlayRange | null;
  /** Ids of the selected keys: body keys (`k…`) and face keys (`f…`) together. */
  selection: readonly string[];
  /** Copied body keys, as key JSON of a project document. */
  clipboard: readonly unknown[];
  /** Copied face keys. */
  faceClipboard: readonly FaceKeyCopy[];
  /** Every edit of a part keys it at the playhead. */
  autoKey: boolean;
}

/** Answers whether a change that moves the playhead or starts playback may go ahead now. */
export type TimeGuard = (change: Partial<TimelineValue>) => boolean;

export class TimelineState {
  private current: TimelineValue = { time: 0, playing: false, loop: true, range: null, selection: [], clipboard: [], faceClipboard: [], autoKey: false };
  private readonly listeners: ((changed: ReadonlySet<keyof TimelineValue>) => void)[] = [];
  guard: TimeGuard | null = null;

  get value(): Readonly<TimelineValue> {
    return this.current;
  }

  update(change: Partial<TimelineValue>, options: { force?: boolean } = {}): void {
    const v = this.current;
    const moves = (change.time !== undefined && change.time !== v.time) || (change.playing === true && !v.playing);
    if (moves && !v.playing && !options.force && this.guard && !this.guard(change)) return;
    const changed = new Set(Object.keys(change) as (keyof TimelineValue)[]);
    this.current = { ...this.current, ...change };
    for (const l of this.listeners) l(changed);
  }

  subscribe(listener: (changed: ReadonlySet<keyof TimelineValue>) => void): void {
    this.listeners.push(listener);
  }
}
