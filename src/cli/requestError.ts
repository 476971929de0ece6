/**
 * Bad input to a CLI command: the core's FieldError (`.field`, `.problem`), under the name the
 * CLI has always used. `main` turns it into exit code 2 and one line on stderr (or an
 * `{ "error" }` line with `--lines`); anything else a handler throws is a bug and exits with 1.
 */
import { FieldError, isFieldOf } from "../core/fieldError.ts";

export const RequestError = FieldError;
export type RequestError = FieldError;

/**
 * Runs `fn`, passing its FieldErrors on as bad input about `field` (or about the field they
 * name, when that is below `field`): an error with no field becomes one about `field`, or
 * `request` when `field` is "". Other errors — bugs — pass through.
 */
export function asRequestError<T>(field: string, fn: () => T): T {
  try {
    return fn();
  } catch (e) {
    if (!(e instanceof FieldError)) throw e;
    if (e.field === "") throw new FieldError(field || "request", e.problem);
    if (field === "" || isFieldOf(e.field, field)) throw e;
    throw e.under(field);
  }
}
