/**
 * Issue 17: transcendental calls (sin, cos, atan2, acos, sqrt, …; see mathCounter.ts) per
 * solveArm and per recoverArm, counted by an instrumented run — `Math`'s functions wrapped in
 * counters for this report only. Two sets:
 * - `bench`: the core.bench cases — right arm, torso, collar and fingers at rest, wrist at rest,
 *   reachable targets (solve); random in-range poses of that arm alone (recover).
 * - `posed`: random torso, collar, wrists and fingers, both arms (fixtures.posedRequests); the
 *   solve and the recovery run in each request's own pose (a pose copy first, not counted).
 * Each set is run once uninstrumented (so FK's memoised joint rotations are in steady state),
 * then once counted; the table gives mean calls per call of the operation and the most in one call.
 */
import { readFileSync } from "node:fs";
import {
  type BodyModel,
  type ElevationMode,
  type FkData,
  type Pose,
  clonePose,
  copyPose,
  createArmIk,
  createBodyModel,
  createElevationIntervals,
  createFkData,
  createLimitModel,
  createPose,
  feasibleElevation,
  forwardKinematics,
  recoverArm,
  solveArm,
  solveArmWithLimits,
} from "../src/core/index.ts";
import { collisionModelOf, feasibleElevationOutside } from "../src/core/collision/index.ts";
import { type Animation, type AnimationEvaluator, animationDuration, createEvaluator, evaluate } from "../src/animation/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { armFixture, countUnreachable, heldDragElevation, heldTorsoPoses, posedPathClip, posedRequests, poseSampler, reachableTargets } from "./fixtures.ts";
import { createPreIssue17FkData, preIssue17ForwardKinematics, preIssue17RecoverArm, preIssue17SolveArm } from "./baselines/preIssue17.ts";
import { type Cell, report } from "./harness.ts";
import { type MathCounts, COUNTED_MATH, countMathCalls, totalCalls, zeroCounts } from "./mathCounter.ts";

interface CountedCase {
  /** "today" or "before issue 17" (bench/baselines/preIssue17.ts, the frozen pre-optimisation code). */
  readonly code?: string;
  readonly operation: string;
  readonly set: "bench" | "posed" | "held";
  readonly mode: ElevationMode | "—";
  readonly calls: number;
  /** One call of the operation on input k (uncounted setup such as a pose copy goes in `prepare`). */
  readonly prepare: (k: number) => void;
  readonly run: (k: number) => unknown;
  /** Whether a call landed where it should (a solve reaching its target); counted into `failed`. */
  readonly failed?: () => boolean;
}

function countCase(c: CountedCase): { mean: MathCounts; maxTotal: number; failed: number } {
  for (let k = 0; k < c.calls; k++) {
    c.prepare(k);
    c.run(k);
  }
  const sum = zeroCounts();
  let maxTotal = 0;
  let failed = 0;
  for (let k = 0; k < c.calls; k++) {
    c.prepare(k);
    const one = zeroCounts();
    countMathCalls(one, () => c.run(k));
    for (const name of COUNTED_MATH) sum[name] += one[name];
    maxTotal = Math.max(maxTotal, totalCalls(one));
    if (c.failed?.()) failed++;
  }
  const mean = zeroCounts();
  for (const name of COUNTED_MATH) mean[name] = sum[name] / c.calls;
  return { mean, maxTotal, failed };
}

function benchSolve(mode: ElevationMode, n: number, impl: Impl = TODAY): CountedCase {
  const f = armFixture("right", mode);
  const data = impl.data(f);
  const targets = reachableTargets(f, n, 11, f.ik.wrist);
  const elevations = Float64Array.from({ length: n }, (_, i) => -1 + (2 * i) / n);
  countUnreachable(f, targets, `transcendentals: solveArm, bench, ${mode}`, f.ik.wrist);
  return {
    operation: "solveArm",
    set: "bench",
    mode,
    calls: n,
    prepare: (k) => {
      f.ik.target.set(targets.subarray(3 * k, 3 * k + 3));
      f.ik.elevation = elevations[(k * 7) % n];
    },
    run: () => impl.solve(f.model, f.chain, f.pose, data, f.ik),
    failed: () => f.ik.status !== "ok",
    code: impl.code,
  };
}

