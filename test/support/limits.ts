/** Direct evaluation of the joint limits, the brute-force side of the feasible-elevation tests. */
import {
  type ElevationIntervals,
  type LimitModel,
  type Pose,
  type ShoulderExcess,
  type Side,
  rangeExcess,
  shoulderExcessOfPose,
} from "../../src/core/index.ts";
import type { Rig } from "./rig.ts";

const excess: ShoulderExcess = { cone: 0, twist: 0 };

/** Are the arm's shoulder, elbow and wrist of `pose` inside their limits? */
export function armWithinLimits(rig: Rig, limits: LimitModel, pose: Pose, side: Side): boolean {
  const { model } = rig;
  const c = rig.chains[side];
  shoulderExcessOfPose(limits.shoulder, model.joints[c.shoulder], pose.angles, excess);
  if (excess.cone > 0 || excess.twist !== 0) return false;
  for (const j of [c.elbow, c.wrist]) {
    const joint = model.joints[j];
    for (let k = 0; k < joint.dofs.length; k++) {
      const a = joint.dofOffset + k;
      if (rangeExcess(limits.ranges[limits.rangeOfAngle[a]], pose.angles[a]) !== 0) return false;
    }
  }
  return true;
}

/** Whether elevation `e` lies in one of the intervals. */
export function intervalsContain(set: ElevationIntervals, e: number): boolean {
  for (let i = 0; i < set.count; i++) if (e >= set.from[i] && e <= set.to[i]) return true;
  return false;
}
