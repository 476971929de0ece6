import { readFileSync } from "node:fs";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { add3, createArmChain, createArmIk, createArticulator, createFkData, createPose, distance3, forwardKinematics, rotateVec3, solveArm } from "../src/core/index.ts";
import { capsuleDepth, collisionModelOf, createCapsulePlacement, penetrations, placeCapsules } from "../src/core/collision/index.ts";
import { animationDuration, createAnimation, createEvaluator, evaluate, keyPose } from "../src/animation/index.ts";
import { contactTarget } from "../src/animation/skinContact.ts";
import { parseProject } from "../src/formats/projectDocument.ts";

const project = parseProject('{ "version": 1 }');
const model = project.model;
const collision = collisionModelOf(model);
const placement = createCapsulePlacement(collision);
const fk = createFkData(model);
const chain = createArmChain(model, "right");
const deg = Math.PI / 180;
/** a wrapped into (−π, π]. */
const signed = (a: number) => Math.atan2(Math.sin(a), Math.cos(a));

/** Deepest penetration of the torso, neck or head by the arm's upper arm, forearm and hand capsules, all but `resting` (metres, by FK). */
function armDepth(pose: ReturnType<typeof createPose>, side: "left" | "right", resting = -1, hand = true): number {
  forwardKinematics(model, pose, fk);
  placeCapsules(collision, fk, placement);
  const arm = collision.arms[side];
  let worst = 0;
  for (const i of hand ? [arm.upperArm, arm.forearm, ...arm.hand] : [arm.upperArm, arm.forearm]) {
    if (i === resting) continue;
    for (const j of collision.body) worst = Math.max(worst, capsuleDepth(collision, placement, i, j));
  }
  return worst;
}

const coord = (lo: number, hi: number) => fc.double({ min: lo, max: hi, noNaN: true });
// Targets around the right half of the body, in front of it and behind it.
const targetArb = fc.tuple(coord(-0.45, 0.15), coord(0.85, 1.6), coord(-0.3, 0.4));
const keyArb = fc.record({ target: targetArb, elevation: coord(-Math.PI, Math.PI) });

describe("playback with collision avoidance", () => {
  it("keeps the arm outside the body, and moves its elevation continuously — no flips across a blocked stretch; steps only where the side it was on closes or the stretch itself does (seed 167)", () => {
    let blockedFrames = 0, forcedJumps = 0, returns = 0, follows = 0;
    fc.assert(
      fc.property(fc.array(keyArb, { minLength: 2, maxLength: 3 }), (keys) => {
        const animation = createAnimation(model);
        const pose = createPose(model);
        const art = createArticulator(model, "right", "rightIndexTip");
        const ik = createArmIk("right", art);
        keys.forEach((k, i) => {
          ik.target.set(k.target);
          ik.elevation = k.elevation;
          solveArm(model, chain, pose, fk, ik);
          keyPose(animation, { part: "rightArm", time: i * 0.5, pose, arms: { right: { articulator: art } }, interpolation: { rightArm: { mode: "path", curve: "line", ease: "linear" } } });
        });
        const plain = createEvaluator(model);
        const avoid = createEvaluator(model, { collisions: "avoid" });
        const framePose = createPose(model), plainPose = createPose(model);
        let previous = Number.NaN, previousKeyed = Number.NaN;
        const end = animationDuration(animation);
        for (let f = 0; f <= end * 1000; f++) {
          const t = f / 1000;
          evaluate(animation, t, framePose, avoid);
          evaluate(animation, t, plainPose, plain);
          const e = avoid.ik.right.elevation;
          for (const v of framePose.angles) expect(Number.isFinite(v)).toBe(true);
          if (avoid.status.right !== "fk" && avoid.avoidance.depth.right === 0) expect(armDepth(framePose, "right", -1, false)).toBeLessThanOrEqual(1e-9);
          if (armDepth(plainPose, "right", -1, false) > 1e-9) blockedFrames++;
          if (!Number.isNaN(previous)) {
            const step = Math.abs(Math.atan2(Math.sin(e - previous), Math.cos(e - previous)));
            const keyed = plain.ik.right.elevation;
            const side = Math.sign(signed(e - keyed)), previousSide = Math.sign(signed(previous - previousKeyed));
            if (step > 0.05 && side === 0) {
              returns++; // the blocked stretch closed: back on the keyed elevation
            } else if (step > 0.05 && side === previousSide) {
              follows++; // the end of the stretch it rests on moved fast (near a grazing contact), same side
            } else if (step > 0.05) {
              // A change of side (or a step off the keyed elevation) only when the elevation it left is no longer outside the body.
              const probe = createPose(model);
              probe.angles.set(framePose.angles);
              const again = createArmIk("right", art);
              again.target.set(avoid.ik.right.target);
              again.wrist.set(avoid.ik.right.wrist);
              again.elevation = previous;
              solveArm(model, chain, probe, fk, again);
              expect(armDepth(probe, "right", -1, false), `jump of ${(step / deg).toFixed(1)}° at t = ${t}`).toBeGreaterThan(0);
              forcedJumps++;
            }
          }
          previousKeyed = plain.ik.right.elevation;
          previous = e;
        }
      }),
      { seed: 167, numRuns: 30 },
    );
    expect(blockedFrames).toBeGreaterThan(1000); // the keyed paths do go through the body
    console.log(`playback: ${blockedFrames} frames where the keyed elevation enters the body, ${forcedJumps} forced jumps, ${returns} returns to the keyed elevation, ${follows} fast steps along a moving end`);
  });
});

