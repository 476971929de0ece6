/**
 * The timeline's UI state: current time, playback, selection and clipboard. Saved with nothing
 * and never undone (Theatre.js's split: document state apart from UI state).
 */
export interface TimelineValue {
  /** Seconds. */
  time: number;
  playing: boolean;
  loop: boolean;
  /** Ids of the selected keys. */
  selection: readonly string[];
  /** Copied keys, as key JSON of a project document. */
  clipboard: readonly unknown[];
}

export class TimelineState {
  private current: TimelineValue = { time: 0, playing: false, loop: true, selection: [], clipboard: [] };
  private readonly listeners: ((changed: ReadonlySet<keyof TimelineValue>) => void)[] = [];

  get value(): Readonly<TimelineValue> {
    return this.current;
  }

  update(change: Partial<TimelineValue>): void {
    const changed = new Set(Object.keys(change) as (keyof TimelineValue)[]);
    this.current = { ...this.current, ...change };
    for (const l of this.listeners) l(changed);
  }

  subscribe(listener: (changed: ReadonlySet<keyof TimelineValue>) => void): void {
    this.listeners.push(listener);
  }
}
