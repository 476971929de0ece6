/** A project records its avatar (OPTIONAL field `avatar`) and opens without the file. */
import { createHash } from "node:crypto";
import { beforeAll, describe, expect, it } from "vitest";
import { type AvatarFile, readAvatar } from "../src/formats/avatar/index.ts";
import { avatarRecord, avatarRecordStatus } from "../src/formats/avatarRecord.ts";
import { createProject, parseProject, projectFromJson, projectToJson, serializeProject } from "../src/formats/projectDocument.ts";
import { AVATAR_FIXTURES, writeAvatarFile } from "./fixtures/avatars.ts";

let file: AvatarFile;
let bytes: ArrayBuffer;
beforeAll(async () => {
  bytes = await writeAvatarFile(AVATAR_FIXTURES.vrm0);
  file = await readAvatar(bytes, "alice.vrm");
});

function projectOnAvatar() {
  const json = projectToJson(createProject());
  return { ...json, model: { stature: file.avatar.model.stature }, avatar: avatarRecord(file.name, file.sha256, file.avatar.model, file.avatar.missing) };
}

describe("a project's avatar record", () => {
  it("records the file name, the SHA-256 of its bytes (as Node's crypto computes it) and the measured model", () => {
    expect(file.sha256).toBe(createHash("sha256").update(new Uint8Array(bytes)).digest("hex"));
    const record = projectOnAvatar().avatar;
    expect(record.file).toBe("alice.vrm");
    expect(record.missing).toEqual(["upperChest"]);
  });

  it("opens without the file: the model rebuilt from the record is the avatar's, bit for bit, and the status says it is the recorded proportions", () => {
    const project = parseProject(JSON.stringify(projectOnAvatar()));
    const a = file.avatar.model, b = project.model;
    expect(b.joints.map((j) => [j.name, Array.from(j.offset), j.dofs.map((d) => [d.min, d.max, Array.from(d.axis)])])).toEqual(
      a.joints.map((j) => [j.name, Array.from(j.offset), j.dofs.map((d) => [d.min, d.max, Array.from(d.axis)])]),
    );
    expect(b.landmarks.map((l) => [l.name, l.joint, Array.from(l.offset)])).toEqual(a.landmarks.map((l) => [l.name, l.joint, Array.from(l.offset)]));
    expect(avatarRecordStatus(project.avatar!, null)).toBe("avatar alice.vrm is not loaded: showing its recorded proportions (1.60 m) on the default figure; open the file to see the avatar");
    expect(avatarRecordStatus(project.avatar!, { name: "alice.vrm", sha256: file.sha256 })).toBe("avatar alice.vrm");
    expect(avatarRecordStatus(project.avatar!, { name: "bob.vrm", sha256: "0".repeat(64) })).toMatch(/^avatar bob\.vrm is not the recorded alice\.vrm/);
  });

  it("survives save → open → save unchanged", () => {
    const project = projectFromJson(projectOnAvatar());
    const text = serializeProject(project);
    expect(serializeProject(parseProject(text))).toBe(text);
    expect(JSON.parse(text).avatar.sha256).toBe(file.sha256);
  });

  it("is optional: a project without it is the default figure and is written without it", () => {
    const json = projectToJson(projectFromJson(projectToJson(createProject(1.6))));
    expect("avatar" in json).toBe(false);
    expect(json.model.stature).toBe(1.6);
  });

  it("a bad record names the field", () => {
    const bad = projectOnAvatar();
    expect(() => projectFromJson({ ...bad, avatar: { ...bad.avatar, sha256: "xyz" } })).toThrow(/^avatar\.sha256: expected 64 lower-case hex digits/);
    const offsets = Object.fromEntries(Object.entries(bad.avatar.offsets).filter(([name]) => name !== "rightHand"));
    expect(() => projectFromJson({ ...bad, avatar: { ...bad.avatar, offsets } })).toThrow("avatar.offsets.rightHand: missing");
  });
});
