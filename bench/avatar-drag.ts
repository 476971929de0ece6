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

interface BenchWindow {
  __bench: { canvas: HTMLCanvasElement; events: PointerEvent[]; times: Float64Array };
}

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
  const p = await page.evaluate(() => window.__elbowroom!.project(window.__elbowroom!.ik().right.shownTarget));
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  await page.evaluate(
    ({ x, y, moves, warmup }) => {
      const canvas = document.querySelector("canvas.viewport-canvas") as HTMLCanvasElement;
      const hook = window.__elbowroom!;
      const events: PointerEvent[] = [];
      for (let i = 0; i < moves + warmup; i++) {
        const a = (i / 120) * 2 * Math.PI;
        const r = 25 + 15 * Math.sin(i / 37);
        events.push(new PointerEvent("pointermove", { clientX: x + r * Math.cos(a), clientY: y + r * Math.sin(a), pointerId: 1, pointerType: "mouse", isPrimary: true, buttons: 1, bubbles: true }));
      }
      // The moves must drive the avatar's own bones: two moves apart, its right hand bone has moved.
      canvas.dispatchEvent(events[0]);
      const b0 = hook.avatar.bones().rightHand;
      canvas.dispatchEvent(events[30]);
      const b1 = hook.avatar.bones().rightHand;
      const moved = Math.hypot(b1[0] - b0[0], b1[1] - b0[1], b1[2] - b0[2]);
      if (!(moved > 1e-3)) throw new Error(`bench: synthetic moves did not move the avatar's hand bone (${moved} m)`);
      for (let i = 0; i < warmup; i++) canvas.dispatchEvent(events[i]);
      (window as unknown as BenchWindow).__bench = { canvas, events, times: new Float64Array(moves) };
    },
    { x: p.x, y: p.y, moves: MOVES, warmup: WARMUP },
  );
  const result = await page.evaluate(() => {
    const { canvas, events, times } = (window as unknown as BenchWindow).__bench;
    for (let i = 0; i < times.length; i++) {
      const t0 = performance.now();
      canvas.dispatchEvent(events[300 + i]);
      times[i] = performance.now() - t0;
    }
    const hook = window.__elbowroom!;
    const frames = new Float64Array(100);
    for (let i = 0; i < frames.length; i++) {
      canvas.dispatchEvent(events[i]);
      frames[i] = hook.timeFrame();
    }
    return { isolated: crossOriginIsolated, times: Array.from(times), frames: Array.from(frames) };
  });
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
