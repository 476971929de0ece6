/**
 * The core's hot paths (issue 2): one arm's solve and recovery, and full-body FK, each cycling
 * through 1024 prepared random inputs so that branch prediction cannot learn a single case.
 * Issue 17: each main case also runs on the pre-optimisation code ("before issue 17",
 * bench/baselines/preIssue17.ts) in the same run, so the old figures stand beside the new.
 */
import {
  type ArmChain,
  type ArmIk,
  type BodyModel,
  type FkData,
  type Pose,
  clonePose,
  copyArmIk,
  copyPose,
  createArmIk,
  createFkData,
  createPose,
  forwardKinematics,
  jointRotation,
  recoverArm,
  solveArm,
  swingTwistAngles,
} from "../src/core/index.ts";
import { shoulderFrame } from "../src/core/armGeometry.ts";
import { bench } from "./harness.ts";
import { armFixture, countUnreachable, heldDragElevation, heldTorsoPoses, posedRequests, poseSampler, reachableTargets } from "./fixtures.ts";
import { createPreIssue17FkData, preIssue17ForwardKinematics, preIssue17RecoverArm, preIssue17SolveArm } from "./baselines/preIssue17.ts";

type ArmOp = (model: BodyModel, chain: ArmChain, pose: Pose, data: FkData, ik: ArmIk) => ArmIk;
/** Today's code, and the same case on the pre-issue-17 code (bench/baselines/preIssue17.ts) beside it. */
const VERSIONS = [
  { suffix: "", solve: solveArm as ArmOp, recover: recoverArm as ArmOp, fk: forwardKinematics, fkData: false },
  { suffix: " (before issue 17)", solve: preIssue17SolveArm as ArmOp, recover: preIssue17RecoverArm as ArmOp, fk: preIssue17ForwardKinematics as unknown as typeof forwardKinematics, fkData: true },
] as const;

const N = 1024;
const MASK = N - 1;
/** FkData count of the torso-held recovery (a power of two; see there). */
const HELD_DATAS = 64;

for (const v of VERSIONS) for (const mode of ["swing", "spherical"] as const) {
  if (v.fkData && mode === "spherical") continue;
  const f = armFixture("right", mode);
  const data = v.fkData ? (createPreIssue17FkData(f.model) as FkData) : f.data;
  const solve = v.solve;
  // The solve holds the wrist at rest (f.ik.wrist stays 0), so the targets are made with it at rest.
  const targets = reachableTargets(f, N, 11, f.ik.wrist);
  const elevations = Float64Array.from({ length: N }, (_, i) => -1 + (2 * i) / N);
  const unreachable = countUnreachable(f, targets, `solveArm, ${mode}`, f.ik.wrist, (k) => elevations[(k * 7) & MASK]);
  bench(
    `solveArm, ${mode}${v.suffix}`,
    (i) => {
      const k = i & MASK;
      f.ik.target[0] = targets[3 * k];
      f.ik.target[1] = targets[3 * k + 1];
      f.ik.target[2] = targets[3 * k + 2];
      f.ik.elevation = elevations[(k * 7) & MASK];
      solve(f.model, f.chain, f.pose, data, f.ik);
    },
    { group: "core", note: `one arm, index fingertip, random reachable target (wrist at rest; ${unreachable} of ${N} unreachable)` },
  );
}

