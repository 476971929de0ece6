/**
 * Issue 7, "Solve": elbowroom's analytic solve against three.js's CCDIKSolver and a textbook
 * damped-least-squares solver, on the same right arm (shoulder, elbow, wrist held, articulator =
 * index fingertip) and the same seeded reachable targets (FK of random in-range arm poses, each
 * with its pose's wrist angles). Every solve starts cold from the same neutral pose.
 */
import { copyPose, createFkData, createPose, forwardKinematics, jointRotation, solveArm, type Pose } from "../src/core/index.ts";
import { type BenchResult, report } from "./harness.ts";
import { armFixture, poseSampler } from "./fixtures.ts";
import { createDlsSolver } from "./baselines/dampedLeastSquares.ts";
import { createThreeArmChain, setThreePose, setThreeTarget, setThreeWrist, threeError } from "./baselines/threeArmChain.ts";
import { distribution } from "./stats.ts";

interface Case {
  readonly target: Float64Array;
  readonly wrist: Float64Array;
}

function makeCases(count: number, seed: number): Case[] {
  const f = armFixture("right");
  const sample = poseSampler(f.model, seed, "right");
  const wristOffset = f.model.joints[f.chain.wrist].dofOffset;
  const cases: Case[] = [];
  for (let i = 0; i < count; i++) {
    sample(f.pose, "arm");
    forwardKinematics(f.model, f.pose, f.data);
    cases.push({ target: f.data.landmarkPosition[f.tipLandmark].slice(), wrist: f.pose.angles.slice(wristOffset, wristOffset + 3) });
  }
  return cases;
}

interface Solver {
  readonly name: string;
  readonly note: string;
  /** Resets to the start pose with case i's wrist, solves case i. */
  solve(i: number): void;
  /** The articulator's distance to case i's target after `solve(i)`, by the core's FK. */
  error(i: number): number;
  iterations?(): number;
}

