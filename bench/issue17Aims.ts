/**
 * The "Issue 17 — aims" table of docs/benchmarks.md: each aim of issue 17 with the figure this
 * run measured, the figure of the pre-issue-17 code in the same run where one exists (the
 * "(before issue 17)" rows, bench/baselines/preIssue17.ts), and whether the aim is met — computed
 * from the numbers, never written by hand. A row the results do not hold reads "not measured"
 * (a filtered or partial run, or a benchmark that failed to load), so the page still renders.
 */
import type { Cell, Table } from "./harness.ts";
import type { Results } from "./results.ts";

type Bench = Results["benches"][number];

const NOT_MEASURED = "not measured";
const BEFORE = " (before issue 17)";

/** The core bench row named `name` (the first of `names` present: rows renamed since a run). */
function benchRow(results: Results, ...names: string[]): Bench | undefined {
  for (const name of names) {
    const b = results.benches.find((x) => x.name === name);
    if (b) return b;
  }
  return undefined;
}

function headlineValue(results: Results, key: string): number | undefined {
  for (const r of results.reports) {
    const v = r.headline?.[key];
    if (typeof v === "number") return v;
  }
  return undefined;
}

/** The largest headline value among keys starting with `prefix` and ending with `suffix`. */
function worstHeadline(results: Results, prefix: string, suffix: string): number | undefined {
  let worst: number | undefined;
  for (const r of results.reports) {
    for (const [k, v] of Object.entries(r.headline ?? {})) {
      if (k.startsWith(prefix) && k.endsWith(suffix) && typeof v === "number") worst = worst === undefined ? v : Math.max(worst, v);
    }
  }
  return worst;
}

const ns = (v: number) => (v >= 1e4 ? `${(v / 1e3).toFixed(1)} µs` : `${v.toFixed(v < 100 ? 1 : 0)} ns`);
const count = (v: number) => `${Number(v.toFixed(2))}`;
const bytes = (v: number) => `${Number(v.toFixed(1))}`;
const mm = (v: number) => (v === 0 ? "0 mm" : v < 1e-3 ? `${v.toExponential(1)} mm` : `${Number(v.toPrecision(3))} mm`);
const percent = (v: number) => `${Number(v.toFixed(2))} %`;

interface Aim {
  readonly aim: string;
  readonly case: string;
  readonly value: number | undefined;
  readonly before?: number | undefined;
  readonly format: (v: number) => string;
  /** null: shown for context, no aim applies (e.g. the rows that include FK's work). */
  readonly met: ((v: number) => boolean) | null;
}

function row(a: Aim): Cell[] {
  const measured = a.value === undefined ? NOT_MEASURED : a.format(a.value);
  const before = a.before === undefined ? "—" : a.format(a.before);
  const met = a.met === null ? "— (context)" : a.value === undefined ? NOT_MEASURED : a.met(a.value) ? "met" : "**not met**";
  return [a.aim, a.case, measured, before, met];
}

const median = (b: Bench | undefined) => b?.medianNs;
const allocated = (b: Bench | undefined) => (b?.bytesPerCall === null ? undefined : b?.bytesPerCall);

/**
 * Zero bytes per call: what the harness and the probes print as 0.0 (they resolve tenths of a
 * byte). Not rounded to whole bytes: 0.4 bytes per call is a 16-byte box every 40 calls, an
 * allocation all the same.
 */
const zeroBytes = (v: number) => Number(v.toFixed(1)) === 0;
/**
 * The jump is zero to rounding: recover → solve agrees within 1e-13 rad (issue 17's exactness),
 * which moves a point of a 1 m arm by at most 1e-13 m = 1e-10 mm.
 */
const JUMP_ZERO_MM = 1e-10;

