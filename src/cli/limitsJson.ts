/**
 * The joint-limit parts of the `solve`, `recover` and `fk` responses: the feasible elevation
 * intervals of an arm (degrees, the `elevation` convention, within [−180, 180]; an interval across
 * ±180 comes as two) and the limits a pose breaks.
 */
import { type ArmIk, type Pose, type Violation, createElevationIntervals, feasibleElevation, violations } from "../core/index.ts";
import { toDegrees } from "../formats/jsonValues.ts";
import type { ModelContext } from "./modelContext.ts";

const _intervals = createElevationIntervals();

/** `[[from, to], …]` in degrees for the solve of `ik` (its target, articulator, wrist) from `pose`. */
export function feasibleElevationJson(context: ModelContext, pose: Pose, ik: ArmIk): [number, number][] {
  feasibleElevation(context.model, context.chains[ik.side], pose, context.fk, ik, _intervals);
  const out: [number, number][] = [];
  for (let i = 0; i < _intervals.count; i++) out.push([toDegrees(_intervals.from[i]), toDegrees(_intervals.to[i])]);
  return out;
}

/** `[{ joint, limit, by }]`, `by` in degrees; empty when the pose is within every limit. */
export function violationsJson(context: ModelContext, pose: Pose): Violation[] {
  return violations(context.model, pose);
}
