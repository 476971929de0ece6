/** The onion skins' frame offsets as typed: "−2 −1 +1 +2" (spaces or commas; − or -). */
import { FieldError } from "../../core/fieldError.ts";

/** At most this many ghosts, each at most this many frames away. */
export const MAX_ONION_SKINS = 8;
export const MAX_ONION_OFFSET = 120;

/** "−2 −1 +1 +2" → [-2, -1, 1, 2], sorted, duplicates dropped. Throws a FieldError naming the field. */
export function parseOnionOffsets(text: string, field = "onion skin offsets"): number[] {
  if (text.length > 1000) throw new FieldError(field, `at most 1000 characters, got ${text.length}`);
  const parts = text.replace(/[−–]/g, "-").split(/[\s,]+/).filter((p) => p !== "");
  if (parts.length === 0) throw new FieldError(field, "expected frame offsets such as -2 -1 1 2");
  if (parts.length > MAX_ONION_SKINS) throw new FieldError(field, `at most ${MAX_ONION_SKINS} offsets, got ${parts.length}`);
  const out: number[] = [];
  for (const p of parts) {
    const n = Number(p);
    if (!/^[+-]?\d+$/.test(p) || n === 0 || Math.abs(n) > MAX_ONION_OFFSET) throw new FieldError(field, `"${p}" is not a whole number of frames from −${MAX_ONION_OFFSET} to ${MAX_ONION_OFFSET}, other than 0`);
    if (!out.includes(n)) out.push(n);
  }
  return out.sort((a, b) => a - b);
}
