import { readFileSync } from "node:fs";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { createArmChain, createFkData, createPose, forwardKinematics } from "../src/core/index.ts";
import { nearBodyClip, nearBodyClipArb } from "./support/nearBodyPaths.ts";
import { type Animation, animationDuration, createEvaluator, evaluate } from "../src/animation/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";

// Playback with avoidance is a function of time (avoidanceHistory.ts): a frame reached by a seek
// (the evaluator's last frame far away) is the frame sequential playback reaches, at any frame
// rate. Measured: 0 m (bit for bit) on every case below; asserted 1e-9 m at every joint (elsewhere
// up to 1.5e-8 m was seen: an arc end found to 1e-7 rad, docs/collision.md). Before,
// with the continuity taken from the caller's previous frame, seed 5 differed by 402 mm (the arm
// kept on the other side of the body).
const TOLERANCE = 1e-9;
const RATES = [30, 50]; // 50 fps: four frames in five fall between the history's 1/120 s grid frames

/** Largest distance (m) of any joint between the frame sequential playback at each rate reaches and the same frame after a far seek. */
function seekVersusSequential(animation: Animation): number {
  const model = animation.model;
  const fk = createFkData(model);
  const end = animationDuration(animation);
  const seeking = createEvaluator(model);
  const played = createPose(model), sought = createPose(model);
  let worst = 0;
  for (const fps of RATES) {
    const sequential = createEvaluator(model);
    for (let f = 0; f <= Math.ceil(end * fps - 1e-9); f++) {
      const t = Math.min(end, f / fps);
      evaluate(animation, t, played, sequential);
      forwardKinematics(model, played, fk);
      const reference = fk.worldPositionFlat.slice();
      evaluate(animation, t - 10, sought, seeking); // far from t (before the first key: the first key's pose)
      evaluate(animation, t, sought, seeking);
      forwardKinematics(model, sought, fk);
      const p = fk.worldPositionFlat;
      for (let i = 0; i < p.length; i += 3) worst = Math.max(worst, Math.hypot(p[i] - reference[i], p[i + 1] - reference[i + 1], p[i + 2] - reference[i + 2]));
    }
  }
  return worst;
}

const model = parseProject('{ "version": 1 }').model;
const fk = createFkData(model);
const chain = createArmChain(model, "right");

describe("playback with avoidance is a function of time: a seek equals sequential playback at any rate", () => {
  it(`right-arm path clips through and around the body: every frame after a far seek equals it at ${RATES.join(" and ")} fps within 1e-9 m (seed 5)`, () => {
    fc.assert(
      fc.property(nearBodyClipArb, (keys) => {
        const animation = nearBodyClip(model, chain, fk, keys);
        expect(seekVersusSequential(animation)).toBeLessThanOrEqual(TOLERANCE);
      }),
      { seed: 5, numRuns: 10, endOnFailure: true }, // no shrinking
    );
  });

  for (const name of ["food", "idea", "clothes", "mother", "father", "thank-you", "wh-question", "yes-no-question"]) {
    it(`${name}: every frame after a far seek equals it at ${RATES.join(" and ")} fps within 1e-9 m`, () => {
      const p = parseProject(readFileSync(new URL(`../examples/signs/${name}.json`, import.meta.url), "utf8"));
      expect(seekVersusSequential(p.animation)).toBeLessThanOrEqual(TOLERANCE);
    });
  }
});
