/**
 * A CLI command: a pure function from the parsed JSON request to a JSON-ready response object
 * (degrees and metres, finite numbers only). Bad input throws a RequestError naming the field.
 */
export interface Command {
  /** One line for `--help`. */
  readonly summary: string;
  readonly run: (request: unknown) => object;
}
