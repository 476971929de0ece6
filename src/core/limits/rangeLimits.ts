/**
 * Range limits: every degree of freedom except the shoulder's is held to the model's own
 * anatomical range (`DofDef.min`/`max`, from the AAOS values in docs/anatomy): collar, spine, neck
 * and head, elbow flexion 0–150°, wrist (pronation/supination 80°, flexion 80°, extension 70°,
 * radial 20°, ulnar 30°) and every finger joint. These joints are single-axis or small-range
 * Euler joints, far from any gimbal lock, so plain ranges are exact enough and are what a slider
 * shows. The shoulder is the exception (`shoulderLimit.ts`).
 */
import type { BodyModel } from "../bodyModel.ts";

export interface RangeLimit {
  /** The joint's index in the model. */
  readonly joint: number;
  /** Index of the angle in `Pose.angles`. */
  readonly angle: number;
  /** The DOF's name (`flexion`, `twist`, …). */
  readonly name: string;
  readonly min: number;
  readonly max: number;
}

/** A range for every DOF of every joint that is not a swing–twist shoulder, in angle order. */
export function createRangeLimits(model: BodyModel): RangeLimit[] {
  const out: RangeLimit[] = [];
  for (const j of model.joints) {
    if (j.rotation === "swingTwist") continue;
    j.dofs.forEach((d, k) => out.push({ joint: j.index, angle: j.dofOffset + k, name: d.name, min: d.min, max: d.max }));
  }
  return out;
}

/** Signed excess of `value` beyond [min, max]: negative below, positive above, 0 inside. */
export function rangeExcess(limit: RangeLimit, value: number): number {
  return value < limit.min ? value - limit.min : value > limit.max ? value - limit.max : 0;
}
