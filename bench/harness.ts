/**
 * The benchmark harness: `bench/*.bench.ts` files register timing cases with `bench()` and
 * result tables with `report()`; `npm run bench` (scripts/bench.mjs → bench/run.ts) imports every
 * such file, runs what they registered and prints one table.
 *
 * Timing. A case runs `fn` in batches; one sample is the wall time of one batch (process.hrtime)
 * divided by its calls, so the timer's own ~50 ns cost is spread over the batch. The batch size is
 * calibrated after a warm-up so that a batch takes about `batchTargetNs`. Median and 95th
 * percentile are over the samples.
 *
 * Allocation. Run under `node --expose-gc` with a large young generation (see scripts/bench.mjs):
 * after the warm-up, one untimed round of the allocation loop itself (so that V8 compiles and
 * on-stack-replaces that loop, and any call feedback it gathers, outside the measured rounds);
 * then per round gc(), read the young generation's used bytes (new space + new large-object
 * space, `v8.getHeapSpaceStatistics`), make N calls, read it again; bytes per call =
 * (delta − the same for an empty loop) / N, the median of 5 rounds, with the rounds' least and
 * most beside it. Every object, boxed double, closure or array that JS code allocates is born in
 * the young generation, so this counts them all; what it leaves out is what V8 itself puts in
 * old and code space while the loop runs — compiled code, deoptimisation data, feedback — which
 * `process.memoryUsage().heapUsed` (the figure before session 5) counted as the call's: a round
 * in which a function was optimised or the loop was OSR-compiled read tens of KB more (an empty
 * loop's first round read 11 bytes per call of it). That part is still reported, separately, as
 * `outsideYoungBytesPerCall` (old, code and large-object space growth beyond the young
 * generation's, same rounds): nonzero there in steady state means something is retained or
 * pretenured, or the JIT had not settled. A garbage collection inside a round would hide
 * allocation, so rounds are sized to stay far below the young generation, and a `gc`
 * PerformanceObserver flags any round a collection ran in (`gcDuringAllocation`). Zero means
 * nothing reached the JS heap per call in steady state (escape-analysed temporaries do not
 * count — they never exist).
 *
 * Zero in one process is not zero in every process: which calls V8 inlines depends on the
 * feedback every earlier caller left (a bench file's setup included), and a double passed to or
 * returned from a call it does not inline is boxed. So the same case can read 0 here and 64 bytes
 * in a run with other files loaded — deterministic within the run (every round the same), i.e.
 * real allocation of that compiled code, not noise. The allocation probes
 * (bench/*allocation-probe.ts) measure in a fresh process; both are reported.
 */
import { PerformanceObserver, performance } from "node:perf_hooks";
import { getHeapSpaceStatistics } from "node:v8";
import { uniformFloat64 } from "pure-rand/distribution/uniformFloat64";
import { xoroshiro128plus } from "pure-rand/generator/xoroshiro128plus";

export interface BenchOptions {
  /** Heading the case is listed under (default: the file's name). */
  readonly group?: string;
  /** Shown next to the result (what one call is). */
  readonly note?: string;
  /** Time spent sampling, milliseconds (default 400; `--quick` divides it by 4). */
  readonly timeMs?: number;
  /** Calls per allocation round (default 20 000, fewer for heavy calls). */
  readonly allocationCalls?: number;
}

/** One call of the measured operation; `i` counts calls, for cycling through prepared inputs. */
export type BenchFn = (i: number) => void;

export interface BenchResult {
  readonly group: string;
  readonly name: string;
  readonly note?: string;
  readonly medianNs: number;
  readonly p95Ns: number;
  readonly minNs: number;
  readonly samples: number;
  readonly callsPerSample: number;
  /** Calls per second at the median. */
  readonly opsPerSecond: number;
  /** Bytes reaching the JS heap (the young generation) per call in steady state (median over rounds); null without gc(). */
  readonly bytesPerCall: number | null;
  /** The least and the most of the rounds (equal when the allocation is steady); null without gc(). */
  readonly bytesPerCallRange: readonly [number, number] | null;
  /** Growth of the rest of the heap (old, code space) per call beyond the young generation's, median over the rounds: the JIT's or retained bytes; null without gc(). */
  readonly outsideYoungBytesPerCall: number | null;
  readonly gcDuringAllocation: boolean;
}

export type Cell = string | number | null;

export interface Table {
  readonly title?: string;
  readonly columns: readonly string[];
  readonly rows: readonly (readonly Cell[])[];
  readonly notes?: readonly string[];
}

