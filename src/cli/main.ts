/**
 * `elbowroom <command> [--lines]`: one JSON request on stdin → one JSON response on stdout; with
 * `--lines`, a JSON Lines stream in → one response line per request line, in order.
 *
 * Exit codes: 0 done; 2 bad input or usage (one line on stderr naming the field, nothing on
 * stdout); 1 an internal error (a bug). With `--lines` a bad line is answered in-band with
 * `{ "error": "…", "line": n }` and the stream goes on; the exit code is then 0. 3: the output
 * could not be written (a full disk), one line on stderr.
 */
import type { Readable, Writable } from "node:stream";
import { FieldError } from "../core/fieldError.ts";
import { INPUT_BOUNDS, assertJsonDepth, bytesText } from "../formats/inputBounds.ts";
import { readInputBytes, readLines } from "./inputText.ts";
import { type Command, commands } from "./commands/index.ts";
import { assertFiniteJson } from "./finiteJson.ts";
import { loadAvatarContext } from "./avatarContext.ts";
import { RequestError } from "./requestError.ts";
import { suggestName } from "../formats/documentError.ts";
import { excerpt, quoteName } from "../core/fieldError.ts";

export interface Io {
  readonly stdin: Readable & { isTTY?: boolean };
  readonly stdout: Writable;
  readonly stderr: Writable;
}

export const EXIT_OK = 0;
export const EXIT_INTERNAL = 1;
export const EXIT_BAD_INPUT = 2;
export const EXIT_OUTPUT = 3;

export function usage(): string {
  const width = Math.max(...Object.keys(commands).map((n) => n.length));
  const lines = Object.entries(commands).map(([name, c]) => `  ${name.padEnd(width)}  ${c.summary}`);
  return [
    "usage: elbowroom <command> [--lines] [--avatar <path>]",
    "",
    "Reads one JSON request on stdin and writes one JSON response on stdout (degrees, metres).",
    "  --lines          JSON Lines: one request per line in, one response per line out, in order",
    "  --avatar <path>  work on the model of a .vrm/.glb/.gltf avatar (as \"avatar\" in each request)",
    "",
    "commands:",
    ...lines,
    "",
    "Bad input: exit code 2 and one line on stderr naming the field. Documentation: docs/cli.md",
  ].join("\n");
}

/** Parses one request text and runs it; the response as one line of JSON. */
export function respond(command: Command, text: string): string {
  return runRequest(command, parseRequestText(text));
}

/** Runs a parsed request; the response as one line of JSON, checked to hold only finite numbers. */
function runRequest(command: Command, request: unknown): string {
  const response = command.run(request);
  assertFiniteJson(response);
  return JSON.stringify(response);
}

/**
 * `respond` on an avatar: first loads the avatar the request names (`"avatar"`), or `avatar`
 * (`--avatar`) for a request that names none.
 */
export async function respondOnAvatar(command: Command, text: string, avatar: string | undefined): Promise<string> {
  let request = parseRequestText(text);
  if (avatar !== undefined && request !== null && typeof request === "object" && !Array.isArray(request) && !("avatar" in request)) {
    request = { ...request, avatar };
  }
  const named = request !== null && typeof request === "object" ? (request as { avatar?: unknown }).avatar : undefined;
  if (typeof named === "string") await loadAvatarContext(named);
  return runRequest(command, request);
}

function parseRequestText(text: string): unknown {
  let request: unknown;
  // Editors on some systems start files with a byte-order mark, which JSON.parse refuses.
  const body = text.charCodeAt(0) === 0xfeff ? text.slice(1) : text;
  assertJsonDepth(body, "request");
  try {
    request = body.trim() === "" ? {} : JSON.parse(body);
  } catch (e) {
    throw new RequestError("request", `invalid JSON (${excerpt((e as Error).message, 120)})`);
  }
  return request;
}

/** A failure to write the output (a full disk, a closed pipe): exit 3, not a bug. */
class OutputError extends Error {}

function write(stream: Writable, text: string | Uint8Array): Promise<void> {
  return new Promise((resolve, reject) => {
    stream.write(text, (error) => (error ? reject(new OutputError(`output: could not write (${error.message.split("\n")[0]})`)) : resolve()));
  });
}

/** Writes `out` (text, bytes, or text chunks one after the other), waiting for each chunk to be taken. */
async function writeOutput(stream: Writable, out: string | Uint8Array | Iterable<string>): Promise<void> {
  if (typeof out === "string" || out instanceof Uint8Array) return write(stream, out);
  for (const chunk of out) await write(stream, chunk);
}

/** Stdin as bytes; over the size bound a FieldError, raised before it is read whole. */
async function readRequestBytes(io: Io): Promise<Buffer> {
  if (io.stdin.isTTY) return Buffer.alloc(0);
  const bytes = await readInputBytes(io.stdin, INPUT_BOUNDS.inputBytes);
  if (bytes === null) throw new FieldError("input", `larger than ${bytesText(INPUT_BOUNDS.inputBytes)}, the limit (see "Bounds on input" in docs/cli.md)`);
  return bytes;
}

/** Bytes as text, BOM removed. */
function textOf(bytes: Buffer): string {
  const text = bytes.toString("utf8");
  return text.charCodeAt(0) === 0xfeff ? text.slice(1) : text;
}

/** Stdin as text, BOM removed; over the size bound a FieldError, raised before it is read whole. */
async function readRequestText(io: Io): Promise<string> {
  return textOf(await readRequestBytes(io));
}

