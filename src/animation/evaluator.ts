/**
 * Evaluating an animation at a time: writes the pose of that frame. Order: torso (and root) and
 * hands by FK first, then each arm — its collar and a seed pose by angle interpolation, then, in
 * path mode or under a contact, the solve. Contacts are placed through FK of the already
 * evaluated torso, so they hold exactly however the torso and head move.
 *
 * The evaluator object holds every piece of scratch, so a frame allocates nothing. A track without
 * keys leaves its part of the pose as it was. World positions are not computed: run
 * `forwardKinematics` on the result when they are needed.
 */
import { type ArmChain, createArmChain } from "../core/armChain.ts";
import { type ArmIk, type ArmStatus, createArmIk } from "../core/armIk.ts";
import { solveArm } from "../core/armSolver.ts";
import type { Articulator } from "../core/articulator.ts";
import { createArticulator } from "../core/articulator.ts";
import type { BodyModel } from "../core/bodyModel.ts";
import type { Side } from "../core/boneNames.ts";
import { type FkData, createFkData } from "../core/forwardKinematics.ts";
import { slerpQuat } from "../core/math/quat.ts";
import { type ReadonlyVec3, type Vec3, copy3, vec3 } from "../core/math/vec3.ts";
import type { Pose } from "../core/pose.ts";
import type { Animation, Track } from "./animation.ts";
import { contactPoint, sameContact } from "./contact.ts";
import { SKIN_TOLERANCE, contactTarget } from "./skinContact.ts";
import { collisionModelOf } from "../core/collision/bodyCollisionModel.ts";
import { avoidingElevation } from "../core/collision/avoidingElevation.ts";
import { articulatorCapsule } from "../core/collision/skinContact.ts";
import { easeInPlace } from "./interpolation.ts";
import type { Key } from "./key.ts";
import { catmullRomPointAt, linePointAt } from "./pathCurve.ts";
import { trackDofs } from "./track.ts";
import { FieldError } from "../core/fieldError.ts";
import { keyIndexAt } from "./keyTimes.ts";
import { AvoidanceHistory, type HistoryFrames, beginAvoidanceFrame, endAvoidanceFrame } from "./avoidanceHistory.ts";
export { keyIndexAt };

/** How an arm was placed at the last evaluated frame: by its angles, or by a solve and its result. */
export type ArmFrameStatus = "fk" | ArmStatus;

export interface AnimationEvaluator {
  readonly model: BodyModel;
  readonly chains: Readonly<Record<Side, ArmChain>>;
  /** Each arm's IK state at the last frame where it was solved. */
  readonly ik: Readonly<Record<Side, ArmIk>>;
  readonly status: Record<Side, ArmFrameStatus>;
  readonly fk: FkData;
  readonly endA: Float64Array;
  readonly endB: Float64Array;
  readonly pointA: Vec3;
  readonly pointB: Vec3;
  readonly target: Vec3;
  readonly before: Vec3;
  readonly after: Vec3;
  readonly options: EvaluatorOptions;
  /** Collision avoidance: the elevation each arm was solved at, the time of that frame, and the depth left (metres). */
  readonly avoidance: {
    readonly elevation: Record<Side, number>;
    readonly time: Record<Side, number>;
    readonly depth: Record<Side, number>;
    /** The hand capsule resting on a contact at that frame (left out of the check), −1 for none. */
    readonly excused: Record<Side, number>;
  };
  /** The continuity of the avoidance as a function of time: each frame's previous elevations (avoidanceHistory.ts). */
  readonly history: AvoidanceHistory;
  /** The time being evaluated. */
  time: number;
}

export interface EvaluatorOptions {
  /**
   * Contacts put the articulator's skin on the skin of the body (torso, neck, head) or of the other
   * hand (`contactTarget`: a fingertip end-on touches with its tip, across with its pad), not its
   * point (a fingertip's bone end) on the landmark. Default true; `false` for the bare landmark point.
   */
  readonly skinContacts?: boolean;
  /**
   * `"avoid"`: path and contact segments solve at the keyed elevation if it keeps the upper arm and
   * forearm (and, with `avoidHands`, the hand) outside the body, else at an end of the blocked
   * stretch — continuous from frame to frame (`avoidingElevation`). `"ignore"`: at the keyed
   * elevation, into the body or not. Default `"avoid"`.
   */
  readonly collisions?: "ignore" | "avoid";
  /**
   * With `collisions: "avoid"`: keep the hand's capsules (palm, finger bones) outside the body too,
   * all but the one resting on a contact. Default true; false: upper arm and forearm only.
   */
  readonly avoidHands?: boolean;
}

