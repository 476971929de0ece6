/**
 * The elevation for playback with collision avoidance: the keyed (interpolated) elevation if it
 * keeps the upper arm and forearm outside the body, else an end of the blocked stretch it lies in
 * — the end nearer the elevation chosen at the previous frame when there is one, so that the arm
 * stays on the side it was on and does not flip when the request crosses the middle of the
 * stretch; the nearer end to the request otherwise. With no free elevation at all: the one where
 * the arm goes least deep (`leastPenetratingDelta`).
 */
import type { ArmChain } from "../armChain.ts";
import type { ArmIk } from "../armIk.ts";
import type { BodyModel } from "../bodyModel.ts";
import type { FkData } from "../forwardKinematics.ts";
import type { Pose } from "../pose.ts";
import { createArcSet, setFullCircle, wrapFrom } from "../limits/circleArcs.ts";
import { createShoulderFamily, feasibleDeltaArcs } from "../limits/feasibleElevation.ts";
import { limitModelOf } from "../limits/limitModel.ts";
import type { CollisionModel } from "./bodyCollisionModel.ts";
import { type HandCheck, collisionFreeDeltaArcs, leastPenetratingDelta } from "./collisionFreeElevation.ts";

const TURN = 2 * Math.PI;
const _family = createShoulderFamily();
const _limits = createArcSet();
const _free = createArcSet();
const _least = new Float64Array(2);
const _hand: { ik: ArmIk; excused: number } = { ik: null as unknown as ArmIk, excused: -1 };

/** Circular distance of two angles. */
function apart(a: number, b: number): number {
  const d = wrapFrom(a, b);
  return Math.min(d, TURN - d);
}

/**
 * Writes to `out` [elevation (user convention, within π of `ik.elevation`), depth (metres, 0 when
 * outside)] for the solve of `ik` (its target, articulator, wrist and requested elevation).
 * `previous`: the elevation chosen at the previous frame, NaN for none. `excused`: with a number,
 * the hand's capsules are kept outside too (placed by FK of the solve at the requested elevation),
 * all but that one (a capsule index: the one resting on a contact; −1 for none); without, only the
 * upper arm and forearm. Leaves `ik` and the pose's angles untouched. Allocation-free.
 */
export function avoidingElevation(
  model: BodyModel,
  chain: ArmChain,
  pose: Pose,
  data: FkData,
  ik: ArmIk,
  collision: CollisionModel,
  previous: number,
  out: Float64Array,
  excused?: number,
): Float64Array {
  feasibleDeltaArcs(model, chain, pose, data, ik, limitModelOf(model), _family, _limits);
  let hand: HandCheck | null = null;
  if (excused !== undefined) {
    _hand.ik = ik;
    _hand.excused = excused;
    hand = _hand;
  }
  collisionFreeDeltaArcs(model, chain, pose, data, _family, collision, _free, hand);
  const requested = -ik.elevation;
  if (_free.count === 0) {
    leastPenetratingDelta(setFullCircle(_limits), requested, _least);
    out[0] = -_least[0];
    out[1] = _least[1];
    return out;
  }
  // The blocked stretch around the request: from the nearest arc end before it to the nearest arc start after it.
  let back = Infinity, ahead = Infinity;
  for (let k = 0; k < _free.count; k++) {
    const start = _free.start[k], length = _free.length[k];
    if (wrapFrom(requested, start) <= length) {
      out[0] = ik.elevation;
      out[1] = 0;
      return out;
    }
    back = Math.min(back, wrapFrom(requested, start + length));
    ahead = Math.min(ahead, wrapFrom(start, requested));
  }
  const low = requested - back, high = requested + ahead;
  let pick: number;
  if (Number.isFinite(previous)) pick = apart(low, -previous) <= apart(high, -previous) ? low : high;
  else pick = back <= ahead ? low : high;
  out[0] = -pick;
  out[1] = 0;
  return out;
}