describe("the six example signs with skin contacts and avoidance", () => {
  const FPS = 120;
  for (const name of ["food", "idea", "clothes", "mother", "father", "thank-you"]) {
    it(`${name}: no penetration at any frame — arms, hands (the capsule resting on a contact excepted) and the two hands against each other: measured ≤ 0.12 mm (FOOD, a joint-mode frame just off the lips), asserted ≤ 0.15 mm (aim ≤ 2 mm) — and the contacts hold on the skin (≤ 1 mm)`, () => {
      const p = parseProject(readFileSync(new URL(`../examples/signs/${name}.json`, import.meta.url), "utf8"));
      const ev = createEvaluator(p.model, { skinContacts: true, collisions: "avoid", avoidHands: true });
      const pose = createPose(p.model);
      const data = createFkData(p.model);
      const end = animationDuration(p.animation);
      let armWorst = 0, handWorst = 0, contactWorst = 0, contactFrames = 0;
      const target = new Float64Array(3);
      for (let f = 0; f <= Math.round(end * FPS); f++) {
        const t = Math.min(end, f / FPS);
        evaluate(p.animation, t, pose, ev);
        for (const side of ["left", "right"] as const) armWorst = Math.max(armWorst, armDepth(pose, side, ev.avoidance.excused[side]));
        const resting = [ev.avoidance.excused.left, ev.avoidance.excused.right].filter((i) => i >= 0);
        for (const q of penetrations(p.model, pose, data, undefined, resting)) handWorst = Math.max(handWorst, q.depth);
      }
      // At every contact key the articulator is on its skin target (and so its skin on the body's).
      for (const side of ["left", "right"] as const) {
        for (const k of p.animation.tracks[side === "left" ? "leftArm" : "rightArm"].keys) {
          if (!k.arm?.contact) continue;
          evaluate(p.animation, k.time, pose, ev);
          contactTarget(p.model, pose, data, k.arm.contact, k.arm.articulator, target);
          forwardKinematics(p.model, pose, data);
          const art = k.arm.articulator;
          const world = new Float64Array(3);
          rotateVec3(world, data.worldRotation[art.joint], art.offset);
          add3(world, world, data.worldPosition[art.joint]);
          contactWorst = Math.max(contactWorst, distance3(world, target));
          contactFrames++;
        }
      }
      console.log(`${name}: arm and hand ${(armWorst * 1000).toFixed(2)} mm, deepest of all pairs (hands against each other too) ${handWorst.toFixed(2)} mm, contact ${(contactWorst * 1000).toFixed(4)} mm over ${contactFrames} contact keys`);
      expect(armWorst).toBeLessThanOrEqual(0.00015);
      expect(handWorst).toBeLessThanOrEqual(0.15);
      expect(contactWorst).toBeLessThanOrEqual(0.001);
      expect(contactFrames).toBeGreaterThan(0);
    });
  }
});
