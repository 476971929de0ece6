/**
 * Issue 17's benchmark inputs and its aims table: the "torso held" rows time what they say (every
 * prepared pose differs from the held one only in the arm's shoulder and elbow, every target is
 * reachable, the held recovery finds FK's memo and the frame memo warm), the allocation probes'
 * output is read as printed, and the aims table computes met / not met from the numbers and says
 * "not measured" for a missing row.
 */
import { describe, expect, it } from "vitest";
import { clonePose, createArmIk, createFkData, forwardKinematics, recoverArm, solveArm } from "../src/core/index.ts";
import { armFixture, heldDragElevation, heldTorsoPoses } from "../bench/fixtures.ts";
import { heldCase } from "../bench/core-transcendentals.bench.ts";
import { parseProbeOutput } from "../bench/allocation-probes.bench.ts";
import { issue17Aims } from "../bench/issue17Aims.ts";
import { countMathCalls, totalCalls, zeroCounts } from "../bench/mathCounter.ts";
import type { Results } from "../bench/results.ts";

const N = 1024;

describe("torso-held inputs (fixtures.heldTorsoPoses, seeds 31 and 32)", () => {
  const f = armFixture("right");
  const h = heldTorsoPoses(f, N);
  const armDofs = new Set<number>();
  for (const j of [f.chain.shoulder, f.chain.elbow]) f.model.joints[j].dofs.forEach((_, d) => armDofs.add(f.model.joints[j].dofOffset + d));

  it("every pose is the held pose but for the arm's shoulder and elbow angles, which differ from pose to pose", () => {
    let changed = 0;
    for (const p of h.poses) {
      for (let i = 0; i < p.angles.length; i++) if (!armDofs.has(i)) expect(p.angles[i]).toBe(h.held.angles[i]);
      expect([...p.rootPosition, ...p.rootRotation]).toEqual([...h.held.rootPosition, ...h.held.rootRotation]);
      if ([...armDofs].some((i) => p.angles[i] !== h.held.angles[i])) changed++;
    }
    expect(changed).toBe(N);
    expect(new Set(h.poses.map((p) => [...armDofs].map((i) => p.angles[i]).join())).size).toBe(N);
  });

  it("every target is reached (status ok) by the IK drag's solve with the held wrist and its elevations", () => {
    const pose = clonePose(h.held);
    const ik = createArmIk("right", f.ik.articulator);
    ik.wrist.set(h.wrist);
    let unreachable = 0;
    for (let k = 0; k < N; k++) {
      ik.target.set(h.targets.subarray(3 * k, 3 * k + 3));
      ik.elevation = heldDragElevation(k, N);
      if (solveArm(f.model, f.chain, pose, f.data, ik).status !== "ok") unreachable++;
    }
    expect(unreachable).toBe(0);
  });

  it("the held recovery's calls cost what a recovery right after FK costs, and less than one with FK's memo cold", () => {
    const c = heldCase("recover", 128);
    for (let k = 0; k < c.calls; k++) c.run(k); // as the report: once uncounted
    const g = armFixture("right", "swing", f.model);
    const ik = createArmIk("right", g.ik.articulator);
    for (let k = 0; k < 64; k++) {
      const held = zeroCounts();
      countMathCalls(held, () => c.run(k));
      // The reference: FK on the pose into a fresh FkData, recover once (the frame memo now holds
      // this torso), then the counted recovery.
      const data = createFkData(f.model);
      forwardKinematics(f.model, h.poses[k], data);
      recoverArm(f.model, g.chain, h.poses[k], data, ik);
      const afterFk = zeroCounts();
      countMathCalls(afterFk, () => recoverArm(f.model, g.chain, h.poses[k], data, ik));
      expect(held, `pose ${k}`).toEqual(afterFk);
      // Cold: a fresh FkData, FK never run on it — the torso's, collar's and arm's rotations are computed.
      const cold = zeroCounts();
      countMathCalls(cold, () => recoverArm(f.model, g.chain, h.poses[k], createFkData(f.model), ik));
      expect(totalCalls(held), `pose ${k}`).toBeLessThan(totalCalls(cold));
    }
  });
});