for (const v of VERSIONS) {
  // Issue 17's `posed` set: random torso, collar, wrists and fingers, both arms, each request
  // solved in its own pose (so FK's memoised torso and collar rotations change every call).
  const right = armFixture("right");
  const left = armFixture("left", "swing", right.model);
  if (v.fkData) for (const f of [right, left]) (f as { data: FkData }).data = createPreIssue17FkData(f.model) as FkData;
  const r = posedRequests(right.model, N, 21);
  const solve = v.solve;
  bench(
    `solveArm, swing, posed, new torso every call${v.suffix}`,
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
      solve(f.model, f.chain, f.pose, f.data, f.ik);
    },
    { group: "core", note: "a new posed torso every call: random torso, collar, wrists, fingers, both arms — the call computes the torso's and collar's rotations (FK's work) — includes a pose copy" },
  );
  const recover = v.recover;
  bench(
    `recoverArm, swing, posed, new torso every call${v.suffix}`,
    (i) => {
      const k = i & MASK;
      const f = r.sides[k] === "right" ? right : left;
      copyPose(f.pose, r.poses[k]);
      recover(f.model, f.chain, f.pose, f.data, f.ik);
    },
    { group: "core", note: "a new posed torso every call, as the solve row above: the recovery computes the torso's, collar's and arm's rotations (FK's work) — includes a pose copy" },
  );
}

