/**
 * `elbowroom <command> [--lines]`: one JSON request on stdin → one JSON response on stdout; with
 * `--lines`, a JSON Lines stream in → one response line per request line, in order.
 *
 * Exit codes: 0 done; 2 bad input or usage (one line on stderr naming the field, nothing on
 * stdout); 1 an internal error (a bug). With `--lines` a bad line is answered in-band with
 * `{ "error": "…", "line": n }` and the stream goes on; the exit code is then 0.
 */
import { createInterface } from "node:readline";
import type { Readable, Writable } from "node:stream";
import { type Command, commands } from "./commands/index.ts";
import { assertFiniteJson } from "./finiteJson.ts";
import { loadAvatarContext } from "./avatarContext.ts";
import { RequestError } from "./requestError.ts";
import { suggestName } from "../formats/documentError.ts";

export interface Io {
  readonly stdin: Readable & { isTTY?: boolean };
  readonly stdout: Writable;
  readonly stderr: Writable;
}

export const EXIT_OK = 0;
export const EXIT_INTERNAL = 1;
export const EXIT_BAD_INPUT = 2;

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
  const response = command.run(parseRequestText(text));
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
  const response = command.run(request);
  assertFiniteJson(response);
  return JSON.stringify(response);
}

function parseRequestText(text: string): unknown {
  let request: unknown;
  // Editors on some systems start files with a byte-order mark, which JSON.parse refuses.
  const body = text.charCodeAt(0) === 0xfeff ? text.slice(1) : text;
  try {
    request = body.trim() === "" ? {} : JSON.parse(body);
  } catch (e) {
    throw new RequestError("request", `invalid JSON (${(e as Error).message})`);
  }
  return request;
}

async function readBytes(stream: Readable): Promise<Buffer> {
  const chunks: Buffer[] = [];
  for await (const chunk of stream) chunks.push(typeof chunk === "string" ? Buffer.from(chunk) : (chunk as Buffer));
  return Buffer.concat(chunks);
}

async function readAll(stream: Readable): Promise<string> {
  return (await readBytes(stream)).toString("utf8");
}

function write(stream: Writable, text: string | Uint8Array): Promise<void> {
  return new Promise((resolve, reject) => {
    stream.write(text, (error) => (error ? reject(error) : resolve()));
  });
}

/** One line: a RequestError's message, or anything else as an internal error (a bug). */
function errorText(e: unknown): string {
  if (e instanceof RequestError) return e.message;
  const message = (e instanceof Error ? e.message : String(e)).split("\n")[0];
  return message.startsWith("internal error") ? message : `internal error: ${message}`;
}

async function runLines(command: Command, io: Io, avatar: string | undefined): Promise<number> {
  const lines = createInterface({ input: io.stdin, crlfDelay: Infinity });
  let n = 0;
  for await (const line of lines) {
    n++;
    if (line.trim() === "") continue;
    let out: string;
    try {
      out = await respondOnAvatar(command, line, avatar);
    } catch (e) {
      out = JSON.stringify({ error: errorText(e), line: n });
    }
    const ok = io.stdout.write(out + "\n");
    // Respect backpressure: a consumer slower than the solver must not make us buffer the stream.
    if (!ok) await new Promise<void>((resolve) => io.stdout.once("drain", () => resolve()));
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
    await write(io.stderr, `usage: ${bad !== undefined ? `unknown option "${bad}"` : `one command expected, got ${names.join(" ")}`}; elbowroom --help lists them\n`);
    return EXIT_BAD_INPUT;
  }
  const command = Object.prototype.hasOwnProperty.call(commands, names[0]) ? commands[names[0]] : undefined;
  if (!command) {
    await write(io.stderr, `command: unknown command "${names[0]}"${suggestName(names[0], Object.keys(commands))}; commands: ${Object.keys(commands).join(", ")}\n`);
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
      const bytes = io.stdin.isTTY ? Buffer.alloc(0) : await readBytes(io.stdin);
      const out = await command.stream(bytes.toString("utf8"), avatar === undefined ? options : { ...options, avatar }, new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength));
      await write(io.stdout, out);
      return EXIT_OK;
    } catch (e) {
      await write(io.stderr, errorText(e) + "\n");
      return e instanceof RequestError ? EXIT_BAD_INPUT : EXIT_INTERNAL;
    }
  }
  if (flags.includes("--lines")) return runLines(command, io, avatar);

  const text = io.stdin.isTTY ? "" : await readAll(io.stdin);
  try {
    await write(io.stdout, (await respondOnAvatar(command, text, avatar)) + "\n");
    return EXIT_OK;
  } catch (e) {
    await write(io.stderr, errorText(e) + "\n");
    return e instanceof RequestError ? EXIT_BAD_INPUT : EXIT_INTERNAL;
  }
}
