/**
 * How a track moves from one key to the next. The settings belong to the segment's first key
 * (its outgoing segment), so every segment has exactly one and retiming keys keeps them.
 *
 * - `joint`: the angles of each joint interpolate. Angle interpolation rather than slerp of local
 *   rotations then back to angles, because (a) for every one-axis motion — all 1-DOF joints
 *   (elbow, finger PIP/DIP, thumb IP) and any joint where one DOF changes — it *is* the slerp of
 *   the local rotations (slerp is invariant under multiplying both ends by a fixed rotation),
 *   (b) where the two differ, the slerp is often not a rotation the joint can make at all (a
 *   finger's MCP has two DOFs; the slerp between two of its rotations leaves that 2-D set), and
 *   (c) the anatomical ranges are a box in angle space, so interpolated angles stay in range.
 *   The rotation interpolation of this mode is therefore R(s) = jointRotation(lerp(θa, θb, s)).
 * - `path`: arms only. The articulator's target moves along a line, or a centripetal Catmull-Rom
 *   spline through the keyed targets, while elevation and wrist interpolate and the arm is solved
 *   every frame (straight hand paths, for tracing shapes).
 * - `hold`: the first key's values until the next key (a step).
 */
export const interpolationModes = ["joint", "path", "hold"] as const;
export type InterpolationMode = (typeof interpolationModes)[number];

export const pathCurves = ["line", "spline"] as const;
export type PathCurve = (typeof pathCurves)[number];

/** Timing within a segment: `in` starts slowly, `out` arrives slowly, `inOut` both. */
export const easings = ["linear", "in", "out", "inOut"] as const;
export type Easing = (typeof easings)[number];

export interface Interpolation {
  mode: InterpolationMode;
  /** The target's path in `path` mode (ignored otherwise). */
  curve: PathCurve;
  ease: Easing;
}

export function defaultInterpolation(): Interpolation {
  return { mode: "joint", curve: "line", ease: "inOut" };
}

export function copyInterpolation(out: Interpolation, a: Readonly<Interpolation>): Interpolation {
  out.mode = a.mode;
  out.curve = a.curve;
  out.ease = a.ease;
  return out;
}

/**
 * Eased segment parameter: 0 at 0 and 1 at 1 exactly. The one-sided easings are cubic Hermite
 * curves whose free end has slope 1, so they join a linear neighbour without a kink.
 */
export function ease(easing: Easing, u: number): number {
  _u[0] = u;
  easeInPlace(_u, easing);
  return _u[0];
}

const _u = new Float64Array(1);

/**
 * `ease` on `values[0]`, in place. The frame loop uses this form: V8 boxes doubles passed to or
 * returned from calls it does not inline, and an array element passes none.
 */
export function easeInPlace(values: Float64Array, easing: Easing): void {
  const u = values[0];
  if (u <= 0) values[0] = 0;
  else if (u >= 1) values[0] = 1;
  else if (easing === "in") values[0] = u * u * (2 - u);
  else if (easing === "out") values[0] = u * (1 + u - u * u);
  else if (easing === "inOut") values[0] = u * u * (3 - 2 * u);
}
