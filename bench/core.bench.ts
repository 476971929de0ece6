/**
 * The core's hot paths (issue 2): one arm's solve and recovery, and full-body FK, each cycling
 * through 1024 prepared random inputs so that branch prediction cannot learn a single case.
 */
import { copyPose, createPose, forwardKinematics, recoverArm, solveArm } from "../src/core/index.ts";
import { bench } from "./harness.ts";
import { armFixture, countUnreachable, posedRequests, poseSampler, reachableTargets } from "./fixtures.ts";

const N = 1024;
const MASK = N - 1;

for (const mode of ["swing", "spherical"] as const) {
  const f = armFixture("right", mode);
  // The solve holds the wrist at rest (f.ik.wrist stays 0), so the targets are made with it at rest.
  const targets = reachableTargets(f, N, 11, f.ik.wrist);
  const elevations = Float64Array.from({ length: N }, (_, i) => -1 + (2 * i) / N);
  const unreachable = countUnreachable(f, targets, `solveArm, ${mode}`, f.ik.wrist, (k) => elevations[(k * 7) & MASK]);
  bench(
    `solveArm, ${mode}`,
    (i) => {
      const k = i & MASK;
      f.ik.target[0] = targets[3 * k];
      f.ik.target[1] = targets[3 * k + 1];
      f.ik.target[2] = targets[3 * k + 2];
      f.ik.elevation = elevations[(k * 7) & MASK];
      solveArm(f.model, f.chain, f.pose, f.data, f.ik);
    },
    { group: "core", note: `one arm, index fingertip, random reachable target (wrist at rest; ${unreachable} of ${N} unreachable)` },
  );
}

{
  // Issue 17's `posed` set: random torso, collar, wrists and fingers, both arms, each request
  // solved in its own pose (so FK's memoised torso and collar rotations change every call).
  const right = armFixture("right");
  const left = armFixture("left", "swing", right.model);
  const r = posedRequests(right.model, N, 21);
  bench(
    "solveArm, swing, posed",
    (i) => {
      const k = i & MASK;
      const f = r.sides[k] === "right" ? right : left;
      copyPose(f.pose, r.poses[k]);
      const t = f.ik.target, w = f.ik.wrist, o = 3 * k;
      t[0] = r.targets[o];
      t[1] = r.targets[o + 1];
      t[2] = r.targets[o + 2];
      w[0] = r.wrists[o];
      w[1] = r.wrists[o + 1];
      w[2] = r.wrists[o + 2];
      f.ik.elevation = r.elevations[k];
      solveArm(f.model, f.chain, f.pose, f.data, f.ik);
    },
    { group: "core", note: "random torso, collar, wrists, fingers, both arms (includes a pose copy)" },
  );
}

for (const mode of ["swing", "spherical"] as const) {
  const f = armFixture("right", mode);
  const sample = poseSampler(f.model, 12);
  const poses = Array.from({ length: N }, () => sample(createPose(f.model)));
  bench(
    `recoverArm, ${mode}`,
    (i) => {
      copyPose(f.pose, poses[i & MASK]);
      recoverArm(f.model, f.chain, f.pose, f.data, f.ik);
    },
    { group: "core", note: "one arm, random full-body pose (includes a pose copy)" },
  );
}

{
  const f = armFixture("right");
  const sample = poseSampler(f.model, 13);
  const poses = Array.from({ length: N }, () => sample(createPose(f.model)));
  bench(
    "copyPose",
    (i) => {
      copyPose(f.pose, poses[i & MASK]);
    },
    { group: "core", note: "the copy the recovery case includes" },
  );
  bench(
    "forwardKinematics",
    (i) => {
      forwardKinematics(f.model, poses[i & MASK], f.data);
    },
    { group: "core", note: `full body: ${f.model.joints.length} joints, ${f.model.landmarks.length} landmarks` },
  );
}

{
  // A slider drag: one DOF changes per call, so FK recomputes one joint's rotation (the others are
  // memoised by their angles in FkData) but still every world placement.
  const f = armFixture("right");
  const pose = poseSampler(f.model, 14)(createPose(f.model));
  const dof = f.model.joints[f.chain.elbow].dofOffset;
  bench(
    "forwardKinematics, one DOF changed",
    (i) => {
      pose.angles[dof] = 0.5 + 0.001 * (i & 1023);
      forwardKinematics(f.model, pose, f.data);
    },
    { group: "core", note: "full body after one slider move (the elbow)" },
  );
}