for (const v of VERSIONS) for (const mode of ["swing", "spherical"] as const) {
  if (v.fkData && mode === "spherical") continue;
  const f = armFixture("right", mode);
  const data = v.fkData ? (createPreIssue17FkData(f.model) as FkData) : f.data;
  const recover = v.recover;
  const sample = poseSampler(f.model, 12);
  const poses = Array.from({ length: N }, () => sample(createPose(f.model)));
  bench(
    `recoverArm, ${mode}${v.suffix}`,
    (i) => {
      copyPose(f.pose, poses[i & MASK]);
      recover(f.model, f.chain, f.pose, data, f.ik);
    },
    { group: "core", note: "one arm, a new random full-body pose every call (torso posed: the call computes its rotations, FK's work; includes a pose copy)" },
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
  for (const v of VERSIONS) {
    const data = v.fkData ? (createPreIssue17FkData(f.model) as FkData) : f.data;
    const fk = v.fk;
    bench(
      `forwardKinematics${v.suffix}`,
      (i) => {
        fk(f.model, poses[i & MASK], data);
      },
      { group: "core", note: `full body: ${f.model.joints.length} joints, ${f.model.landmarks.length} landmarks` },
    );
  }
}

{
  // Issue 17: the solve's and the recovery's hot pieces on their own. A solve after FK (the app's
  // case after an FK edit: torso, collar, wrist and finger rotations memoised), and the two
  // rotation ↔ angle conversions every solve and every FK miss run.
  const right = armFixture("right");
  const left = armFixture("left", "swing", right.model);
  const r = posedRequests(right.model, N, 21);
  const sideOf = r.sides.map((side) => (side === "right" ? right : left));
  for (const v of VERSIONS) {
    const solve = v.solve, recover = v.recover;
    const datas = v.fkData ? [createPreIssue17FkData(right.model) as FkData, createPreIssue17FkData(right.model) as FkData] : [right.data, left.data];
    const fk = v.fk;
    // Calls alternate on each request: a pose copy, FK and recoverArm (an FK edit as the app
    // follows it), then solveArm in that pose with a new elevation (the IK edit after it), which
    // finds the torso, collar, wrist and finger rotations memoised.
    bench(
      `solveArm, swing, posed, memo warm${v.suffix}`,
      (i) => {
        const k = (i >> 1) & MASK;
        const f = sideOf[k];
        const data = datas[f === right ? 0 : 1];
        if ((i & 1) === 0) {
          copyPose(f.pose, r.poses[k]);
          fk(f.model, f.pose, data);
        }
        const t = f.ik.target, w = f.ik.wrist, o = 3 * k;
        t[0] = r.targets[o];
        t[1] = r.targets[o + 1];
        t[2] = r.targets[o + 2];
        w[0] = r.wrists[o];
        w[1] = r.wrists[o + 1];
        w[2] = r.wrists[o + 2];
        f.ik.elevation = r.elevations[k] + 0.25 * (i & 1);
        if ((i & 1) === 1) solve(f.model, f.chain, f.pose, data, f.ik);
        else recover(f.model, f.chain, f.pose, data, f.ik);
      },
      { group: "core", note: "posed requests; calls alternate: pose copy + FK + recoverArm, then solveArm on that pose (the app after an FK edit) — time per call is the mean of the two" },
    );
  }
  const q = new Float64Array(4);
  const shoulder = right.chain.shoulderJoint;
  const angles = new Float64Array(3);
  const rotations = Float64Array.from({ length: 4 * N }, (_, i) => Math.sin(1.7 * i + 0.3));
  bench(
    "swingTwistAngles",
    (i) => {
      const o = 4 * (i & MASK);
      q[0] = rotations[o];
      q[1] = rotations[o + 1];
      q[2] = rotations[o + 2];
      q[3] = rotations[o + 3];
      swingTwistAngles(angles, shoulder, q, 0);
    },
    { group: "core", note: "the shoulder's angles from a rotation (unnormalised, as the solve hands it)" },
  );
  const wristJoint = right.model.joints[right.chain.wrist];
  const wristAngles = Float64Array.from({ length: 3 * N }, (_, i) => Math.sin(2.3 * i));
  bench(
    "jointRotation (wrist, 3 DOF)",
    (i) => {
      jointRotation(q, wristJoint, wristAngles, 3 * (i & MASK));
    },
    { group: "core", note: "what an FK memo miss costs per joint" },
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

{
  // Issue 17: the torso posed and held — the torso, collar, wrist and fingers of one random pose,
  // the arm's shoulder and elbow from other random poses (fixtures.heldTorsoPoses): an IK drag
  // (the target moves through reachable points of that pose, so the frame memo chain.frameMemo
  // and FK's joint memo hit), and the recovery after an FK edit of the arm. And the solve's
  // first step on its own: the shoulder frame with the memo hitting and missing.
  const f = armFixture("right");
  const h = heldTorsoPoses(f, N);
  f.ik.wrist.set(h.wrist);
  copyPose(f.pose, h.held);
  let unreachable = 0;
  for (let k = 0; k < N; k++) {
    f.ik.target.set(h.targets.subarray(3 * k, 3 * k + 3));
    f.ik.elevation = heldDragElevation(k, N);
    if (solveArm(f.model, f.chain, f.pose, f.data, f.ik).status !== "ok") unreachable++;
  }
  if (unreachable > 0) throw new Error(`bench: IK drag: ${unreachable} of ${N} targets unreachable`);
  for (const v of VERSIONS) {
    const solve = v.solve;
    const data = v.fkData ? (createPreIssue17FkData(f.model) as FkData) : f.data;
    const pose = clonePose(h.held);
    const ik = copyArmIk(createArmIk("right", f.ik.articulator), f.ik);
    bench(
      `solveArm, swing, posed torso held (IK drag)${v.suffix}`,
      (i) => {
        const k = i & MASK;
        ik.target[0] = h.targets[3 * k];
        ik.target[1] = h.targets[3 * k + 1];
        ik.target[2] = h.targets[3 * k + 2];
        ik.elevation = heldDragElevation(k, N);
        solve(f.model, f.chain, pose, data, ik);
      },
      { group: "core", note: `random torso, collar, wrist and fingers held; the target moves (all ${N} reachable)` },
    );
  }
  // The recovery after an FK edit of the arm, torso held: HELD_DATAS poses that differ only in
  // the shoulder and elbow angles, each with its own FkData that FK has already run on (its memo
  // holds that pose's rotations, the collar placement is the same in all, so chain.frameMemo
  // hits): only recoverArm is timed, no FK and no pose copy. Several FkData rather than one so
  // that the arm's angles change every call without FK inside the timed call; 64 of them (about
  // 40 KB touched) keep them in cache as the app's one FkData is.
  let heldDatas: FkData[] = [];
  for (const v of VERSIONS) {
    const recover = v.recover, fk = v.fk;
    const datas = h.poses.slice(0, HELD_DATAS).map((p) => {
      const data = v.fkData ? (createPreIssue17FkData(f.model) as FkData) : createFkData(f.model);
      fk(f.model, p, data);
      return data;
    });
    if (!v.fkData) heldDatas = datas;
    const ik = createArmIk("right", f.ik.articulator);
    bench(
      `recoverArm, posed torso held (FK edit of the arm)${v.suffix}`,
      (i) => {
        const k = i & (HELD_DATAS - 1);
        recover(f.model, f.chain, h.poses[k], datas[k], ik);
      },
      {
        group: "core",
        note: `torso, collar, wrist and fingers held, shoulder and elbow new each call; FK has run on each of the ${HELD_DATAS} poses into its own FkData, so only recoverArm is timed`,
      },
    );
  }
  // The same edit as the app runs it: FK of the edited pose, then the recovery — and FK alone
  // on the same poses, so the difference is the recovery's cost after FK (a cross-check of the row
  // above). It comes out higher than the recovery alone; the third row separates why: FK into
  // another FkData, then the held recovery above (its memos warm), so what that adds over the
  // recovery alone is running after FK's loop (the caches and branch history FK leaves), not
  // memo misses.
  {
    const elsewhere = createFkData(f.model);
    const pose = clonePose(h.held);
    const ik = createArmIk("right", f.ik.articulator);
    const shoulder = f.model.joints[f.chain.shoulder], elbow = f.model.joints[f.chain.elbow];
    const armDofs = [...shoulder.dofs.map((_, d) => shoulder.dofOffset + d), ...elbow.dofs.map((_, d) => elbow.dofOffset + d)];
    const armAngles = Float64Array.from({ length: N * armDofs.length }, (_, x) => h.poses[Math.floor(x / armDofs.length)].angles[armDofs[x % armDofs.length]]);
    const setArm = (k: number) => {
      const o = armDofs.length * k;
      for (let d = 0; d < armDofs.length; d++) pose.angles[armDofs[d]] = armAngles[o + d];
    };
    bench(
      "forwardKinematics + recoverArm, posed torso held (FK edit of the arm)",
      (i) => {
        setArm(i & MASK);
        forwardKinematics(f.model, pose, f.data);
        recoverArm(f.model, f.chain, pose, f.data, ik);
      },
      { group: "core", note: "the app's FK edit of shoulder and elbow: set the arm's 4 angles, FK, recover (torso, collar, wrist and fingers held)" },
    );
    bench(
      "forwardKinematics (another FkData) + recoverArm, posed torso held (FK edit of the arm)",
      (i) => {
        setArm(i & MASK);
        forwardKinematics(f.model, pose, elsewhere);
        const k = i & (HELD_DATAS - 1);
        recoverArm(f.model, f.chain, h.poses[k], heldDatas[k], ik);
      },
      { group: "core", note: `FK of the edited pose into a FkData the recovery does not read, then the held recovery (${HELD_DATAS} FkData, memos warm): the cost of running after FK` },
    );
    bench(
      "forwardKinematics, posed torso held (FK edit of the arm)",
      (i) => {
        setArm(i & MASK);
        forwardKinematics(f.model, pose, f.data);
      },
      { group: "core", note: "the row above without the recovery: the difference is recoverArm after FK" },
    );
  }
  const shoulder = new Float64Array(3);
  bench(
    "shoulderFrame, torso held (memo hit)",
    () => {
      shoulderFrame(f.model, f.chain, f.pose, f.data, shoulder);
    },
    { group: "core", note: "the solve's first step during an IK drag" },
  );
  const other = createPose(f.model);
  const spine = f.chain.pathDofs[f.chain.pathDofs.length - 4]; // a spine angle below the collar
  bench(
    "shoulderFrame, one torso angle changed (memo miss)",
    (i) => {
      other.angles[spine] = 0.001 * (i & MASK);
      shoulderFrame(f.model, f.chain, other, f.data, shoulder);
    },
    { group: "core", note: "the path placed again: one joint's rotation recomputed, every placement on the path" },
  );
}