/**
 * `fkFirst`: FK runs on the request's pose before the (counted) solve, so its memo is warm.
 * `drag`: the request is solved once uncounted first, then counted with another elevation — the
 * second step of an IK drag, torso, collar, wrist and fingers unchanged.
 */
function posedSolve(mode: ElevationMode, n: number, fkFirst = false, impl: Impl = TODAY, drag = false): CountedCase {
  const right = armFixture("right", mode);
  const left = armFixture("left", mode, right.model);
  const datas = new Map([right, left].map((x) => [x, impl.data(x)]));
  const r = posedRequests(right.model, n, 21);
  let f = right;
  return {
    operation: drag ? "solveArm, IK drag step" : fkFirst ? "solveArm after FK" : "solveArm",
    set: "posed",
    mode,
    calls: n,
    prepare: (k) => {
      f = r.sides[k] === "right" ? right : left;
      copyPose(f.pose, r.poses[k]);
      if (fkFirst) impl.fk(f.model, f.pose, datas.get(f)!);
      f.ik.target.set(r.targets.subarray(3 * k, 3 * k + 3));
      f.ik.wrist.set(r.wrists.subarray(3 * k, 3 * k + 3));
      f.ik.elevation = r.elevations[k];
      if (drag) {
        impl.solve(f.model, f.chain, f.pose, datas.get(f)!, f.ik);
        f.ik.elevation = r.elevations[k] + 0.25;
      }
    },
    run: () => impl.solve(f.model, f.chain, f.pose, datas.get(f)!, f.ik),
    failed: () => f.ik.status !== "ok",
    code: impl.code,
  };
}

function recoverCase(set: "bench" | "posed", mode: ElevationMode, n: number, fkFirst = false, impl: Impl = TODAY): CountedCase {
  const right = armFixture("right", mode);
  const left = armFixture("left", mode, right.model);
  const datas = new Map([right, left].map((x) => [x, impl.data(x)]));
  const sample = poseSampler(right.model, set === "bench" ? 12 : 22);
  const poses: Pose[] = Array.from({ length: n }, () => sample(createPose(right.model), set === "bench" ? "arm" : "all"));
  const sideOf = (k: number) => (set === "bench" || k % 2 === 0 ? right : left);
  let f = right;
  return {
    operation: fkFirst ? "recoverArm after FK" : "recoverArm",
    set,
    mode,
    calls: n,
    prepare: (k) => {
      f = sideOf(k);
      copyPose(f.pose, poses[k]);
      if (fkFirst) impl.fk(f.model, f.pose, datas.get(f)!);
    },
    run: () => impl.recover(f.model, f.chain, f.pose, datas.get(f)!, f.ik),
    code: impl.code,
  };
}

function fkCase(n: number, impl: Impl = TODAY): CountedCase {
  const f = armFixture("right");
  const data = impl.data(f);
  const sample = poseSampler(f.model, 23);
  const poses = Array.from({ length: n }, () => sample(createPose(f.model)));
  return {
    operation: "forwardKinematics",
    set: "posed",
    mode: "—",
    calls: n,
    prepare: () => {},
    run: (k) => impl.fk(f.model, poses[k], data),
    code: impl.code,
  };
}

/**
 * Issue 17's torso held (fixtures.heldTorsoPoses, as core.bench's "posed torso held" rows): the
 * torso, collar, wrist and fingers of one random pose, the shoulder and elbow new each call.
 * `recover`: the recovery after an FK edit of the arm — FK has run on each pose into its own
 * FkData (`datas` of them, cycled), so only recoverArm is counted. Otherwise the IK drag: the
 * target moves through the held pose's reachable points, one FkData (its memo holds the torso).
 */
