/**
 * Issue 7, "Solve": elbowroom's analytic solve against three.js's CCDIKSolver and a textbook
 * damped-least-squares solver, on the same right arm (shoulder, elbow, wrist held, articulator =
 * index fingertip) and the same seeded reachable targets (FK of random in-range arm poses, each
 * with its pose's wrist angles). Two scenarios: every solve from the same cold start pose, and
 * tracking — targets along continuous paths, each solve starting from the previous solution
 * (how an interactive drag or a retarget uses a solver, and the iterative solvers' best case).
 */
import { copyPose, createFkData, createPose, forwardKinematics, jointRotation, solveArm, type Pose } from "../src/core/index.ts";
import { type Cell, type RunContext, report } from "./harness.ts";
import { armFixture, poseSampler } from "./fixtures.ts";
import { createDlsSolver } from "./baselines/dampedLeastSquares.ts";
import { createThreeArmChain, setThreePose, setThreeTarget, setThreeWrist, threeError } from "./baselines/threeArmChain.ts";
import { distribution } from "./stats.ts";

interface Case {
  readonly target: Float64Array;
  readonly wrist: Float64Array;
}

const PATH_STEPS = 50;

/** Targets of random in-range arm poses; with `paths`, runs of PATH_STEPS poses interpolated between random ones. */
function makeCases(count: number, seed: number, paths: boolean): Case[] {
  const f = armFixture("right");
  const sample = poseSampler(f.model, seed, "right");
  const wristOffset = f.model.joints[f.chain.wrist].dofOffset;
  const a = createPose(f.model), b = createPose(f.model);
  const cases: Case[] = [];
  for (let i = 0; i < count; i++) {
    if (!paths) sample(f.pose, "arm");
    else {
      const k = i % PATH_STEPS;
      if (k === 0) {
        sample(a, "arm");
        sample(b, "arm");
      }
      const t = k / (PATH_STEPS - 1);
      for (let d = 0; d < f.pose.angles.length; d++) f.pose.angles[d] = (1 - t) * a.angles[d] + t * b.angles[d];
    }
    forwardKinematics(f.model, f.pose, f.data);
    cases.push({ target: f.data.landmarkPosition[f.tipLandmark].slice(), wrist: f.pose.angles.slice(wristOffset, wristOffset + 3) });
  }
  return cases;
}

interface Solver {
  readonly name: string;
  readonly short: string;
  /** Solves case i; `cold`: first back to the start pose, else on from the previous solution. */
  solve(i: number, cold: boolean): void;
  /** The articulator's distance to case i's target after `solve(i)`. */
  error(i: number): number;
  iterations?(): number;
}

function solversFor(cases: readonly Case[]): Solver[] {
  const f = armFixture("right", "swing");
  const { model } = f;
  const wristOffset = model.joints[f.chain.wrist].dofOffset;
  const elbowOffset = model.joints[f.chain.elbow].dofOffset;
  const start = createPose(model);
  start.angles[elbowOffset] = 0.3; // a slightly bent elbow: no solver starts at the straight-arm singularity
  const fkError = (pose: Pose, i: number) => {
    forwardKinematics(model, pose, f.data);
    const p = f.data.landmarkPosition[f.tipLandmark], t = cases[i].target;
    return Math.hypot(p[0] - t[0], p[1] - t[1], p[2] - t[2]);
  };

  const elbowroomPose = createPose(model);
  const elbowroom: Solver = {
    name: "elbowroom (analytic)",
    short: "elbowroom",
    solve(i, cold) {
      if (cold) copyPose(elbowroomPose, start);
      f.ik.target.set(cases[i].target);
      f.ik.wrist.set(cases[i].wrist);
      f.ik.elevation = 0;
      solveArm(model, f.chain, elbowroomPose, f.data, f.ik);
    },
    error: (i) => fkError(elbowroomPose, i),
  };

  const ccd = (iterations: number): Solver => {
    const chain = createThreeArmChain(model, "right", { iterations });
    setThreePose(model, chain, start);
    const q = new Float64Array(4);
    const startShoulder = chain.shoulder.quaternion.clone(), startElbow = chain.elbow.quaternion.clone();
    return {
      name: `three.js CCDIKSolver, ${iterations} iterations`,
      short: `CCD (${iterations} it.)`,
      solve(i, cold) {
        if (cold) {
          chain.shoulder.quaternion.copy(startShoulder);
          chain.elbow.quaternion.copy(startElbow);
          chain.shoulder.updateMatrixWorld(true);
        }
        jointRotation(q, model.joints[f.chain.wrist], cases[i].wrist, 0);
        setThreeWrist(chain, q);
        const t = cases[i].target;
        setThreeTarget(chain, t[0], t[1], t[2]);
        chain.solver.update();
      },
      // On three's own matrices: test/baselines.test.ts shows they equal the core's FK.
      error: () => threeError(chain),
    };
  };

  const dls = (maxIterations: number): Solver => {
    const solver = createDlsSolver(model, "right", createFkData(model), { maxIterations });
    const pose = createPose(model);
    return {
      name: `damped least squares (baseline), ≤ ${maxIterations} iterations`,
      short: "DLS",
      solve(i, cold) {
        if (cold) {
          copyPose(pose, start);
          pose.angles.set(cases[i].wrist, wristOffset);
          solver.start(pose);
        } else solver.setWrist(cases[i].wrist);
        const t = cases[i].target;
        solver.solve(t[0], t[1], t[2]);
      },
      error(i) {
        pose.angles.set(cases[i].wrist, wristOffset);
        solver.writePose(pose);
        return fkError(pose, i);
      },
      iterations: () => solver.iterations,
    };
  };
  return [elbowroom, ccd(10), ccd(100), dls(100)];
}

