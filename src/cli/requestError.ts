/**
 * Bad input to a CLI command: the message starts with the field it is about (`target: …`).
 * `main` turns it into exit code 2 and one line on stderr (or an `{ "error" }` line with
 * `--lines`); anything else a handler throws is a bug and exits with 1.
 */
import { DocumentError } from "../formats/documentError.ts";

export class RequestError extends Error {
  override readonly name = "RequestError";
  readonly field: string;
  constructor(field: string, problem: string) {
    super(`${field}: ${problem}`);
    this.field = field;
  }
}

/**
 * Runs `fn`, turning a DocumentError, or a core TypeError/RangeError about `field` (the core
 * names the field at the start of its message: `field: …`, `field.sub: …`), into a
 * RequestError. Other errors — bugs — pass through. With `field` "" only DocumentErrors convert.
 */
export function asRequestError<T>(field: string, fn: () => T): T {
  try {
    return fn();
  } catch (e) {
    if (e instanceof DocumentError) throw new RequestError(e.path || "request", e.message.slice(e.path.length + 2));
    if (field !== "" && (e instanceof TypeError || e instanceof RangeError)) {
      const colon = e.message.indexOf(": ");
      const about = colon < 0 ? "" : e.message.slice(0, colon);
      if (about === field || about.startsWith(`${field}.`) || about.startsWith(`${field}[`)) throw new RequestError(about, e.message.slice(colon + 2));
    }
    throw e;
  }
}
