/**
 * A fuzz run over every CLI command through `main` (in-process, in-memory stdin/stdout/stderr):
 * valid requests mutated with oversized and hostile values — huge and deep JSON, 1 MB names,
 * 1e308, keys at 1e9 s, BOMs, bare CRs, invalid UTF-8, truncated text, hostile options, BVH files
 * with absurd frame counts, depths and scales. Each run is classified:
 *
 * - crash: `main` threw (or rejected) instead of returning an exit code;
 * - internal: exit 1 or an "internal error" line (a bug);
 * - wrongExit: an exit code other than 0 / 2 / 3, or exit 2 with output on stdout;
 * - multiLine: an error that is not exactly one line (stderr, or an in-band `--lines` error);
 * - unreadable: exit 0 with output its reader refuses (JSON lines with non-finite numbers, a BVH
 *   file that parseBvh refuses, a .glb without its header, a project the project reader refuses).
 *
 *   npx tsx bench/cliFuzz.ts [cases=100000] [seed=14]
 */
import { PassThrough, Readable } from "node:stream";
import { pathToFileURL } from "node:url";
import { main } from "../src/cli/main.ts";
import { parseBvh } from "../src/formats/bvh/bvhParse.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { INPUT_BOUNDS } from "../src/formats/inputBounds.ts";

export interface FuzzTally {
  cases: number;
  ok: number;
  refused: number;
  crash: number;
  internal: number;
  wrongExit: number;
  multiLine: number;
  unreadable: number;
  /** The first few failures, for the report. */
  examples: string[];
}

/** A small seeded generator (mulberry32): the run is the same for the same seed. */
function rng(seed: number) {
  let a = seed >>> 0;
  const next = () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  return {
    next,
    int: (n: number) => Math.floor(next() * n),
    pick: <T>(xs: readonly T[]): T => xs[Math.floor(next() * xs.length)],
    chance: (p: number) => next() < p,
  };
}
type Rng = ReturnType<typeof rng>;

const HOSTILE_NUMBERS = [0, -0, 1, -1, 0.5, 1e-300, 5e-324, 1e308, -1e308, 1e9, 3600, 3601, 240, 241, 1e4, 10001, 0.0333667, 29.97, 2 ** 53, -1e9];
const HOSTILE_STRINGS = ["", "x", "left", "right", "leftIndexTip", "rightPalm", "nose", "__proto__", "constructor", "toString", "a".repeat(300), "\u0000", "\ufeff", "line\nbreak", "cr\rbreak", "\u2028"];
const HUGE = "n".repeat(1 << 20);

function hostileValue(r: Rng, depth = 0): unknown {
  switch (r.int(depth > 2 ? 4 : 8)) {
    case 0: return r.pick(HOSTILE_NUMBERS);
    case 1: return r.pick(HOSTILE_STRINGS);
    case 2: return r.pick([null, true, false]);
    case 3: return r.chance(0.02) ? HUGE : r.next() * 10 - 5;
    case 4: return Array.from({ length: r.pick([0, 1, 2, 3, 4, 100]) }, () => hostileValue(r, depth + 1));
    case 5: return Object.fromEntries(Array.from({ length: r.int(4) }, () => [r.pick(["pose", "arm", "target", "joints", "x", "__proto__", "keys", "fps"]), hostileValue(r, depth + 1)]));
    case 6: return [r.pick(HOSTILE_NUMBERS), r.pick(HOSTILE_NUMBERS), r.pick(HOSTILE_NUMBERS)];
    default: return { landmark: r.pick(HOSTILE_STRINGS) };
  }
}

