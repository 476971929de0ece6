/**
 * Seek versus sequential playback (docs/collision.md, "Evaluation is a function of time"): every
 * frame of each example sign, and of seeded random right-arm path clips near the body (the
 * generator of test/collisionPlayback.test.ts), evaluated on its own (a fresh evaluator) against
 * the same frame reached by sequential playback at 30, 60 and 120 fps; and the rates against each
 * other at their common frames. Largest distance at any joint (mm).
 *
 *   npx tsx scripts/seek-vs-sequential.ts [signs|random|all] [seed] [runs]
 */
import { readFileSync } from "node:fs";
import fc from "fast-check";
import { createArmChain, createFkData, createPose, forwardKinematics } from "../src/core/index.ts";
import { nearBodyClip, nearBodyClipArb } from "../test/support/nearBodyPaths.ts";
import { type Animation, animationDuration, createEvaluator, evaluate } from "../src/animation/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";

function positions(model: Animation["model"], anim: Animation, t: number, ev: ReturnType<typeof createEvaluator>, pose: ReturnType<typeof createPose>, fk: ReturnType<typeof createFkData>): Float64Array {
  evaluate(anim, t, pose, ev);
  forwardKinematics(model, pose, fk);
  const out = new Float64Array(fk.worldPosition.length * 3);
  fk.worldPosition.forEach((p, j) => out.set(p, 3 * j));
  return out;
}
function maxDiff(a: Float64Array, b: Float64Array): number {
  let w = 0;
  for (let i = 0; i < a.length; i += 3) w = Math.max(w, Math.hypot(a[i] - b[i], a[i + 1] - b[i + 1], a[i + 2] - b[i + 2]));
  return w;
}
type Res = { worst: number; at: number; fps: number; n: number; nd: number; fpsWorst: number };
function compare(anim: Animation): Res {
  const model = anim.model;
  const end = animationDuration(anim);
  const fk = createFkData(model);
  const pose = createPose(model);
  const res: Res = { worst: 0, at: -1, fps: 0, n: 0, nd: 0, fpsWorst: 0 };
  const seqs: Map<number, Float64Array>[] = [];
  for (const fps of [30, 60, 120]) {
    const seq = createEvaluator(model);
    const seqPose = createPose(model);
    const byFrame = new Map<number, Float64Array>();
    for (let f = 0; f <= Math.ceil(end * fps); f++) {
      const t = Math.min(end, f / fps);
      const a = positions(model, anim, t, seq, seqPose, fk);
      byFrame.set(Math.round(t * 120), a);
      const fresh = createEvaluator(model);
      const b = positions(model, anim, t, fresh, pose, fk);
      const d = maxDiff(a, b);
      res.n++;
      if (d > 1e-9) res.nd++;
      if (d > res.worst) { res.worst = d; res.at = t; res.fps = fps; }
    }
    seqs.push(byFrame);
  }
  // fps vs fps at common frames (every 1/30 s)
  for (const [k, a] of seqs[0]) for (const s of seqs.slice(1)) { const b = s.get(k); if (b) res.fpsWorst = Math.max(res.fpsWorst, maxDiff(a, b)); }
  return res;
}
const which = process.argv[2] ?? "all";
if (which === "all" || which === "signs") {
  for (const name of ["food", "idea", "clothes", "mother", "father", "thank-you", "wh-question", "yes-no-question"]) {
    const p = parseProject(readFileSync(`examples/signs/${name}.json`, "utf8"));
    const r = compare(p.animation);
    console.log(`${name}: seek vs sequential worst ${(r.worst * 1000).toExponential(2)} mm at t=${r.at.toFixed(4)} (${r.fps} fps), ${r.nd}/${r.n} frames differ; fps vs fps ${(r.fpsWorst * 1000).toExponential(2)} mm`);
  }
}
if (which === "all" || which === "random") {
  const project = parseProject('{ "version": 1 }');
  const model = project.model;
  const fk = createFkData(model);
  const chain = createArmChain(model, "right");
  const runs = fc.sample(nearBodyClipArb, { seed: Number(process.argv[3] ?? 167), numRuns: Number(process.argv[4] ?? 30) });
  let all = 0, allFps = 0, differing = 0;
  runs.forEach((keys, r) => {
    const animation = nearBodyClip(model, chain, fk, keys);
    const res = compare(animation);
    if (res.worst > 1e-9) differing++;
    all = Math.max(all, res.worst); allFps = Math.max(allFps, res.fpsWorst);
    console.log(`run ${r}: seek vs sequential ${(res.worst * 1000).toFixed(3)} mm at t=${res.at.toFixed(4)} (${res.fps} fps), ${res.nd}/${res.n} frames; fps vs fps ${(res.fpsWorst * 1000).toFixed(3)} mm`);
  });
  console.log(`random: ${differing}/${runs.length} runs differ; worst seek ${(all * 1000).toFixed(3)} mm, fps vs fps ${(allFps * 1000).toFixed(3)} mm`);
}
