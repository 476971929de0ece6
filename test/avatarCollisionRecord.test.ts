/**
 * A project's avatar record carries the avatar's fitted collision capsules (OPTIONAL field
 * `avatar.collision`), so the project played without the file — the CLI's `sample`, the app before
 * the file is opened — collides, touches the skin and avoids the body as on the avatar.
 */
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { beforeAll, describe, expect, it } from "vitest";
import { loadAvatarContext } from "../src/cli/avatarContext.ts";
import { commands } from "../src/cli/commands/index.ts";
import { collisionModelOf, collisionOverridesOf, createCollisionModel } from "../src/core/collision/index.ts";
import { type AvatarFile, readAvatar } from "../src/formats/avatar/index.ts";
import { MAX_RECORD_CAPSULES } from "../src/formats/avatarCollisionRecord.ts";
import { avatarRecord } from "../src/formats/avatarRecord.ts";
import { createProject, parseProject, projectFromJson, projectToJson, serializeProject } from "../src/formats/projectDocument.ts";
import { AVATAR_FIXTURES, writeAvatarFile } from "./fixtures/avatars.ts";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const food = JSON.parse(readFileSync(path.join(root, "examples/signs/food.json"), "utf8")) as unknown;
const dir = mkdtempSync(path.join(tmpdir(), "elbowroom-collision-record-"));
const avatarPath = path.join(dir, "child.vrm");
let file: AvatarFile;

beforeAll(async () => {
  const bytes = new Uint8Array(await writeAvatarFile(AVATAR_FIXTURES.child));
  writeFileSync(avatarPath, bytes);
  await loadAvatarContext(avatarPath);
  file = await readAvatar(bytes, "child.vrm");
}, 60_000);

type Json = Record<string, unknown>;
function projectOnAvatar(): Json & { avatar: Json & { collision: Record<string, Json> } } {
  const json = projectToJson(createProject());
  return JSON.parse(JSON.stringify({ ...json, model: { stature: file.avatar.model.stature }, avatar: avatarRecord(file.name, file.sha256, file.avatar.model, file.avatar.missing) })) as never;
}
function withCollision(collision: unknown): Json {
  const p = projectOnAvatar();
  return { ...p, avatar: { ...p.avatar, collision } };
}
function withCapsule(name: string, change: Json): Json {
  const p = projectOnAvatar();
  return withCollision({ ...p.avatar.collision, [name]: { ...p.avatar.collision[name], ...change } });
}
/** Largest difference between two capsule lists of the same names: ends and radius, metres. */
function capsuleDifference(a: ReturnType<typeof collisionModelOf>, b: ReturnType<typeof collisionModelOf>): number {
  let worst = 0;
  for (const c of a.capsules) {
    const d = b.capsules.find((x) => x.name === c.name);
    if (!d) return Infinity;
    for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(c.a[k] - d.a[k]), Math.abs(c.b[k] - d.b[k]));
    worst = Math.max(worst, Math.abs(c.radius - d.radius));
  }
  return worst;
}