export function issue17Aims(results: Results): Table {
  const calls = "transcendental calls ≤ 15 per solve, torso posed";
  const time = "median ≤ 0.4 µs, solve and recover, torso posed";
  const zero = "0 bytes per call: solve, recover, FK (harness and probe)";
  const h = (key: string) => headlineValue(results, key);
  const both = (name: string, ...older: string[]) => [benchRow(results, name, ...older), benchRow(results, `${name}${BEFORE}`, ...older.map((o) => `${o}${BEFORE}`))] as const;
  const fkRecover = benchRow(results, "forwardKinematics + recoverArm, posed torso held (FK edit of the arm)");
  const fkAlone = benchRow(results, "forwardKinematics, posed torso held (FK edit of the arm)");
  const [drag, dragBefore] = both("solveArm, swing, posed torso held (IK drag)");
  const [held, heldBefore] = both("recoverArm, posed torso held (FK edit of the arm)");
  const [solveNew, solveNewBefore] = both("solveArm, swing, posed, new torso every call", "solveArm, swing, posed");
  const [recoverNew, recoverNewBefore] = both("recoverArm, swing, posed, new torso every call");
  const [solve, solveBefore] = both("solveArm, swing");
  const [recover, recoverBefore] = both("recoverArm, swing");
  const [fk, fkBefore] = both("forwardKinematics");
  const countAim = (label: string, key: string, met: Aim["met"] = (v) => v <= 15): Aim => ({
    aim: calls,
    case: label,
    value: h(key),
    before: h(`${key}${BEFORE}`),
    format: count,
    met,
  });
  const timeAim = (label: string, b: Bench | undefined, before: Bench | undefined, met: Aim["met"] = (v) => v <= 400): Aim => ({
    aim: time,
    case: label,
    value: median(b),
    before: median(before),
    format: ns,
    met,
  });
  const zeroAim = (label: string, b: Bench | undefined, before: Bench | undefined): Aim => ({
    aim: zero,
    case: label,
    value: allocated(b),
    before: allocated(before),
    format: bytes,
    met: zeroBytes,
  });
  const probeAim = (label: string, prefix: string): Aim => ({
    aim: zero,
    case: label,
    value: worstHeadline(results, `probe: ${prefix}`, "(bytes/call)"),
    format: bytes,
    met: zeroBytes,
  });
  const jumpMax = (mode: string): Aim => ({
    aim: "jump benchmark: 0 jump (≤ 1e-10 mm, rounding)",
    case: `jump max, elbowroom (${mode})`,
    value: h(`jump max, elbowroom (${mode}) (mm)`),
    format: mm,
    met: (v) => v <= JUMP_ZERO_MM,
  });
  const aims: Aim[] = [
    countAim("solveArm after FK (posed requests)", "solveArm after FK posed calls"),
    countAim("solveArm, IK drag step (posed requests)", "solveArm, IK drag step posed calls"),
    countAim("solveArm, torso held (IK drag)", "solveArm, torso held (IK drag) held calls"),
    countAim("recoverArm after FK (posed requests; the solve's bound)", "recoverArm after FK posed calls"),
    countAim("recoverArm, torso held (FK edit of the arm; the solve's bound)", "recoverArm, torso held (FK edit of the arm) held calls"),
    countAim("solveArm, new posed torso every call (includes FK's work)", "solveArm posed calls", null),
    countAim("path-mode playback, torso posed and held, per arm solve (includes the frame's other work)", "evaluate, both arms path, torso posed, torso held, calls per arm solve", null),
    countAim("feasibleElevation, torso seen (posed requests; per call)", "feasibleElevation, torso seen, calls per call", null),
    timeAim("solveArm, swing, posed torso held (IK drag)", drag, dragBefore),
    timeAim("recoverArm, posed torso held (FK edit of the arm)", held, heldBefore),
    timeAim(
      "(FK + recoverArm) − FK alone, torso held: the recovery right after FK, a difference of two medians timed apart (cross-check; it also holds what running after FK's loop costs)",
      fkRecover && fkAlone ? ({ ...fkRecover, medianNs: fkRecover.medianNs - fkAlone.medianNs } as Bench) : undefined,
      undefined,
      null,
    ),
    timeAim("solveArm, swing, posed, new torso every call (includes FK's work)", solveNew, solveNewBefore, null),
    timeAim("recoverArm, swing, posed, new torso every call (includes FK's work)", recoverNew, recoverNewBefore, null),
    zeroAim("harness: solveArm, swing", solve, solveBefore),
    zeroAim("harness: solveArm, swing, posed torso held (IK drag)", drag, dragBefore),
    zeroAim("harness: recoverArm, swing", recover, recoverBefore),
    zeroAim("harness: recoverArm, posed torso held (FK edit of the arm)", held, heldBefore),
    zeroAim("harness: forwardKinematics", fk, fkBefore),
    probeAim("probe: solveArm (worst of its cases)", "solveArm"),
    probeAim("probe: recoverArm (worst of its cases)", "recoverArm"),
    probeAim("probe: forwardKinematics (worst of its cases)", "forwardKinematics"),
    jumpMax("swing"),
    jumpMax("spherical"),
    {
      aim: "tracking: 100 % within 1e-6 m",
      case: "tracking a path: elbowroom within 1e-6 m",
      value: h("tracking: elbowroom within 1e-6 m (%)"),
      format: percent,
      met: (v) => v === 100,
    },
  ];
  return {
    columns: ["issue 17 aim", "case", "measured", "before issue 17", "met"],
    // The aim is named on the first of its rows.
    rows: aims.map((a, k) => (k > 0 && aims[k - 1].aim === a.aim ? ["", ...row(a).slice(1)] : row(a))),
  };
}
