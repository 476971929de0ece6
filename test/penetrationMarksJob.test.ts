// The penetration marks off the edit path (src/app/timeline/penetrationMarksJob.ts): starting a
// job samples nothing; idle slices sample the frames in order and deliver exactly the one-pass
// marks; an edit (a new animation) started while a pass runs cancels it, and the marks delivered
// are the edited animation's.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { type Animation, animationDuration, retimeKeys, trackNames } from "../src/animation/index.ts";
import { createPose } from "../src/core/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { type PenetrationMark, PenetrationMarksJob, PenetrationMarksPass, penetrationMarks } from "../src/app/timeline/penetrationMarksJob.ts";

/**
 * FOOD with its left hand sent into the chest at 0.4 s (path keys, the target 2 cm in front of the
 * spine): the default playback avoids the body and rests on the skin, so the example itself has no
 * marks; this one enters the body at frames 10–14 whatever the elevation.
 */
const food = () => {
  const doc = JSON.parse(readFileSync(new URL("../examples/signs/food.json", import.meta.url), "utf8"));
  for (const k of doc.keys) {
    if (k.id === "k12") k.ik.target = [0, 1.25, 0.02];
    if (["k7", "k12", "k17"].includes(k.id)) k.interpolation.mode = "path";
  }
  return parseProject(JSON.stringify(doc));
};

/** A scheduler run by hand: each slice may sample `perSlice` frames. */
function manualIdle(perSlice: number) {
  const queue: ((more: () => boolean) => void)[] = [];
  return {
    queue,
    idle: (slice: (more: () => boolean) => void) => void queue.push(slice),
    drain(): number {
      let slices = 0;
      while (queue.length > 0) {
        let n = 0;
        queue.shift()!(() => ++n < perSlice);
        slices++;
      }
      return slices;
    },
  };
}

const pass = (p: ReturnType<typeof food>, animation: Animation) => new PenetrationMarksPass(animation, p.model, p.model, createPose(p.model), animationDuration(animation), p.fps);

describe("penetration marks job", () => {
  it("samples nothing when started; 10-frame idle slices deliver the one-pass marks once; a key edit moves them", () => {
    const p = food();
    const before = penetrationMarks(p.animation, p.model, p.model, createPose(p.model), animationDuration(p.animation), p.fps);
    expect(before.length).toBeGreaterThan(0);
    const delivered: PenetrationMark[][] = [];
    const m = manualIdle(10);
    const job = new PenetrationMarksJob((marks) => delivered.push(marks), m.idle);
    job.start(pass(p, p.animation));
    expect(job.pending).toBe(true);
    expect(delivered).toEqual([]); // the edit returns before any frame is sampled
    const frames = Math.round(animationDuration(p.animation) * p.fps) + 1;
    expect(m.drain()).toBe(Math.ceil(frames / 10));
    expect(delivered).toEqual([before]);
    expect(job.pending).toBe(false);

    // The edit: every key 1 s later (30 frames at FOOD's 30 fps) — the marks follow, 30 frames on.
    const ids = trackNames.flatMap((t) => p.animation.tracks[t].keys.map((k) => k.id));
    retimeKeys(p.animation, null, ids, (t) => t + 1, (t) => Math.round(t * p.fps) / p.fps);
    job.start(pass(p, p.animation));
    m.drain();
    expect(delivered).toHaveLength(2);
    const after = delivered[1];
    expect(after).toEqual(penetrationMarks(p.animation, p.model, p.model, createPose(p.model), animationDuration(p.animation), p.fps));
    expect(after.map((k) => k.frame)).toEqual(before.map((k) => k.frame + p.fps));
  });

  it("an edit during a pass cancels it: only the newest animation's marks are delivered, and settled() waits for them", async () => {
    const p = food();
    const edited = structuredClone(p.animation);
    const ids = trackNames.flatMap((t) => edited.tracks[t].keys.map((k) => k.id));
    retimeKeys(edited, null, ids, (t) => t + 0.5, (t) => Math.round(t * p.fps) / p.fps);
    const delivered: PenetrationMark[][] = [];
    const m = manualIdle(5);
    const job = new PenetrationMarksJob((marks) => delivered.push(marks), m.idle);
    job.start(pass(p, p.animation));
    let n = 0;
    m.queue.shift()!(() => ++n < 5); // part of the first pass
    job.start(pass(p, edited));
    let settled = false;
    const wait = job.settled().then(() => (settled = true));
    await Promise.resolve();
    expect(settled).toBe(false);
    m.drain();
    await wait;
    expect(delivered).toEqual([penetrationMarks(edited, p.model, p.model, createPose(p.model), animationDuration(edited), p.fps)]);
    await job.settled(); // nothing running: at once
  });
});
