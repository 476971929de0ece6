import { spawnSync } from "node:child_process";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { describe, expect, it } from "vitest";
import { commands } from "../src/cli/commands/index.ts";
import { RequestError } from "../src/cli/requestError.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { AVATAR_FIXTURES, writeAvatarFile } from "./fixtures/avatars.ts";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const food = JSON.parse(readFileSync(path.join(root, "examples/signs/food.json"), "utf8"));

function fieldOf(request: unknown): string {
  try {
    commands.retarget.run(request);
  } catch (e) {
    if (e instanceof RequestError) return e.message;
    throw e;
  }
  throw new Error("expected a RequestError");
}

describe("elbowroom retarget", () => {
  it("{ project, model } → { project, report }: the project on the described body, its contacts solved onto it", () => {
    const out = commands.retarget.run({ project: food, model: { stature: 1.2, proportions: { head: 1.25, upperArm: 0.9 } } }) as {
      project: unknown;
      report: { contacts: { beforeMm: number; afterMm: number; worstActiveMm: number }[]; keys: unknown[]; needsLook: string[] };
    };
    const project = parseProject(JSON.stringify(out.project));
    expect(project.model.stature).toBe(1.2);
    expect((out.project as { model: unknown }).model).toEqual({ stature: 1.2, proportions: { head: 1.25, upperArm: 0.9 } });
    expect(out.report.contacts.length).toBe(2);
    for (const c of out.report.contacts) {
      expect(c.beforeMm).toBeGreaterThan(5);
      expect(c.afterMm).toBeLessThan(1e-6);
      expect(c.worstActiveMm).toBeLessThan(1e-6);
    }
    expect(out.report.keys.length).toBe(project.animation.tracks.leftArm.keys.length + project.animation.tracks.rightArm.keys.length);
  });

  it("bad requests name the field", () => {
    expect(fieldOf({ model: {} })).toMatch(/^project: expected a project document, got nothing/);
    expect(fieldOf({ project: food })).toMatch(/^model: expected the new body/);
    expect(fieldOf({ project: food, model: { stature: 3 } })).toMatch(/^model\.stature: expected a stature from 0\.5 to 2\.5 m, got 3/);
    expect(fieldOf({ project: food, model: { proportions: { forearm: 9 } } })).toMatch(/^model\.proportions\.forearm: expected a factor from 0\.2 to 5/);
    expect(fieldOf({ project: food, model: { proportions: { hed: 1 } } })).toMatch(/^model\.proportions: unknown field "hed" \(did you mean "head"\?\)/);
    expect(fieldOf({ project: food, model: {}, avatar: "a.vrm" })).toMatch(/^avatar: give either/);
    expect(fieldOf({ project: { version: 1, keys: [{ id: "k1" }] }, model: {} })).toMatch(/^project\.keys\[0\]/);
  });

  it("--lines: one response line per request, a bad line answered in-band", () => {
    const good = JSON.stringify({ project: food, model: { stature: 1.95 } });
    const input = [good, JSON.stringify({ project: food }), good].join("\n") + "\n";
    const r = spawnSync(process.execPath, [path.join(root, "bin", "elbowroom.mjs"), "retarget", "--lines"], { input, encoding: "utf8", cwd: root });
    expect(r.status).toBe(0);
    const lines = r.stdout.trimEnd().split("\n").map((l) => JSON.parse(l));
    expect(lines.length).toBe(3);
    expect(lines[0].report.worstMm).toBeLessThan(1e-6);
    expect(lines[1]).toEqual({ error: expect.stringMatching(/^model: /), line: 2 });
    expect(lines[2]).toEqual(lines[0]);
  });

  it("{ project, avatar: file } through the process: the avatar's measured model (read once for the stream), a missing file named", async () => {
    const dir = mkdtempSync(path.join(tmpdir(), "elbowroom-retarget-"));
    const file = path.join(dir, "tall.glb");
    writeFileSync(file, Buffer.from(await writeAvatarFile(AVATAR_FIXTURES.tall)));
    const input = [JSON.stringify({ project: food, avatar: file }), JSON.stringify({ project: food, avatar: path.join(dir, "none.vrm") }), JSON.stringify({ project: food, avatar: file })].join("\n") + "\n";
    const r = spawnSync(process.execPath, [path.join(root, "bin", "elbowroom.mjs"), "retarget", "--lines"], { input, encoding: "utf8", cwd: root });
    expect(r.status).toBe(0);
    const lines = r.stdout.trimEnd().split("\n").map((l) => JSON.parse(l));
    expect(lines.length).toBe(3);
    expect(lines[0].report.contacts.length).toBe(2);
    expect(lines[0].report.worstMm).toBeLessThan(1e-6);
    // The avatar's stature as measured from the file (1.95 m).
    expect(lines[0].project.model.stature).toBeCloseTo(1.95, 2);
    expect(lines[1]).toEqual({ error: expect.stringMatching(/^avatar: cannot read .*none\.vrm \(ENOENT\)/), line: 2 });
    expect(lines[2]).toEqual(lines[0]);
  }, 60_000);
});
