/**
 * The deepest penetration of each example sign, played at 120 fps by the default evaluator
 * (collision avoidance with the hands on), the capsules resting on a contact left out against the
 * body: `npx tsx scripts/sign-penetrations.ts [--skin on|off] [--collisions avoid|ignore] [sign…]`
 * (`--skin`: skin contacts; default: the evaluator's). Prints, per sign, the deepest pair
 * (capsule names, depth in mm, time) and the worst pairs by name.
 */
import { readFileSync } from "node:fs";
import { createFkData, createPose } from "../src/core/index.ts";
import { penetrations } from "../src/core/collision/index.ts";
import { animationDuration, createEvaluator, evaluate } from "../src/animation/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";

const FPS = 120;
const args = process.argv.slice(2);
const option = (name: string): string | undefined => {
  const i = args.indexOf(name);
  return i < 0 ? undefined : args.splice(i, 2)[1];
};
const skin = option("--skin");
const collisions = option("--collisions") as "avoid" | "ignore" | undefined;
const options = { ...(skin === undefined ? {} : { skinContacts: skin === "on" }), ...(collisions === undefined ? {} : { collisions }) };
const names = args.length > 0 ? args : ["food", "idea", "clothes", "mother", "father", "thank-you"];
for (const name of names) {
  const p = parseProject(readFileSync(new URL(`../examples/signs/${name}.json`, import.meta.url), "utf8"));
  const ev = createEvaluator(p.model, options);
  const pose = createPose(p.model);
  const data = createFkData(p.model);
  const end = animationDuration(p.animation);
  const byPair = new Map<string, { depth: number; t: number }>();
  for (let f = 0; f <= Math.round(end * FPS); f++) {
    const t = Math.min(end, f / FPS);
    evaluate(p.animation, t, pose, ev);
    const resting = [ev.avoidance.excused.left, ev.avoidance.excused.right].filter((i) => i >= 0);
    for (const q of penetrations(p.model, pose, data, undefined, resting)) {
      const k = `${q.a}/${q.b}`;
      const w = byPair.get(k);
      if (!w || q.depth > w.depth) byPair.set(k, { depth: q.depth, t });
    }
  }
  const list = [...byPair].sort((a, b) => b[1].depth - a[1].depth);
  const worst = list[0]?.[1].depth ?? 0;
  console.log(`${name}: ${worst.toFixed(2)} mm  ${list.slice(0, 6).map(([k, v]) => `${k} ${v.depth.toFixed(1)}@${v.t.toFixed(2)}`).join(", ")}`);
}
