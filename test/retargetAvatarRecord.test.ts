// A project retargeted onto an avatar records that avatar (file name, content hash, measured model), so it reopens on it.
import { createHash } from "node:crypto";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { beforeAll, describe, expect, it } from "vitest";
import { commands } from "../src/cli/commands/index.ts";
import { loadAvatarContext } from "../src/cli/avatarContext.ts";
import { createFkData, forwardKinematics, distance3 } from "../src/core/index.ts";
import { collisionModelOf } from "../src/core/collision/index.ts";
import { avatarRecord } from "../src/formats/avatarRecord.ts";
import { readAvatar } from "../src/formats/avatar/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { retargetProject } from "../src/formats/retargetProject.ts";
import { clipFromProject } from "../src/formats/bvh/projectClip.ts";
import { AVATAR_FIXTURES, writeAvatarFile } from "./fixtures/avatars.ts";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const food = JSON.parse(readFileSync(path.join(root, "examples/signs/food.json"), "utf8")) as unknown;
const dir = mkdtempSync(path.join(tmpdir(), "elbowroom-retarget-record-"));
const file = path.join(dir, "child.vrm");
let bytes: Buffer;

beforeAll(async () => {
  bytes = Buffer.from(await writeAvatarFile(AVATAR_FIXTURES.child));
  writeFileSync(file, bytes);
  await loadAvatarContext(file);
});

interface Out {
  project: { avatar?: { file: string; sha256: string; stature: number; missing: string[] } };
}

describe("retarget onto an avatar records the avatar", () => {
  it("CLI retarget { project, avatar }: the project's `avatar` is the file's name and SHA-256 and its measured model; reopened without the file it is on that model, every frame's joints where the avatar's FK puts them (1e-12 m)", async () => {
    const out = commands.retarget.run({ project: food, avatar: file }) as Out;
    const record = out.project.avatar!;
    expect(record.file).toBe("child.vrm");
    expect(record.sha256).toBe(createHash("sha256").update(bytes).digest("hex"));
    const avatar = (await readAvatar(new Uint8Array(bytes), "child.vrm")).avatar;
    expect(record.stature).toBe(avatar.model.stature);
    expect(record.missing).toEqual(avatar.missing);

    // Reopened (no file at hand): the model is rebuilt from the record, and the keys play on it as on the avatar.
    const reopened = parseProject(JSON.stringify(out.project));
    expect(reopened.avatar?.sha256).toBe(record.sha256);
    expect(reopened.model.landmarks.map((l) => [l.name, Array.from(l.offset)])).toEqual(avatar.model.landmarks.map((l) => [l.name, Array.from(l.offset)]));
    const onRecord = clipFromProject(reopened);
    // The record carries the avatar's capsules fitted to its mesh (`collision`) as well as its
    // measurements; contacts land on the collision model's skin, so the reopened project plays as
    // the avatar with its fitted capsules (without them FOOD's joints differ by up to 13 mm).
    expect(collisionModelOf(reopened.model)).toEqual(collisionModelOf(avatar.model));
    const onAvatar = clipFromProject(retargetProject(parseProject(JSON.stringify(food)), avatar.model).project);
    expect(onRecord.frames.length).toBe(onAvatar.frames.length);
    const a = createFkData(reopened.model), b = createFkData(avatar.model);
    let worst = 0;
    onRecord.frames.forEach((pose, f) => {
      forwardKinematics(reopened.model, pose, a);
      forwardKinematics(avatar.model, onAvatar.frames[f], b);
      for (let j = 0; j < a.worldPosition.length; j++) worst = Math.max(worst, distance3(a.worldPosition[j], b.worldPosition[j]));
    });
    // Measured 5e-16 m (the keys pass through the JSON document).
    expect(worst).toBeLessThan(1e-12);
  }, 60_000);

  it("a project recorded on one avatar, retargeted onto another body, does not keep the old record; onto its own model it does", async () => {
    const avatar = (await readAvatar(new Uint8Array(bytes), "child.vrm")).avatar;
    const onChild = retargetProject(parseProject(JSON.stringify(food)), avatar.model, {}, { avatar: avatarRecord("child.vrm", "a".repeat(64), avatar.model, avatar.missing) }).project;
    expect(onChild.avatar?.file).toBe("child.vrm");
    expect(retargetProject(onChild, onChild.model).project.avatar?.file).toBe("child.vrm");
    const out = commands.retarget.run({ project: JSON.parse(JSON.stringify({ ...(commands.retarget.run({ project: food, avatar: file }) as Out).project })), model: { stature: 1.8 } }) as Out;
    expect(out.project.avatar).toBeUndefined();
    expect(parseProject(JSON.stringify(out.project)).model.stature).toBe(1.8);
  }, 60_000);
});
