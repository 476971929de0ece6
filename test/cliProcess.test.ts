import { spawnSync } from "node:child_process";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const bin = path.join(root, "bin", "elbowroom.mjs");

function cli(args: string[], input: string) {
  const r = spawnSync(process.execPath, [bin, ...args], { input, encoding: "utf8", cwd: root });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe("the elbowroom process", () => {
  it("answers one request with one JSON line and exit code 0", () => {
    const r = cli(["solve"], JSON.stringify({ arm: "right", articulator: "rightIndexTip", target: [-0.3, 1.3, 0.35] }));
    expect(r.code).toBe(0);
    expect(r.stderr).toBe("");
    const lines = r.stdout.split("\n");
    expect(lines).toHaveLength(2);
    expect(lines[1]).toBe("");
    expect(JSON.parse(lines[0]).status).toBe("ok");
  });

  it("exits with 2 and one stderr line naming the field for bad input, writing nothing on stdout", () => {
    const cases: [string[], string, RegExp][] = [
      [["solve"], JSON.stringify({ arm: "right", articulator: "rightIndexTip", target: [0, 1] }), /^target: expected 3 numbers/],
      [["fk"], JSON.stringify({ pose: { joints: { leftElbow: { angles: [1] } } } }), /^pose\.joints: unknown joint "leftElbow"/],
      [["fk"], '{ "pose": ', /^request: invalid JSON/],
      [["solve"], '{ "arm": "left", "articulator": "leftPalm", "target": [1e400, 0, 0] }', /^target\[0\]: expected a finite number of metres, got Infinity/],
      [["solv"], "{}", /^command: unknown command "solv" \(did you mean "solve"\?\)/],
      [["fk", "--line"], "{}", /^usage: unknown option "--line"/],
      [["--lines"], "{}", /^usage: elbowroom <command> \[--lines\], a command expected \(skeleton, fk, solve, recover/],
    ];
    for (const [args, input, message] of cases) {
      const r = cli(args, input);
      expect(r.code, r.stderr).toBe(2);
      expect(r.stdout).toBe("");
      expect(r.stderr.endsWith("\n")).toBe(true);
      expect(r.stderr.trimEnd().split("\n")).toHaveLength(1);
      expect(r.stderr).toMatch(message);
    }
  });

  it("with --lines answers every line in order, a bad line in-band, and goes on", () => {
    const lines = [
      JSON.stringify({ arm: "left", articulator: "leftIndexTip", target: [0.3, 1.3, 0.35] }),
      '{"arm": "left", "articulator": "leftIndexTip", "target": [0.3, 1.3]}',
      "not json",
      "",
      JSON.stringify({ arm: "right", articulator: "rightPalm", target: [-5, 1.3, 0] }),
    ];
    const r = cli(["solve", "--lines"], lines.join("\n") + "\n");
    expect(r.code).toBe(0);
    expect(r.stderr).toBe("");
    const out = r.stdout.trimEnd().split("\n").map((l) => JSON.parse(l));
    expect(out).toHaveLength(4);
    expect(out[0].status).toBe("ok");
    expect(out[1]).toEqual({ error: "target: expected 3 numbers ([x, y, z], a world point in metres), got 2", line: 2 });
    expect(out[2].error).toMatch(/^request: invalid JSON/);
    expect(out[2].line).toBe(3);
    expect(out[3].status).toBe("unreachable");
  });

  it("reads a request file that starts with a byte-order mark, and an empty request as {}", () => {
    const r = cli(["fk"], '\uFEFF{ "pose": {} }');
    expect(r.code, r.stderr).toBe(0);
    expect(JSON.parse(r.stdout).positions.hips).toEqual([0, 0.9275, 0]);
    const s = cli(["skeleton"], "");
    expect(s.code, s.stderr).toBe(0);
    expect(JSON.parse(s.stdout).stature).toBe(1.75);
  });

  it("lists the commands with --help", () => {
    const r = cli(["--help"], "");
    expect(r.code).toBe(0);
    for (const name of ["skeleton", "fk", "solve", "recover"]) expect(r.stdout).toMatch(new RegExp(`^  ${name} `, "m"));
  });
});
