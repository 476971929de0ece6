/**
 * Right-arm path clips through and around the body (the playback-avoidance tests' cases): 2–3
 * keys half a second apart, each a solve of the index fingertip to a target around the right half
 * of the body, in front and behind, at any elevation, joined by straight paths.
 */
import fc from "fast-check";
import { type ArmChain, type BodyModel, type FkData, createArmIk, createArticulator, createPose, solveArm } from "../../src/core/index.ts";
import { type Animation, createAnimation, keyPose } from "../../src/animation/index.ts";

export interface NearBodyKey {
  readonly target: readonly [number, number, number];
  readonly elevation: number;
}

const coord = (lo: number, hi: number) => fc.double({ min: lo, max: hi, noNaN: true });

/** A key's target (metres, world) and elevation. */
export const nearBodyKeyArb: fc.Arbitrary<NearBodyKey> = fc.record({
  target: fc.tuple(coord(-0.45, 0.15), coord(0.85, 1.6), coord(-0.3, 0.4)),
  elevation: coord(-Math.PI, Math.PI),
});

/** A clip's keys. */
export const nearBodyClipArb = fc.array(nearBodyKeyArb, { minLength: 2, maxLength: 3 });

/** The clip of `keys` on `model` (its right arm `chain`, `fk` scratch). */
export function nearBodyClip(model: BodyModel, chain: ArmChain, fk: FkData, keys: readonly NearBodyKey[]): Animation {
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
  return animation;
}