const ARMS = ["left", "right"] as const;
function validRequest(r: Rng, command: string): Record<string, unknown> {
  const arm = r.pick(ARMS);
  const pose = { joints: { [`${arm}UpperArm`]: { angles: [r.next() * 90, r.next() * 60 - 30, 0] }, [`${arm}LowerArm`]: { angles: [r.next() * 120] } } };
  switch (command) {
    case "skeleton": return r.chance(0.5) ? {} : { stature: 0.5 + 2 * r.next() };
    case "fk": return { pose };
    case "recover": return { pose, arm, articulator: `${arm}IndexTip` };
    case "solve": return { pose, arm, articulator: `${arm}IndexTip`, target: [(arm === "left" ? 1 : -1) * 0.3, 1.3, 0.3], elevation: r.next() * 90 };
    case "sample": case "export": return { project: project(r), ...(r.chance(0.3) ? { fps: r.pick([1, 24, 30, 60, 240]) } : {}) };
    default: return { bvh: bvhFile(r) };
  }
}

function project(r: Rng): Record<string, unknown> {
  // Over-long projects mostly past the duration bound (refused at once); an hour rarely (it streams for seconds).
  const end = r.chance(0.05) ? (r.chance(0.04) ? 3600 : r.pick([3601, 1e9, 1e308])) : r.next() * 2;
  return {
    version: 1,
    fps: r.pick([1, 24, 30, 29.97, 60]),
    keys: [
      { id: "k0", time: 0, part: "torso", pose: { joints: { head: { angles: [0, 0, 0] } } } },
      { id: "k1", time: end, part: "torso", pose: { joints: { head: { angles: [r.next() * 40, 0, 0] } } } },
    ],
  };
}

function bvhFile(r: Rng): string {
  const depth = r.chance(0.03) ? r.pick([300, 6000]) : 1 + r.int(4);
  const open: string[] = [];
  const names = ["Hips", "Spine", "Chest", "Neck", "Head", "LeftArm"];
  for (let d = 0; d < depth; d++) {
    const name = r.chance(0.01) ? "q".repeat(5000) : names[d] ?? `J${d}`;
    const offset = r.chance(0.05) ? [0, r.pick([1e308, 1e6, -1e300]), 0] : [0, d === 0 ? 0 : 10, 0];
    open.push(`${d === 0 ? "ROOT" : "JOINT"} ${name}`, "{", `OFFSET ${offset.join(" ")}`, `CHANNELS ${d === 0 ? 6 : 3} ${d === 0 ? "Xposition Yposition Zposition " : ""}Zrotation Xrotation Yrotation`);
  }
  const close = ["End Site", "{", "OFFSET 0 10 0", "}", ...Array.from({ length: depth }, () => "}")];
  const lines = 1 + r.int(3);
  const declared = r.chance(0.05) ? r.pick([100_000_000, 36_001, lines + 1]) : lines;
  const value = () => String(r.chance(0.05) ? r.pick([1e308, 2e6, -1e9, Number.NaN]) : Math.round(r.next() * 40 - 20));
  const rows = Array.from({ length: lines }, () => Array.from({ length: 3 + 3 * depth }, value).join(" "));
  const frameTime = r.pick(["0.0333333", "0.0333667", "0.0166833", "0.0417083", "2", "1e-9", "0"]);
  return ["HIERARCHY", ...open, ...close, "MOTION", `Frames: ${declared}`, `Frame Time: ${frameTime}`, ...rows, ""].join(r.chance(0.1) ? "\r\n" : "\n");
}

/** Sets a random path of `value` to a hostile value (or removes it). */
function mutate(r: Rng, value: Record<string, unknown>): unknown {
  if (r.chance(0.05)) return hostileValue(r);
  const copy = structuredClone(value) as Record<string, unknown>;
  let node: Record<string, unknown> = copy;
  for (let step = 0; step < 4; step++) {
    const keys = Object.keys(node);
    if (keys.length === 0 || r.chance(0.35)) break;
    const k = r.pick(keys);
    const child = node[k];
    if (child === null || typeof child !== "object") break;
    node = child as Record<string, unknown>;
  }
  const keys = Object.keys(node);
  const k = keys.length > 0 && r.chance(0.8) ? r.pick(keys) : r.pick(["extra", "__proto__", "constructor", HUGE.slice(0, 1000 + r.int(2e5))]);
  if (r.chance(0.1)) delete node[k];
  else node[k] = hostileValue(r);
  return copy;
}