export function heldCase(operation: "recover" | "solve", n: number, impl: Impl = TODAY, datas = 64): CountedCase {
  const f = armFixture("right");
  const h = heldTorsoPoses(f, n);
  const ik = createArmIk("right", f.ik.articulator);
  ik.wrist.set(h.wrist);
  if (operation === "recover") {
    const fkDatas = h.poses.slice(0, datas).map((p) => {
      const data = impl.data({ model: f.model, data: createFkData(f.model) });
      impl.fk(f.model, p, data);
      return data;
    });
    return {
      operation: "recoverArm, torso held (FK edit of the arm)",
      set: "held",
      mode: "swing",
      calls: n,
      prepare: () => {},
      run: (k) => impl.recover(f.model, f.chain, h.poses[k % datas], fkDatas[k % datas], ik),
      code: impl.code,
    };
  }
  const pose = clonePose(h.held);
  const data = impl.data(f);
  return {
    operation: "solveArm, torso held (IK drag)",
    set: "held",
    mode: "swing",
    calls: n,
    prepare: (k) => {
      ik.target.set(h.targets.subarray(3 * k, 3 * k + 3));
      ik.elevation = heldDragElevation(k, n);
    },
    run: () => impl.solve(f.model, f.chain, pose, data, ik),
    failed: () => ik.status !== "ok",
    code: impl.code,
  };
}

/** A counted call of one of the other hot paths on the posed requests (fixtures.posedRequests). */
interface HotPathCase {
  readonly operation: string;
  /** "seen": FK has run (uncounted) on the request's pose first; "new": the pose is copied in, FK's memo holds the previous request's torso. */
  readonly torso: "seen" | "new" | "held" | "moving" | "at rest";
  readonly per: string;
  /** Divides the per-call counts (calls of the operation per unit: solves per frame). */
  readonly divide?: number;
  readonly counted: CountedCase;
}

function posedHotPath(model: BodyModel, operation: string, n: number, seen: boolean, call: (f: ReturnType<typeof armFixture>) => unknown): HotPathCase {
  const right = armFixture("right", "swing", model);
  const left = armFixture("left", "swing", model);
  const r = posedRequests(right.model, n, 21);
  let f = right;
  return {
    operation,
    torso: seen ? "seen" : "new",
    per: "call",
    counted: {
      operation,
      set: "posed",
      mode: "swing",
      calls: n,
      prepare: (k) => {
        f = r.sides[k] === "right" ? right : left;
        copyPose(f.pose, r.poses[k]);
        if (seen) forwardKinematics(f.model, f.pose, f.data);
        f.ik.target.set(r.targets.subarray(3 * k, 3 * k + 3));
        f.ik.wrist.set(r.wrists.subarray(3 * k, 3 * k + 3));
        f.ik.elevation = r.elevations[k];
      },
      run: () => call(f),
    },
  };
}

function playbackCase(name: string, animation: Animation, torso: HotPathCase["torso"], n: number, evaluator: AnimationEvaluator, solvesPerFrame?: number): HotPathCase[] {
  const pose = createPose(animation.model);
  const end = animationDuration(animation);
  const times = Float64Array.from({ length: n }, (_, i) => (end * i) / (n - 1));
  const counted: CountedCase = {
    operation: name,
    set: "posed",
    mode: "swing",
    calls: n,
    prepare: () => {},
    run: (k) => evaluate(animation, times[k], pose, evaluator),
  };
  const frame: HotPathCase = { operation: name, torso, per: "frame", counted };
  return solvesPerFrame ? [frame, { operation: name, torso, per: "arm solve", divide: solvesPerFrame, counted }] : [frame];
}

