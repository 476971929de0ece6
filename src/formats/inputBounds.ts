/**
 * The bounds on every input the formats and the CLI read, each checked before the work it
 * bounds starts (docs/cli.md, "Bounds on input", lists them; a test keeps the two the same).
 * Over a bound: a FieldError naming the field and the bound.
 */
import { FieldError } from "../core/fieldError.ts";

const MIB = 1024 * 1024;

export const INPUT_BOUNDS = {
  /** Bytes of one stdin (a request, a project, a BVH file); refused before it is read whole. */
  inputBytes: 64 * MIB,
  /** Bytes of one `--lines` request line (a longer line gets its error line and the batch goes on). */
  lineBytes: 16 * MIB,
  /** Nesting depth of a JSON request or document (arrays and objects). */
  jsonDepth: 64,
  /** Seconds: the time of the last key of a project. */
  duration: 3600,
  /** Frames of a BVH export written to stdout (`export --format bvh`): an hour at 240 fps, streamed. */
  bvhExportFrames: 3600 * 240 + 1,
  /** Frames of an export answered as one JSON value (`{ "project" } → { "bvh" }`) or as a .glb. */
  wholeExportFrames: 36_000,
  /** Frames of a `sample` response (each frame carries every joint and landmark). */
  sampleFrames: 18_000,
  /** Frames of a BVH file read by `import` (checked against the frame lines present, not `Frames:`). */
  bvhImportFrames: 36_000,
  /** Joints of a BVH hierarchy. */
  bvhJoints: 1024,
  /** Nesting depth of a BVH hierarchy. */
  bvhDepth: 256,
  /** Characters of a name: a BVH joint, a key id, a reference file. */
  nameLength: 256,
  /** Characters of one line of a BVH file. */
  bvhLineLength: 1 * MIB,
} as const;

/** `n` bytes in words: `64 MiB`, `512 bytes`. */
export function bytesText(n: number): string {
  return n >= MIB && n % MIB === 0 ? `${n / MIB} MiB` : `${n} bytes`;
}

/** Throws a FieldError on `field` unless `count` frames are within `limit`. */
export function assertFrameCount(count: number, limit: number, field: string, what: string): void {
  if (!(count <= limit)) throw new FieldError(field, `${what} would be ${count} frames, over the limit of ${limit} (see "Bounds on input" in docs/cli.md)`);
}

/**
 * The nesting depth of JSON text (brackets outside strings), stopping once past `limit`: a
 * linear scan that runs before JSON.parse and zod, so a hostile depth costs nothing more.
 */
export function jsonDepthOver(text: string, limit: number): boolean {
  let depth = 0;
  let inString = false;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (inString) {
      if (c === 0x5c) i++; // backslash: skip the escaped character
      else if (c === 0x22) inString = false;
    } else if (c === 0x22) inString = true;
    else if (c === 0x5b || c === 0x7b) {
      if (++depth > limit) return true;
    } else if (c === 0x5d || c === 0x7d) depth--;
  }
  return false;
}

/** Throws a FieldError on `field` when JSON `text` nests deeper than the bound. */
export function assertJsonDepth(text: string, field: string): void {
  if (jsonDepthOver(text, INPUT_BOUNDS.jsonDepth)) throw new FieldError(field, `nested deeper than ${INPUT_BOUNDS.jsonDepth} arrays or objects, the limit`);
}
