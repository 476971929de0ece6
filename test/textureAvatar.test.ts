// The texture-padded test avatar (test/fixtures/textureAvatar.ts, used by the avatar-open benchmark) is a valid file whose
// texture changes nothing that is measured.
import { inflateSync } from "node:zlib";
import { describe, expect, it } from "vitest";
import { readAvatar } from "../src/formats/avatar/index.ts";
import { AVATAR_FIXTURES, writeAvatarFile } from "./fixtures/avatars.ts";
import { noisePng, withTexture } from "./fixtures/textureAvatar.ts";

describe("texture-padded avatar", () => {
  it("the PNG is valid: signature, IHDR of the size asked, and IDAT inflating to height rows of 1 + 4 × width bytes", () => {
    const png = noisePng(33, 7);
    expect(Array.from(png.subarray(0, 8))).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    expect(png.toString("ascii", 12, 16)).toBe("IHDR");
    expect([png.readUInt32BE(16), png.readUInt32BE(20)]).toEqual([33, 7]);
    const idat = png.indexOf("IDAT");
    expect(inflateSync(png.subarray(idat + 4, idat + 4 + png.readUInt32BE(idat - 4))).length).toBe(7 * (1 + 4 * 33));
  });

  it("grows the file by the texture, and reads as the same avatar: the same model, bit for bit", async () => {
    const plain = await writeAvatarFile(AVATAR_FIXTURES.vrm1);
    const padded = withTexture(plain, 256, 256);
    expect(padded.byteLength - plain.byteLength).toBeGreaterThan(256 * 256 * 4);
    const a = (await readAvatar(plain, "a.vrm")).avatar.model, b = (await readAvatar(padded, "b.vrm")).avatar.model;
    expect(b.landmarks.map((l) => [l.name, Array.from(l.offset)])).toEqual(a.landmarks.map((l) => [l.name, Array.from(l.offset)]));
    expect(b.joints.map((j) => Array.from(j.offset))).toEqual(a.joints.map((j) => Array.from(j.offset)));
  }, 60_000);
});