function otherHotPaths(n: number): HotPathCase[] {
  const model = createBodyModel();
  const limitModel = createLimitModel(model);
  const collisionModel = collisionModelOf(model);
  const out = createElevationIntervals();
  const clamp = { limits: "clamp", limitModel } as const;
  const outside = { limits: true, limitModel, collisionModel };
  const cases: HotPathCase[] = [];
  for (const seen of [true, false]) {
    cases.push(posedHotPath(model, "feasibleElevation", n, seen, (f) => feasibleElevation(f.model, f.chain, f.pose, f.data, f.ik, out, limitModel)));
    cases.push(posedHotPath(model, "feasibleElevationOutside (with limits)", n, seen, (f) => feasibleElevationOutside(f.model, f.chain, f.pose, f.data, f.ik, out, outside)));
    cases.push(posedHotPath(model, "solveArmWithLimits, clamp", n, seen, (f) => solveArmWithLimits(f.model, f.chain, f.pose, f.data, f.ik, clamp)));
  }
  // A path-mode playback frame, both arms: skin contacts and avoidance off, so a frame is exactly
  // one solveArm per arm; and CLOTHES as the app plays it (avoidance and skin contacts on).
  const plain = { collisions: "ignore", skinContacts: false } as const;
  for (const torso of ["held", "moving"] as const) {
    const clip = posedPathClip(torso);
    cases.push(...playbackCase("evaluate, both arms path, torso posed", clip, torso, n, createEvaluator(clip.model, plain), 2));
  }
  const clothes = parseProject(readFileSync(new URL("../examples/signs/clothes.json", import.meta.url), "utf8")).animation;
  cases.push(...playbackCase("evaluate, CLOTHES, avoidance and skin contacts on", clothes, "at rest", n, createEvaluator(clothes.model)));
  return cases;
}

interface Impl {
  readonly code: string;
  readonly solve: typeof solveArm;
  readonly recover: typeof recoverArm;
  readonly fk: typeof forwardKinematics;
  /** FkData for this code (the old FK keeps its own memo). */
  readonly data: (f: { model: Parameters<typeof createPreIssue17FkData>[0]; data: FkData }) => FkData;
}
const TODAY: Impl = { code: "today", solve: solveArm, recover: recoverArm, fk: forwardKinematics, data: (f) => f.data };
const BEFORE: Impl = {
  code: "before issue 17",
  solve: preIssue17SolveArm as typeof solveArm,
  recover: preIssue17RecoverArm as typeof recoverArm,
  fk: preIssue17ForwardKinematics as unknown as typeof forwardKinematics,
  data: (f) => createPreIssue17FkData(f.model) as FkData,
};