describe("the avatar record's collision capsules", () => {
  it("are written for a fitted avatar: every capsule the model collides with, in its order, the fit's additions naming the capsule they are beside", () => {
    const record = avatarRecord(file.name, file.sha256, file.avatar.model, file.avatar.missing);
    const fitted = collisionModelOf(file.avatar.model).capsules;
    expect(Object.keys(record.collision!)).toEqual(fitted.map((c) => c.name));
    expect(fitted.length).toBe(47);
    expect(record.collision!.face).toEqual({ like: "head", joint: "head", a: Array.from(fitted.find((c) => c.name === "face")!.a), b: Array.from(fitted.find((c) => c.name === "face")!.b), radius: fitted.find((c) => c.name === "face")!.radius });
    expect(record.collision!.chest.like).toBeUndefined();
    expect(record.collision!.chest.joint).toBe("upperChest");
  });

  it("reopened without the file, collisionModelOf(model) is the avatar's fitted collision model bit for bit; without the field it is the landmark-built one, its ends and radii up to 62.7 mm off", () => {
    const reopened = parseProject(JSON.stringify(projectOnAvatar()));
    expect(reopened.model).not.toBe(file.avatar.model);
    expect(collisionModelOf(reopened.model)).toEqual(collisionModelOf(file.avatar.model));
    // The JSON numbers read back as the same doubles.
    const fitted = collisionModelOf(file.avatar.model).capsules, rebuilt = collisionModelOf(reopened.model).capsules;
    expect(rebuilt.every((c, i) => c.radius === fitted[i].radius && [0, 1, 2].every((k) => c.a[k] === fitted[i].a[k] && c.b[k] === fitted[i].b[k]))).toBe(true);

    const old = projectOnAvatar();
    delete (old.avatar as Json).collision;
    const onOld = projectFromJson(old);
    expect(collisionOverridesOf(onOld.model)).toBeUndefined();
    expect(collisionModelOf(onOld.model)).toEqual(createCollisionModel(file.avatar.model, null));
    // What the field changes on this avatar: measured 62.7 mm (an end of a capsule; the fit's 5 added capsules aside).
    const built = collisionModelOf(onOld.model);
    expect(built.capsules.length).toBe(42);
    const gap = capsuleDifference(built, collisionModelOf(file.avatar.model));
    expect(gap).toBeGreaterThan(0.062);
    expect(gap).toBeLessThan(0.063);
  });

  it("save → open → save keeps the field unchanged", () => {
    const text = serializeProject(parseProject(JSON.stringify(projectOnAvatar())));
    expect(serializeProject(parseProject(text))).toBe(text);
    expect(JSON.parse(text).avatar.collision).toEqual(projectOnAvatar().avatar.collision);
  });

  it("an avatar read with fitCollision: false (landmark-built capsules) is recorded without the field", async () => {
    const unfitted = await readAvatar(new Uint8Array(readFileSync(avatarPath)), "child.vrm", { fitCollision: false });
    expect("collision" in avatarRecord(unfitted.name, unfitted.sha256, unfitted.avatar.model, unfitted.avatar.missing)).toBe(false);
  });

  it("CLI sample: FOOD retargeted onto the avatar plays without the file (the record) as with it (--avatar), every joint and landmark within 1e-12 m; an old record without the field plays up to 31.9 mm off", () => {
    const project = (commands.retarget.run({ project: food, avatar: avatarPath }) as { project: Json & { avatar: Json } }).project;
    const sample = (request: Json) => (commands.sample.run(request) as { frames: { positions: Record<string, number[]>; landmarks: Record<string, number[]>; penetrations: unknown }[] }).frames;
    const withFile = sample({ project, avatar: avatarPath });
    const worst = (frames: ReturnType<typeof sample>) => {
      expect(frames.length).toBe(withFile.length);
      let w = 0;
      frames.forEach((f, i) => {
        for (const part of ["positions", "landmarks"] as const) {
          for (const [name, p] of Object.entries(f[part])) {
            const q = withFile[i][part][name];
            w = Math.max(w, Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
          }
        }
      });
      return w;
    };
    expect(withFile.length).toBeGreaterThan(10);
    // Measured 0 m: the same keys, the same capsules.
    const onRecordFrames = sample({ project });
    expect(worst(onRecordFrames)).toBeLessThan(1e-12);
    // The penetration report is computed on the same capsules: the same pairs and depths.
    expect(onRecordFrames.map((f) => f.penetrations)).toEqual(withFile.map((f) => f.penetrations));
    const old = { ...project.avatar };
    delete old.collision;
    const off = worst(sample({ project: { ...project, avatar: old } }));
    // Measured 31.9 mm (the contacts land on the other capsules' skin, avoidance lifts the arms elsewhere).
    expect(off).toBeGreaterThan(0.0315);
    expect(off).toBeLessThan(0.0322);
  }, 120_000);

  describe("a bad field is one line naming it", () => {
    it.each([
      ["a capsule's radius out of range", () => withCapsule("chest", { radius: 0 }), /^avatar\.collision\.chest\.radius: expected a radius from 0\.0001 to 1 m, got 0$/],
      ["a radius too large", () => withCapsule("head", { radius: 2 }), /^avatar\.collision\.head\.radius: expected a radius from 0\.0001 to 1 m, got 2$/],
      ["a radius not finite", () => withCapsule("head", { radius: Number.NaN }), /^avatar\.collision\.head\.radius: expected the radius in metres/],
      ["an end of two numbers", () => withCapsule("rightForearm", { a: [0, 0] }), /^avatar\.collision\.rightForearm\.a: expected 3 numbers .*, got 2$/],
      ["an end too far", () => withCapsule("rightForearm", { b: [0, 1e5, 0] }), /^avatar\.collision\.rightForearm\.b\[1\]: expected metres within ±10000, got 100000$/],
      ["a joint that is not a bone", () => withCapsule("neck", { joint: "tail" }), /^avatar\.collision\.neck\.joint: expected a joint name of the model, got "tail"$/],
      ["a joint the capsule does not hang on", () => withCapsule("neck", { joint: "hips" }), /^avatar\.collision\.neck\.joint: expected "neck", the joint capsule "neck" hangs on, got "hips"$/],
      ["a capsule the model does not have", () => withCollision({ chset: { joint: "upperChest", a: [0, 0, 0], b: [0, 0, 0], radius: 0.1 } }), /^avatar\.collision\.chset: not a capsule of the model \(did you mean "chest"\?\)/],
      ["an added capsule beside no built one", () => withCapsule("face", { like: "face" }), /^avatar\.collision\.face\.like: "face" is not a built capsule of the model/],
      ["a built capsule naming one it is beside", () => withCapsule("chest", { like: "head" }), /^avatar\.collision\.chest\.like: "chest" is a built capsule of the model/],
      ["an unknown field of a capsule", () => withCapsule("chest", { radios: 0.1 }), /^avatar\.collision\.chest: unknown field "radios" \(did you mean "radius"\?\)/],
      ["a bad capsule name", () => withCollision({ __proto__x: {} }), /^avatar\.collision\.__proto__x: expected a capsule name \(a letter, then letters and digits, at most 64\), got "__proto__x"$/],
      ["not an object", () => withCollision([]), /^avatar\.collision: expected \{ capsule: \{ joint, a, b, radius \} \}/],
      [
        `more than ${MAX_RECORD_CAPSULES} capsules`,
        () => withCollision(Object.fromEntries(Array.from({ length: MAX_RECORD_CAPSULES + 1 }, (_, i) => [`extra${i}`, { like: "head", joint: "head", a: [0, 0, 0], b: [0, 0.1, 0], radius: 0.05 }]))),
        new RegExp(`^avatar\\.collision: expected at most ${MAX_RECORD_CAPSULES} capsules`),
      ],
    ])("%s", (_what, make, message) => {
      expect(() => projectFromJson(make())).toThrow(message);
    });

    it("the error is one line", () => {
      try {
        projectFromJson(withCapsule("chest", { radius: -1 }));
        expect.unreachable();
      } catch (e) {
        expect((e as Error).message).not.toContain("\n");
      }
    });
  });
});
