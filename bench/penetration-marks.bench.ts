/**
 * The timeline's penetration marks (src/app/timeline/penetrationMarksJob.ts): what a full pass
 * over a clip of `MAX_SAMPLES` (2 400) frames costs — the work that ran on the edit path after
 * every key edit before it moved to idle slices — and what an edit now pays to start the pass
 * (its setup only: evaluator, pose, FK buffers; no frame sampled). FOOD stretched to 80 s at
 * 30 fps, so every frame of the 2 400 is sampled.
 */
import { readFileSync } from "node:fs";
import { animationDuration, retimeKeys, scaleAbout, trackNames } from "../src/animation/index.ts";
import { createPose } from "../src/core/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { MAX_SAMPLES, PenetrationMarksJob, PenetrationMarksPass, penetrationMarks } from "../src/app/timeline/penetrationMarksJob.ts";
import { bench } from "./harness.ts";

const project = parseProject(readFileSync(new URL("../examples/signs/food.json", import.meta.url), "utf8"));
const { model, animation, fps } = project;
const ids = trackNames.flatMap((t) => animation.tracks[t].keys.map((k) => k.id));
retimeKeys(animation, null, ids, scaleAbout(0, (MAX_SAMPLES - 1) / fps / animationDuration(animation)), (t) => Math.round(t * fps) / fps);
const duration = animationDuration(animation);
const shown = createPose(model);
if (Math.round(duration * fps) + 1 !== MAX_SAMPLES) throw new Error(`penetration-marks bench: expected ${MAX_SAMPLES} frames, got ${Math.round(duration * fps) + 1}`);

bench("full pass, 2 400 frames (was on the edit path)", () => void penetrationMarks(animation, model, model, shown, duration, fps), {
  group: "timeline penetration marks",
  note: "evaluate + penetrations per frame, FOOD stretched to 80 s at 30 fps",
  timeMs: 4000,
  allocationCalls: 2,
});

const job = new PenetrationMarksJob(() => {}, () => {});
bench("edit path now: start the pass", () => job.start(new PenetrationMarksPass(animation, model, model, shown, duration, fps)), {
  group: "timeline penetration marks",
  note: "evaluator and buffers set up, the frames left to idle slices",
  allocationCalls: 200,
});

let pass = new PenetrationMarksPass(animation, model, model, shown, duration, fps);
bench("one frame of an idle slice", () => {
  if (pass.done) pass = new PenetrationMarksPass(animation, model, model, shown, duration, fps);
  let n = 0;
  pass.run(() => ++n < 1);
}, { group: "timeline penetration marks", note: "evaluate + penetrations of one frame (a slice samples while ≥ 1 ms of idle time is left)" });
