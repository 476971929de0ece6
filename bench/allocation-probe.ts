/**
 * A second look at the core's allocation, stripped to the calls themselves: prepared inputs,
 * one call site per case, heapUsed before and after 200 000 calls (20 000 for the heavier
 * intervals, limited solve and animation frame) following gc(), median of seven rounds, each
 * round after as many calls again to settle the JIT. The harness (bench/harness.ts) measures the same cases inside its timing
 * machinery, where V8's inlining decisions differ and boxed doubles show up more.
 *
 *   node --expose-gc --max-semi-space-size=64 --import tsx bench/allocation-probe.ts
 */
import { readFileSync } from "node:fs";
import {
  createElevationIntervals,
  createLimitModel,
  feasibleElevation,
  solveArmWithLimits,
  createArmChain,
  createArmIk,
  createArticulator,
  createBodyModel,
  createFkData,
  createPose,
  forwardKinematics,
  recoverArm,
  solveArm,
} from "../src/core/index.ts";
import { animationDuration, createEvaluator, evaluate } from "../src/animation/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { armFixture, reachableTargets } from "./fixtures.ts";

const gc = (globalThis as { gc?: () => void }).gc;
if (!gc) throw new Error("run with node --expose-gc (see the header of this file)");

const model = createBodyModel();
const data = createFkData(model);
const pose = createPose(model);
const chain = createArmChain(model, "right");
const ik = createArmIk("right", createArticulator(model, "right", "rightIndexTip"));
const tip = model.landmarkIndex.get("rightIndexTip")!;

const poses = Array.from({ length: 64 }, (_, k) => {
  const p = createPose(model);
  p.angles.forEach((_, i) => (p.angles[i] = Math.sin(i * 7.3 + k) * 0.5));
  return p;
});
const targets = poses.map((p) => forwardKinematics(model, p, data).landmarkPosition[tip].slice());

/** The seven rounds' bytes per call, sorted (the median is [3]; min and max show how steady they were). */
function bytesPerCall(f: (i: number) => void, calls = 200_000): number[] {
  const rounds: number[] = [];
  for (let r = 0; r < 7; r++) {
    for (let i = 0; i < calls; i++) f(i); // warm up / settle the JIT
    gc!();
    const before = process.memoryUsage().heapUsed;
    for (let i = 0; i < calls; i++) f(i);
    rounds.push((process.memoryUsage().heapUsed - before) / calls);
  }
  return rounds.sort((a, b) => a - b);
}

const rows: [string, number[]][] = [
  ["solveArm (random reachable targets)", bytesPerCall((i) => { ik.target.set(targets[i & 63]); solveArm(model, chain, pose, data, ik); })],
  ["recoverArm (random full poses)", bytesPerCall((i) => { recoverArm(model, chain, poses[i & 63], data, ik); })],
  ["forwardKinematics (random full poses)", bytesPerCall((i) => { forwardKinematics(model, poses[i & 63], data); })],
  ["forwardKinematics (one DOF changed)", bytesPerCall((i) => { pose.angles[3] = (i & 7) * 0.01; forwardKinematics(model, pose, data); })],
];

// The limits' hot paths, as bench/limits-intervals.bench.ts runs them: the exact feasible
// intervals and the clamped solve (intervals, nearest feasible elevation, solve or the limited
// fallback), cycling through 1024 seeded reachable targets and elevations all round the circle.
const f = armFixture("right");
const limitModel = createLimitModel(f.model);
const reachable = reachableTargets(f, 1024, 61, [0, 0, 0]);
const elevations = Float64Array.from({ length: 1024 }, (_, i) => -3 + (6 * i) / 1024);
const intervals = createElevationIntervals();
const clamp = { limits: "clamp", limitModel } as const;
function setTarget(k: number): void {
  f.ik.target[0] = reachable[3 * k];
  f.ik.target[1] = reachable[3 * k + 1];
  f.ik.target[2] = reachable[3 * k + 2];
}
rows.push(
  ["feasibleElevation (random reachable targets)", bytesPerCall((i) => { setTarget(i & 1023); feasibleElevation(f.model, f.chain, f.pose, f.data, f.ik, intervals, limitModel); }, 20_000)],
  ["solveArmWithLimits, clamp", bytesPerCall((i) => { const k = i & 1023; setTarget(k); f.ik.elevation = elevations[(k * 7) & 1023]; f.ik.wrist.fill(0); solveArmWithLimits(f.model, f.chain, f.pose, f.data, f.ik, clamp); }, 20_000)],
);

// One animation frame in path mode (CLOTHES: both arms solved, thumbs pinned), the default
// evaluator (avoidance on), played in order at 120 fps and round again: a frame in order is what
// playback costs (a time out of order is a seek, which walks the avoidance history from the
// run's start: bench/seek.bench.ts). The times are numbers already on the heap (a tagged array:
// the {} keeps its elements tagged), as the app's clock hands them over, so the probe loop boxes
// nothing into the call itself.
const clothes = parseProject(readFileSync(new URL("../examples/signs/clothes.json", import.meta.url), "utf8")).animation;
const evaluator = createEvaluator(clothes.model);
const framePose = createPose(clothes.model);
const frames = Math.floor(animationDuration(clothes) * 120) + 1;
const times: number[] = Array.from({ length: 1024 }, (_, i) => (i % frames) / 120);
(times as unknown[]).push({});
rows.push(["evaluate, CLOTHES (one frame, both arms path)", bytesPerCall((i) => evaluate(clothes, times[i & 1023], framePose, evaluator), 20_000)]);

for (const [name, r] of rows) console.log(`${name.padEnd(48)} ${r[3].toFixed(1)} bytes/call (rounds ${r[0].toFixed(1)}–${r[6].toFixed(1)})`);