function textOf(r: Rng, value: unknown): string {
  let text = JSON.stringify(value) ?? "null";
  const roll = r.next();
  if (roll < 0.03) text = "\ufeff" + text;
  else if (roll < 0.06) text = text.slice(0, r.int(text.length));
  else if (roll < 0.08) text = "[".repeat(r.pick([65, 1000, 200_000])) + "]".repeat(r.int(3));
  else if (roll < 0.1) text = text.replace(/,/g, r.pick([",\r", ",\n", ", "]));
  return text;
}

interface Run { args: string[]; input: Buffer | Iterable<Buffer>; kind: "json" | "lines" | "bvh" | "glb" | "project" }

function caseOf(r: Rng): Run {
  const commands = ["skeleton", "fk", "solve", "recover", "sample", "export", "import"];
  const command = r.pick(commands);
  const valid = validRequest(r, command);
  const request = r.chance(0.6) ? mutate(r, valid) : valid;
  const roll = r.next();
  if (command === "export" && roll < 0.4) {
    const format = r.chance(0.85) ? "bvh" : r.pick(["glb", "gltf", "", "bvh\n"]);
    const fps = r.chance(0.3) ? ["--fps", r.pick(["30", "0x10", "0", "241", "1e2", "", "-1", "29.97", "240"])] : [];
    const p = (request as { project?: unknown } | null)?.project ?? request;
    return { args: ["export", "--format", format, ...fps], input: Buffer.from(textOf(r, p)), kind: format === "glb" ? "glb" : "bvh" };
  }
  if (command === "import" && roll < 0.5) {
    const scale = r.chance(0.2) ? ["--scale", r.pick(["0.01", "1e308", "0x10", "-1", "", "1e-300", "NaN"])] : [];
    const stature = r.chance(0.1) ? ["--stature", r.pick(["1.7", "9", "0"])] : [];
    let text = bvhFile(r);
    if (r.chance(0.1)) text = text.slice(0, r.int(text.length));
    const bytes = r.chance(0.02) ? Buffer.concat([Buffer.from(text), Buffer.from([0xff, 0xfe, 0xc3])]) : Buffer.from(text);
    return { args: ["import", "--format", r.chance(0.95) ? "bvh" : "x", ...scale, ...stature], input: bytes, kind: "project" };
  }
  if (roll < 0.75) {
    const lines = Array.from({ length: 1 + r.int(4) }, () => textOf(r, r.chance(0.5) ? mutate(r, valid) : valid).replace(/\n/g, " "));
    if (r.chance(0.01)) lines.push(`{"x":"${"a".repeat(16 * 1024 * 1024)}"}`);
    return { args: [command, "--lines"], input: Buffer.from(lines.join(r.chance(0.2) ? "\r\n" : "\n")), kind: "lines" };
  }
  if (r.chance(0.004)) {
    // Over the input bound, in 1 MiB chunks (never built whole).
    const chunk = Buffer.alloc(1 << 20, 0x20);
    return { args: [command], input: Array.from({ length: 65 }, () => chunk), kind: "json" };
  }
  const args = r.chance(0.03) ? [command, r.pick(["--line", "--fps", "--format=bvh", "extra"])] : [command];
  return { args, input: Buffer.from(textOf(r, request)), kind: "json" };
}

function finite(value: unknown): boolean {
  if (typeof value === "number") return Number.isFinite(value);
  if (Array.isArray(value)) return value.every(finite);
  if (value !== null && typeof value === "object") return Object.values(value).every(finite);
  return true;
}