/**
 * A number per arm, written at every frame. A class, not a `{ left, right }` literal: literals of
 * that shape share V8's hidden class with `chains`, `ik` and `status`, which hold objects and
 * strings, so the fields would be stored tagged and every double written would be boxed on the
 * heap; the class keeps its own, with unboxed double fields.
 */
class SideNumbers {
  // `declare`: no class-field initialisers, which would set the fields to undefined before the
  // constructor's numbers and so make them tagged again.
  declare left: number;
  declare right: number;
  constructor(value: number) {
    this.left = value;
    this.right = value;
  }
}

/** The avoidance history's grid frames: this evaluator's, on an evaluator of their own. */
const historyFrames: HistoryFrames = {
  evaluate,
  walker: (ev) => ({ ...createEvaluator(ev.model, ev.options), history: new AvoidanceHistory(true) }),
};

function armTrackDofCount(model: BodyModel): number {
  return Math.max(trackDofs(model, "leftArm").length, trackDofs(model, "rightArm").length);
}

export function createEvaluator(model: BodyModel, options: EvaluatorOptions = {}): AnimationEvaluator {
  if (options.collisions !== undefined && options.collisions !== "ignore" && options.collisions !== "avoid") {
    throw new FieldError(`collisions`, `expected "ignore" or "avoid", got ${JSON.stringify(options.collisions)}`);
  }
  const armDofs = armTrackDofCount(model);
  const ik = (side: Side) => createArmIk(side, createArticulator(model, side, `${side}MiddleTip`));
  return {
    model,
    chains: { left: createArmChain(model, "left"), right: createArmChain(model, "right") },
    ik: { left: ik("left"), right: ik("right") },
    status: { left: "fk", right: "fk" },
    fk: createFkData(model),
    endA: new Float64Array(armDofs),
    endB: new Float64Array(armDofs),
    pointA: vec3(),
    pointB: vec3(),
    target: vec3(),
    before: vec3(),
    after: vec3(),
    options: { ...options, collisions: options.collisions ?? "avoid", avoidHands: options.avoidHands ?? true },
    avoidance: { elevation: new SideNumbers(Number.NaN), time: new SideNumbers(Number.NaN), depth: new SideNumbers(0), excused: { left: -1, right: -1 } },
    history: new AvoidanceHistory(false),
    time: 0,
  };
}

/** (1 − s)·a + s·b: exactly a at s = 0 and exactly b at s = 1. */
function mix(a: number, b: number, s: number): number {
  return (1 - s) * a + s * b;
}

/** The change from a to b the shorter way round, for free angles like the elevation. */
function turnBetween(a: number, b: number): number {
  const turn = 2 * Math.PI;
  return b - a - turn * Math.round((b - a) / turn);
}

function writeAngles(pose: Pose, dofs: Int32Array, values: ArrayLike<number>): void {
  for (let k = 0; k < dofs.length; k++) pose.angles[dofs[k]] = values[k];
}

/** Angles mixed by the current segment parameter `_s[0]`. */
function writeMix(pose: Pose, dofs: Int32Array, a: ArrayLike<number>, b: ArrayLike<number>): void {
  const s = _s[0];
  for (let k = 0; k < dofs.length; k++) pose.angles[dofs[k]] = mix(a[k], b[k], s);
}

// Doubles passed to or returned from calls V8 does not inline are boxed on the heap; the eased
// segment parameter is handed over through this array instead, so the frame loop allocates nothing.
const _s = new Float64Array(1);

/** The eased parameter at `time` of the segment a → b, into `_s[0]`. */
function segmentParameter(a: Key, b: Key, time: number): void {
  _s[0] = (time - a.time) / (b.time - a.time);
  easeInPlace(_s, a.interpolation.ease);
}

