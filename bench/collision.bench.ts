/**
 * Issue 16: the collision-free elevation intervals of one arm (target under 20 µs) — the arm's
 * upper arm and forearm against the torso, neck and head, with and without the joint limits —
 * cycling through 1024 seeded targets near the body (a face or chest landmark ± 20 cm) and 1024
 * reachable ones anywhere.
 */
import { createElevationIntervals, createLimitModel, createPose, forwardKinematics } from "../src/core/index.ts";
import { collisionModelOf, feasibleElevationOutside } from "../src/core/collision/index.ts";
import { armFixture, reachableTargets } from "./fixtures.ts";
import { bench, seededRandom } from "./harness.ts";

const N = 1024;
const MASK = N - 1;
const f = armFixture("right");
const limitModel = createLimitModel(f.model);
const collisionModel = collisionModelOf(f.model);
const out = createElevationIntervals();

function nearBodyTargets(count: number, seed: number): Float64Array {
  const random = seededRandom(seed);
  const data = f.data;
  forwardKinematics(f.model, createPose(f.model), data);
  const names = ["chin", "mouth", "sternum", "navel", "rightUpperChest", "leftUpperChest", "rightCheek", "forehead"];
  const targets = new Float64Array(3 * count);
  for (let i = 0; i < count; i++) {
    const p = data.landmarkPosition[f.model.landmarkIndex.get(names[i % names.length])!];
    for (let k = 0; k < 3; k++) targets[3 * i + k] = p[k] + 0.4 * (random() - 0.5);
  }
  return targets;
}

for (const [kind, targets] of [["near the body", nearBodyTargets(N, 165)], ["reachable", reachableTargets(f, N, 61)]] as const) {
  for (const limits of [false, true]) {
    const options = { limits, limitModel, collisionModel };
    bench(
      `feasibleElevationOutside, ${kind}${limits ? ", with limits" : ""}`,
      (i) => {
        const k = i & MASK;
        f.ik.target[0] = targets[3 * k];
        f.ik.target[1] = targets[3 * k + 1];
        f.ik.target[2] = targets[3 * k + 2];
        feasibleElevationOutside(f.model, f.chain, f.pose, f.data, f.ik, out, options);
      },
      { group: "collision", note: `collision-free elevation intervals, one arm, index fingertip, target ${kind}${limits ? ", ∩ joint limits" : ""}` },
    );
  }
}
