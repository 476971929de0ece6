// Benchmark: main-thread time of one pointer-move of an IK target drag on a skinned avatar in the
// posing app, in Chromium: the edit, both arms' recovery, the avatar adapter posing the file's own
// bones (the skinned mesh's skeleton) and the handles. As bench/app-drag.ts, with an avatar made
// by code (test/fixtures/avatars.ts) opened first through File → Open avatar….
//
//   npx tsx bench/avatar-drag.ts [--avatar aPoseRolled] [--detail 2.5] [--moves 3000]
//
// `--detail` thickens the fixture's mesh (2.5 ≈ a 10 MB file). Synthetic pointermove events are
// dispatched synchronously in the page (cross-origin isolated: ≈5 µs performance.now()), each timed
// with performance.now(); warm-up moves are discarded; the frame after a move (panel sync + draw
// calls, no GPU wait; the GPU skinning runs in SwiftShader) is timed apart.
import { AVATAR_FIXTURES, type AvatarFixtureKey, writeAvatarFile } from "../test/fixtures/avatars.ts";
import { openApp } from "../e2e/support/app.ts";
import { startTargetDrag } from "./pointerDrag.ts";

const arg = (name: string, fallback: string) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const KEY = arg("avatar", "aPoseRolled") as AvatarFixtureKey;
const DETAIL = Number(arg("detail", "1"));
const MOVES = Number(arg("moves", "3000"));
const WARMUP = 300;

const fixture = { ...AVATAR_FIXTURES[KEY], detail: DETAIL };
const bytes = Buffer.from(await writeAvatarFile(fixture));
const fileName = `${fixture.name}.${fixture.format === "glb" ? "glb" : "vrm"}`;

const app = await openApp({ isolated: true });
try {
  const { page } = app;
  await page.getByRole("button", { name: "Front", exact: true }).click();
  const opened = Date.now();
  await page.setInputFiles('input[aria-label="open avatar file"]', { name: fileName, mimeType: "application/octet-stream", buffer: bytes });
  await page.locator(".avatar-status").waitFor({ state: "visible" });
  const openMs = Date.now() - opened;
  const shown = await page.evaluate(() => window.__elbowroom!.avatar.shown());
  if (!shown) throw new Error(`bench: ${fileName} did not open: ${await page.locator(".avatar-message").textContent()}`);
  await startTargetDrag(page, MOVES, WARMUP, "avatarHand");
  const result = await page.evaluate((warmup) => {
    const drag = window.__pointerDrag!;
    drag.time(warmup);
    const { canvas, events, times } = drag;
    const hook = window.__elbowroom!;
    const frames = new Float64Array(100);
    for (let i = 0; i < frames.length; i++) {
      canvas.dispatchEvent(events[i]);
      frames[i] = hook.timeFrame();
    }
    return { isolated: crossOriginIsolated, times: Array.from(times), frames: Array.from(frames) };
  }, WARMUP);
  await page.mouse.up();
  const q = (xs: number[], f: number) => [...xs].sort((a, b) => a - b)[Math.min(xs.length - 1, Math.floor(f * xs.length))];
  const ms = (v: number) => `${v.toFixed(3)} ms`;
  console.log(`Chromium ${await app.browser.version()}, avatar ${fileName} (${(bytes.length / 2 ** 20).toFixed(1)} MiB, ${shown.pickMeshes} pick meshes), ${MOVES} pointer-moves after ${WARMUP} warm-up, timer ${result.isolated ? "≈5 µs (isolated)" : "100 µs"}`);
  console.log(`open (File → Open avatar… to the status line, wall clock incl. the test harness): ${openMs} ms`);
  console.log(`pointer-move (edit + recovery of both arms + avatar bones + handles): median ${ms(q(result.times, 0.5))}, p95 ${ms(q(result.times, 0.95))}, max ${ms(Math.max(...result.times))}`);
  console.log(`frame at the next rAF (panel sync + draw calls, no GPU wait): median ${ms(q(result.frames, 0.5))}, p95 ${ms(q(result.frames, 0.95))}`);
  if (app.errors.length) console.log("page errors:", app.errors);
} finally {
  await app.close();
}
