/**
 * Issue 7, "Scale": solves per second for 1, 100 and 10 000 simultaneous figures in one process
 * (a crowd, or a batch retarget), and how the cost per solve grows with the number of figures.
 * Every figure has its own pose, FK data and IK state for both arms (one shared body model); a
 * frame moves every figure's two hand targets a little along a circle and solves both arms.
 */
import {
  type ArmIk,
  type FkData,
  type Pose,
  createArmChain,
  createArmIk,
  createArticulator,
  createBodyModel,
  createFkData,
  createPose,
  forwardKinematics,
  solveArm,
} from "../src/core/index.ts";
import { type Cell, type LinePlot, report } from "./harness.ts";
import { poseSampler } from "./fixtures.ts";

interface Figure {
  readonly pose: Pose;
  readonly data: FkData;
  readonly arms: readonly ArmIk[];
  /** Per arm: the centre of its target's circle, x y z. */
  readonly centres: Float64Array;
}

report({
  id: "scale",
  title: "Scale: many figures in one process",
  order: 40,
  async run(ctx) {
    const model = createBodyModel();
    const chains = [createArmChain(model, "left"), createArmChain(model, "right")];
    const counts = ctx.quick ? [1, 100, 1000] : [1, 100, 10_000];
    const rows: Cell[][] = [];
    const solvePoints: [number, number][] = [];
    const framePoints: [number, number][] = [];
    let oneFigureNs = 0;
    const headline: Record<string, number> = {};
    for (const n of counts) {
      globalThis.gc?.();
      const heapBefore = process.memoryUsage().heapUsed;
      const sample = poseSampler(model, 4242 + n, "right", 0.6);
      const figures: Figure[] = [];
      for (let i = 0; i < n; i++) {
        const pose = createPose(model);
        sample(pose, "all");
        const data = createFkData(model);
        const arms = chains.map((c) => createArmIk(c.side, createArticulator(model, c.side, `${c.side}IndexTip`)));
        // Each arm's circle is centred where its fingertip is in the sampled pose: reachable.
        forwardKinematics(model, pose, data);
        const centres = new Float64Array(6);
        chains.forEach((c, k) => centres.set(data.landmarkPosition[model.landmarkIndex.get(`${c.side}IndexTip`)!], 3 * k));
        figures.push({ pose, data, arms, centres });
      }
      globalThis.gc?.();
      const bytesPerFigure = (process.memoryUsage().heapUsed - heapBefore) / n;

      const solveFrame = (frame: number, withFk: boolean) => {
        const a = 0.05 * frame;
        const dx = 0.03 * Math.cos(a), dy = 0.03 * Math.sin(a);
        for (let i = 0; i < n; i++) {
          const fig = figures[i];
          for (let k = 0; k < 2; k++) {
            const ik = fig.arms[k];
            ik.target[0] = fig.centres[3 * k] + dx;
            ik.target[1] = fig.centres[3 * k + 1] + dy;
            ik.target[2] = fig.centres[3 * k + 2];
            solveArm(model, chains[k], fig.pose, fig.data, ik);
          }
          if (withFk) forwardKinematics(model, fig.pose, fig.data);
        }
      };
      const timeMs = n >= 10_000 ? 3000 : 800;
      const solveOnly = await ctx.measure(`${n} figures: solve both arms`, (f) => solveFrame(f, false), { group: "scale", timeMs });
      const withFk = await ctx.measure(`${n} figures: solve both arms + FK`, (f) => solveFrame(f, true), { group: "scale", timeMs });
      const nsPerSolve = solveOnly.medianNs / (2 * n);
      if (n === 1) oneFigureNs = nsPerSolve;
      const solvesPerSecond = 1e9 / nsPerSolve;
      rows.push([
        n,
        Math.round(solvesPerSecond),
        Math.round(nsPerSolve),
        nsPerSolve / oneFigureNs,
        withFk.medianNs / 1e6,
        Math.round(1e9 / withFk.medianNs),
        n >= 100 ? Math.round(bytesPerFigure) : null, // one figure is below the heap measurement's noise
      ]);
      solvePoints.push([n, nsPerSolve]);
      framePoints.push([n, withFk.medianNs / n]);
      headline[`solves per second, ${n} figure${n === 1 ? "" : "s"}`] = Math.round(solvesPerSecond);
      if (n === counts[counts.length - 1]) headline[`cost per solve, ${n} figures / 1 figure`] = nsPerSolve / oneFigureNs;
    }
    const plot: LinePlot = {
      kind: "line",
      id: "scale",
      title: "Cost per figure and per solve against the number of figures",
      xLabel: "figures in the process",
      yLabel: "ns",
      logX: true,
      logY: true,
      series: [
        { name: "ns per arm solve", points: solvePoints },
        { name: "ns per figure: 2 solves + FK", points: framePoints },
      ],
    };
    return {
      notes: [
        "Single-threaded (one process, one thread). Each frame moves both hand targets of every figure 3 cm around a circle about a " +
          "reachable point and solves both arms; the second timing also runs full-body FK for every figure. Random poses within 60 % of " +
          "every range. Memory per figure: the JS heap grown by creating the figures (pose, FK data, two IK states), divided by their number.",
      ],
      tables: [
        {
          columns: ["figures", "solves/s", "ns/solve", "ns/solve vs 1 figure", "ms/frame (solves + FK)", "frames/s (solves + FK)", "heap bytes/figure"],
          rows,
        },
      ],
      plots: [plot],
      headline,
    };
  },
});
