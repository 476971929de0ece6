/**
 * Bounded work (issue 14): every input bound is checked before the work, over a bound gives
 * exit 2 and one line naming the field and the bound, and a `--lines` batch survives its lines.
 * Each case here failed (a crash, a hang to heap exhaustion, a stack trace, a wrong reading)
 * before the fix.
 */
import { spawnSync } from "node:child_process";
import { openSync, closeSync, existsSync } from "node:fs";
import path from "node:path";
import { PassThrough, Readable } from "node:stream";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { main } from "../src/cli/main.ts";
import { INPUT_BOUNDS } from "../src/formats/inputBounds.ts";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");

async function cli(args: string[], input: string | Uint8Array | Iterable<Buffer>) {
  const stdout = new PassThrough(), stderr = new PassThrough();
  const out: Buffer[] = [], err: Buffer[] = [];
  stdout.on("data", (c: Buffer) => out.push(c));
  stderr.on("data", (c: Buffer) => err.push(c));
  const chunks = typeof input === "string" || input instanceof Uint8Array ? [Buffer.from(input)] : input;
  const code = await main(args, { stdin: Readable.from(chunks), stdout, stderr });
  return { code, stdout: Buffer.concat(out).toString("utf8"), stderr: Buffer.concat(err).toString("utf8") };
}

function expectOneLineError(r: { code: number; stdout: string; stderr: string }, pattern: RegExp) {
  expect(r.code, r.stderr).toBe(2);
  expect(r.stdout).toBe("");
  expect(r.stderr.trimEnd().split("\n")).toHaveLength(1);
  expect(r.stderr).toMatch(pattern);
}

const key = (time: number) => ({ id: "k1", time, part: "torso", pose: { joints: { head: { angles: [10, 0, 0] } } } });
const project = (time: number, fps = 30) => ({ version: 1, fps, keys: [{ ...key(0), id: "k0" }, key(time)] });

/** A BVH with a chain of `depth` joints and `lines` frame lines, declaring `declared` frames. */
function bvh(depth: number, declared: number, lines: number): string {
  const open: string[] = [];
  for (let d = 0; d < depth; d++) open.push(`${d === 0 ? "ROOT" : "JOINT"} j${d}`, "{", `OFFSET 0 ${d === 0 ? 0 : 10} 0`, `CHANNELS ${d === 0 ? 6 : 3} ${d === 0 ? "Xposition Yposition Zposition " : ""}Zrotation Xrotation Yrotation`);
  const close = ["End Site", "{", "OFFSET 0 10 0", "}", ...Array.from({ length: depth }, () => "}")];
  const row = Array.from({ length: 3 + 3 * depth }, () => "0").join(" ");
  return ["HIERARCHY", ...open, ...close, "MOTION", `Frames: ${declared}`, "Frame Time: 0.0333333", ...Array.from({ length: lines }, () => row), ""].join("\n");
}

describe("bounded work", () => {
  it("a key at 1e9 s is refused by sample and export at the key, naming the bound", async () => {
    const text = JSON.stringify(project(1e9));
    expectOneLineError(await cli(["export", "--format", "bvh"], text), /^keys\[1\]\.time: expected a time of at most 3600 seconds/);
    expectOneLineError(await cli(["sample"], JSON.stringify({ project: project(1e9) })), /^project\.keys\[1\]\.time: expected a time of at most 3600 seconds/);
    expectOneLineError(await cli(["export"], JSON.stringify({ project: project(1e9) })), /^project\.keys\[1\]\.time: expected a time of at most 3600 seconds/);
  });

  it("in --lines, the over-long project gets its error line and the batch goes on", async () => {
    const lines = [JSON.stringify({ project: project(1e9) }), JSON.stringify({ project: project(1) })].join("\n");
    const r = await cli(["sample", "--lines"], lines);
    expect(r.code).toBe(0);
    const out = r.stdout.trimEnd().split("\n").map((l) => JSON.parse(l));
    expect(out[0]).toEqual({ error: expect.stringMatching(/^project\.keys\[1\]\.time: /), line: 1 });
    expect(out[1].frames).toHaveLength(31);
  });

  it("frame counts over the bound are refused before sampling, naming fps or the project and the limit", async () => {
    expectOneLineError(await cli(["sample"], JSON.stringify({ project: project(3600), fps: 240 })), new RegExp(`^fps: the sampling \\(3600 s at 240 fps\\) would be 864001 frames, over the limit of ${INPUT_BOUNDS.sampleFrames}`));
    expectOneLineError(await cli(["export"], JSON.stringify({ project: project(3600, 240) })), new RegExp(`^project: the export \\(3600 s at 240 fps\\) would be 864001 frames, over the limit of ${INPUT_BOUNDS.wholeExportFrames}`));
    expectOneLineError(await cli(["export", "--format", "glb", "--fps", "240"], JSON.stringify(project(3600))), /^--fps: the export .* over the limit of 36000/);
  });

  it("a BVH declaring 100 000 000 frames with one frame line is refused at its Frames line", async () => {
    expectOneLineError(await cli(["import", "--format", "bvh"], bvh(2, 100_000_000, 1)), /^line \d+: 100000000 frames, over the limit of 36000/);
    // Within the bound but not there: the end of the file, found before anything is reserved.
    expectOneLineError(await cli(["import", "--format", "bvh"], bvh(2, 30_000, 1)), /^line \d+: expected frame 2 of 30000, got the end of the file/);
  });

  it("a hierarchy 6 000 deep is refused at the joint past the bound, without a stack overflow", async () => {
    expectOneLineError(await cli(["import", "--format", "bvh"], bvh(6000, 1, 1)), new RegExp(`^line \\d+: the hierarchy is nested deeper than ${INPUT_BOUNDS.bvhDepth} joints`));
  });

  it("a BVH joint name over the name bound is refused with an excerpt of it", async () => {
    const text = bvh(2, 1, 1).replace("JOINT j1", `JOINT ${"n".repeat(5000)}`);
    const r = await cli(["import", "--format", "bvh"], text);
    expectOneLineError(r, /^line \d+: joint name "n+…" is longer than 256 characters/);
    expect(r.stderr.length).toBeLessThan(200);
  });

  it("input over the size bound is refused after one chunk past it, not read whole", async () => {
    const chunk = Buffer.alloc(1 << 20, 0x20);
    let produced = 0;
    function* chunks() {
      for (let i = 0; i < 1000; i++) {
        produced++;
        yield chunk;
      }
    }
    expectOneLineError(await cli(["fk"], chunks()), /^input: larger than 64 MiB, the limit/);
    expect(produced).toBe(INPUT_BOUNDS.inputBytes / chunk.length + 1);
  });

  it("a JSON request nested deeper than the bound is refused before parsing", async () => {
    expectOneLineError(await cli(["fk"], "[".repeat(100_000)), /^request: nested deeper than 64 arrays or objects/);
  });
});

