/**
 * The CLI on a user's avatar: code-made .vrm/.glb files on disk, `"avatar"` in requests and
 * `--avatar`, through `main` as a shell would run it.
 */
import { mkdtempSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { PassThrough, Readable } from "node:stream";
import { beforeAll, describe, expect, it } from "vitest";
import { main } from "../src/cli/main.ts";
import { createBodyModel } from "../src/core/index.ts";
import { AVATAR_FIXTURES, type AvatarFixtureKey, createAvatarScene, writeAvatarFile } from "./fixtures/avatars.ts";

async function cli(args: string[], input: string) {
  const stdout = new PassThrough(), stderr = new PassThrough();
  const out: Buffer[] = [], err: Buffer[] = [];
  stdout.on("data", (c: Buffer) => out.push(c));
  stderr.on("data", (c: Buffer) => err.push(c));
  const code = await main(args, { stdin: Readable.from([Buffer.from(input)]), stdout, stderr });
  return { code, stdout: Buffer.concat(out).toString("utf8"), stderr: Buffer.concat(err).toString("utf8") };
}

const dir = mkdtempSync(join(tmpdir(), "elbowroom-avatars-"));
const paths = {} as Record<AvatarFixtureKey, string>;
const keys = Object.keys(AVATAR_FIXTURES) as AvatarFixtureKey[];

beforeAll(async () => {
  for (const key of keys) {
    const f = AVATAR_FIXTURES[key];
    paths[key] = join(dir, `${f.name}.${f.format === "glb" ? "glb" : "vrm"}`);
    writeFileSync(paths[key], new Uint8Array(await writeAvatarFile(f)));
  }
  writeFileSync(join(dir, "broken.vrm"), "glTF but not really");
});

type Vec = [number, number, number];
const dist = (a: Vec, b: Vec) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

describe.each(keys)("CLI on avatar %s", (key) => {
  it("skeleton reports VRM joint names, offsets, DOFs, landmarks and a restPose whose fk puts every joint at the file's bone (1e-6 m, −Z files turned to +Z)", async () => {
    const skeleton = await cli(["skeleton"], JSON.stringify({ avatar: paths[key] }));
    expect(skeleton.stderr).toBe("");
    const s = JSON.parse(skeleton.stdout) as { joints: { name: string; dofs: unknown[] }[]; landmarks: unknown[]; restPose: unknown; avatar: { missing: string[]; turnedToFaceZ: boolean } };
    expect(s.joints.map((j) => j.name)).toContain("leftUpperArm");
    expect(s.landmarks.length).toBe(createBodyModel().landmarks.length);
    const fixture: { format: string; facingMinusZ?: boolean } = AVATAR_FIXTURES[key];
    expect(s.avatar.turnedToFaceZ).toBe(fixture.format === "vrm0" || fixture.facingMinusZ === true);
    const fk = await cli(["fk", "--avatar", paths[key]], JSON.stringify({ pose: s.restPose }));
    expect(fk.stderr).toBe("");
    const positions = (JSON.parse(fk.stdout) as { positions: Record<string, Vec> }).positions;
    const truth = createAvatarScene(AVATAR_FIXTURES[key]).truth.bonesFacingZ;
    let worst = 0;
    for (const [bone, p] of Object.entries(truth)) worst = Math.max(worst, dist(positions[bone], p.toArray()));
    expect(Object.keys(truth).length).toBe(s.joints.length - s.avatar.missing.length);
    expect(worst).toBeLessThan(1e-6);
  });

  it("solve reaches a target within 1e-9 m on the avatar's model, and recover → solve gives the same pose back", async () => {
    const fk = JSON.parse((await cli(["fk"], JSON.stringify({ avatar: paths[key], pose: { joints: { rightUpperArm: { angles: [40, -30, 10] }, rightLowerArm: { angles: [70] } } } }))).stdout) as { landmarks: Record<string, Vec>; pose: unknown };
    const target = fk.landmarks.rightIndexTip;
    const solved = await cli(["solve", "--avatar", paths[key]], JSON.stringify({ arm: "right", articulator: "rightIndexTip", target, elevation: 15 }));
    expect(solved.stderr).toBe("");
    const out = JSON.parse(solved.stdout) as { ik: { status: string; error: number }; landmarks: Record<string, Vec>; pose: unknown };
    expect(out.ik.status).toBe("ok");
    expect(dist(out.landmarks.rightIndexTip, target)).toBeLessThan(1e-9);
    const recovered = JSON.parse((await cli(["recover", "--avatar", paths[key]], JSON.stringify({ pose: out.pose, arm: "right", articulator: "rightIndexTip" }))).stdout) as { ik: { elevation: number; target: Vec } };
    expect(Math.abs(recovered.ik.elevation - 15)).toBeLessThan(1e-7);
    expect(dist(recovered.ik.target, target)).toBeLessThan(1e-9);
  });
});

describe("CLI avatar errors", () => {
  it("a missing file, a corrupt file, and a stature beside an avatar: exit 2, one line naming the field", async () => {
    const missing = await cli(["skeleton"], JSON.stringify({ avatar: join(dir, "nope.vrm") }));
    expect(missing.code).toBe(2);
    expect(missing.stderr).toMatch(/^avatar: cannot read .*nope\.vrm \(ENOENT\)\n$/);
    const broken = await cli(["fk", "--avatar", join(dir, "broken.vrm")], "{}");
    expect(broken.code).toBe(2);
    expect(broken.stderr).toMatch(/^avatar: .*broken\.vrm: corrupt: .*\n$/);
    const both = await cli(["skeleton"], JSON.stringify({ avatar: paths.vrm1, stature: 1.6 }));
    expect(both.code).toBe(2);
    expect(both.stderr).toBe("stature: not with an avatar: the avatar's model has the avatar's own height\n");
  });

  it("--lines on an avatar answers every line, errors in-band", async () => {
    const lines = [JSON.stringify({ pose: {} }), JSON.stringify({ avatar: join(dir, "broken.vrm") }), JSON.stringify({ pose: {} })].join("\n");
    const out = await cli(["fk", "--lines", "--avatar", paths.child], lines);
    const rows = out.stdout.trim().split("\n").map((l) => JSON.parse(l) as { positions?: Record<string, Vec>; error?: string });
    expect(rows).toHaveLength(3);
    expect(rows[0].positions!.head[1]).toBeLessThan(1.2);
    expect(rows[1].error).toMatch(/^avatar: .*broken\.vrm: corrupt/);
    expect(rows[2].positions).toEqual(rows[0].positions);
  });
});