/** Checks one exit-0 output with its reader; a reason or "". */
function unreadable(kind: Run["kind"], out: Buffer): string {
  try {
    if (kind === "bvh") {
      if (out.length <= INPUT_BOUNDS.inputBytes) parseBvh(out.toString("utf8"));
      else {
        // Larger than import reads (an hour at 240 fps): the frame lines counted against `Frames:`.
        const head = out.toString("utf8", 0, 1 << 16);
        const frames = Number(/\nFrames: (\d+)\n/.exec(head)?.[1]);
        let lines = 0;
        for (let i = out.indexOf(10); i >= 0; i = out.indexOf(10, i + 1)) lines++;
        const header = head.slice(0, head.indexOf("\nFrame Time:")).split("\n").length + 1;
        if (!(lines === header + frames)) return `${lines} lines for ${frames} frames`;
      }
    }
    else if (kind === "glb") {
      if (out.toString("latin1", 0, 4) !== "glTF" || out.readUInt32LE(8) !== out.length) return "a .glb without its header or length";
    } else if (kind === "project") parseProject(out.toString("utf8"));
    else {
      const text = out.toString("utf8");
      if (!text.endsWith("\n")) return "no final newline";
      for (const line of text.slice(0, -1).split("\n")) {
        const v: unknown = JSON.parse(line);
        if (!finite(v)) return "a non-finite number";
        if (kind === "lines" && v !== null && typeof v === "object" && "error" in v) {
          const e = (v as { error: unknown }).error;
          if (typeof e !== "string" || /[\r\n\u2028\u2029]/.test(e)) return `a multi-line in-band error`;
          if (e.startsWith("internal error")) return `internal: ${e}`;
        }
      }
    }
  } catch (e) {
    return (e as Error).message.split("\n")[0].slice(0, 200);
  }
  return "";
}

export async function fuzzCli(cases: number, seed: number, onProgress?: (done: number, tally: FuzzTally) => void): Promise<FuzzTally> {
  const r = rng(seed);
  const tally: FuzzTally = { cases: 0, ok: 0, refused: 0, crash: 0, internal: 0, wrongExit: 0, multiLine: 0, unreadable: 0, examples: [] };
  const note = (what: keyof FuzzTally, run: Run, detail: string) => {
    (tally[what] as number)++;
    if (tally.examples.length < 20) tally.examples.push(`${what}: ${run.args.join(" ")}: ${detail.slice(0, 300)}`);
  };
  for (let i = 0; i < cases; i++) {
    const run = caseOf(r);
    const stdout = new PassThrough(), stderr = new PassThrough();
    const out: Buffer[] = [], err: Buffer[] = [];
    stdout.on("data", (c: Buffer) => out.push(c));
    stderr.on("data", (c: Buffer) => err.push(c));
    tally.cases++;
    let code: number;
    try {
      code = await main(run.args, { stdin: Readable.from(Buffer.isBuffer(run.input) ? [run.input] : run.input), stdout, stderr });
    } catch (e) {
      note("crash", run, String(e));
      continue;
    }
    const o = Buffer.concat(out), e = Buffer.concat(err).toString("utf8");
    if (code === 0) {
      const why = o.length === 0 && run.kind !== "json" ? "" : unreadable(run.kind, o);
      if (why.startsWith("internal")) note("internal", run, why);
      else if (why.startsWith("a multi-line")) note("multiLine", run, why);
      else if (why) note("unreadable", run, why);
      else if (e !== "") note("wrongExit", run, `exit 0 with stderr ${e}`);
      else tally.ok++;
    } else if (code === 2 || code === 3) {
      if (!e.endsWith("\n") || e.slice(0, -1).includes("\n") || /[\r\u2028\u2029]/.test(e)) note("multiLine", run, JSON.stringify(e.slice(0, 200)));
      else if (e.startsWith("internal error")) note("internal", run, e);
      else if (code === 2 && o.length > 0) note("wrongExit", run, "exit 2 with output on stdout");
      else tally.refused++;
    } else if (code === 1) note("internal", run, e);
    else note("wrongExit", run, `exit ${code}: ${e}`);
    if (onProgress && (i + 1) % 1000 === 0) onProgress(i + 1, tally);
  }
  return tally;
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? "").href) {
  const cases = Number(process.argv[2] ?? 100_000), seed = Number(process.argv[3] ?? 14);
  const started = Date.now();
  const tally = await fuzzCli(cases, seed, (done, t) => {
    if (done % 10_000 === 0) console.error(`${done} cases, ${((Date.now() - started) / 1000).toFixed(0)} s: ${JSON.stringify({ ...t, examples: t.examples.length })}`);
  });
  console.log(JSON.stringify(tally, null, 2));
}
