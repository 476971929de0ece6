/**
 * Errors in JSON documents, named by the exact field path and what was expected there, e.g.
 * `pose.joints.leftUpperArm.angles: expected 3 numbers (swingForward, swingUp, twist), got 2`.
 * Every document parser in `src/formats` reports through this, so the CLI, the app's file loader
 * and the tests all see one shape of message.
 */
import type { z } from "zod";

export class DocumentError extends Error {
  override readonly name = "DocumentError";
  /** The field the error is about, e.g. `pose.joints.leftHand.angles[1]`. */
  readonly path: string;
  constructor(path: string, problem: string) {
    super(`${path}: ${problem}`);
    this.path = path;
  }
}

/** `base` extended by a zod issue path: keys as `.key`, indices as `[i]`. */
export function fieldPath(base: string, path: readonly PropertyKey[]): string {
  let out = base;
  for (const key of path) {
    if (typeof key === "number") out += `[${key}]`;
    else out += out === "" ? String(key) : `.${String(key)}`;
  }
  return out;
}

/** A short description of a received value for an error message. */
export function describeValue(value: unknown): string {
  if (value === undefined) return "nothing (the field is missing)";
  if (value === null) return "null";
  if (typeof value === "string") return JSON.stringify(value.length > 40 ? `${value.slice(0, 40)}…` : value);
  if (typeof value === "number" || typeof value === "boolean") return String(value);
  if (Array.isArray(value)) return `an array of ${value.length}`;
  return `a ${typeof value}`;
}

function valueAt(root: unknown, path: readonly PropertyKey[]): unknown {
  let v = root;
  for (const key of path) {
    if (v === null || typeof v !== "object") return undefined;
    v = (v as Record<PropertyKey, unknown>)[key];
  }
  return v;
}

/**
 * The first zod issue as a DocumentError. Schema messages starting with "expected" (and not
 * already saying what they got) get what was received appended — for a wrong-length array its
 * length — so schemas state only the expectation.
 */
export function documentErrorFromZod(error: z.ZodError, input: unknown, base: string): DocumentError {
  const issue = error.issues[0];
  const path = fieldPath(base, issue.path);
  let message = issue.message;
  if (message.startsWith("expected") && !message.includes(", got ")) {
    const received = valueAt(input, issue.path);
    const lengthIssue = (issue.code === "too_small" || issue.code === "too_big") && Array.isArray(received);
    message += `, got ${lengthIssue ? String((received as unknown[]).length) : describeValue(received)}`;
  }
  return new DocumentError(path || base, message);
}

/** Validates `input` against `schema`, throwing a DocumentError for the first problem. */
export function parseDocument<S extends z.ZodType>(schema: S, input: unknown, base: string): z.output<S> {
  const result = schema.safeParse(input);
  if (!result.success) throw documentErrorFromZod(result.error, input, base);
  return result.data;
}

function editDistance(a: string, b: string): number {
  let row = Array.from({ length: b.length + 1 }, (_, j) => j);
  for (let i = 1; i <= a.length; i++) {
    const next = [i];
    for (let j = 1; j <= b.length; j++) {
      next[j] = Math.min(row[j] + 1, next[j - 1] + 1, row[j - 1] + (a[i - 1] === b[j - 1] ? 0 : 1));
    }
    row = next;
  }
  return row[b.length];
}

/** ` (did you mean "x"?)` for the closest of `names` to a misspelt `name`, or "" if none is close. */
export function suggestName(name: string, names: Iterable<string>): string {
  const lower = name.toLowerCase();
  let best = "";
  let bestDistance = Infinity;
  for (const candidate of names) {
    const d = candidate.toLowerCase() === lower ? 0 : editDistance(lower, candidate.toLowerCase());
    if (d < bestDistance) {
      bestDistance = d;
      best = candidate;
    }
  }
  return bestDistance <= Math.max(2, Math.floor(name.length / 4)) ? ` (did you mean "${best}"?)` : "";
}
