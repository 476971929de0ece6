/**
 * The elevation for playback with collision avoidance, from the free arcs of this frame (the
 * elevations keeping the upper arm, forearm and, when asked, the hand outside the body):
 *
 * - With the previous frame's choice still free (it lies in one free arc: the side of the body
 *   the arm is on), the choice stays in that arc: the request (keyed elevation) if it lies there,
 *   else the end of that arc nearer to it. So the arm never goes across the body to another arc
 *   between two frames, even when the request comes free on the far side (hysteresis).
 * - Else (no previous frame, or its choice is in the body now: its side closed): the request if it
 *   is free, else the end of the blocked stretch around it nearer to the previous choice, or with
 *   none the end nearer to the request (the first frame of a run: deterministic, the nearest
 *   free elevation). Playback hands in the previous frame of a fixed 1/120 s grid walked from the
 *   run's start (src/animation/avoidanceHistory.ts), so a seek gives what sequential play does.
 * - With no free elevation at all: the one where the arm goes least deep (`leastPenetratingDelta`).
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
 * `out[0]` on entry: the elevation chosen at the previous frame, NaN for none (read from the array,
 * not passed as a number: a double crossing this call, which V8 does not inline into the playback
 * frame, would be boxed on the heap at every frame). `excused`: with a number,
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
  out: Float64Array,
  excused?: number,
): Float64Array {
  const previous = out[0];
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
    _least[0] = requested;
    leastPenetratingDelta(setFullCircle(_limits), _least);
    out[0] = -_least[0];
    out[1] = _least[1];
    return out;
  }
  const prev = Number.isFinite(previous) ? -previous : Number.NaN;
  // wrapFrom written out below: this function is too large for V8 to inline it, and each call
  // would box its two doubles and its result on the heap (48 bytes a frame).
  // The free arc holding the previous frame's choice: the side of the body the arm is on.
  let side = -1;
  if (!Number.isNaN(prev)) {
    for (let k = 0; k < _free.count; k++) {
      const r = (prev - _free.start[k]) % TURN;
      if ((r < 0 ? r + TURN : r) <= _free.length[k]) {
        side = k;
        break;
      }
    }
  }
  let pick: number;
  if (side >= 0) {
    // Stay on that side while it is free: the request if it lies in that arc, else the arc's end
    // nearer to it — never across the body to another arc, even one holding the request.
    const start = _free.start[side], length = _free.length[side];
    const r = (requested - start) % TURN;
    const into = r < 0 ? r + TURN : r;
    if (into <= length) {
      out[0] = ik.elevation;
      out[1] = 0;
      return out;
    }
    pick = into - length <= TURN - into ? requested - (into - length) : requested + (TURN - into);
  } else {
    // The blocked stretch around the request: from the nearest arc end before it to the nearest arc start after it.
    let back = Infinity, ahead = Infinity;
    for (let k = 0; k < _free.count; k++) {
      const start = _free.start[k], length = _free.length[k];
      const r = (requested - start) % TURN;
      if ((r < 0 ? r + TURN : r) <= length) {
        out[0] = ik.elevation;
        out[1] = 0;
        return out;
      }
      const rb = (requested - (start + length)) % TURN, ra = (start - requested) % TURN;
      back = Math.min(back, rb < 0 ? rb + TURN : rb);
      ahead = Math.min(ahead, ra < 0 ? ra + TURN : ra);
    }
    const low = requested - back, high = requested + ahead;
    // The previous choice is in the body now (its side closed) or there is none: the end nearer to
    // it, else the end nearer to the request.
    if (!Number.isNaN(prev)) pick = apart(low, prev) <= apart(high, prev) ? low : high;
    else pick = back <= ahead ? low : high;
  }
  out[0] = -pick;
  out[1] = 0;
  return out;
}
