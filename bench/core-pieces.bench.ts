/**
 * Issue 17: the solve's and the recovery's hot functions on their own, with the torso posed and
 * held (fixtures.heldTorsoPoses: the torso, collar, wrist and fingers of one random pose, FK run
 * on it, so the memos hold what an IK drag finds) — each cycling through 1024 prepared inputs
 * where the function takes varying inputs. shoulderFrame's memo hit and one-angle miss,
 * swingTwistAngles and jointRotation are in core.bench.ts.
 */
import { type Pose, articulatorInHand, createFkData, forwardKinematics } from "../src/core/index.ts";
import { chooseElbowInto } from "../src/core/armSolver.ts";
import {
  aimRotationScaled,
  alignRotationScaled,
  forearmVector,
  forearmVectorPosed,
  shoulderFrame,
  worldToCanonical,
} from "../src/core/armGeometry.ts";
import { quat } from "../src/core/math/quat.ts";
import { vec3 } from "../src/core/math/vec3.ts";
import { armFixture, heldTorsoPoses, posedRequests } from "./fixtures.ts";
import { bench, seededRandom } from "./harness.ts";

const N = 1024;
const MASK = N - 1;
const GROUP = "core pieces";

const f = armFixture("right");
const h = heldTorsoPoses(f, N);
const pose: Pose = h.poses[0];
forwardKinematics(f.model, pose, f.data);
f.ik.wrist.set(h.wrist);
const shoulder = vec3();
const collar = quat();
collar.set(shoulderFrame(f.model, f.chain, pose, f.data, shoulder));

{
  // Every torso angle new each call: the path to the collar placed anew, every rotation on it
  // recomputed (the solve's first step when the torso moved).
  const r = posedRequests(f.model, N, 21);
  const data = createFkData(f.model);
  const out = vec3();
  bench(
    "shoulderFrame, all torso angles new (path placed anew)",
    (i) => {
      shoulderFrame(f.model, f.chain, r.poses[i & MASK], data, out);
    },
    { group: GROUP, note: "a new random torso and collar each call: every joint rotation on the path recomputed and placed" },
  );
}

{
  const out = vec3();
  bench(
    "worldToCanonical",
    (i) => {
      const k = 3 * (i & MASK);
      out[0] = h.targets[k];
      out[1] = h.targets[k + 1];
      out[2] = h.targets[k + 2];
      worldToCanonical(f.chain, collar, shoulder, out, out);
    },
    { group: GROUP, note: "the target into the canonical shoulder frame (torso held)" },
  );
}

{
  const out = vec3();
  bench(
    "forearmVectorPosed, wrist and fingers seen (memo hit)",
    () => {
      forearmVectorPosed(f.model, f.chain, pose, f.data, f.ik, out);
    },
    { group: GROUP, note: "b from FK's memoised wrist and finger rotations (what the solve and the recovery call)" },
  );
  bench(
    "forearmVector, wrist from its angles",
    () => {
      forearmVector(f.model, f.chain, pose, f.data, f.ik, out);
    },
    { group: GROUP, note: "b with the wrist's rotation computed from ik.wrist (the limits' and the intervals' route)" },
  );
  bench(
    "articulatorInHand, fingers seen (memo hit)",
    () => {
      articulatorInHand(f.model, pose, f.data, f.ik.articulator, f.chain.wrist, out);
    },
    { group: GROUP, note: "the index fingertip in the hand's frame: three finger joints, memoised rotations" },
  );
}

// Random A0 and canonical targets: directions uniform on the sphere, lengths over the arm's reach.
const random = seededRandom(41);
function vectors(lo: number, hi: number): Float64Array {
  const out = new Float64Array(4 * N);
  for (let k = 0; k < N; k++) {
    const z = 2 * random() - 1, a = 2 * Math.PI * random(), s = Math.sqrt(1 - z * z), len = lo + (hi - lo) * random();
    out[4 * k] = len * s * Math.cos(a);
    out[4 * k + 1] = len * s * Math.sin(a);
    out[4 * k + 2] = len * z;
    out[4 * k + 3] = len;
  }
  return out;
}

{
  const a0s = vectors(0.2, 0.75);
  const a0 = new Float64Array(4);
  const out = quat();
  bench(
    "alignRotationScaled",
    (i) => {
      const o = 4 * (i & MASK);
      a0[0] = a0s[o];
      a0[1] = a0s[o + 1];
      a0[2] = a0s[o + 2];
      a0[3] = a0s[o + 3];
      alignRotationScaled(a0, f.ik, out);
    },
    { group: GROUP, note: "R_s from A0 (random directions): one square root, two atan2 (includes copying A0 into its array)" },
  );
}

for (const mode of ["swing", "spherical"] as const) {
  const ts = vectors(0.1, 0.75);
  const t = new Float64Array(4);
  const out = quat();
  const g = armFixture("right", mode, f.model);
  bench(
    `aimRotationScaled, ${mode}`,
    (i) => {
      const o = 4 * (i & MASK);
      t[0] = ts[o];
      t[1] = ts[o + 1];
      t[2] = ts[o + 2];
      t[3] = ts[o + 3];
      aimRotationScaled(t, g.ik, out);
    },
    { group: GROUP, note: "R_t from the canonical target (random directions): φa, θa, ρ and the norm (includes copying t into its array)" },
  );
}

{
  // chooseElbow's reachable path (the solve inlines it and calls chooseElbowInto only when the
  // target is out of reach): the reach of each held-torso target, the current elbow random.
  const b = forearmVectorPosed(f.model, f.chain, pose, f.data, f.ik, vec3());
  const t = vec3();
  const reach = new Float64Array(N);
  for (let k = 0; k < N; k++) {
    t.set(h.targets.subarray(3 * k, 3 * k + 3));
    worldToCanonical(f.chain, collar, shoulder, t, t);
    reach[k] = Math.hypot(t[0], t[1], t[2]);
  }
  const current = Float64Array.from({ length: N }, () => f.chain.elbowMin + (f.chain.elbowMax - f.chain.elbowMin) * random());
  const io = new Float64Array(3);
  bench(
    "chooseElbow, reachable",
    (i) => {
      const k = i & MASK;
      io[0] = reach[k];
      io[1] = current[k];
      chooseElbowInto(f.chain, b, io);
    },
    { group: GROUP, note: "γ for a reach the arm has (held-torso targets), the root nearer a random current elbow (chooseElbowInto: scalars through an array)" },
  );
}
