/**
 * Counts calls of the transcendental (and square-root) functions of `Math` while a function runs:
 * each is replaced by a counting wrapper for the duration and restored after, also when it throws.
 * For instrumented reports only — the wrappers defeat the JIT's inlining of the math calls, so
 * nothing may be timed while they are in place.
 */
export const COUNTED_MATH = [
  "sin",
  "cos",
  "tan",
  "asin",
  "acos",
  "atan",
  "atan2",
  "sqrt",
  "hypot",
  "cbrt",
  "exp",
  "expm1",
  "log",
  "log1p",
  "log2",
  "log10",
  "pow",
  "sinh",
  "cosh",
  "tanh",
  "asinh",
  "acosh",
  "atanh",
] as const;

export type CountedMath = (typeof COUNTED_MATH)[number];
export type MathCounts = Record<CountedMath, number>;

export function zeroCounts(): MathCounts {
  return Object.fromEntries(COUNTED_MATH.map((name) => [name, 0])) as MathCounts;
}

/** Runs `fn` with every `COUNTED_MATH` function counting into `counts` (added to what it holds). */
export function countMathCalls<T>(counts: MathCounts, fn: () => T): T {
  const math = Math as unknown as Record<CountedMath, (...args: number[]) => number>;
  const originals = COUNTED_MATH.map((name) => math[name]);
  COUNTED_MATH.forEach((name, k) => {
    const original = originals[k];
    math[name] = (...args: number[]) => {
      counts[name]++;
      return original(...args);
    };
  });
  try {
    return fn();
  } finally {
    COUNTED_MATH.forEach((name, k) => (math[name] = originals[k]));
  }
}

export function totalCalls(counts: MathCounts): number {
  return COUNTED_MATH.reduce((sum, name) => sum + counts[name], 0);
}
