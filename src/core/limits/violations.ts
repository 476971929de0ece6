/**
 * The limits a pose breaks. A limit counts as broken only beyond `LIMIT_TOLERANCE`, so that a
 * pose put exactly on a limit (a clamped solve ends on the boundary) is not reported for rounding.
 */
import type { BodyModel } from "../bodyModel.ts";
import type { BoneName } from "../boneNames.ts";
import type { Pose } from "../pose.ts";
import { type LimitModel, limitModelOf } from "./limitModel.ts";
import { rangeExcess } from "./rangeLimits.ts";
import { type ShoulderExcess, shoulderExcessOfPose } from "./shoulderLimit.ts";

/** Radians: excesses up to this are rounding, not a violation. */
export const LIMIT_TOLERANCE = 1e-9;

export interface Violation {
  readonly joint: BoneName;
  /** `cone` (shoulder direction), `twist.min`/`twist.max` (shoulder), or `<dof>.min`/`<dof>.max`. */
  readonly limit: string;
  /** How far beyond the limit, degrees (positive). */
  readonly by: number;
}

const toDeg = 180 / Math.PI;
const _excess: ShoulderExcess = { cone: 0, twist: 0 };

/** Every limit `pose` breaks, in joint order; empty when it is within all of them. */
export function violations(model: BodyModel, pose: Pose, limits: LimitModel = limitModelOf(model)): Violation[] {
  const out: Violation[] = [];
  for (const joint of model.joints) {
    if (joint.rotation === "swingTwist") {
      shoulderExcessOfPose(limits.shoulder, joint, pose.angles, _excess);
      if (_excess.cone > LIMIT_TOLERANCE) out.push({ joint: joint.name, limit: "cone", by: _excess.cone * toDeg });
      if (Math.abs(_excess.twist) > LIMIT_TOLERANCE) {
        out.push({ joint: joint.name, limit: _excess.twist < 0 ? "twist.min" : "twist.max", by: Math.abs(_excess.twist) * toDeg });
      }
      continue;
    }
    for (let k = 0; k < joint.dofs.length; k++) {
      const angle = joint.dofOffset + k;
      const r = limits.ranges[limits.rangeOfAngle[angle]];
      const e = rangeExcess(r, pose.angles[angle]);
      if (Math.abs(e) > LIMIT_TOLERANCE) out.push({ joint: joint.name, limit: `${r.name}.${e < 0 ? "min" : "max"}`, by: Math.abs(e) * toDeg });
    }
  }
  return out;
}
