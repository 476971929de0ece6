/**
 * Issue 6: the exact feasible elevation intervals of one arm (target under 20 µs), and the solve
 * with limits clamped, against the plain solve — cycling through 1024 seeded reachable targets.
 */
import { createElevationIntervals, createLimitModel, feasibleElevation, solveArmWithLimits } from "../src/core/index.ts";
import { armFixture, reachableTargets } from "./fixtures.ts";
import { bench } from "./harness.ts";

const N = 1024;
const MASK = N - 1;
const f = armFixture("right");
const limitModel = createLimitModel(f.model);
const targets = reachableTargets(f, N, 61, [0, 0, 0]); // both cases solve with the wrist at rest
const elevations = Float64Array.from({ length: N }, (_, i) => -3 + (6 * i) / N);
const out = createElevationIntervals();
const clamp = { limits: "clamp", limitModel } as const;

function setTarget(k: number): void {
  f.ik.target[0] = targets[3 * k];
  f.ik.target[1] = targets[3 * k + 1];
  f.ik.target[2] = targets[3 * k + 2];
}

bench(
  "feasibleElevation",
  (i) => {
    setTarget(i & MASK);
    feasibleElevation(f.model, f.chain, f.pose, f.data, f.ik, out, limitModel);
  },
  { group: "limits", note: "exact feasible intervals, one arm, index fingertip, random reachable target" },
);

bench(
  "solveArmWithLimits, clamp",
  (i) => {
    const k = i & MASK;
    setTarget(k);
    f.ik.elevation = elevations[(k * 7) & MASK];
    f.ik.wrist.fill(0);
    solveArmWithLimits(f.model, f.chain, f.pose, f.data, f.ik, clamp);
  },
  { group: "limits", note: "intervals + nearest feasible elevation + solve (or the limited fallback)" },
);
