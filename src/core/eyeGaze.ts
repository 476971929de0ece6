/**
 * Eye gaze: the yaw and pitch that turn one eye from looking straight ahead (the head's +z) to a
 * target point, limited to the eye's range of motion. Angles are in the head's frame:
 * yaw about the head's up axis (+y), positive towards the figure's left (+x); pitch positive up.
 * The gaze direction for (yaw, pitch) is (sin yaw · cos pitch, sin pitch, cos yaw · cos pitch).
 * Nothing here allocates.
 */
import { hypot2 } from "./math/hypot.ts";
import { type ReadonlyQuat, rotateVec3, rotateVec3Inverse } from "./math/quat.ts";
import { type ReadonlyVec3, type Vec3, sub3 } from "./math/vec3.ts";
import type { Side } from "./boneNames.ts";
import { FieldError } from "./fieldError.ts";

/** How far an eye turns from straight ahead, radians (all ≥ 0). */
export interface EyeRange {
  /** Towards the ear on the eye's own side. */
  readonly outer: number;
  /** Towards the nose. */
  readonly inner: number;
  readonly up: number;
  readonly down: number;
}

const DEG = Math.PI / 180;

/** The human range of comfortable eye rotation (VRM look-at's defaults are of this size). */
export const DEFAULT_EYE_RANGE: EyeRange = { outer: 40 * DEG, inner: 30 * DEG, up: 25 * DEG, down: 35 * DEG };

export interface EyeAngles {
  /** Radians, positive towards the figure's left. */
  yaw: number;
  /** Radians, positive up. */
  pitch: number;
  /** Whether the target lay outside the range (the angles are then the range's edge). */
  clamped: boolean;
}

export function createEyeAngles(): EyeAngles {
  return { yaw: 0, pitch: 0, clamped: false };
}

/** Checks a range given by a user: finite, 0 to 90°. Throws a RangeError naming `field`. */
export function checkEyeRange(range: EyeRange, field = "range"): EyeRange {
  for (const k of ["outer", "inner", "up", "down"] as const) {
    const v = range[k];
    if (!Number.isFinite(v) || v < 0 || v > 90 * DEG) throw new FieldError(`${field}.${k}`, `expected 0 to 90 degrees, got ${String(v / DEG)}`);
  }
  return range;
}

const _d = new Float64Array(3);

/**
 * The unclamped-then-clamped angles of the eye of `side` centred at `eye` (world), in a head whose
 * world rotation is `head`, looking at `target` (world). A target at the eye's centre (no
 * direction) gives straight ahead, not NaN.
 */
export function eyeAnglesTo(side: Side, eye: ReadonlyVec3, head: ReadonlyQuat, target: ReadonlyVec3, range: EyeRange, out: EyeAngles): EyeAngles {
  sub3(_d, target, eye);
  rotateVec3Inverse(_d, head, _d);
  const x = _d[0], y = _d[1], z = _d[2];
  const flat = hypot2(x, z);
  if (!(flat > 1e-12) && !(Math.abs(y) > 1e-12)) {
    out.yaw = 0;
    out.pitch = 0;
    out.clamped = false;
    return out;
  }
  const yaw = flat > 1e-12 ? Math.atan2(x, z) : 0;
  const pitch = Math.atan2(y, flat);
  // The left eye's outer side is +x (positive yaw), the right eye's −x.
  const maxYaw = side === "left" ? range.outer : range.inner;
  const minYaw = side === "left" ? -range.inner : -range.outer;
  out.yaw = yaw > maxYaw ? maxYaw : yaw < minYaw ? minYaw : yaw;
  out.pitch = pitch > range.up ? range.up : pitch < -range.down ? -range.down : pitch;
  out.clamped = out.yaw !== yaw || out.pitch !== pitch;
  return out;
}

/** The world gaze direction (unit) of an eye turned by `angles` in a head of world rotation `head`. */
export function gazeDirection(angles: Readonly<EyeAngles>, head: ReadonlyQuat, out: Vec3): Vec3 {
  const cp = Math.cos(angles.pitch);
  out[0] = Math.sin(angles.yaw) * cp;
  out[1] = Math.sin(angles.pitch);
  out[2] = Math.cos(angles.yaw) * cp;
  return rotateVec3(out, head, out);
}