/** An equirectangular heat map over directions: values[row][col] at lat[row], lon[col] (degrees). */
export interface HeatmapPlot {
  readonly kind: "heatmap";
  readonly id: string;
  readonly title: string;
  readonly unit: string;
  readonly lon: readonly number[];
  readonly lat: readonly number[];
  /** null: no reachable sample in that cell. */
  readonly values: readonly (readonly (number | null)[])[];
  readonly logScale?: boolean;
  readonly lonLabel?: string;
  readonly latLabel?: string;
  /** Fixed colour range, so that maps meant to be compared share one scale. */
  readonly range?: readonly [number, number];
}

/** Lines over a common x axis. */
export interface LinePlot {
  readonly kind: "line";
  readonly id: string;
  readonly title: string;
  readonly xLabel: string;
  readonly yLabel: string;
  readonly logX?: boolean;
  readonly logY?: boolean;
  readonly series: readonly { readonly name: string; readonly points: readonly (readonly [number, number])[] }[];
}

export type Plot = HeatmapPlot | LinePlot;

export interface ReportResult {
  readonly tables: readonly Table[];
  readonly plots?: readonly Plot[];
  /** Paragraphs of text placed after the title (method, caveats). */
  readonly notes?: readonly string[];
  /** Key numbers for the summary (e.g. headline ratios), name → value. */
  readonly headline?: Readonly<Record<string, number>>;
}

export interface ReportSpec {
  readonly id: string;
  readonly title: string;
  /** Order in the results page (lower first; default 100). */
  readonly order?: number;
  readonly run: (context: RunContext) => ReportResult | Promise<ReportResult>;
}

export interface RunContext {
  /** `--quick`: smaller sample sizes, for trying things out (results are not for publishing). */
  readonly quick: boolean;
  /** Time one operation with the harness's method (for reports that time several solvers). */
  measure(name: string, fn: BenchFn, options?: BenchOptions): Promise<BenchResult>;
}

interface BenchSpec {
  readonly name: string;
  readonly fn: BenchFn;
  readonly options: BenchOptions;
  readonly file: string;
}

const benches: BenchSpec[] = [];
const reports: (ReportSpec & { readonly file: string })[] = [];
let currentFile = "";

/** Registers a timing case. `fn` must do exactly one call of the operation per invocation. */
export function bench(name: string, fn: BenchFn, options: BenchOptions = {}): void {
  benches.push({ name, fn, options, file: currentFile });
}

/** Registers a report: a computation that produces tables and plots for the results page. */
export function report(spec: ReportSpec): void {
  reports.push({ ...spec, file: currentFile });
}

/** For the runner: which file the following registrations come from. */
export function setCurrentFile(file: string): void {
  currentFile = file;
}

export function registered(): { benches: readonly BenchSpec[]; reports: readonly (ReportSpec & { readonly file: string })[] } {
  return { benches, reports };
}

const gc: (() => void) | undefined = (globalThis as { gc?: () => void }).gc;

// Start times of recent collections (performance.now() ms). Entries arrive asynchronously, so a
// round checks, after yielding, whether one started inside its own time window.
const gcStarts: number[] = [];
const gcObserver = new PerformanceObserver((list) => {
  for (const e of list.getEntries()) gcStarts.push(e.startTime);
  if (gcStarts.length > 1000) gcStarts.splice(0, gcStarts.length - 1000);
});
gcObserver.observe({ entryTypes: ["gc"] });

/** Lets queued PerformanceObserver callbacks run. */
function settle(): Promise<void> {
  return new Promise((resolve) => setImmediate(resolve));
}

function now(): bigint {
  return process.hrtime.bigint();
}

function runBatch(fn: BenchFn, start: number, calls: number): number {
  const t0 = now();
  for (let i = start; i < start + calls; i++) fn(i);
  return Number(now() - t0);
}

const emptyFn: BenchFn = () => {};

/** Median and 95th percentile of a sorted array. */
export function quantile(sorted: ArrayLike<number>, q: number): number {
  if (sorted.length === 0) return Number.NaN;
  const pos = (sorted.length - 1) * q;
  const lo = Math.floor(pos), hi = Math.ceil(pos);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo);
}

/** Bytes used in the young generation (new space and new large-object space): where JS code's allocations are born. */
function youngBytes(): number {
  let used = 0;
  for (const space of getHeapSpaceStatistics()) if (space.space_name === "new_space" || space.space_name === "new_large_object_space") used += space.space_used_size;
  return used;
}

