// VRMA round trip in the browser: a sign retargeted onto a code-made VRM avatar and exported as .vrma
// (`export --format vrma --avatar`), then played in Chromium by the real loaders — three-vrm's
// VRMLoaderPlugin for the avatar, three-vrm-animation's VRMAnimationLoaderPlugin and
// createVRMAnimationClip for the animation, three.js's AnimationMixer — on a test page that imports
// the published ES modules (e2e/pages/vrma-roundtrip.html). Every humanoid bone the avatar has must
// be where elbowroom's FK of the avatar's model puts it, at sampled frames.
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import type { Server } from "node:http";
import { tmpdir } from "node:os";
import path from "node:path";
import type { Browser, Page } from "playwright-core";
import { Quaternion, Vector3 } from "three";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { commands } from "../src/cli/commands/index.ts";
import { loadAvatarContext } from "../src/cli/avatarContext.ts";
import { createFkData, forwardKinematics } from "../src/core/index.ts";
import { clipFromProject } from "../src/formats/bvh/projectClip.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { retargetProject } from "../src/formats/retargetProject.ts";
import { AVATAR_FIXTURES, writeAvatarFile } from "../test/fixtures/avatars.ts";
import { ROOT, launchBrowser, serve } from "./support/app.ts";

let browser: Browser;
let page: Page;
let server: Server;
const errors: string[] = [];

beforeAll(async () => {
  const served = await serve(ROOT);
  server = served.server;
  browser = await launchBrowser();
  page = await browser.newPage();
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(m.text());
  });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(`${served.url}e2e/pages/vrma-roundtrip.html`);
  await page.waitForFunction(() => "__vrmaRoundTrip" in window);
});

afterAll(async () => {
  await browser?.close();
  await new Promise<void>((resolve) => (server ? server.close(() => resolve()) : resolve()));
});

const dir = mkdtempSync(path.join(tmpdir(), "elbowroom-vrma-e2e-"));
const foodText = readFileSync(path.join(ROOT, "examples/signs/food.json"), "utf8");

interface Played {
  metaVersion: string;
  tracks: number;
  positions: ([number, number, number] | null)[][];
}

describe("VRMA round trip in Chromium", () => {
  // VRM 1.0 in T-pose; VRM 0.x facing −Z with its arms 5° down at rest; an A-posed VRM 1.0 with
  // twisted bone axes; a 1.2 m child with its arms 20° down. Where the rest is not a T-pose the
  // export writes rotations relative to it (the normalized bones start from it).
  const cases = [["vrm1", AVATAR_FIXTURES.vrm1], ["vrm0", AVATAR_FIXTURES.vrm0], ["vrm1", AVATAR_FIXTURES.aPoseRolled], ["vrm1", AVATAR_FIXTURES.child]] as const;
  for (const [key, fixture] of cases) {
    it(`FOOD exported onto ${fixture.name} (.vrma), played on the .vrm by three-vrm-animation in the page: every humanoid bone within 1e-6 m of elbowroom's FK at sampled frames`, async () => {
      const vrmBytes = Buffer.from(await writeAvatarFile(fixture));
      const file = path.join(dir, `${fixture.name}.vrm`);
      writeFileSync(file, vrmBytes);
      const { file: avatar } = await loadAvatarContext(file);
      const vrma = (await commands.export.stream!(foodText, { format: "vrma", avatar: file })) as Uint8Array;

      // What elbowroom's FK says: FOOD retargeted onto the avatar's model, in the file's scene frame.
      const model = avatar.avatar.model;
      const clip = clipFromProject(retargetProject(parseProject(foodText), model).project);
      const bones = Object.keys(avatar.bones).filter((b) => b in model.jointIndex);
      const frames = [0, 3, 7, 12, 18, clip.frames.length - 1];
      const played = (await page.evaluate(
        ([v, a, times, names]) => (window as unknown as { __vrmaRoundTrip: { play(...args: unknown[]): Promise<unknown> } }).__vrmaRoundTrip.play(v, a, times, names),
        [vrmBytes.toString("base64"), Buffer.from(vrma).toString("base64"), frames.map((f) => f / clip.fps), bones] as const,
      )) as Played;
      expect(played.metaVersion).toBe(key === "vrm1" ? "1" : "0");
      expect(played.tracks).toBeGreaterThan(bones.length / 2);

      const fk = createFkData(model);
      const facingInv = new Quaternion(...avatar.facing).invert();
      let worst = 0, moved = 0;
      frames.forEach((f, i) => {
        forwardKinematics(model, clip.frames[f], fk);
        bones.forEach((b, k) => {
          const at = played.positions[i][k];
          expect(at, b).not.toBeNull();
          const want = new Vector3().fromArray(fk.worldPosition[model.jointIndex[b as keyof typeof model.jointIndex]]).applyQuaternion(facingInv);
          worst = Math.max(worst, new Vector3(...at!).distanceTo(want));
          if (i > 0) moved = Math.max(moved, new Vector3(...at!).distanceTo(new Vector3(...played.positions[0][k]!)));
        });
      });
      // The sign moves the hands well away from where they start, so a frame slip would show.
      expect(moved).toBeGreaterThan(0.03);
      // Measured 2e-8 to 7e-8 m (float32 keys); the issue asks 1e-5 m.
      expect(worst).toBeLessThan(1e-6);
      expect(errors).toEqual([]);
    });
  }
});
