/**
 * Retiming a selection of keys — body and face alike — by one time map: a move (t + Δ) or a
 * scale about a pivot. Each moved time is snapped (to a frame, in the app). Two keys of one track
 * never share a moment: a retime that would put two keys of a track at the same time (moved onto
 * each other, or onto a key that did not move) is refused as a whole — nothing changes and the
 * error names the track and the time — so no key is lost without asking.
 */
import type { Animation } from "./animation.ts";
import type { FaceAnimation } from "./face.ts";
import { trackNames } from "./track.ts";
import { FieldError } from "../core/fieldError.ts";

/** Seconds: keys stay within an hour (the project's bound on its duration). */
export const MAX_KEY_TIME = 3600;

interface Timed {
  time: number;
}

interface Lane {
  readonly label: string;
  readonly keys: Timed[];
  readonly ids: readonly string[];
}

function lanes(animation: Animation, face: FaceAnimation | null): Lane[] {
  const out: Lane[] = trackNames.map((name) => ({ label: name, keys: animation.tracks[name].keys, ids: animation.tracks[name].keys.map((k) => k.id) }));
  if (face) {
    for (const t of face.expressions) out.push({ label: `face ${t.name}`, keys: t.keys, ids: t.keys.map((k) => k.id) });
    out.push({ label: "gaze", keys: face.gaze, ids: face.gaze.map((k) => k.id) });
  }
  return out;
}

/** The first and last time of the selected keys, or null when none of `ids` is a key. */
export function selectionSpan(animation: Animation, face: FaceAnimation | null, ids: readonly string[]): { start: number; end: number } | null {
  const wanted = new Set(ids);
  let start = Infinity;
  let end = -Infinity;
  for (const lane of lanes(animation, face)) {
    lane.keys.forEach((k, i) => {
      if (!wanted.has(lane.ids[i])) return;
      start = Math.min(start, k.time);
      end = Math.max(end, k.time);
    });
  }
  return start <= end ? { start, end } : null;
}

/** The time map of a scale by `factor` about `pivot` (seconds). */
export function scaleAbout(pivot: number, factor: number): (time: number) => number {
  if (!Number.isFinite(pivot) || !Number.isFinite(factor) || factor <= 0) throw new FieldError("scale", `expected a pivot in seconds and a factor > 0, got ${pivot}, ${factor}`);
  return (t) => pivot + (t - pivot) * factor;
}

/**
 * Retimes the keys with `ids` (body `k…` and face `f…` ids; unknown ids are ignored) to
 * `snap(map(time))`. All or nothing: throws a FieldError (field `keys`) if a new time is not in
 * 0…3600 s or two keys of one track would share a time (the message names the track, the time
 * and, given `fps`, the frame). Returns how many keys changed time.
 */
export function retimeKeys(animation: Animation, face: FaceAnimation | null, ids: readonly string[], map: (time: number) => number, snap: (time: number) => number = (t) => t, fps?: number): number {
  const wanted = new Set(ids);
  const plans: { lane: Lane; times: number[] }[] = [];
  for (const lane of lanes(animation, face)) {
    let any = false;
    const times = lane.keys.map((k, i) => {
      if (!wanted.has(lane.ids[i])) return k.time;
      any = true;
      const t = snap(map(k.time));
      if (!Number.isFinite(t) || t < -1e-9 || t > MAX_KEY_TIME) throw new FieldError("keys", `a ${lane.label} key would move to ${String(t)} s, outside 0…${MAX_KEY_TIME} s; nothing moved`);
      return Math.max(0, t);
    });
    if (!any) continue;
    const sorted = times.slice().sort((a, b) => a - b);
    for (let i = 1; i < sorted.length; i++) {
      if (sorted[i] === sorted[i - 1]) {
        const frame = fps === undefined ? "" : ` (frame ${Math.round(sorted[i] * fps)})`;
        throw new FieldError("keys", `two ${lane.label} keys would land at ${sorted[i].toFixed(3)} s${frame}; nothing moved`);
      }
    }
    plans.push({ lane, times });
  }
  let changed = 0;
  for (const { lane, times } of plans) {
    lane.keys.forEach((k, i) => {
      if (k.time !== times[i]) changed++;
      k.time = times[i];
    });
    lane.keys.sort((a, b) => a.time - b.time);
  }
  return changed;
}
