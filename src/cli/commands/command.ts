/**
 * A CLI command: a pure function from the parsed JSON request to a JSON-ready response object
 * (degrees and metres, finite numbers only). Bad input throws a RequestError naming the field.
 */
export interface Command {
  /** One line for `--help`. */
  readonly summary: string;
  readonly run: (request: unknown) => object;
  /** Options taking a value (`--format bvh`), for commands with a `stream` form. */
  readonly options?: readonly string[];
  /**
   * The raw form, used when any of `options` is given: stdin's text → stdout's text or bytes
   * (a BVH file, a .glb) instead of JSON, or text chunks to write one after the other (a long
   * BVH file, never held whole); `bytes` is stdin as it came, for binary input (.vrma, .glb).
   * Bad input throws a RequestError before the first chunk, as in `run`.
   */
  readonly stream?: (input: string, options: Readonly<Record<string, string>>, bytes?: Uint8Array) => Promise<string | Uint8Array | Iterable<string>>;
}