interface ScenarioResult {
  readonly rows: Cell[][];
  readonly medianNs: Record<string, number>;
  readonly ok6: Record<string, number>;
}

async function scenario(ctx: RunContext, cases: readonly Case[], tracking: boolean): Promise<ScenarioResult> {
  const count = cases.length;
  const cold = (i: number) => !tracking || i % PATH_STEPS === 0;
  const rows: Cell[][] = [];
  const medianNs: Record<string, number> = {};
  const ok6: Record<string, number> = {};
  for (const s of solversFor(cases)) {
    const errors = new Float64Array(count);
    let iterSum = 0;
    for (let i = 0; i < count; i++) {
      s.solve(i, cold(i));
      errors[i] = s.error(i);
      iterSum += s.iterations ? s.iterations() : 0;
    }
    const d = distribution(errors);
    const share = (tol: number) => errors.filter((e) => e <= tol).length / count;
    const timing = await ctx.measure(`${s.name}${tracking ? ", tracking" : ""}`, (i) => s.solve(i % count, cold(i % count)), { group: "solvers", timeMs: 500 });
    medianNs[s.short] = timing.medianNs;
    ok6[s.short] = share(1e-6);
    rows.push([
      s.name,
      timing.medianNs / 1000,
      timing.p95Ns / 1000,
      d.median,
      d.p99,
      d.max,
      `${(100 * share(1e-4)).toFixed(2)} %`,
      `${(100 * share(1e-6)).toFixed(2)} %`,
      s.iterations ? iterSum / count : null,
      timing.bytesPerCall === null ? null : Math.round(timing.bytesPerCall),
    ]);
  }
  return { rows, medianNs, ok6 };
}

const COLUMNS = ["solver", "µs/solve (median)", "µs p95", "error median (m)", "error p99 (m)", "error max (m)", "≤ 1e-4 m", "≤ 1e-6 m", "mean iterations", "bytes/solve"];

report({
  id: "solvers",
  title: "Solve: elbowroom vs three.js CCDIKSolver vs damped least squares",
  order: 10,
  async run(ctx) {
    const count = ctx.quick ? 1000 : 10_000;
    const coldRun = await scenario(ctx, makeCases(count, 7, false), false);
    const trackRun = await scenario(ctx, makeCases(count, 8, true), true);
    const headline: Record<string, number> = {};
    for (const [label, r] of [
      ["cold start", coldRun],
      ["tracking", trackRun],
    ] as const) {
      for (const other of ["CCD (10 it.)", "CCD (100 it.)", "DLS"]) headline[`${label}: ${other} time / elbowroom time`] = r.medianNs[other] / r.medianNs.elbowroom;
      for (const name of ["elbowroom", "CCD (100 it.)", "DLS"]) headline[`${label}: ${name} within 1e-6 m (%)`] = 100 * r.ok6[name];
    }
    return {
      notes: [
        `${count.toLocaleString("en-US")} reachable targets per scenario: the index fingertip of random arm poses with every angle in its range, ` +
          "torso and collar at rest; each solver gets the target and that pose's wrist angles and solves shoulder + elbow. Error: the " +
          "fingertip's distance to the target after the solve, by the core's FK (for CCD by three's bone matrices, which equal it).",
        "**Cold start** (seed 7): every solve from the same start pose (T-pose, elbow bent 0.3 rad); the time includes that reset. " +
          `**Tracking** (seed 8): ${count / PATH_STEPS} paths of ${PATH_STEPS} targets, each from poses interpolated between two random ones ` +
          "(the wrist moves with them), every solve starting from the previous solution; reset at the start of each path only.",
        "The DLS solver is a textbook implementation written for this benchmark (bench/baselines/dampedLeastSquares.ts: Buss 2004, λ = 0.05 m, " +
          "error clamped to 0.1 m per step, stops below 1e-10 m); no maintained npm package offers damped least squares for a custom chain. Its " +
          "misses are local minima with the elbow at a limit. CCD is three.js's own solver on a SkinnedMesh built from the core model " +
          "(bench/baselines/threeArmChain.ts), elbow a hinge clamped to its range, shoulder free; its `iteration` is a maximum (it stops when " +
          "no link turns) and it skips link rotations below 1e-5 rad, which bounds its accuracy at about 1e-5 m on this arm.",
      ],
      tables: [
        { title: "Cold start", columns: COLUMNS, rows: coldRun.rows },
        { title: "Tracking", columns: COLUMNS, rows: trackRun.rows },
      ],
      headline,
    };
  },
});
