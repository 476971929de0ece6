/**
 * Alternating timing of two source trees in one process, so that the ratio holds under load:
 * the core of another checkout (e.g. an earlier commit) against this tree's, round by round.
 *
 *   git archive <commit> src | tar -x -C /tmp/before && echo '{"type":"module"}' > /tmp/before/package.json
 *   node --expose-gc --min-semi-space-size=64 --max-semi-space-size=64 --import tsx bench/compare-trees.ts /tmp/before
 *
 * (The package.json matters: loaded as CommonJS the other tree runs several times slower.)
 * Not a *.bench.ts file: `npm run bench` does not run it. Prints medians and the median of the
 * per-round ratios now/before. A second argument keeps only the cases whose name contains it.
 */
import path from "node:path";
import { pathToFileURL } from "node:url";
import * as now from "../src/core/index.ts";
import * as nowGeometry from "../src/core/armGeometry.ts";

const dir = process.argv[2];
if (!dir) throw new Error("usage: compare-trees.ts <directory holding the other tree's src/>");
const prev = (await import(pathToFileURL(path.resolve(dir, "src/core/index.ts")).href)) as typeof now;
const prevGeometry = (await import(pathToFileURL(path.resolve(dir, "src/core/armGeometry.ts")).href)) as typeof nowGeometry;
import { poseSampler, posedRequests } from "./fixtures.ts";
type Lib = typeof now;
const N = 1024, MASK = N - 1;
function cases(L: Lib, G: typeof nowGeometry) {
  const model = L.createBodyModel();
  const mk = (side: "right" | "left", mode: "swing" | "spherical" = "swing") => ({ chain: L.createArmChain(model, side), pose: L.createPose(model), data: L.createFkData(model), ik: L.createArmIk(side, L.createArticulator(model, side, `${side}IndexTip`), mode) });
  const tip = model.landmarkIndex.get("rightIndexTip")!;
  // rest-torso targets with the wrist at rest
  const s = poseSampler(model as never, 11, "right"); const tmp = L.createPose(model), td = L.createFkData(model);
  const targets = new Float64Array(3 * N);
  for (let k = 0; k < N; k++) { s(tmp as never, "arm"); const w = model.joints[model.jointIndex.rightHand].dofOffset; tmp.angles.fill(0, w, w + 3); L.forwardKinematics(model, tmp, td); targets.set(td.landmarkPosition[tip], 3 * k); }
  const sw = mk("right"), sp = mk("right", "spherical");
  // IK drag with posed torso held
  const held = poseSampler(model as never, 31)(L.createPose(model) as never) as unknown as ReturnType<typeof L.createPose>;
  const dr = mk("right"); L.copyPose(dr.pose, held);
  const w = model.joints[dr.chain.wrist].dofOffset; dr.ik.wrist.set(held.angles.subarray(w, w + 3));
  const dragT = new Float64Array(3 * N); const arm = poseSampler(model as never, 32, "right");
  for (let k = 0; k < N; k++) { arm(tmp as never, "arm"); const keep = tmp.angles.slice(); L.copyPose(tmp, held); for (const j of [dr.chain.shoulder, dr.chain.elbow]) { const f = model.joints[j].dofOffset, e = f + model.joints[j].dofs.length; tmp.angles.set(keep.subarray(f, e), f); } L.forwardKinematics(model, tmp, td); dragT.set(td.landmarkPosition[tip], 3 * k); }
  // recover after FK, posed
  const r = posedRequests(model as never, N, 21);
  const rr = mk("right"), rl = mk("left");
  const fkSample = poseSampler(model as never, 23); // one sampler: each pose a new random one
  const fkPoses = Array.from({ length: N }, () => fkSample(L.createPose(model) as never) as unknown as ReturnType<typeof L.createPose>);
  const fkd = L.createFkData(model);
  const one = L.createPose(model); L.copyPose(one, fkPoses[0]); const dof = model.joints[model.jointIndex.rightLowerArm].dofOffset;
  // recover after an FK edit of the arm (the held torso, collar, wrist and fingers of the drag
  // case; shoulder, elbow and wrist angles from the drag's random arm poses): one FkData per pose,
  // FK run on it once, so the recovery alone is timed with every memo as the app's edit leaves it.
  const ED = 32;
  const edits = Array.from({ length: ED }, () => { arm(tmp as never, "arm"); const p = L.createPose(model); L.copyPose(p, held); for (const j of [dr.chain.shoulder, dr.chain.elbow, dr.chain.wrist]) { const f = model.joints[j].dofOffset, e = f + model.joints[j].dofs.length; p.angles.set(tmp.angles.subarray(f, e), f); } const d = L.createFkData(model); L.forwardKinematics(model, p, d); return { p, d }; });
  // the same with the wrist held too (an edit of the shoulder or the elbow)
  const editsArm = Array.from({ length: ED }, () => { arm(tmp as never, "arm"); const p = L.createPose(model); L.copyPose(p, held); for (const j of [dr.chain.shoulder, dr.chain.elbow]) { const f = model.joints[j].dofOffset, e = f + model.joints[j].dofs.length; p.angles.set(tmp.angles.subarray(f, e), f); } const d = L.createFkData(model); L.forwardKinematics(model, p, d); return { p, d }; });
  const re = mk("right");
  // the shoulder frame on its own: the drag's held torso (hit), one spine angle changed (miss)
  const sh = new Float64Array(3), other = L.createPose(model); L.copyPose(other, held);
  const spine = dr.chain.pathDofs[dr.chain.pathDofs.length - 4];
  return {
    "solve swing (rest torso)": (i: number) => { const k = i & MASK; sw.ik.target[0] = targets[3 * k]; sw.ik.target[1] = targets[3 * k + 1]; sw.ik.target[2] = targets[3 * k + 2]; sw.ik.elevation = -1 + (2 * ((k * 7) & MASK)) / N; L.solveArm(model, sw.chain, sw.pose, sw.data, sw.ik); },
    "solve spherical (rest torso)": (i: number) => { const k = i & MASK; sp.ik.target[0] = targets[3 * k]; sp.ik.target[1] = targets[3 * k + 1]; sp.ik.target[2] = targets[3 * k + 2]; sp.ik.elevation = -1 + (2 * ((k * 7) & MASK)) / N; L.solveArm(model, sp.chain, sp.pose, sp.data, sp.ik); },
    "solve swing, posed torso held (IK drag)": (i: number) => { const k = i & MASK; dr.ik.target[0] = dragT[3 * k]; dr.ik.target[1] = dragT[3 * k + 1]; dr.ik.target[2] = dragT[3 * k + 2]; dr.ik.elevation = -1 + (2 * ((k * 7) & MASK)) / N; L.solveArm(model, dr.chain, dr.pose, dr.data, dr.ik); },
    "recover after FK, posed (pair: FK + recover)": (i: number) => { const k = i & MASK; const f = r.sides[k] === "right" ? rr : rl; L.copyPose(f.pose, r.poses[k] as never); L.forwardKinematics(model, f.pose, f.data); L.recoverArm(model, f.chain, f.pose, f.data, f.ik); },
    "recover, posed pose held": (i: number) => { rr.ik.elevation = i; L.recoverArm(model, dr.chain, dr.pose, dr.data, rr.ik); },
    "recover after arm FK edit, torso held (alone)": (i: number) => { const e = edits[i & (ED - 1)]; L.recoverArm(model, re.chain, e.p, e.d, re.ik); },
    "recover after shoulder/elbow FK edit, torso and hand held (alone)": (i: number) => { const e = editsArm[i & (ED - 1)]; L.recoverArm(model, re.chain, e.p, e.d, re.ik); },
    "shoulderFrame, torso held (memo hit)": () => { G.shoulderFrame(model, dr.chain, dr.pose, dr.data, sh); },
    "shoulderFrame, one torso angle changed (miss)": (i: number) => { other.angles[spine] = 0.001 * (i & MASK); G.shoulderFrame(model, dr.chain, other, dr.data, sh); },
    "FK full (random poses)": (i: number) => { L.forwardKinematics(model, fkPoses[i & MASK], fkd); },
    "FK one DOF changed": (i: number) => { one.angles[dof] = 0.5 + 0.001 * (i & MASK); L.forwardKinematics(model, one, fkd); },
  };
}
const A = cases(prev as unknown as Lib, prevGeometry), B = cases(now, nowGeometry);
function time(f: (i: number) => void) { const n = 20000; for (let i = 0; i < 3000; i++) f(i); const t0 = process.hrtime.bigint(); for (let i = 0; i < n; i++) f(i); return Number(process.hrtime.bigint() - t0) / n; }
const res: Record<string, { a: number[]; b: number[] }> = {};
// An optional second argument keeps only the cases whose name contains it (and runs 31 rounds).
const only = process.argv[3];
const names = (Object.keys(B) as (keyof typeof B)[]).filter((k) => !only || k.includes(only));
for (let round = 0; round < (only ? Number(process.env.ROUNDS ?? 31) : 11); round++) for (const name of names) { (res[name] ??= { a: [], b: [] }); res[name].a.push(time(A[name])); res[name].b.push(time(B[name])); }
const med = (v: number[]) => v.sort((x, y) => x - y)[v.length >> 1];
for (const [k, v] of Object.entries(res)) { const a = med(v.a), b = med(v.b); const ratios = v.a.map((x, i) => v.b[i] / x); const lo = (v: number[]) => Math.min(...v).toFixed(0).padStart(5);
  console.log(`${k.padEnd(58)} before ${a.toFixed(0).padStart(5)} ns  now ${b.toFixed(0).padStart(5)} ns  now/before (median of per-round ratios) ${med(ratios).toFixed(2)}  (min: before ${lo(v.a)}, now ${lo(v.b)})`); }