describe("--lines: a batch survives its lines", () => {
  const good = JSON.stringify({ arm: "left", articulator: "leftIndexTip", target: [0.3, 1.3, 0.35] });
  it("a bad line, an oversized line and a bare CR: each answered in order with the right line number", async () => {
    const oversized = `{"x":"${"a".repeat(INPUT_BOUNDS.lineBytes)}"}`;
    const withCr = good.replace(`"target"`, `\r"target"`);
    const text = [good, "not json", oversized, withCr, `${good}\r`, good].join("\n");
    const r = await cli(["solve", "--lines"], text);
    expect(r.code).toBe(0);
    const out = r.stdout.trimEnd().split("\n").map((l) => JSON.parse(l));
    expect(out).toHaveLength(6);
    expect(out[0].status).toBe("ok");
    expect(out[1]).toEqual({ error: expect.stringMatching(/^request: invalid JSON/), line: 2 });
    expect(out[2]).toEqual({ error: `request: line longer than 16 MiB, the limit (see "Bounds on input" in docs/cli.md)`, line: 3 });
    expect(out[3].status).toBe("ok"); // the bare CR is whitespace inside the request
    expect(out[4].status).toBe("ok"); // CRLF
    expect(out[5].status).toBe("ok");
  });
});

describe("small input defects", () => {
  it("--fps and --scale take decimal numbers only (0x10 is not 16)", async () => {
    expectOneLineError(await cli(["export", "--format", "bvh", "--fps", "0x10"], JSON.stringify(project(1))), /^--fps: expected a whole number of frames per second from 1 to 240, got "0x10"/);
    expectOneLineError(await cli(["import", "--format", "bvh", "--scale", "0x10"], bvh(2, 1, 1)), /^--scale: expected metres per unit of the file, got "0x10"/);
    expect((await cli(["export", "--format", "bvh", "--fps", "16"], JSON.stringify(project(1)))).stdout).toMatch(/Frames: 17\n/);
  });

  it("export reads a project that starts with a byte-order mark, as the other commands do", async () => {
    const r = await cli(["export", "--format", "bvh"], `\ufeff${JSON.stringify(project(1))}`);
    expect(r.stderr).toBe("");
    expect(r.code).toBe(0);
    expect(r.stdout).toMatch(/^HIERARCHY\n/);
  });

  it.runIf(existsSync("/dev/full"))("a full disk gives one line on stderr and exit 3, not a stack trace", () => {
    const full = openSync("/dev/full", "w");
    try {
      const r = spawnSync(process.execPath, [path.join(root, "bin", "elbowroom.mjs"), "skeleton"], { input: "{}", stdio: ["pipe", full, "pipe"], encoding: "utf8", cwd: root });
      expect(r.status).toBe(3);
      expect(r.stderr.trimEnd().split("\n")).toHaveLength(1);
      expect(r.stderr).toMatch(/^output: could not write \(ENOSPC/);
    } finally {
      closeSync(full);
    }
  });
});

describe("the bounds table in docs/cli.md", () => {
  it("lists every bound with its value", async () => {
    const { readFileSync } = await import("node:fs");
    const doc = readFileSync(path.join(root, "docs", "cli.md"), "utf8");
    const rows = new Map([...doc.matchAll(/^\| `(\w+)` \| ([^|]+) \|/gm)].map((m) => [m[1], m[2].trim()]));
    const { bytesText } = await import("../src/formats/inputBounds.ts");
    for (const [name, value] of Object.entries(INPUT_BOUNDS)) {
      const bytes = /Bytes$|LineLength$/.test(name);
      const expected = bytes ? bytesText(value) : name === "duration" ? `${value} s` : String(value);
      expect(rows.get(name), name).toBe(expected);
    }
  });
});
