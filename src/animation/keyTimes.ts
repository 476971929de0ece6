/**
 * Key lists kept sorted by time — the body tracks' keys and the face tracks' alike: finding the
 * key at a time, and inserting a key in order (one key per moment).
 */

/** Index of the last key at or before `time`, −1 if the first key is later. Keys are sorted. */
export function keyIndexAt(keys: readonly { readonly time: number }[], time: number): number {
  let lo = 0, hi = keys.length - 1, found = -1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (keys[mid].time <= time) {
      found = mid;
      lo = mid + 1;
    } else hi = mid - 1;
  }
  return found;
}

/** Inserts `key` in time order; a key at the same moment is replaced and returned. */
export function insertByTime<K extends { readonly time: number }>(keys: K[], key: K): K | undefined {
  const same = keys.findIndex((k) => k.time === key.time);
  if (same >= 0) return keys.splice(same, 1, key)[0];
  let i = keys.length;
  while (i > 0 && keys[i - 1].time > key.time) i--;
  keys.splice(i, 0, key);
  return undefined;
}
