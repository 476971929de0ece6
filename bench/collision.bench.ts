/**
 * Issue 16: the collision-free elevation intervals of one arm (target under 20 µs) — the arm's
 * upper arm and forearm against the torso, neck and head, with and without the joint limits —
 * cycling through 1024 seeded targets near the body (a face or chest landmark ± 20 cm) and 1024
 * reachable ones anywhere, with the palm and finger capsules too, and beside the search as it was
 * before its speed-up (bench/baselines/collisionFreeBefore.ts); and a playback frame with
 * avoidance on both arms, hands off and on (target under 0.1 ms).
 */
import { readFileSync } from "node:fs";
import {
  createArmChain,
  createArmIk,
  createArticulator,
  createElevationIntervals,
  createFkData,
  createLimitModel,
  createPose,
  forwardKinematics,
  solveArm,
} from "../src/core/index.ts";
import { type Animation, animationDuration, createAnimation, createEvaluator, evaluate, keyPose } from "../src/animation/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { articulatorCapsule, collisionModelOf, feasibleElevationOutside } from "../src/core/collision/index.ts";
import { feasibleElevationOutside as feasibleElevationOutsideBefore } from "./baselines/collisionFreeBefore.ts";
import { armFixture, reachableTargets } from "./fixtures.ts";
import { bench, seededRandom } from "./harness.ts";

const N = 1024;
const MASK = N - 1;
const f = armFixture("right");
const limitModel = createLimitModel(f.model);
const collisionModel = collisionModelOf(f.model);
const out = createElevationIntervals();

function nearBodyTargets(count: number, seed: number): Float64Array {
  const random = seededRandom(seed);
  const data = f.data;
  forwardKinematics(f.model, createPose(f.model), data);
  const names = ["chin", "mouth", "sternum", "navel", "rightUpperChest", "leftUpperChest", "rightCheek", "forehead"];
  const targets = new Float64Array(3 * count);
  for (let i = 0; i < count; i++) {
    const p = data.landmarkPosition[f.model.landmarkIndex.get(names[i % names.length])!];
    for (let k = 0; k < 3; k++) targets[3 * i + k] = p[k] + 0.4 * (random() - 0.5);
  }
  return targets;
}

const hand = { excused: articulatorCapsule(collisionModel, "right", f.ik.articulator) };
const variants = [
  { limits: false, hands: false },
  { limits: true, hands: false },
  { limits: true, hands: true },
] as const;
for (const [kind, targets] of [["near the body", nearBodyTargets(N, 165)], ["reachable", reachableTargets(f, N, 61)]] as const) {
  for (const { limits, hands } of variants) {
    const options = { limits, limitModel, collisionModel, hand: hands ? hand : undefined };
    const label = `${kind}${limits ? ", with limits" : ""}${hands ? ", with hands" : ""}`;
    const note = `collision-free elevation intervals, one arm, index fingertip, target ${kind}${limits ? ", ∩ joint limits" : ""}${hands ? ", palm and finger capsules too" : ""}`;
    for (const [suffix, fn] of [["", feasibleElevationOutside], [" (before)", feasibleElevationOutsideBefore]] as const) {
      // The old search only beside the cases the issue names (near the body, limits, ± hands; reachable with limits).
      if (suffix && !limits) continue;
      bench(
        `feasibleElevationOutside, ${label}${suffix}`,
        (i) => {
          const k = i & MASK;
          f.ik.target[0] = targets[3 * k];
          f.ik.target[1] = targets[3 * k + 1];
          f.ik.target[2] = targets[3 * k + 2];
          fn(f.model, f.chain, f.pose, f.data, f.ik, out, options);
        },
        { group: "collision", note: suffix ? `${note}; the search before session 4's speed-up (bench/baselines/collisionFreeBefore.ts)` : note },
      );
    }
  }
}

// A playback frame with avoidance on both arms: CLOTHES (both arms in path mode, thumbs pinned to
// the chest) and a clip whose right-arm path passes through the body, played in order at 1024
// frames over the clip (so the continuity of the choice is exercised).
function playbackCase(name: string, animation: Animation, note: string, avoidHands = false): void {
  const evaluator = createEvaluator(animation.model, { collisions: "avoid", skinContacts: true, avoidHands });
  const pose = createPose(animation.model);
  const end = animationDuration(animation);
  const times = Float64Array.from({ length: N }, (_, i) => (end * i) / (N - 1));
  bench(name, (i) => evaluate(animation, times[i & MASK], pose, evaluator), { group: "collision", note });
}

function throughTheBody(): Animation {
  const project = parseProject('{ "version": 1 }');
  const { model } = project;
  const animation = createAnimation(model);
  const data = createFkData(model);
  const pose = createPose(model);
  const path = { mode: "path", curve: "line", ease: "inOut" } as const;
  const targets = [
    [-0.35, 1.0, 0.25],
    [-0.4, 0.85, -0.2],
    [-0.1, 1.3, 0.3],
  ];
  const elevations = [-0.3, -0.7, 0.2];
  for (let k = 0; k < targets.length; k++) {
    for (const side of ["left", "right"] as const) {
      const chain = createArmChain(model, side);
      const ik = createArmIk(side, createArticulator(model, side, `${side}IndexTip`));
      const t = targets[k];
      ik.target.set(side === "right" ? t : [-t[0], t[1], t[2]]);
      ik.elevation = elevations[k];
      solveArm(model, chain, pose, data, ik);
    }
    const arms = { left: { articulator: createArticulator(model, "left", "leftIndexTip") }, right: { articulator: createArticulator(model, "right", "rightIndexTip") } };
    keyPose(animation, { part: "body", time: k * 0.5, pose, arms, interpolation: { leftArm: path, rightArm: path } });
  }
  return animation;
}

const clothes = parseProject(readFileSync(new URL("../examples/signs/clothes.json", import.meta.url), "utf8")).animation;
playbackCase("evaluate with avoidance, CLOTHES", clothes, "both arms path mode, collision-free elevation and skin contacts every frame");
const through = throughTheBody();
playbackCase("evaluate with avoidance, paths through the body", through, "both arms path mode through the torso's sides and back, avoidance every frame");
playbackCase("evaluate with avoidance, CLOTHES, hands on", clothes, "as CLOTHES, the palm and finger capsules kept outside too (avoidHands)", true);
playbackCase("evaluate with avoidance, paths through the body, hands on", through, "as paths through the body, the palm and finger capsules kept outside too (avoidHands)", true);
