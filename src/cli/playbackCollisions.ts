/**
 * Whether playback (`sample`, `export`) keeps the arms and hands outside the body: the request
 * field `"collisions"` and the flag `--collisions`, `"avoid"` (the default, as in the app) or
 * `"ignore"` (every frame at its keyed elevation, into the body or not). docs/collision.md.
 */
import { z } from "zod";
import { quoteName } from "../core/fieldError.ts";
import type { EvaluatorOptions } from "../animation/index.ts";
import { RequestError } from "./requestError.ts";

const MODES = ["avoid", "ignore"] as const;
export type PlaybackCollisions = (typeof MODES)[number];

export const playbackCollisionsField = z.enum(MODES, { error: 'expected "avoid" or "ignore"' }).optional();

/** The `--collisions` flag's value, checked: a one-line error naming the flag for anything else. */
export function playbackCollisionsOption(text: string | undefined): PlaybackCollisions | undefined {
  if (text === undefined) return undefined;
  if (!(MODES as readonly string[]).includes(text)) throw new RequestError("--collisions", `expected avoid or ignore, got ${quoteName(text)}`);
  return text as PlaybackCollisions;
}

/** The evaluator options for a request's `collisions` (default: the evaluator's, avoidance on). */
export function playbackOptions(collisions: PlaybackCollisions | undefined): EvaluatorOptions {
  return collisions === undefined ? {} : { collisions };
}
