/**
 * Errors in JSON documents, named by the exact field path and what was expected there, e.g.
 * `pose.joints.leftUpperArm.angles: expected 3 numbers (swingForward, swingUp, twist), got 2`.
 * Every document parser in `src/formats` reports through this, so the CLI, the app's file loader
 * and the tests all see one shape of message.
 */
import type { z } from "zod";
import { FieldError, quoteName } from "../core/fieldError.ts";

/**
 * The error of a bad document: the core's FieldError under the name the formats have always
 * used (one class, so `instanceof DocumentError`, `instanceof RequestError` and
 * `instanceof FieldError` are the same test). `.path` is `.field`.
 */
export const DocumentError = FieldError;
export type DocumentError = FieldError;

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
  if (typeof value === "string") return quoteName(value);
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

const TYPE_WORDS: Readonly<Record<string, string>> = {
  number: "a number", int: "a whole number", nan: "a number", string: "a string", boolean: "true or false",
  array: "an array", object: "an object", null: "null", bigint: "a number",
};

/** Zod's own messages, in our words: used for any issue whose schema gave no message of its own. */
function ownWords(issue: z.core.$ZodRawIssue): string {
  switch (issue.code) {
    case "invalid_type":
      return `expected ${TYPE_WORDS[issue.expected] ?? `a value of type ${issue.expected}`}`;
    case "too_small":
      return issue.origin === "array" ? `expected at least ${String(issue.minimum)} items` : issue.origin === "string" ? `expected at least ${String(issue.minimum)} characters` : `expected ${issue.inclusive === false ? "more than" : "at least"} ${String(issue.minimum)}`;
    case "too_big":
      return issue.origin === "array" ? `expected at most ${String(issue.maximum)} items` : issue.origin === "string" ? `expected at most ${String(issue.maximum)} characters` : `expected ${issue.inclusive === false ? "less than" : "at most"} ${String(issue.maximum)}`;
    case "invalid_value":
      return `expected ${issue.values.map((v) => JSON.stringify(v)).join(" or ")}`;
    case "not_multiple_of":
      return issue.divisor === 1 ? "expected a whole number" : `expected a multiple of ${String(issue.divisor)}`;
    case "unrecognized_keys":
      return `unknown field ${quoteName(issue.keys[0] ?? "")}`;
    case "invalid_format":
      return `expected ${issue.format}`;
    default:
      return "expected a different value";
  }
}

/**
 * The first zod issue as a DocumentError. Schema messages starting with "expected" (and not
 * already saying what they got) get what was received appended — for a wrong-length array its
 * length — so schemas state only the expectation. An issue at the very top (an unknown key of
 * the document itself) is about `fallback` (`project: unknown field "foo"`, not `: unknown field`).
 */
export function documentErrorFromZod(error: z.ZodError, input: unknown, base: string, fallback = "document"): DocumentError {
  const issue = error.issues[0];
  const path = fieldPath(base, issue.path);
  let message = issue.message;
  if (message.startsWith("expected") && !message.includes(", got ")) {
    const received = valueAt(input, issue.path);
    const lengthIssue = (issue.code === "too_small" || issue.code === "too_big") && Array.isArray(received);
    message += `, got ${lengthIssue ? String((received as unknown[]).length) : describeValue(received)}`;
  }
  return new FieldError(path || fallback, message);
}

/** Validates `input` against `schema`, throwing a DocumentError for the first problem. */
export function parseDocument<S extends z.ZodType>(schema: S, input: unknown, base: string, fallback = "document"): z.output<S> {
  const result = schema.safeParse(input, { error: ownWords });
  if (!result.success) throw documentErrorFromZod(result.error, input, base, fallback);
  return result.data;
}

/** Names longer than this get no suggestion (no known name is that long). */
const MAX_SUGGESTED_LENGTH = 64;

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
  if (name.length > MAX_SUGGESTED_LENGTH) return "";
  const lower = name.toLowerCase();
  const limit = Math.max(2, Math.floor(name.length / 4));
  let best = "";
  let bestDistance = Infinity;
  for (const candidate of names) {
    // The distance is at least the difference in length: skip the quadratic step when that is too far.
    if (Math.abs(candidate.length - name.length) > limit) continue;
    const d = candidate.toLowerCase() === lower ? 0 : editDistance(lower, candidate.toLowerCase());
    if (d < bestDistance) {
      bestDistance = d;
      best = candidate;
    }
  }
  return bestDistance <= limit ? ` (did you mean "${best}"?)` : "";
}
