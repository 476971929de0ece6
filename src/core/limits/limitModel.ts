/**
 * The static limit model of a body: the shoulder cone and twist range (both arms, in right-arm
 * form) and a range for every other DOF. Built once per body model, like the model itself.
 */
import type { BodyModel } from "../bodyModel.ts";
import { type RangeLimit, createRangeLimits } from "./rangeLimits.ts";
import { type ShoulderLimit, createShoulderLimit } from "./shoulderLimit.ts";

export interface LimitModel {
  readonly shoulder: ShoulderLimit;
  /** Range limits in `Pose.angles` order. */
  readonly ranges: readonly RangeLimit[];
  /** `rangeOfAngle[i]`: index in `ranges` of angle i's limit, −1 for the shoulders' angles. */
  readonly rangeOfAngle: Int32Array;
}

export function createLimitModel(model: BodyModel): LimitModel {
  const ranges = createRangeLimits(model);
  const rangeOfAngle = new Int32Array(model.dofCount).fill(-1);
  ranges.forEach((r, i) => (rangeOfAngle[r.angle] = i));
  return { shoulder: createShoulderLimit(model), ranges, rangeOfAngle };
}

const cache = new WeakMap<BodyModel, LimitModel>();

/** The limit model of `model`, built on first use and kept with it. */
export function limitModelOf(model: BodyModel): LimitModel {
  let limits = cache.get(model);
  if (!limits) {
    limits = createLimitModel(model);
    cache.set(model, limits);
  }
  return limits;
}
