/**
 * Expression names a face track may carry: the VRM 1.0 presets (VRMC_vrm expressions.preset) and
 * any custom name an avatar defines (VRM custom expressions, or the morph targets of a glTF face).
 * The default figure's own morph targets — the presets plus the non-manual shapes of ASL grammar
 * (brows, eyes, mouth morphemes) — are listed in `figureFaceShapes`.
 */
import { FieldError } from "../core/fieldError.ts";
export const vrmExpressionPresets = [
  "happy", "angry", "sad", "relaxed", "surprised",
  "aa", "ih", "ou", "ee", "oh",
  "blink", "blinkLeft", "blinkRight",
  "lookUp", "lookDown", "lookLeft", "lookRight",
  "neutral",
] as const;
export type VrmExpressionPreset = (typeof vrmExpressionPresets)[number];

/** The default figure's extra face shapes (besides the VRM presets), by these exact morph-target names. */
export const figureFaceShapes = [
  "browRaise", "browLower", "browKnit", "eyeWide", "eyeSquint",
  "mouthOpen", "mouthPress", "mouthRound", "mouthTeeth", "tongueOut", "cheekPuff",
] as const;

/** Every expression the default figure has. */
export const figureExpressions: readonly string[] = [...vrmExpressionPresets, ...figureFaceShapes];

/** Longest expression name accepted (VRM custom names are free text; this bounds them). */
export const MAX_EXPRESSION_NAME = 64;
/** Most expression tracks in one animation. */
export const MAX_EXPRESSION_TRACKS = 256;
/** Most keys on one face track. */
export const MAX_FACE_KEYS = 10000;

export function isVrmExpressionPreset(name: string): name is VrmExpressionPreset {
  return (vrmExpressionPresets as readonly string[]).includes(name);
}

/** Why `name` cannot be an expression name, or null if it can. */
export function expressionNameProblem(name: unknown): string | null {
  if (typeof name !== "string") return "expected an expression name (a string)";
  if (name.length === 0) return "expected a non-empty expression name";
  if (name.length > MAX_EXPRESSION_NAME) return `expected an expression name of at most ${MAX_EXPRESSION_NAME} characters, got ${name.length}`;
  for (let i = 0; i < name.length; i++) {
    const c = name.charCodeAt(i);
    if (c < 0x20 || c === 0x7f) return "expected an expression name without control characters";
  }
  return null;
}

export function checkExpressionName(name: unknown, field = "expression"): string {
  const problem = expressionNameProblem(name);
  if (problem) throw new FieldError(`${field}`, `${problem}`);
  return name as string;
}
