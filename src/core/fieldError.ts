/**
 * The one error for bad input, everywhere (core, animation, formats, CLI, app): it names the
 * field it is about in `.field` and says what was wrong in `.problem`; its message is
 * `field: problem`, always one line of bounded length. Callers read `.field` and `.problem`,
 * never parse the message. It is a RangeError, so code that catches `RangeError` still catches it.
 *
 * Geometric cases (too far, singular) are not errors: the solver reports them in its status.
 */

/** Longest message a FieldError carries, characters; longer problems are cut with "…". */
export const MAX_MESSAGE_LENGTH = 400;

/** Longest excerpt of a name or value quoted in a message, characters. */
export const MAX_EXCERPT_LENGTH = 40;

/** Whitespace runs holding a line break (CR, LF, LS, PS) or a tab become one space. */
function oneLine(text: string): string {
  return /[\r\n\u2028\u2029\t]/.test(text) ? text.replace(/\s*[\r\n\u2028\u2029\t]+\s*/g, " ") : text;
}

function cut(text: string, max: number): string {
  return text.length > max ? `${text.slice(0, max - 1)}…` : text;
}

/** `text` on one line and cut to `max` characters ("…" marks a cut): for quoting input in a message. */
export function excerpt(text: string, max = MAX_EXCERPT_LENGTH): string {
  return cut(oneLine(text.length > 4 * max ? text.slice(0, 4 * max) : text), max);
}

/** A name from the input as a quoted excerpt, e.g. `"leftIndexTipp"` or `"aaaaa…"`. */
export function quoteName(name: string): string {
  return JSON.stringify(excerpt(name));
}

export class FieldError extends RangeError {
  override readonly name = "FieldError";
  /** The field the error is about, as a path: `target`, `pose.joints.leftHand.angles[1]`, `--fps`; "" for the whole input. */
  readonly field: string;
  /** What is wrong, without the field: `expected three finite numbers`. One line. */
  readonly problem: string;
  constructor(field: string, problem: string) {
    const f = excerpt(field, 120);
    const p = cut(oneLine(problem), MAX_MESSAGE_LENGTH - f.length - 2);
    super(f === "" ? p : `${f}: ${p}`);
    this.field = f;
    this.problem = p;
  }
  /** The field as a document path (the name DocumentError used). */
  get path(): string {
    return this.field;
  }
  /** The same problem with `prefix` in front of the field: `under("project")` makes `keys[0]` into `project.keys[0]`. */
  under(prefix: string): FieldError {
    return new FieldError(joinField(prefix, this.field), this.problem);
  }
}

/** `prefix` and `field` as one path: `a` + `b` → `a.b`, `a` + `[0]` → `a[0]`, either empty → the other. */
export function joinField(prefix: string, field: string): string {
  if (prefix === "") return field;
  if (field === "") return prefix;
  return field.startsWith("[") ? `${prefix}${field}` : `${prefix}.${field}`;
}

/** Whether `field` is `about` or a path below it (`about.x`, `about[0]`). */
export function isFieldOf(field: string, about: string): boolean {
  return field === about || field.startsWith(`${about}.`) || field.startsWith(`${about}[`);
}

/** Throws a FieldError unless `v` is an array of three finite numbers (the core's one vector check). */
export function assertFiniteVec3(v: ArrayLike<number> | null | undefined, field: string, what = "three finite numbers"): void {
  if (!v || v.length !== 3 || !Number.isFinite(v[0]) || !Number.isFinite(v[1]) || !Number.isFinite(v[2])) {
    throw new FieldError(field, `expected ${what}`);
  }
}

/** Throws a FieldError unless `x` is a finite number. */
export function assertFiniteNumber(x: number, field: string, what = "a finite number"): void {
  if (typeof x !== "number" || !Number.isFinite(x)) throw new FieldError(field, `expected ${what}`);
}
