/**
 * The allocation probe of `allocation-probe.ts`, for the collision hot paths: the collision-free
 * elevation intervals (near the body, limits, ± hands) and a playback frame with avoidance on
 * both arms (CLOTHES, hands on) — prepared inputs, one call site per case, heapUsed before and
 * after 20 000 calls following gc(), median of seven rounds.
 *
 *   node --expose-gc --max-semi-space-size=64 --import tsx bench/collision-allocation-probe.ts
 */
import { readFileSync } from "node:fs";
import { createElevationIntervals, createLimitModel, createPose, forwardKinematics } from "../src/core/index.ts";
import { articulatorCapsule, collisionModelOf, feasibleElevationOutside } from "../src/core/collision/index.ts";
import { animationDuration, createEvaluator, evaluate } from "../src/animation/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { armFixture } from "./fixtures.ts";
import { seededRandom } from "./harness.ts";

const gc = (globalThis as { gc?: () => void }).gc;
if (!gc) throw new Error("run with node --expose-gc (see the header of this file)");

function bytesPerCall(f: (i: number) => void): number {
  const calls = 20_000;
  const rounds: number[] = [];
  for (let r = 0; r < 7; r++) {
    for (let i = 0; i < calls; i++) f(i); // warm up / settle the JIT
    gc!();
    const before = process.memoryUsage().heapUsed;
    for (let i = 0; i < calls; i++) f(i);
    rounds.push((process.memoryUsage().heapUsed - before) / calls);
  }
  return rounds.sort((a, b) => a - b)[3];
}

const f = armFixture("right");
const limitModel = createLimitModel(f.model);
const collisionModel = collisionModelOf(f.model);
const out = createElevationIntervals();
const random = seededRandom(165);
forwardKinematics(f.model, createPose(f.model), f.data);
const names = ["chin", "mouth", "sternum", "navel", "rightUpperChest", "leftUpperChest", "rightCheek", "forehead"];
const targets = new Float64Array(3 * 1024);
for (let i = 0; i < 1024; i++) {
  const p = f.data.landmarkPosition[f.model.landmarkIndex.get(names[i % names.length])!];
  for (let k = 0; k < 3; k++) targets[3 * i + k] = p[k] + 0.4 * (random() - 0.5);
}
const plain = { limits: true, limitModel, collisionModel };
const withHands = { ...plain, hand: { excused: articulatorCapsule(collisionModel, "right", f.ik.articulator) } };
function intervals(options: typeof plain): (i: number) => void {
  return (i) => {
    const k = i & 1023;
    f.ik.target[0] = targets[3 * k];
    f.ik.target[1] = targets[3 * k + 1];
    f.ik.target[2] = targets[3 * k + 2];
    feasibleElevationOutside(f.model, f.chain, f.pose, f.data, f.ik, out, options);
  };
}

const clothes = parseProject(readFileSync(new URL("../examples/signs/clothes.json", import.meta.url), "utf8")).animation;
const evaluator = createEvaluator(clothes.model, { collisions: "avoid", skinContacts: true, avoidHands: true });
const pose = createPose(clothes.model);
const end = animationDuration(clothes);
const times = Float64Array.from({ length: 1024 }, (_, i) => (end * i) / 1023);
// The same times as numbers already on the heap (a tagged array: the {} keeps its elements
// tagged), as the app's clock hands them over: read from the Float64Array above, each time is
// boxed by this loop itself (16 bytes) to cross the call into `evaluate`, before the frame begins.
const heapTimes: number[] = Array.from(times);
(heapTimes as unknown[]).push({});

const rows: [string, number][] = [
  ["feasibleElevationOutside (near the body, limits)", bytesPerCall(intervals(plain))],
  ["feasibleElevationOutside (… with hands)", bytesPerCall(intervals(withHands))],
  ["evaluate, avoidance on, both arms path, hands on (CLOTHES)", bytesPerCall((i) => evaluate(clothes, times[i & 1023], pose, evaluator))],
  ["… the time already a heap number (the frame's own bytes)", bytesPerCall((i) => evaluate(clothes, heapTimes[i & 1023], pose, evaluator))],
];
for (const [name, bytes] of rows) console.log(`${name.padEnd(60)} ${bytes.toFixed(1)} bytes/call`);
