/**
 * Issue 17: a path-mode playback frame with the torso posed (fixtures.posedPathClip: both arms in
 * path mode through four body keys, torso, collar, wrists and fingers posed), the torso held (the
 * same at every key) and moving (each key its own, so every frame's torso is new) — skin contacts
 * and avoidance off, so a frame is one solveArm per arm. Frames in order through the clip, 1024
 * of them, as playback visits them. The transcendental calls of the same frames are counted in
 * core-transcendentals.bench.ts.
 */
import { createPose } from "../src/core/index.ts";
import { animationDuration, createEvaluator, evaluate } from "../src/animation/index.ts";
import { posedPathClip } from "./fixtures.ts";
import { bench } from "./harness.ts";

const N = 1024;
const MASK = N - 1;

for (const torso of ["held", "moving"] as const) {
  const clip = posedPathClip(torso);
  const evaluator = createEvaluator(clip.model, { collisions: "ignore", skinContacts: false });
  const pose = createPose(clip.model);
  const end = animationDuration(clip);
  const times = Float64Array.from({ length: N }, (_, i) => (end * i) / (N - 1));
  bench(
    `evaluate, both arms path, torso posed and ${torso}`,
    (i) => {
      evaluate(clip, times[i & MASK], pose, evaluator);
    },
    {
      group: "animation",
      note: `both arms path mode, two solves a frame (skin contacts and avoidance off); torso, collar, wrists and fingers posed, ${torso === "held" ? "the same at every key" : "new at every frame"}; bytes/call include the time the loop boxes to pass it to evaluate (16 bytes in collision-allocation-probe.ts, which separates the two)`,
    },
  );
}
