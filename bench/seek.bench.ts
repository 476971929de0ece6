/**
 * Playback with avoidance as a function of time (src/animation/avoidanceHistory.ts): what a seek
 * costs — the walk of the avoidance history on its 1/120 s grid from the start of the arm's run
 * to the time — against sequential playback, which advances the history a grid frame or a few
 * per frame (at 120 fps none: every frame is a grid frame).
 */
import { readFileSync } from "node:fs";
import { createPose } from "../src/core/index.ts";
import { type Animation, animationDuration, createEvaluator, evaluate } from "../src/animation/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { bench } from "./harness.ts";

const N = 1024;
const MASK = N - 1;

function sign(name: string): Animation {
  return parseProject(readFileSync(new URL(`../examples/signs/${name}.json`, import.meta.url), "utf8")).animation;
}

/** Each call a seek: the times spread over the clip in a scrambled order, far from each other. */
function seekCase(name: string, animation: Animation): void {
  const evaluator = createEvaluator(animation.model);
  const pose = createPose(animation.model);
  const end = animationDuration(animation);
  const times = Float64Array.from({ length: N }, (_, i) => (end * ((i * 389) & MASK)) / N);
  bench(`seek, ${name}`, (i) => evaluate(animation, times[i & MASK], pose, evaluator), {
    group: "seek",
    note: `a frame after a far seek: the history walked from the run's start (${end.toFixed(2)} s clip, mean walk ${((end / 2) * 120).toFixed(0)} grid frames)`,
  });
}

/** Frames in order at `fps`, wrapping at the end (one seek back to 0 per pass). */
function sequentialCase(name: string, animation: Animation, fps: number): void {
  const evaluator = createEvaluator(animation.model);
  const pose = createPose(animation.model);
  const count = Math.floor(animationDuration(animation) * fps) + 1;
  const times = Float64Array.from({ length: count }, (_, i) => i / fps);
  bench(`sequential ${fps} fps, ${name}`, (i) => evaluate(animation, times[i % count], pose, evaluator), {
    group: "seek",
    note: `a frame of sequential playback: ${120 / fps - 1} grid frame(s) of history walked per frame`,
  });
}

const clothes = sign("clothes");
seekCase("CLOTHES", clothes);
for (const fps of [120, 60, 30]) sequentialCase("CLOTHES", clothes, fps);
seekCase("IDEA", sign("idea"));
