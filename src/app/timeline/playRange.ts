/**
 * The play range: the stretch of the timeline playback loops within, and whose ends Home and End
 * jump to. Frames on the timeline, seconds here. Without one the range is 0 to the last key.
 */
import { FieldError } from "../../core/fieldError.ts";
import { MAX_KEY_TIME } from "../../animation/index.ts";

export interface PlayRange {
  /** Seconds. */
  readonly start: number;
  readonly end: number;
}

/** The range in effect: the set one, or 0 … `duration`. */
export function effectiveRange(range: PlayRange | null, duration: number): PlayRange {
  return range ?? { start: 0, end: duration };
}

/** A range from frame numbers typed in the bar; a FieldError naming the field otherwise. */
export function rangeFromFrames(start: number, end: number, fps: number): PlayRange {
  const max = Math.round(MAX_KEY_TIME * fps);
  for (const [field, f] of [["range start", start], ["range end", end]] as const) {
    if (!Number.isInteger(f) || f < 0 || f > max) throw new FieldError(field, `expected a whole frame from 0 to ${max}, got ${String(f)}`);
  }
  if (end <= start) throw new FieldError("range end", `expected a frame after the start (${start}), got ${end}`);
  return { start: start / fps, end: end / fps };
}

/**
 * The time after `dt` seconds of playback from `time`: inside the range, looping back to its
 * start past its end (or stopping at the end without `loop`). A time outside the range starts
 * from the range's start.
 */
export function advance(time: number, dt: number, range: PlayRange, loop: boolean): { time: number; stopped: boolean } {
  const { start, end } = range;
  const length = end - start;
  if (length <= 0) return { time: start, stopped: true };
  const from = time < start || time > end ? start : time;
  const t = from + dt;
  if (t < end) return { time: t, stopped: false };
  if (!loop) return { time: end, stopped: true };
  return { time: start + ((t - start) % length), stopped: false };
}