interface AllocationResult {
  readonly bytes: number | null;
  readonly range: readonly [number, number] | null;
  readonly outside: number | null;
  readonly gcSeen: boolean;
}

async function allocationPerCall(fn: BenchFn, calls: number, rounds: number): Promise<AllocationResult> {
  if (!gc) return { bytes: null, range: null, outside: null, gcSeen: false };
  // One round untimed: the loop below is shared by every case, and is compiled (and OSR'd) with
  // feedback from this case's fn here, not inside a measured round.
  await heapDelta(emptyFn, calls);
  await heapDelta(fn, calls);
  const perRound: number[] = [];
  const outside: number[] = [];
  let gcSeen = false;
  for (let r = 0; r < rounds; r++) {
    const base = await heapDelta(emptyFn, calls);
    const delta = await heapDelta(fn, calls);
    gcSeen ||= base.gc || delta.gc;
    perRound.push(Math.max(0, delta.young - base.young) / calls);
    outside.push((delta.heap - delta.young - (base.heap - base.young)) / calls);
  }
  perRound.sort((a, b) => a - b);
  outside.sort((a, b) => a - b);
  return { bytes: quantile(perRound, 0.5), range: [perRound[0], perRound[perRound.length - 1]], outside: Math.max(0, quantile(outside, 0.5)), gcSeen };
}

async function heapDelta(fn: BenchFn, calls: number): Promise<{ young: number; heap: number; gc: boolean }> {
  gc!();
  await settle();
  const t0 = performance.now();
  const h0 = process.memoryUsage().heapUsed;
  const y0 = youngBytes();
  for (let i = 0; i < calls; i++) fn(i);
  const y1 = youngBytes();
  const h1 = process.memoryUsage().heapUsed;
  const t1 = performance.now();
  await settle();
  await settle();
  return { young: y1 - y0, heap: h1 - h0, gc: gcStarts.some((t) => t >= t0 && t <= t1) };
}

export interface MeasureSettings {
  readonly quick: boolean;
  readonly batchTargetNs?: number;
}

/** Times `fn` and measures its steady-state allocation (see the file comment for the method). */
export async function measure(group: string, name: string, fn: BenchFn, options: BenchOptions, settings: MeasureSettings): Promise<BenchResult> {
  const timeMs = (options.timeMs ?? 400) / (settings.quick ? 4 : 1);
  const batchTarget = settings.batchTargetNs ?? 50_000;

  // Warm-up: let the JIT compile and inline the hot path (about a fifth of the budget).
  let i = 0;
  const warmEnd = Date.now() + timeMs / 5;
  let calls = 1;
  while (Date.now() < warmEnd) {
    const ns = runBatch(fn, i, calls);
    i += calls;
    if (ns < batchTarget) calls *= 2;
  }
  // Calibrate the batch to about batchTarget.
  const probe = runBatch(fn, i, calls);
  i += calls;
  const perCall = Math.max(probe / calls, 0.1);
  calls = Math.max(1, Math.round(batchTarget / perCall));

  const samples: number[] = [];
  const end = Date.now() + timeMs;
  while (Date.now() < end || samples.length < 5) {
    samples.push(runBatch(fn, i, calls) / calls);
    i += calls;
  }
  samples.sort((a, b) => a - b);

  // Rounds of about 20 ms (at least 3 calls, at most 20 000): long enough to see one allocation per call.
  // (A call of more than 10 ms gets one call per round and 2 rounds: it is not a hot path.)
  const allocationCalls = options.allocationCalls ?? Math.max(perCall > 1e7 ? 1 : 3, Math.min(20_000, Math.round(2e7 / Math.max(perCall, 1))));
  const alloc = await allocationPerCall(fn, allocationCalls, perCall > 1e7 ? 2 : 5);
  const median = quantile(samples, 0.5);
  return {
    group,
    name,
    ...(options.note ? { note: options.note } : {}),
    medianNs: median,
    p95Ns: quantile(samples, 0.95),
    minNs: samples[0],
    samples: samples.length,
    callsPerSample: calls,
    opsPerSecond: 1e9 / median,
    bytesPerCall: alloc.bytes,
    bytesPerCallRange: alloc.range,
    outsideYoungBytesPerCall: alloc.outside,
    gcDuringAllocation: alloc.gcSeen,
  };
}

/** Deterministic uniform numbers in [0, 1) (pure-rand's xoroshiro128+), so every solver sees the same inputs. */
export function seededRandom(seed: number): () => number {
  const rng = xoroshiro128plus(seed);
  return () => uniformFloat64(rng);
}
