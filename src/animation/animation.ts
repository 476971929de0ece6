/**
 * An animation: one time-sorted list of keys per track. Mutated in place by the functions here
 * (the app's document store wraps them in named, undoable edits); plain typed arrays inside, so
 * evaluating a frame reads it without allocating.
 */
import type { BodyModel } from "../core/bodyModel.ts";
import type { Key } from "./key.ts";
import { type TrackName, trackDofs, trackNames } from "./track.ts";
import { FieldError, quoteName } from "../core/fieldError.ts";
import { insertByTime } from "./keyTimes.ts";

export interface Track {
  readonly name: TrackName;
  /** Indices into `Pose.angles` that the track's keys hold, in their order. */
  readonly dofs: Int32Array;
  /** Sorted by time; no two at the same time. */
  readonly keys: Key[];
}

export interface Animation {
  readonly model: BodyModel;
  readonly tracks: Readonly<Record<TrackName, Track>>;
  /** Number for the next generated key id. */
  nextKeyNumber: number;
}

export function createAnimation(model: BodyModel): Animation {
  const tracks = {} as Record<TrackName, Track>;
  for (const name of trackNames) tracks[name] = { name, dofs: trackDofs(model, name), keys: [] };
  return { model, tracks, nextKeyNumber: 1 };
}

/** A fresh id, unique in the animation. */
export function newKeyId(animation: Animation): string {
  for (;;) {
    const id = `k${animation.nextKeyNumber++}`;
    if (!findKey(animation, id)) return id;
  }
}

/** The time of the last key, seconds (0 for an empty animation). */
export function animationDuration(animation: Animation): number {
  let end = 0;
  for (const name of trackNames) {
    const keys = animation.tracks[name].keys;
    if (keys.length > 0) end = Math.max(end, keys[keys.length - 1].time);
  }
  return end;
}

/** Every key, track by track, each track in time order. */
export function allKeys(animation: Animation): Key[] {
  return trackNames.flatMap((name) => animation.tracks[name].keys);
}

export function findKey(animation: Animation, id: string): Key | undefined {
  for (const name of trackNames) {
    const key = animation.tracks[name].keys.find((k) => k.id === id);
    if (key) return key;
  }
  return undefined;
}

/**
 * Adds `key` to its track in time order. A key already at that time on the track is replaced
 * (keying the same moment again updates it); the replaced key is returned.
 */
export function insertKey(animation: Animation, key: Key): Key | undefined {
  const track = animation.tracks[key.track];
  if (key.angles.length !== track.dofs.length) {
    throw new FieldError(`key ${key.id}`, `expected ${track.dofs.length} angles for ${key.track}, got ${key.angles.length}`);
  }
  if (findKey(animation, key.id)) throw new FieldError(`key ${key.id}`, "id already used");
  return insertByTime(track.keys, key);
}

/** Removes the key with `id`; returns it, or undefined if there is none. */
export function removeKey(animation: Animation, id: string): Key | undefined {
  for (const name of trackNames) {
    const keys = animation.tracks[name].keys;
    const i = keys.findIndex((k) => k.id === id);
    if (i >= 0) return keys.splice(i, 1)[0];
  }
  return undefined;
}

/**
 * Moves a key to `time`. Moving onto another key of the same track replaces that one (returned),
 * as keying there would.
 */
export function retimeKey(animation: Animation, id: string, time: number): Key | undefined {
  if (!Number.isFinite(time) || time < 0) throw new FieldError("time", `expected seconds ≥ 0, got ${String(time)}`);
  const key = removeKey(animation, id);
  if (!key) throw new FieldError("key", `no key with id ${quoteName(id)}`);
  key.time = time;
  return insertKey(animation, key);
}