/** One line: a RequestError's message, or anything else as an internal error (a bug). */
function errorText(e: unknown): string {
  if (e instanceof RequestError || e instanceof OutputError) return e.message;
  const message = (e instanceof Error ? e.message : String(e)).split("\n")[0];
  return message.startsWith("internal error") ? message : `internal error: ${message}`;
}

function exitCode(e: unknown): number {
  return e instanceof RequestError ? EXIT_BAD_INPUT : e instanceof OutputError ? EXIT_OUTPUT : EXIT_INTERNAL;
}

async function runLines(command: Command, io: Io, avatar: string | undefined): Promise<number> {
  let n = 0;
  // Lines end at LF or CRLF only: a bare CR inside a request is JSON whitespace, not a line end.
  for await (const line of readLines(io.stdin, INPUT_BOUNDS.lineBytes)) {
    n++;
    let out: string;
    if (line === null) {
      out = JSON.stringify({ error: `request: line longer than ${bytesText(INPUT_BOUNDS.lineBytes)}, the limit (see "Bounds on input" in docs/cli.md)`, line: n });
    } else {
      if (line.trim() === "") continue;
      try {
        out = await respondOnAvatar(command, line, avatar);
      } catch (e) {
        out = JSON.stringify({ error: errorText(e), line: n });
      }
    }
    // Respect backpressure: a consumer slower than the solver must not make us buffer the stream.
    try {
      await write(io.stdout, out + "\n");
    } catch (e) {
      await write(io.stderr, errorText(e) + "\n").catch(() => undefined);
      return exitCode(e);
    }
  }
  return EXIT_OK;
}

/** Takes `--name value` / `--name=value` for the value options some commands declare out of argv. */
function valueOptions(argv: readonly string[]): { rest: string[]; options: Record<string, string> } {
  const known = new Set(Object.values(commands).flatMap((c) => c.options ?? []));
  const rest: string[] = [];
  const options: Record<string, string> = {};
  for (let i = 0; i < argv.length; i++) {
    const m = /^--([a-z]+)(?:=(.*))?$/.exec(argv[i]);
    if (m && known.has(m[1])) options[m[1]] = m[2] ?? argv[++i] ?? "";
    else rest.push(argv[i]);
  }
  return { rest, options };
}

/** Takes `--avatar <path>` (every command's) out of argv. */
function avatarOption(argv: readonly string[]): { rest: string[]; avatar: string | undefined } {
  const rest: string[] = [];
  let avatar: string | undefined;
  for (let i = 0; i < argv.length; i++) {
    const m = /^--avatar(?:=(.*))?$/.exec(argv[i]);
    if (m) avatar = m[1] ?? argv[++i] ?? "";
    else rest.push(argv[i]);
  }
  return { rest, avatar };
}

export async function main(argvAll: readonly string[], io: Io): Promise<number> {
  const { rest: withoutAvatar, avatar } = avatarOption(argvAll);
  const { rest: argv, options } = valueOptions(withoutAvatar);
  const flags = argv.filter((a) => a.startsWith("-"));
  const names = argv.filter((a) => !a.startsWith("-"));
  if (flags.includes("--help") || flags.includes("-h")) {
    await write(io.stdout, usage() + "\n");
    return EXIT_OK;
  }
  if (names.length === 0) {
    await write(io.stderr, `usage: elbowroom <command> [--lines], a command expected (${Object.keys(commands).join(", ")}); elbowroom --help tells more\n`);
    return EXIT_BAD_INPUT;
  }
  const bad = flags.find((f) => f !== "--lines");
  if (bad !== undefined || names.length > 1) {
    await write(io.stderr, `usage: ${bad !== undefined ? `unknown option ${quoteName(bad)}` : `one command expected, got ${names.join(" ")}`}; elbowroom --help lists them\n`);
    return EXIT_BAD_INPUT;
  }
  const command = Object.prototype.hasOwnProperty.call(commands, names[0]) ? commands[names[0]] : undefined;
  if (!command) {
    await write(io.stderr, `command: unknown command ${quoteName(names[0])}${suggestName(names[0], Object.keys(commands))}; commands: ${Object.keys(commands).join(", ")}\n`);
    return EXIT_BAD_INPUT;
  }
  const given = Object.keys(options);
  if (given.length > 0) {
    const unknown = given.find((o) => !command.options?.includes(o));
    if (unknown !== undefined || !command.stream) {
      await write(io.stderr, `usage: ${names[0]} takes no option --${unknown ?? given[0]}; elbowroom --help lists the commands\n`);
      return EXIT_BAD_INPUT;
    }
    try {
      if (avatar !== undefined) await loadAvatarContext(avatar, "--avatar");
      const bytes = await readRequestBytes(io);
      const out = await command.stream(textOf(bytes), avatar === undefined ? options : { ...options, avatar }, new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength));
      await writeOutput(io.stdout, out);
      return EXIT_OK;
    } catch (e) {
      await write(io.stderr, errorText(e) + "\n").catch(() => undefined);
      return exitCode(e);
    }
  }
  if (flags.includes("--lines")) return runLines(command, io, avatar);

  try {
    const text = await readRequestText(io);
    await write(io.stdout, (await respondOnAvatar(command, text, avatar)) + "\n");
    return EXIT_OK;
  } catch (e) {
    await write(io.stderr, errorText(e) + "\n").catch(() => undefined);
    return exitCode(e);
  }
}
