/**
 * A second look at the core's allocation, stripped to the calls themselves: prepared inputs,
 * one call site per case, heapUsed before and after 200 000 calls following gc(), median of
 * seven rounds. The harness (bench/harness.ts) measures the same cases inside its timing
 * machinery, where V8's inlining decisions differ and boxed doubles show up more.
 *
 *   node --expose-gc --max-semi-space-size=64 --import tsx bench/allocation-probe.ts
 */
import {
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

function bytesPerCall(f: (i: number) => void): number {
  const calls = 200_000;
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

const rows: [string, number][] = [
  ["solveArm (random reachable targets)", bytesPerCall((i) => { ik.target.set(targets[i & 63]); solveArm(model, chain, pose, data, ik); })],
  ["recoverArm (random full poses)", bytesPerCall((i) => { recoverArm(model, chain, poses[i & 63], data, ik); })],
  ["forwardKinematics (random full poses)", bytesPerCall((i) => { forwardKinematics(model, poses[i & 63], data); })],
  ["forwardKinematics (one DOF changed)", bytesPerCall((i) => { pose.angles[3] = (i & 7) * 0.01; forwardKinematics(model, pose, data); })],
];
for (const [name, bytes] of rows) console.log(`${name.padEnd(40)} ${bytes.toFixed(1)} bytes/call`);
