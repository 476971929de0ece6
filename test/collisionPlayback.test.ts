import { readFileSync } from "node:fs";
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { add3, createArmChain, createArmIk, createArticulator, createFkData, createPose, distance3, forwardKinematics, rotateVec3, solveArm } from "../src/core/index.ts";
import { nearBodyClip, nearBodyClipArb } from "./support/nearBodyPaths.ts";
import { capsuleDepth, collisionModelOf, createCapsulePlacement, penetrations, placeCapsules } from "../src/core/collision/index.ts";
import { animationDuration, createEvaluator, evaluate } from "../src/animation/index.ts";
import { contactTarget } from "../src/animation/skinContact.ts";
import { contactPoint } from "../src/animation/contact.ts";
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


describe("playback with collision avoidance (the default evaluator: hands included)", () => {
  // The continuity rule (avoidingElevation): while the previous frame's elevation is still free,
  // the choice stays in its free arc — the side of the body the arm is on — so between two frames
  // the arm never goes across the body. Every step is therefore one of: a move within free
  // elevations (a slide), or a step forced because the previous elevation is in the body now.
  // Before the rule, a request coming free on the far side of the body was taken at once: the arm
  // passed through the body between two frames.
  it("moves its elevation without crossing the body while the side it is on stays free — no flips; keeps the arm and hand outside (seed 167)", () => {
    let blockedFrames = 0, slides = 0, forced = 0, slideMax = 0;
    fc.assert(
      fc.property(nearBodyClipArb, (keys) => {
        const animation = nearBodyClip(model, chain, fk, keys);
        const art = createArticulator(model, "right", "rightIndexTip");
        const avoiding = createEvaluator(model);
        const ignoring = createEvaluator(model, { collisions: "ignore" });
        const framePose = createPose(model), plainPose = createPose(model), probe = createPose(model);
        const again = createArmIk("right", art);
        /** Depth (m) of the arm and hand at elevation x of this frame's solve. */
        const depthAt = (x: number) => {
          probe.angles.set(framePose.angles);
          again.target.set(avoiding.ik.right.target);
          again.wrist.set(avoiding.ik.right.wrist);
          again.elevation = x;
          solveArm(model, chain, probe, fk, again);
          return armDepth(probe, "right");
        };
        let previous = Number.NaN;
        const end = animationDuration(animation);
        for (let f = 0; f <= end * 1000; f++) {
          const t = f / 1000;
          evaluate(animation, t, framePose, avoiding);
          evaluate(animation, t, plainPose, ignoring);
          const e = avoiding.ik.right.elevation;
          for (const v of framePose.angles) expect(Number.isFinite(v)).toBe(true);
          if (avoiding.status.right !== "fk" && avoiding.avoidance.depth.right === 0) expect(armDepth(framePose, "right")).toBeLessThanOrEqual(1e-9);
          if (armDepth(plainPose, "right") > 1e-9) blockedFrames++;
          if (!Number.isNaN(previous)) {
            const d = signed(e - previous), step = Math.abs(d);
            if (step > 0.05) {
              if (depthAt(previous) > 1e-9) {
                forced++; // the side it was on closed (or moved past it): the step is forced
              } else {
                // Still free: every elevation on the way (0.25° apart) is outside the body.
                const n = Math.ceil(step / (0.25 * deg));
                for (let k = 1; k < n; k++) expect(depthAt(previous + (d * k) / n), `a flip of ${(step / deg).toFixed(1)}° across the body at t = ${t}`).toBeLessThanOrEqual(1e-6);
                slides++;
                slideMax = Math.max(slideMax, step);
              }
            }
          }
          previous = e;
        }
      }),
      { seed: 167, numRuns: 30, endOnFailure: true }, // no shrinking: a run costs seconds
    );
    expect(blockedFrames).toBeGreaterThan(1000); // the keyed paths do go through the body
    expect(slides).toBeGreaterThan(0);
    console.log(`playback: ${blockedFrames} frames where the keyed elevation enters the body; steps over 2.9° per ms: ${slides} within free elevations (largest ${(slideMax / deg).toFixed(1)}°), ${forced} forced`);
  });
});

describe("the six example signs, played by the default evaluator (avoidance with the hands on)", () => {
  const FPS = 120;
  // Deepest penetration measured at 120 fps (mm), all pairs, the capsule resting on a contact
  // excepted. With skin contacts: FOOD 0.12 (a joint-mode frame just off the lips: joint mode is
  // not solved, so not avoided), the other five 0. Without them the articulator's bone end sits on
  // the landmark, a finger radius inside the skin, and the fingers beside it sink with it: up to
  // 11.9 mm (MOTHER's thumb on the chin) — what skin contacts are for.
  const bound = { true: 0.15, false: 12 };
  for (const skinContacts of [true, false]) {
    for (const name of ["food", "idea", "clothes", "mother", "father", "thank-you"]) {
      it(`${name}, skin contacts ${skinContacts ? "on" : "off"}: no penetration at any frame deeper than ${bound[`${skinContacts}`]} mm — arms, hands and the two hands against each other — and the contacts hold (≤ 1 mm)`, () => {
        const p = parseProject(readFileSync(new URL(`../examples/signs/${name}.json`, import.meta.url), "utf8"));
        const ev = createEvaluator(p.model, { skinContacts });
        const pose = createPose(p.model);
        const data = createFkData(p.model);
        const end = animationDuration(p.animation);
        let worst = 0, contactWorst = 0, contactFrames = 0;
        const target = new Float64Array(3);
        for (let f = 0; f <= Math.round(end * FPS); f++) {
          const t = Math.min(end, f / FPS);
          evaluate(p.animation, t, pose, ev);
          const resting = [ev.avoidance.excused.left, ev.avoidance.excused.right].filter((i) => i >= 0);
          for (const q of penetrations(p.model, pose, data, undefined, resting)) worst = Math.max(worst, q.depth);
        }
        // At every contact key the articulator is on its target (the skin target with skin contacts).
        for (const side of ["left", "right"] as const) {
          for (const k of p.animation.tracks[side === "left" ? "leftArm" : "rightArm"].keys) {
            if (!k.arm?.contact) continue;
            evaluate(p.animation, k.time, pose, ev);
            if (skinContacts) contactTarget(p.model, pose, data, k.arm.contact, k.arm.articulator, target);
            else contactPoint(p.model, pose, data, k.arm.contact, target);
            forwardKinematics(p.model, pose, data);
            const art = k.arm.articulator;
            const world = new Float64Array(3);
            rotateVec3(world, data.worldRotation[art.joint], art.offset);
            add3(world, world, data.worldPosition[art.joint]);
            contactWorst = Math.max(contactWorst, distance3(world, target));
            contactFrames++;
          }
        }
        console.log(`${name} (skin contacts ${skinContacts ? "on" : "off"}): deepest ${worst.toFixed(2)} mm, contact ${(contactWorst * 1000).toFixed(4)} mm over ${contactFrames} contact keys`);
        expect(worst).toBeLessThanOrEqual(bound[`${skinContacts}`]);
        expect(contactWorst).toBeLessThanOrEqual(0.001);
        expect(contactFrames).toBeGreaterThan(0);
      });
    }
  }
});
