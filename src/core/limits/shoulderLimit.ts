/**
 * The shoulder's limit: a cone on the upper arm's direction plus a range of twist about it.
 *
 * Why a cone and not ranges on the swing–twist angles: the arm's reachable directions are a
 * region on the sphere (forward and sideways all the way up, only 60° backwards, across the
 * chest a little), and a per-angle box on the swing rotation vector bends that region with the
 * coordinates — a box corner reaches further along its diagonal than along its edges, so the
 * limit would depend on the path the arm takes. A condition on the direction alone has no such
 * artefact. A spherical cap is the simplest such region that still passes through the
 * anatomical end points, and it keeps every limit condition of the analytic solve linear in
 * (cos δ, sin δ) — that is what makes the feasible elevation exact (`feasibleElevation.ts`).
 *
 * The cap is fitted through three end points of the AAOS ranges (Norkin & White), in the collar
 * frame with the arm hanging as reference: extension 60° (arm swung back from hanging),
 * flexion 180° = abduction 180° (straight up, one point), and horizontal adduction 40° past
 * straight ahead (the arm across the chest). The fit then allows about 31° of adduction from
 * hanging, in front of the hip. Medial rotation 70° and lateral rotation 90° are the twist range,
 * measured with the swing–twist decomposition the joint itself uses (T-pose reference; at the
 * hanging arm that is the anatomical neutral rotation). The swing–twist singularity (the arm
 * pointing straight through the chest) is far outside the cap, so the twist is well defined
 * wherever the arm is allowed.
 *
 * Everything is stored in the right arm's form (the left arm is its mirror image, S = diag(−1,1,1)),
 * in the collar's frame, which at rest is aligned with the world: right is −X, forward +Z, up +Y.
 */
import type { BodyModel, JointDef } from "../bodyModel.ts";
import { jointRotation } from "../jointRotation.ts";
import { type ReadonlyQuat, mirrorQuat, quat, rotateVec3 } from "../math/quat.ts";
import { type ReadonlyVec3, type Vec3, cross3, dot3, normalize3, sub3, vec3 } from "../math/vec3.ts";

const deg = Math.PI / 180;

/** Shoulder ranges of motion, degrees (AAOS, Norkin & White; horizontal adduction: clinical norm). */
export const SHOULDER_RANGES = { extension: 60, flexion: 180, abduction: 180, horizontalAdduction: 40, medialRotation: 70, lateralRotation: 90 } as const;

export interface ShoulderLimit {
  /** Cone axis: unit vector in the collar frame, right-arm form. */
  readonly axis: Vec3;
  /** Half-angle of the cone, radians (over 90°: the cap is most of the sphere). */
  readonly halfAngle: number;
  readonly cosHalfAngle: number;
  /** The upper arm's rest direction in the shoulder's frame (right-arm form): the bone the cone holds. */
  readonly restDirection: Vec3;
  /** The twist axis of the swing–twist joint (right-arm form). */
  readonly twistAxis: Vec3;
  /** Twist range, radians (positive = medial rotation on both arms). */
  readonly twistMin: number;
  readonly twistMax: number;
}

/** The upper-arm direction for angles from hanging: swung back (extension) or forward/up. */
function hangingSwungForward(angle: number): Vec3 {
  return vec3(0, -Math.cos(angle), Math.sin(angle)); // forward is +Z
}

/**
 * Fits the cap through extension, straight up, and horizontal adduction. `rightShoulder` is the
 * right upper-arm joint (its twist axis and the elbow offset give the bone's rest direction).
 */
export function createShoulderLimit(model: BodyModel): ShoulderLimit {
  const shoulder: JointDef = model.joints[model.jointIndex.rightUpperArm];
  const elbow: JointDef = model.joints[model.jointIndex.rightLowerArm];
  const back = hangingSwungForward(-SHOULDER_RANGES.extension * deg);
  const up = vec3(0, 1, 0);
  // Horizontal, turned from straight ahead towards the body's midline (+X for the right arm).
  const across = vec3(Math.sin(SHOULDER_RANGES.horizontalAdduction * deg), 0, Math.cos(SHOULDER_RANGES.horizontalAdduction * deg));
  // Equidistant from the three points: axis ⟂ (up − back) and ⟂ (up − across).
  const axis = normalize3(vec3(), cross3(vec3(), sub3(vec3(), up, back), sub3(vec3(), up, across)));
  const lateral = vec3(-1, 0, 0);
  if (dot3(axis, lateral) < dot3(axis, up)) for (let i = 0; i < 3; i++) axis[i] = -axis[i]; // the side that holds the T-pose
  const cosHalfAngle = dot3(axis, up);
  const twist = shoulder.dofs[2];
  return {
    axis,
    halfAngle: Math.acos(cosHalfAngle),
    cosHalfAngle,
    restDirection: normalize3(vec3(), elbow.offset),
    twistAxis: vec3(twist.axis[0], twist.axis[1], twist.axis[2]),
    twistMin: -SHOULDER_RANGES.lateralRotation * deg,
    twistMax: SHOULDER_RANGES.medialRotation * deg,
  };
}

/** Twist of rotation `q` about unit `axis` in the swing–twist decomposition q = swing · twist, in (−π, π]. */
export function twistOf(q: ReadonlyQuat, axis: ReadonlyVec3): number {
  let a = 2 * Math.atan2(q[0] * axis[0] + q[1] * axis[1] + q[2] * axis[2], q[3]);
  if (a > Math.PI) a -= 2 * Math.PI;
  else if (a <= -Math.PI) a += 2 * Math.PI;
  return a;
}

/** How far a shoulder rotation is outside the cone and the twist range, radians (0 inside). */
export interface ShoulderExcess {
  cone: number;
  /** Signed: negative below twistMin, positive above twistMax, 0 inside. */
  twist: number;
}

const _q = quat();
const _d = vec3();

/** Excess of a right-arm-form shoulder rotation `q` (local, in the collar frame). */
export function shoulderExcess(limit: ShoulderLimit, q: ReadonlyQuat, out: ShoulderExcess): ShoulderExcess {
  rotateVec3(_d, q, limit.restDirection);
  // (dot3 and twistOf written out: a double returned from a call V8 does not inline is boxed)
  const axis = limit.axis, ta = limit.twistAxis;
  const c = Math.max(-1, Math.min(1, _d[0] * axis[0] + _d[1] * axis[1] + _d[2] * axis[2]));
  out.cone = Math.max(0, Math.acos(c) - limit.halfAngle);
  let t = 2 * Math.atan2(q[0] * ta[0] + q[1] * ta[1] + q[2] * ta[2], q[3]);
  if (t > Math.PI) t -= 2 * Math.PI;
  else if (t <= -Math.PI) t += 2 * Math.PI;
  out.twist = t < limit.twistMin ? t - limit.twistMin : t > limit.twistMax ? t - limit.twistMax : 0;
  return out;
}

/** The excess of a pose's shoulder joint (a left one is mirrored into right-arm form first). */
export function shoulderExcessOfPose(limit: ShoulderLimit, joint: JointDef, angles: ArrayLike<number>, out: ShoulderExcess): ShoulderExcess {
  jointRotation(_q, joint, angles);
  if (joint.side === "left") mirrorQuat(_q, _q);
  return shoulderExcess(limit, _q, out);
}