describe("allocation probes' output", () => {
  it("reads each '<case>  <bytes> bytes/call' line (with or without the rounds' range after it), names with spaces and parentheses kept, other lines skipped", () => {
    const text = [
      "solveArm (random reachable targets)         0.1 bytes/call",
      "warming up",
      "… the time already a heap number (the frame's own bytes)     16.0 bytes/call",
      "forwardKinematics (one DOF changed)      0.0 bytes/call",
      "recoverArm (random full poses)                   0.0 bytes/call (rounds 0.0–0.2)",
    ].join("\n");
    expect(parseProbeOutput(text)).toEqual([
      { name: "solveArm (random reachable targets)", bytes: 0.1 },
      { name: "… the time already a heap number (the frame's own bytes)", bytes: 16 },
      { name: "forwardKinematics (one DOF changed)", bytes: 0 },
      { name: "recoverArm (random full poses)", bytes: 0 },
    ]);
  });
});

describe("issue 17 aims table", () => {
  const bench = (name: string, medianNs: number, bytesPerCall: number | null) => ({
    group: "core",
    name,
    medianNs,
    p95Ns: medianNs,
    minNs: medianNs,
    samples: 5,
    callsPerSample: 1,
    opsPerSecond: 1e9 / medianNs,
    bytesPerCall,
    bytesPerCallRange: null,
    outsideYoungBytesPerCall: null,
    gcDuringAllocation: false,
  });
  const results = (benches: ReturnType<typeof bench>[], headline: Record<string, number>): Results => ({
    machine: { cpu: "x", cores: 1, memoryGiB: 1, node: "v20", v8: "11", platform: "Linux", arch: "x64", loadAverage: 0 },
    date: "2026-12-20T00:00:00.000Z",
    quick: false,
    filter: null,
    benches,
    failures: [],
    reports: [{ id: "r", title: "r", file: "core-transcendentals", seconds: 1, tables: [], headline }],
  });
  const rowOf = (t: ReturnType<typeof issue17Aims>, label: string) => t.rows.find((r) => r[1] === label)!;

  it("met / not met from the numbers: 400 ns is met, 401 ns is not; 0.04 bytes reads 0.0 and is met, 0.1 is not; 15 calls met, 16 not", () => {
    const t = issue17Aims(
      results(
        [
          bench("solveArm, swing, posed torso held (IK drag)", 400, 0.04),
          bench("recoverArm, posed torso held (FK edit of the arm)", 401, 0.1),
          bench("recoverArm, posed torso held (FK edit of the arm) (before issue 17)", 700, 16),
        ],
        { "solveArm after FK posed calls": 15, "solveArm, IK drag step posed calls": 16, "solveArm after FK posed calls (before issue 17)": 37 },
      ),
    );
    expect(rowOf(t, "solveArm, swing, posed torso held (IK drag)").slice(2)).toEqual(["400 ns", "—", "met"]);
    expect(rowOf(t, "recoverArm, posed torso held (FK edit of the arm)").slice(2)).toEqual(["401 ns", "700 ns", "**not met**"]);
    expect(rowOf(t, "harness: solveArm, swing, posed torso held (IK drag)").slice(2)).toEqual(["0", "—", "met"]);
    expect(rowOf(t, "harness: recoverArm, posed torso held (FK edit of the arm)").slice(2)).toEqual(["0.1", "16", "**not met**"]);
    expect(rowOf(t, "solveArm after FK (posed requests)").slice(2)).toEqual(["15", "37", "met"]);
    expect(rowOf(t, "solveArm, IK drag step (posed requests)").slice(2)).toEqual(["16", "—", "**not met**"]);
  });

  it("a row the results do not hold reads 'not measured', and the table still renders every aim", () => {
    const t = issue17Aims(results([], {}));
    expect(t.rows.length).toBeGreaterThanOrEqual(20);
    for (const r of t.rows) {
      expect(r[2]).toBe("not measured");
      expect(["not measured", "— (context)"]).toContain(r[4]);
    }
    expect(new Set(t.rows.map((r) => r[0]).filter((a) => a !== ""))).toEqual(
      new Set([
        "transcendental calls ≤ 15 per solve, torso posed",
        "median ≤ 0.4 µs, solve and recover, torso posed",
        "0 bytes per call: solve, recover, FK (harness and probe)",
        "jump benchmark: 0 jump (≤ 1e-10 mm, rounding)",
        "tracking: 100 % within 1e-6 m",
      ]),
    );
  });
});