report({
  id: "core-transcendentals",
  title: "Transcendental calls per solve and per recover (instrumented count)",
  order: 20,
  run: ({ quick }) => {
    const n = quick ? 256 : 2048;
    const cases: CountedCase[] = [
      benchSolve("swing", n),
      benchSolve("spherical", n),
      posedSolve("swing", n),
      posedSolve("spherical", n),
      posedSolve("swing", n, true),
      posedSolve("swing", n, false, TODAY, true),
      posedSolve("spherical", n, false, TODAY, true),
      recoverCase("bench", "swing", n),
      recoverCase("posed", "swing", n),
      recoverCase("posed", "spherical", n),
      recoverCase("posed", "swing", n, true),
      fkCase(n),
      heldCase("solve", n),
      heldCase("recover", n),
      // The same on the pre-optimisation code (bench/baselines/preIssue17.ts), for comparison.
      benchSolve("swing", n, BEFORE),
      posedSolve("swing", n, false, BEFORE),
      posedSolve("swing", n, true, BEFORE),
      posedSolve("swing", n, false, BEFORE, true),
      recoverCase("bench", "swing", n, false, BEFORE),
      recoverCase("posed", "swing", n, false, BEFORE),
      recoverCase("posed", "swing", n, true, BEFORE),
      fkCase(n, BEFORE),
      heldCase("solve", n, BEFORE),
      heldCase("recover", n, BEFORE),
    ];
    const results = cases.map((c) => ({ c, ...countCase(c) }));
    const hot = otherHotPaths(quick ? 128 : 1024);
    // A case listed per frame and per arm solve is counted once.
    const counts = new Map<CountedCase, ReturnType<typeof countCase>>();
    const hotResults = hot.map((h) => {
      let r = counts.get(h.counted);
      if (!r) counts.set(h.counted, (r = countCase(h.counted)));
      const div = h.divide ?? 1;
      const mean = zeroCounts();
      for (const name of COUNTED_MATH) mean[name] = r.mean[name] / div;
      return { h, mean, maxTotal: r.maxTotal / div };
    });
    // Only the functions some case calls get a column.
    const used = COUNTED_MATH.filter((name) => results.some((r) => r.mean[name] > 0));
    const hotUsed = COUNTED_MATH.filter((name) => hotResults.some((r) => r.mean[name] > 0));
    // Two decimals, but a rare call (a fallback taken once in thousands) stays visible.
    const fmt = (x: number): number => (x > 0 && x < 0.005 ? Number(x.toPrecision(2)) : Number(x.toFixed(2)));
    const rows: Cell[][] = results.map(({ c, mean, maxTotal, failed }) => [
      c.code ?? "today",
      c.operation,
      c.set,
      c.mode,
      c.calls,
      ...used.map((name) => fmt(mean[name])),
      fmt(totalCalls(mean)),
      maxTotal,
      c.failed ? failed : null,
    ]);
    const headline: Record<string, number> = {};
    for (const { c, mean } of results) {
      if (c.mode === "spherical") continue;
      headline[`${c.operation} ${c.set} calls${c.code === "before issue 17" ? " (before issue 17)" : ""}`] = fmt(totalCalls(mean));
    }
    for (const { h, mean } of hotResults) headline[`${h.operation}, torso ${h.torso}, calls per ${h.per}`] = fmt(totalCalls(mean));
    const hotRows: Cell[][] = hotResults.map(({ h, mean, maxTotal }) => [
      h.operation,
      h.torso,
      h.per,
      h.counted.calls,
      ...hotUsed.map((name) => fmt(mean[name])),
      fmt(totalCalls(mean)),
      fmt(maxTotal),
    ]);
    return {
      tables: [
        {
          title: "Mean calls per call of the operation (Math functions counted; unlisted ones are never called)",
          columns: ["code", "operation", "set", "mode", "calls", ...used, "total", "max in one call", "not ok"],
          rows,
          notes: [
            "bench: right arm, torso, collar, fingers and wrist at rest (the core.bench inputs); posed: random torso, collar, wrists and fingers, both arms.",
            "Each set runs once uncounted first, so FK's memoised joint rotations are in steady state; pose copies are not counted.",
            "solveArm / recoverArm after FK: FK runs (uncounted) on the request's pose first, as in the app after an FK edit, so the torso, collar, arm and finger rotations are memoised and only the arm's own trigonometry is left.",
            "code: today's, or the pre-optimisation code frozen in test/oracle (bench/baselines/preIssue17.ts), counted the same way in the same run.",
            "held: the torso, collar, wrist and fingers of one random pose held, the shoulder and elbow new each call (fixtures.heldTorsoPoses, as core.bench's \"posed torso held\" rows): the IK drag solve (one FkData), and the recovery after an FK edit of the arm, FK having run on each pose into its own FkData (64, cycled).",
          ],
        },
        {
          title: "The other hot paths: the feasible-elevation intervals, the collision-free intervals, the limited solve, a path-mode playback frame",
          columns: ["operation", "torso", "per", "calls", ...hotUsed, "total", "max in one"],
          rows: hotRows,
          notes: [
            "feasibleElevation, feasibleElevationOutside, solveArmWithLimits: the posed requests (random torso, collar, wrists and fingers, both arms), right arm; torso seen: FK has run (uncounted) on the request's pose first, as in the app after an FK edit; new: the pose is copied in and FK's memo holds the previous request's torso.",
            "evaluate, both arms path, torso posed: four body keys with the torso, collar, wrists and fingers posed (40 % of each range), both arms in path mode, skin contacts and avoidance off, so a frame is one solveArm per arm (per arm solve = per frame ÷ 2); torso held: keyed the same at every key; moving: each key its own, so every frame's torso is new. Frames in order through the clip.",
            "evaluate, CLOTHES: the sign as the app plays it (avoidance and skin contacts on, hands off; its torso at rest), per frame.",
          ],
        },
      ],
      notes: [
        "Math's transcendental functions and sqrt are wrapped in counters for this report only (bench/mathCounter.ts) and restored after; nothing is timed meanwhile.",
        "The issue 17 aim is at most 15 per solve with the torso posed.",
      ],
      headline,
    };
  },
});
