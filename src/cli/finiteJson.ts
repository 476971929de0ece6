/**
 * The last check before a response is written: every number in it is finite. JSON.stringify
 * would silently write NaN and Infinity as null; here they are a bug to fix, not output.
 */

/** The path below `value` of its first non-finite number, or null. Paths are built only on failure. */
function nonFinitePath(value: unknown): string | null {
  if (typeof value === "number") return Number.isFinite(value) ? null : "";
  if (Array.isArray(value)) {
    for (let i = 0; i < value.length; i++) {
      const p = nonFinitePath(value[i]);
      if (p !== null) return `[${i}]${p}`;
    }
  } else if (value !== null && typeof value === "object") {
    for (const key in value) {
      const p = nonFinitePath((value as Record<string, unknown>)[key]);
      if (p !== null) return `.${key}${p}`;
    }
  }
  return null;
}

export function assertFiniteJson(value: unknown, path = "response"): void {
  const p = nonFinitePath(value);
  if (p !== null) throw new Error(`internal error: ${path}${p} is not a finite number`);
}