function evaluateFkTrack(track: Track, time: number, pose: Pose): void {
  const keys = track.keys;
  if (keys.length === 0) return;
  const i = keyIndexAt(keys, time);
  const a = keys[Math.max(0, i)];
  if (i < 0 || i === keys.length - 1 || a.interpolation.mode === "hold") {
    writeAngles(pose, track.dofs, a.angles);
    if (a.root) {
      pose.rootPosition.set(a.root.position);
      pose.rootRotation.set(a.root.rotation);
    }
    return;
  }
  const b = keys[i + 1];
  segmentParameter(a, b, time);
  const s = _s[0];
  writeMix(pose, track.dofs, a.angles, b.angles);
  if (a.root && b.root) {
    for (let c = 0; c < 3; c++) pose.rootPosition[c] = mix(a.root.position[c], b.root.position[c], s);
    slerpQuat(pose.rootRotation, a.root.rotation, b.root.rotation, s);
  }
}

function sameArticulator(a: Articulator, b: Articulator): boolean {
  return a === b || (a.joint === b.joint && a.offset[0] === b.offset[0] && a.offset[1] === b.offset[1] && a.offset[2] === b.offset[2]);
}

/** Where key `k`'s articulator goes at this frame: its contact point now, or its keyed target. */
function keyTarget(ev: AnimationEvaluator, pose: Pose, k: Key, out: Vec3): Vec3 {
  const arm = k.arm!;
  if (!arm.contact) return copy3(out, arm.target);
  if (ev.options.skinContacts !== false) return contactTarget(ev.model, pose, ev.fk, arm.contact, arm.articulator, out);
  return contactPoint(ev.model, pose, ev.fk, arm.contact, out);
}

const _choice = new Float64Array(2);

/**
 * Solves the arm with key `k`'s articulator and mode at `target` (elevation and wrist already in
 * `ev.ik[side]`); `on`: the key whose contact the target is (the articulator's capsule rests on
 * the body), or null.
 */
function solveWith(ev: AnimationEvaluator, side: Side, pose: Pose, k: Key, target: ReadonlyVec3, on: Key | null): void {
  const onContact = on !== null;
  // Named loads and stores, not [side]: the keyed ones go megamorphic in the frame loop (many
  // {left, right} records pass through them), and a megamorphic keyed access that misses V8's
  // shared stub cache goes to the runtime, which allocates.
  const left = side === "left";
  const ik = left ? ev.ik.left : ev.ik.right;
  const chain = left ? ev.chains.left : ev.chains.right;
  const arm = k.arm!;
  ik.articulator = arm.articulator;
  ik.mode = arm.mode;
  copy3(ik.target, target);
  const avoid = ev.options.collisions === "avoid";
  const collision = collisionModelOf(ev.model);
  // Reported with or without avoidance, so a penetration report of this frame can leave it out.
  const excused = onContact ? articulatorCapsule(collision, side, arm.articulator) : -1;
  if (left) ev.avoidance.excused.left = excused;
  else ev.avoidance.excused.right = excused;
  const keyed = ik.elevation;
  const skin = onContact && ev.options.skinContacts !== false;
  // The skin target turns with the hand (a fingertip end-on needs no stand-off, across it a
  // radius), and the solve turns the hand: on a contact it is solved again (avoidance included)
  // from the pose reached until the target settles.
  // A contact the avoiding elevation cannot reach (its skin target turns with the hand, so at
  // another elevation it can move out of reach: CLOTHES on a hand without fingers, 1 mm) is played
  // at its keyed elevation instead: the contact is the sign; the key was made reachable there.
  let avoiding = avoid;
  for (let step = 0; ; step++) {
    if (avoiding) {
      const a = ev.avoidance;
      const previous = step > 0 ? _previous[0] : left ? ev.history.priorLeft : ev.history.priorRight;
      if (step === 0) _previous[0] = previous;
      ik.elevation = keyed;
      _choice[0] = previous;
      avoidingElevation(ev.model, chain, pose, ev.fk, ik, collision, _choice, ev.options.avoidHands ? excused : undefined);
      ik.elevation = _choice[0];
      // Named stores, not [side]: a keyed store seeing both names goes generic, and a double
      // handed to the generic store is boxed on the heap at every frame.
      if (side === "left") {
        a.elevation.left = _choice[0];
        a.time.left = ev.time;
        a.depth.left = _choice[1];
      } else {
        a.elevation.right = _choice[0];
        a.time.right = ev.time;
        a.depth.right = _choice[1];
      }
    }
    solveArm(ev.model, chain, pose, ev.fk, ik);
    if (skin && avoiding && ik.status === "unreachable") {
      avoiding = false;
      ik.elevation = keyed;
      if (side === "left") ev.avoidance.elevation.left = keyed;
      else ev.avoidance.elevation.right = keyed;
      copy3(ik.target, target);
      step = -1;
      continue;
    }
    if (!skin || ik.status !== "ok" || step + 1 >= SKIN_STEPS) break;
    keyTarget(ev, pose, on, _skin);
    // distance3 written out: settled to 0 it would take Math.hypot's path, which allocates.
    const dx = _skin[0] - ik.target[0], dy = _skin[1] - ik.target[1], dz = _skin[2] - ik.target[2];
    const moved = dx * dx + dy * dy + dz * dz;
    if (moved === 0 || Math.sqrt(moved) <= SKIN_TOLERANCE) break;
    copy3(ik.target, _skin);
  }
  if (left) ev.status.left = ik.status;
  else ev.status.right = ik.status;
}

