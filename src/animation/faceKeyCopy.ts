/**
 * Copying and pasting face keys: a copy is plain data (the track — an expression name or the
 * gaze —, the time, the weight or the gaze target as its spec, the segment settings), so it can
 * sit in a clipboard while the project changes. Pasting puts copies at `time + (key − start)`;
 * a pasted key on a moment that already has a key on its track replaces it (as keying does).
 */
import type { BodyModel } from "../core/bodyModel.ts";
import { type FaceAnimation, type FaceInterpolation, type GazeTargetSpec, createGazeTarget, gazeTargetSpec, keyExpression, keyGaze } from "./face.ts";

export type FaceKeyCopy =
  | { readonly track: "expression"; readonly expression: string; readonly time: number; readonly weight: number; readonly interpolation: FaceInterpolation }
  | { readonly track: "gaze"; readonly time: number; readonly target: GazeTargetSpec; readonly interpolation: FaceInterpolation };

/** Copies of the face keys with `ids` (others ignored), in track order. */
export function copyFaceKeys(face: FaceAnimation, ids: readonly string[]): FaceKeyCopy[] {
  const wanted = new Set(ids);
  const out: FaceKeyCopy[] = [];
  for (const t of face.expressions) {
    for (const k of t.keys) if (wanted.has(k.id)) out.push({ track: "expression", expression: t.name, time: k.time, weight: k.weight, interpolation: { ...k.interpolation } });
  }
  for (const k of face.gaze) if (wanted.has(k.id)) out.push({ track: "gaze", time: k.time, target: gazeTargetSpec(k.target), interpolation: { ...k.interpolation } });
  return out;
}

/**
 * Pastes `copies` with the moment `start` (default: the earliest copy) at `time`; each new time
 * goes through `snap`. Returns the new keys' ids.
 */
export function pasteFaceKeys(model: BodyModel, face: FaceAnimation, copies: readonly FaceKeyCopy[], time: number, snap: (t: number) => number = (t) => t, start = Math.min(...copies.map((c) => c.time))): string[] {
  const ids: string[] = [];
  for (const c of copies) {
    const at = snap(time + c.time - start);
    const { key } =
      c.track === "expression"
        ? keyExpression(face, { expression: c.expression, time: at, weight: c.weight, interpolation: c.interpolation })
        : keyGaze(face, { time: at, target: createGazeTarget(model, c.target), interpolation: c.interpolation });
    ids.push(key.id);
  }
  return ids;
}
