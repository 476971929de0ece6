/**
 * Where both arms are pinned to each other's hands: the times at which each arm's keys around
 * it pin its articulator to the other hand (as `handContactAt` sees them: a segment counts from
 * its first key's time up to — not including — the next key's when either of its two keys is on
 * the other hand; before the first key and from the last on, that key alone). Keys at the same
 * time pinning each hand to the other are refused by the project parser; overlapping segments —
 * a hand-over, the right hand on the left palm at one key and the left on the right palm at the
 * next — are allowed, and the evaluator breaks the cycle the same way at every frame
 * (`evaluate`: the right arm by its keyed angles first, then the left arm onto it, then the right
 * arm onto the left as placed, so the right arm's contact holds exactly and the left arm's is
 * solved onto the right hand's keyed placement).
 */
import type { Animation } from "./animation.ts";
import type { Key } from "./key.ts";

export interface HandContactOverlap {
  /** Seconds; `from` may be −Infinity (before the first keys) and `to` Infinity (after the last). */
  readonly from: number;
  readonly to: number;
}

function onHand(k: Key | undefined): boolean {
  return k?.arm?.contact?.hand !== undefined;
}

/** The half-open intervals [from, to) in which a sorted arm track's keys pin it to the other hand. */
export function handContactIntervals(keys: readonly Key[]): HandContactOverlap[] {
  const out: HandContactOverlap[] = [];
  if (keys.length === 0) return out;
  const push = (from: number, to: number) => {
    const last = out[out.length - 1];
    if (last && last.to === from) out[out.length - 1] = { from: last.from, to };
    else out.push({ from, to });
  };
  if (onHand(keys[0])) push(-Infinity, keys[0].time);
  for (let i = 0; i < keys.length; i++) {
    const next = keys[i + 1];
    if (onHand(keys[i]) || onHand(next)) push(keys[i].time, next ? next.time : Infinity);
  }
  return out;
}

/** The intervals in which both arms are pinned to each other's hands (empty: never). */
export function handContactOverlaps(animation: Animation): HandContactOverlap[] {
  const left = handContactIntervals(animation.tracks.leftArm.keys);
  const right = handContactIntervals(animation.tracks.rightArm.keys);
  const out: HandContactOverlap[] = [];
  for (const a of left) {
    for (const b of right) {
      const from = Math.max(a.from, b.from), to = Math.min(a.to, b.to);
      if (from < to) out.push({ from, to });
    }
  }
  return out.sort((a, b) => a.from - b.from);
}