/** At most this many solves onto a contact's skin target at a frame (settled: SKIN_TOLERANCE, skinContact.ts). */
const SKIN_STEPS = 10;
const _skin = vec3();
/** The previous frame's elevation as the first pass saw it (the later passes of a frame use the same). */
const _previous = new Float64Array(1);

/** Key `k` alone: its angles, re-solved onto its contact (through the current torso) if it has one. */
function placeKey(ev: AnimationEvaluator, side: Side, pose: Pose, dofs: Int32Array, k: Key): void {
  writeAngles(pose, dofs, k.angles);
  const arm = k.arm!;
  if (!arm.contact && ev.options.collisions !== "avoid") return;
  // With avoidance a key on its own is placed by its IK parameters too, so a path ends where it arrived.
  const ik = side === "left" ? ev.ik.left : ev.ik.right;
  ik.wrist.set(arm.wrist);
  ik.elevation = arm.elevation;
  solveWith(ev, side, pose, k, keyTarget(ev, pose, k, ev.pointA), arm.contact !== null ? k : null);
}

function evaluateArmTrack(ev: AnimationEvaluator, side: Side, track: Track, time: number, pose: Pose): void {
  const keys = track.keys;
  if (keys.length === 0) return;
  // Named, not [side] (see solveWith).
  const left = side === "left";
  if (left) {
    ev.status.left = "fk";
    ev.avoidance.excused.left = -1;
  } else {
    ev.status.right = "fk";
    ev.avoidance.excused.right = -1;
  }
  const i = keyIndexAt(keys, time);
  const a = keys[Math.max(0, i)];
  if (i < 0 || i === keys.length - 1 || a.interpolation.mode === "hold") {
    placeKey(ev, side, pose, track.dofs, a);
    return;
  }
  const b = keys[i + 1];
  segmentParameter(a, b, time);
  const s = _s[0];
  const armA = a.arm!, armB = b.arm!;
  // The collar always interpolates by angle; the rest of the mix is the solve's seed (it picks the
  // elbow root nearest to it) or, in joint mode, the answer.
  writeMix(pose, track.dofs, a.angles, b.angles);
  const pinned = armA.contact !== null && armB.contact !== null && sameContact(armA.contact, armB.contact);
  const solved = (a.interpolation.mode === "path" || pinned) && sameArticulator(armA.articulator, armB.articulator);
  if (solved) {
    const target = ev.target;
    keyTarget(ev, pose, a, ev.pointA);
    keyTarget(ev, pose, b, ev.pointB);
    if (a.interpolation.curve === "spline" && !pinned) {
      const before = i > 0 ? keyTarget(ev, pose, keys[i - 1], ev.before) : null;
      const after = i + 2 < keys.length ? keyTarget(ev, pose, keys[i + 2], ev.after) : null;
      catmullRomPointAt(target, before, ev.pointA, ev.pointB, after, _s);
    } else {
      linePointAt(target, ev.pointA, ev.pointB, _s);
    }
    const ik = left ? ev.ik.left : ev.ik.right;
    const wrist = ik.wrist;
    for (let c = 0; c < 3; c++) wrist[c] = mix(armA.wrist[c], armB.wrist[c], s);
    ik.elevation = armA.elevation + s * turnBetween(armA.elevation, armB.elevation);
    // On a contact: the whole of a pinned segment, or a path's end at its contact key.
    const on = pinned ? a : s === 0 && armA.contact ? a : s === 1 && armB.contact ? b : null;
    solveWith(ev, side, pose, a, target, on);
    return;
  }
  if (!armA.contact && !armB.contact) return;
  // Joint mode from or to a contact: that end's angles are re-solved onto the contact point at this
  // frame (with this frame's collar), so the contact is exact at the key however the torso has
  // moved since it was keyed.
  placeEnd(ev, side, pose, track.dofs, a, ev.endA);
  placeEnd(ev, side, pose, track.dofs, b, ev.endB);
  writeMix(pose, track.dofs, ev.endA, ev.endB);
  // Between the ends the mix is on neither contact: nothing of the hand rests on the body.
  const on = s === 0 ? armA : s === 1 ? armB : null;
  const excused = on?.contact ? articulatorCapsule(collisionModelOf(ev.model), side, on.articulator) : -1;
  if (left) ev.avoidance.excused.left = excused;
  else ev.avoidance.excused.right = excused;
}

