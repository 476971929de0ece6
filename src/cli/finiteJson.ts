/**
 * The last check before a response is written: every number in it is finite. JSON.stringify
 * would silently write NaN and Infinity as null; here they are a bug to fix, not output.
 */
export function assertFiniteJson(value: unknown, path = "response"): void {
  if (typeof value === "number") {
    if (!Number.isFinite(value)) throw new Error(`internal error: ${path} is ${value}`);
  } else if (Array.isArray(value)) {
    for (let i = 0; i < value.length; i++) assertFiniteJson(value[i], `${path}[${i}]`);
  } else if (value !== null && typeof value === "object") {
    for (const [key, v] of Object.entries(value)) assertFiniteJson(v, `${path}.${key}`);
  }
}