report({
  id: "solvers",
  title: "Solve: elbowroom vs three.js CCDIKSolver vs damped least squares",
  order: 10,
  async run(ctx) {
    const count = ctx.quick ? 1000 : 10_000;
    const cases = makeCases(count, 7);
    const f = armFixture("right", "swing");
    const { model } = f;
    const wristOffset = model.joints[f.chain.wrist].dofOffset;
    const elbowOffset = model.joints[f.chain.elbow].dofOffset;
    const start = createPose(model);
    start.angles[elbowOffset] = 0.3; // a slightly bent elbow: no solver starts at the straight-arm singularity
    const work: Pose = createPose(model);
    const withWrist = (i: number) => {
      copyPose(work, start);
      work.angles.set(cases[i].wrist, wristOffset);
    };
    const fkError = (i: number) => {
      forwardKinematics(model, work, f.data);
      const p = f.data.landmarkPosition[f.tipLandmark], t = cases[i].target;
      return Math.hypot(p[0] - t[0], p[1] - t[1], p[2] - t[2]);
    };

    const elbowroom: Solver = {
      name: "elbowroom (analytic)",
      note: "solveArm, swing elevation 0",
      solve(i) {
        withWrist(i);
        f.ik.target.set(cases[i].target);
        f.ik.wrist.set(cases[i].wrist);
        f.ik.elevation = 0;
        solveArm(model, f.chain, work, f.data, f.ik);
      },
      error: fkError,
    };

    const ccd = (iterations: number): Solver => {
      const chain = createThreeArmChain(model, "right", { iterations });
      setThreePose(model, chain, start);
      const q = new Float64Array(4);
      const startShoulder = chain.shoulder.quaternion.clone(), startElbow = chain.elbow.quaternion.clone();
      return {
        name: `three.js CCDIKSolver, ${iterations} iterations`,
        note: "elbow a hinge clamped to its range, shoulder free",
        solve(i) {
          chain.shoulder.quaternion.copy(startShoulder);
          chain.elbow.quaternion.copy(startElbow);
          chain.shoulder.updateMatrixWorld(true);
          jointRotation(q, model.joints[f.chain.wrist], cases[i].wrist, 0);
          setThreeWrist(chain, q);
          const t = cases[i].target;
          setThreeTarget(chain, t[0], t[1], t[2]);
          chain.solver.update();
        },
        // Measured on three's own matrices: the bench's consistency test shows they equal the core's FK.
        error: () => threeError(chain),
      };
    };

    const dls = (maxIterations: number): Solver => {
      const solver = createDlsSolver(model, "right", createFkData(model), { maxIterations });
      return {
        name: `damped least squares (baseline), ≤ ${maxIterations} iterations`,
        note: "λ = 0.05 m, step ≤ 0.1 m, stop at 1e-10 m",
        solve(i) {
          withWrist(i);
          solver.start(work);
          const t = cases[i].target;
          solver.solve(t[0], t[1], t[2]);
        },
        error(i) {
          solver.writePose(work);
          return fkError(i);
        },
        iterations: () => solver.iterations,
      };
    };
    const solvers: Solver[] = [elbowroom, ccd(10), ccd(100), dls(100)];
    const rows: (string | number | null)[][] = [];
    const timings: BenchResult[] = [];
    const stats: Record<string, { medianNs: number; ok4: number; ok6: number }> = {};
    for (const s of solvers) {
      const errors = new Float64Array(count);
      let iterSum = 0;
      for (let i = 0; i < count; i++) {
        s.solve(i);
        errors[i] = s.error(i);
        iterSum += s.iterations ? s.iterations() : 0;
      }
      const d = distribution(errors);
      const ok4 = errors.filter((e) => e <= 1e-4).length / count;
      const ok6 = errors.filter((e) => e <= 1e-6).length / count;
      const timing = await ctx.measure(s.name, (i) => s.solve(i % count), { group: "solvers", timeMs: 600 });
      timings.push(timing);
      stats[s.name] = { medianNs: timing.medianNs, ok4, ok6 };
      rows.push([
        s.name,
        timing.medianNs / 1000,
        timing.p95Ns / 1000,
        d.median,
        d.p99,
        d.max,
        `${(100 * ok4).toFixed(2)} %`,
        `${(100 * ok6).toFixed(2)} %`,
        s.iterations ? iterSum / count : null,
        timing.bytesPerCall === null ? null : Math.round(timing.bytesPerCall),
      ]);
    }
    const er = stats[elbowroom.name];
    const ratio = (name: string) => stats[name].medianNs / er.medianNs;
    return {
      notes: [
        `${count.toLocaleString("en-US")} reachable targets: the index fingertip of random arm poses with every angle in its range (seed 7), ` +
          "torso and collar at rest; each solver gets the target and that pose's wrist angles and solves shoulder + elbow from the same " +
          "start pose (T-pose, elbow bent 0.3 rad) every time. Time per solve includes resetting to the start pose. Error is the " +
          "fingertip's distance to the target after the solve (core FK; for CCD three's own bone matrices, which equal it).",
        "The DLS solver is a textbook implementation written for this benchmark (bench/baselines/dampedLeastSquares.ts); no maintained " +
          "npm package offers damped least squares for a custom chain. CCD is three.js's own solver on a SkinnedMesh built from the core model " +
          "(bench/baselines/threeArmChain.ts); its iteration count is the `iteration` option (it stops early when no link rotates).",
      ],
      tables: [
        {
          columns: ["solver", "µs/solve (median)", "µs p95", "error median (m)", "error p99 (m)", "error max (m)", "≤ 1e-4 m", "≤ 1e-6 m", "mean iterations", "bytes/solve"],
          rows,
        },
      ],
      headline: {
        "CCD (10 it.) time / elbowroom time": ratio(solvers[1].name),
        "CCD (100 it.) time / elbowroom time": ratio(solvers[2].name),
        "DLS time / elbowroom time": ratio(solvers[3].name),
        "elbowroom success ≤ 1e-6 m (%)": 100 * er.ok6,
        "CCD (100 it.) success ≤ 1e-6 m (%)": 100 * stats[solvers[2].name].ok6,
        "DLS success ≤ 1e-6 m (%)": 100 * stats[solvers[3].name].ok6,
      },
    };
  },
});
