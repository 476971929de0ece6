/**
 * Where one angle's slider stops at the limits: an FK edit of a single DOF moves the angle from
 * where it is towards the requested value and stops at the first limit on the way. For a range
 * DOF that is the range's end; for a shoulder angle it is where the upper arm meets its cone or
 * the twist its range, found by bisection along that one angle (the cone is not a box in the
 * swing angles, so no closed-form end exists per slider). A joint already outside its limits is
 * not held (the edit must be able to bring it back).
 */
import type { BodyModel, JointDef } from "../bodyModel.ts";
import { jointRotation } from "../jointRotation.ts";
import { mirrorQuat, quat } from "../math/quat.ts";
import type { Pose } from "../pose.ts";
import { type LimitModel, limitModelOf } from "./limitModel.ts";
import { type ShoulderExcess, shoulderExcess } from "./shoulderLimit.ts";
import { LIMIT_TOLERANCE } from "./violations.ts";

const _angles = new Float64Array(3);
const _q = quat();
const _excess: ShoulderExcess = { cone: 0, twist: 0 };

function shoulderWithin(limits: LimitModel, joint: JointDef, angles: Float64Array): boolean {
  jointRotation(_q, joint, angles, 0);
  if (joint.side === "left") mirrorQuat(_q, _q);
  shoulderExcess(limits.shoulder, _q, _excess);
  return _excess.cone <= LIMIT_TOLERANCE && Math.abs(_excess.twist) <= LIMIT_TOLERANCE;
}

/** The value angle `dof` of `pose` can take on its way to `value` without breaking a limit. */
export function stopAtLimit(model: BodyModel, pose: Pose, dof: number, value: number, limits: LimitModel = limitModelOf(model)): number {
  const range = limits.rangeOfAngle[dof];
  if (range >= 0) {
    const r = limits.ranges[range];
    return Math.min(r.max, Math.max(r.min, value));
  }
  const joint = model.joints.find((j) => j.dofOffset <= dof && dof < j.dofOffset + j.dofs.length)!;
  const k = dof - joint.dofOffset;
  for (let i = 0; i < 3; i++) _angles[i] = pose.angles[joint.dofOffset + i];
  if (!shoulderWithin(limits, joint, _angles)) return value;
  _angles[k] = value;
  if (shoulderWithin(limits, joint, _angles)) return value;
  let inside = pose.angles[dof], outside = value;
  for (let i = 0; i < 60 && Math.abs(outside - inside) > 1e-12; i++) {
    const mid = 0.5 * (inside + outside);
    _angles[k] = mid;
    if (shoulderWithin(limits, joint, _angles)) inside = mid;
    else outside = mid;
  }
  return inside;
}
