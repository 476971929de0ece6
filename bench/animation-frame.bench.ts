/**
 * One animation frame (issue 4): evaluating both arms in path mode, with their solves — target
 * under 0.5 ms. Cases play the clip's frames in order at 120 fps, so every segment and both ends
 * of each are visited.
 */
import { readFileSync } from "node:fs";
import { createArmChain, createArmIk, createArticulator, createFkData, createPose, forwardKinematics, recoverArm, setAngle, solveArm } from "../src/core/index.ts";
import { type Animation, animationDuration, createAnimation, createEvaluator, evaluate, keyPose } from "../src/animation/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { bench } from "./harness.ts";

const N = 1024;
const MASK = N - 1;

/** Both arms in straight-line path mode through four keys each, the torso still. */
function straightPaths(): Animation {
  const project = parseProject('{ "version": 1 }');
  const { model } = project;
  const animation = createAnimation(model);
  const fk = createFkData(model);
  const pose = createPose(model);
  for (const side of ["left", "right"] as const) {
    setAngle(model, pose, `${side}UpperArm`, "swingUp", -0.9);
    setAngle(model, pose, `${side}UpperArm`, "swingForward", 0.6);
    setAngle(model, pose, `${side}LowerArm`, "flexion", 1.4);
  }
  const articulators = { left: createArticulator(model, "left", "leftIndexTip"), right: createArticulator(model, "right", "rightIndexTip") };
  for (let k = 0; k < 4; k++) {
    for (const side of ["left", "right"] as const) {
      const chain = createArmChain(model, side);
      const ik = createArmIk(side, articulators[side]);
      recoverArm(model, chain, pose, fk, ik);
      ik.target[0] += 0.04 * Math.cos(k * 1.3);
      ik.target[1] += 0.05 * Math.sin(k * 1.7);
      ik.target[2] += 0.03 * Math.cos(k * 2.1);
      ik.elevation += 0.1 * Math.sin(k);
      solveArm(model, chain, pose, fk, ik);
    }
    const arms = { left: { articulator: articulators.left }, right: { articulator: articulators.right } };
    const path = { mode: "path", curve: "line", ease: "inOut" } as const;
    keyPose(animation, { part: "body", time: k * 0.4, pose, arms, interpolation: { leftArm: path, rightArm: path } });
  }
  return animation;
}

function frameCase(name: string, animation: Animation, note: string, withFk: boolean): void {
  const { model } = animation;
  const evaluator = createEvaluator(model);
  const pose = createPose(model);
  const fk = createFkData(model);
  const end = animationDuration(animation);
  // In order at 120 fps (playback; each frame is a grid frame of the avoidance history, so no
  // history is walked — a seek's cost is bench/seek.bench.ts), wrapping to 0 at the end.
  const count = Math.floor(end * 120) + 1;
  const times = Float64Array.from({ length: N }, (_, i) => (i % count) / 120);
  bench(
    name,
    (i) => {
      evaluate(animation, times[i & MASK], pose, evaluator);
      if (withFk) forwardKinematics(model, pose, fk);
    },
    { group: "animation", note },
  );
}

const clothes = parseProject(readFileSync(new URL("../examples/signs/clothes.json", import.meta.url), "utf8")).animation;
frameCase("evaluate, both arms path (line)", straightPaths(), "both arms solved every frame; torso and hands interpolated", false);
frameCase("evaluate, CLOTHES", clothes, "both arms path mode (line + spline), thumbs pinned to the chest", false);
frameCase("evaluate + forwardKinematics, CLOTHES", clothes, "a full frame: pose and every world position", true);
