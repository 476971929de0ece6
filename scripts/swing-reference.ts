/**
 * How close hands come to the swing reference's singular direction (straight behind the
 * shoulder): samples random right-arm and collar poses inside the joint limits, collects the
 * directions from the shoulder to points of the hand (collar frame), and reports the nearest to
 * straight behind, and the direction farthest from all of them (where a singular direction would
 * be best placed).
 *
 *   npx tsx scripts/swing-reference.ts
 */
import {
  createArmChain,
  createBodyModel,
  createFkData,
  createPose,
  forwardKinematics,
  normalize3,
  rotateVec3Inverse,
  vec3,
  violations,
} from "../src/core/index.ts";
import { seededRandom } from "../bench/harness.ts";

const model = createBodyModel();
const data = createFkData(model);
const pose = createPose(model);
const chain = createArmChain(model, "right");
const random = seededRandom(11);
const joints = [chain.collar, chain.shoulder, chain.elbow, chain.wrist].map((j) => model.joints[j]);
const points = ["rightIndexTip", "rightMiddleTip", "rightLittleTip", "rightThumbTip", "rightPalm", "rightHandBack"].map((n) => model.landmarkIndex.get(n)!);

const SAMPLES = 600_000;
const directions: Float64Array[] = [];
while (directions.length < SAMPLES) {
  pose.angles.fill(0);
  for (const j of joints) j.dofs.forEach((d, k) => (pose.angles[j.dofOffset + k] = d.min + (d.max - d.min) * random()));
  if (violations(model, pose).length > 0) continue;
  forwardKinematics(model, pose, data);
  const shoulder = data.worldPosition[chain.shoulder];
  for (const p of points) {
    const q = data.landmarkPosition[p];
    const v = vec3(q[0] - shoulder[0], q[1] - shoulder[1], q[2] - shoulder[2]);
    directions.push(normalize3(v, rotateVec3Inverse(v, data.worldRotation[chain.collar], v)));
  }
}

/** Degrees from `c` to the nearest sampled hand direction (stops early below `floor`). */
const angleTo = (c: ArrayLike<number>, floor = -1) => {
  let cosMax = -1;
  const cosFloor = Math.cos((floor * Math.PI) / 180);
  for (const d of directions) {
    const cos = c[0] * d[0] + c[1] * d[1] + c[2] * d[2];
    if (cos > cosMax) {
      cosMax = cos;
      if (floor >= 0 && cos > cosFloor) break;
    }
  }
  return (Math.acos(Math.min(1, cosMax)) * 180) / Math.PI;
};
let best = { clearance: -1, direction: [0, 0, 0] };
const candidates = 4000;
for (let i = 0; i < candidates; i++) {
  // Fibonacci sphere
  const z = 1 - (2 * (i + 0.5)) / candidates, r = Math.sqrt(1 - z * z), phi = i * Math.PI * (3 - Math.sqrt(5));
  const c = [r * Math.cos(phi), r * Math.sin(phi), z];
  const clearance = angleTo(c, best.clearance);
  if (clearance > best.clearance) best = { clearance, direction: c };
}
const [x, y, z] = best.direction;
console.log(`hand directions sampled: ${directions.length}`);
console.log(`straight behind the shoulder: nearest hand direction ${angleTo([0, 0, -1]).toFixed(1)}°`);
console.log(`farthest direction (collar frame, x left, y up, z forward): [${x.toFixed(3)}, ${y.toFixed(3)}, ${z.toFixed(3)}], ${best.clearance.toFixed(1)}° from every hand direction`);
// canonical (x, y, z) = collar (x, z, −y); the front is the negation of the singular direction.
console.log(`as a swing front (canonical right-arm frame): [${(-x).toFixed(3)}, ${(-z).toFixed(3)}, ${y.toFixed(3)}]`);