/** Key `k`'s arm below the collar (the collar keeps this frame's value), solved onto its contact if any; copied to `out`. */
function placeEnd(ev: AnimationEvaluator, side: Side, pose: Pose, dofs: Int32Array, k: Key, out: Float64Array): void {
  const collarDofs = ev.model.joints[(side === "left" ? ev.chains.left : ev.chains.right).collar].dofs.length;
  for (let c = collarDofs; c < dofs.length; c++) pose.angles[dofs[c]] = k.angles[c];
  const arm = k.arm!;
  if (arm.contact) {
    const ik = side === "left" ? ev.ik.left : ev.ik.right;
    ik.wrist.set(arm.wrist);
    ik.elevation = arm.elevation;
    solveWith(ev, side, pose, k, keyTarget(ev, pose, k, ev.pointA), k);
  }
  for (let c = 0; c < dofs.length; c++) out[c] = pose.angles[dofs[c]];
}

/** Writes the pose of `animation` at `time` (seconds) into `pose`. Allocation-free. */
export function evaluate(animation: Animation, time: number, pose: Pose, evaluator: AnimationEvaluator): Pose {
  if (!Number.isFinite(time)) throw new FieldError("time", `expected a finite number of seconds, got ${String(time)}`);
  const tracks = animation.tracks;
  evaluator.time = time;
  beginAvoidanceFrame(animation, time, pose, evaluator, historyFrames);
  evaluateFkTrack(tracks.torso, time, pose);
  evaluateFkTrack(tracks.leftHand, time, pose);
  evaluateFkTrack(tracks.rightHand, time, pose);
  // An arm whose contact is on the other hand goes second, so that hand is where it is this
  // frame. Both arms on each other's hands (segments overlapping in a hand-over; the same key
  // time is refused by the project) is a cycle: it is broken the same way at every frame, never
  // by what `pose` held before — the right arm by its keyed angles, the left arm onto that, then
  // the right arm onto the left as placed (handContactOverlap.ts).
  const leftOnHand = handContactAt(tracks.leftArm, time);
  if (leftOnHand && !handContactAt(tracks.rightArm, time)) {
    evaluateArmTrack(evaluator, "right", tracks.rightArm, time, pose);
    evaluateArmTrack(evaluator, "left", tracks.leftArm, time, pose);
  } else {
    if (leftOnHand) evaluateFkTrack(tracks.rightArm, time, pose);
    evaluateArmTrack(evaluator, "left", tracks.leftArm, time, pose);
    evaluateArmTrack(evaluator, "right", tracks.rightArm, time, pose);
  }
  endAvoidanceFrame(animation, time, evaluator);
  return pose;
}

/** Whether the keys around `time` on an arm track pin its articulator to the other hand. */
export function handContactAt(track: Track, time: number): boolean {
  const keys = track.keys;
  if (keys.length === 0) return false;
  const i = keyIndexAt(keys, time);
  const a = keys[Math.max(0, i)];
  if (a.arm?.contact?.hand !== undefined) return true;
  const b = i >= 0 && i + 1 < keys.length ? keys[i + 1] : null;
  return b !== null && b.arm?.contact?.hand !== undefined;
}
