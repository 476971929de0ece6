/**
 * What makes playback with collision avoidance a function of time: the elevation an arm was
 * solved at the frame before (the continuity of `avoidingElevation`: the arm stays on the side of
 * the body it is on) is taken from a fixed grid of internal frames, `HISTORY_RATE` a second
 * (g_j = j / HISTORY_RATE), never from whatever time the caller evaluated last:
 *
 * - the frame at t solves with, as its previous elevation, the arm's elevation at the grid frame
 *   just before t (the largest g_j < t) — if that grid frame lies in the same run as t, else none;
 * - a grid frame is evaluated the same way from the grid frame before it; a run (per arm) starts
 *   at a key whose segment before is joint mode (or at the first key), so its first grid frame
 *   has no previous elevation (the nearest free one to the keyed).
 *
 * So a seek, sequential playback at any frame rate and export give the same pose at the same time.
 * The evaluator keeps the last grid frame it knows (both arms' elevations): sequential playback
 * advances it (at 120 fps every frame is a grid frame and costs nothing extra; at 60 fps one grid
 * frame more, at 30 three), a seek walks the grid from the start of the run — its cost is one full
 * frame per 1/120 s of the run before t (bench/seek.bench.ts). A walk starts where neither arm's
 * run began before it, so each arm's history is complete (an arm on the other hand depends on it).
 * The record is checked against the animation object and a fingerprint of its keys, so an
 * animation edited in place between frames is walked again, not played from a stale history.
 */
import { copyPose, createPose, type Pose } from "../core/pose.ts";
import type { Animation, Track } from "./animation.ts";
import type { AnimationEvaluator } from "./evaluator.ts";
import type { Key } from "./key.ts";
import { keyIndexAt } from "./keyTimes.ts";

/** Internal frames per second the avoidance's continuity is walked at. */
export const HISTORY_RATE = 120;

/** The evaluator's avoidance history. A class with its doubles declared (unboxed fields; see SideNumbers in evaluator.ts). */
export class AvoidanceHistory {
  /** Previous elevation for this frame's solves, per arm (NaN: none). Read by the evaluator's solve. */
  declare priorLeft: number;
  declare priorRight: number;
  /** The grid frame recorded (its index j), NaN for none, and the arms' elevations there (NaN: not solved). */
  declare index: number;
  declare left: number;
  declare right: number;
  /** The fingerprint of the animation's keys the record belongs to, and the one of this frame. */
  declare recorded: number;
  declare current: number;
  declare animation: Animation | null;
  /** An evaluator of its own for the grid frames (created at the first walk), and its pose. */
  declare walker: AnimationEvaluator | null;
  declare pose: Pose | null;
  /** True for a walker: its previous elevations are set by the walk. */
  declare readonly walking: boolean;
  constructor(walking: boolean) {
    this.priorLeft = Number.NaN;
    this.priorRight = Number.NaN;
    this.index = Number.NaN;
    this.left = Number.NaN;
    this.right = Number.NaN;
    this.recorded = Number.NaN;
    this.current = Number.NaN;
    this.animation = null;
    this.walker = null;
    this.pose = null;
    this.walking = walking;
  }
}

/** How the history evaluates a grid frame and makes its walker (passed in: evaluator.ts imports this file). */
export interface HistoryFrames {
  evaluate(animation: Animation, time: number, pose: Pose, ev: AnimationEvaluator): Pose;
  walker(ev: AnimationEvaluator): AnimationEvaluator;
}

/** Whether the arm's solve continues across key `b` from the segment a → b (it is solved: not joint mode, or pinned to one contact). */
function carries(a: Key, b: Key): boolean {
  if (a.interpolation.mode !== "joint") return true;
  const ca = a.arm?.contact, cb = b.arm?.contact;
  return ca != null && cb != null && ca.joint === cb.joint && ca.offset[0] === cb.offset[0] && ca.offset[1] === cb.offset[1] && ca.offset[2] === cb.offset[2];
}

/** The time the arm's run holding `time` began (a key time); +∞ with no keys or before the first key (no history). */
export function runStart(track: Track, time: number): number {
  const keys = track.keys;
  const i = keyIndexAt(keys, time);
  if (i < 0) return Infinity;
  let r = i;
  while (r > 0 && carries(keys[r - 1], keys[r])) r--;
  return keys[r].time;
}

/** The largest grid index j with j / HISTORY_RATE < time. */
export function gridBefore(time: number): number {
  let j = Math.ceil(time * HISTORY_RATE) - 1;
  while ((j + 1) / HISTORY_RATE < time) j++;
  while (j / HISTORY_RATE >= time) j--;
  return j;
}

/** The smallest grid index j with j / HISTORY_RATE ≥ time. */
function gridFrom(time: number): number {
  return gridBefore(time) + 1;
}

const _print = new Float64Array(1);

/** Folds x into the fingerprint (the factor makes it depend on the order, so a value moving to another field shows). */
function add(x: number): void {
  _print[0] = _print[0] * 1.000000119 + x;
}

function addTrack(track: Track): void {
  const keys = track.keys;
  add(keys.length);
  for (let k = 0; k < keys.length; k++) {
    const key = keys[k];
    add(key.time);
    for (let c = 0; c < key.angles.length; c++) add(key.angles[c]);
    const ip = key.interpolation;
    add(ip.mode.charCodeAt(0) + 256 * ip.curve.charCodeAt(0) + 65536 * (ip.ease.charCodeAt(0) + ip.ease.length));
    if (key.root) for (let c = 0; c < 3; c++) add(key.root.position[c] + key.root.rotation[c]);
    const arm = key.arm;
    if (arm) {
      add(arm.elevation + arm.articulator.joint + (arm.mode === "swing" ? 0.5 : 0));
      for (let c = 0; c < 3; c++) add(arm.target[c] + 3 * arm.wrist[c] + 5 * arm.articulator.offset[c]);
      if (arm.contact) {
        add(arm.contact.joint + 0.25);
        for (let c = 0; c < 3; c++) add(arm.contact.offset[c]);
      }
    }
  }
}

/** A number that changes when a key of the body's tracks changes (time, angles, IK, contact, interpolation). */
function fingerprint(animation: Animation): number {
  _print[0] = 0;
  const t = animation.tracks;
  addTrack(t.torso);
  addTrack(t.leftHand);
  addTrack(t.rightHand);
  addTrack(t.leftArm);
  addTrack(t.rightArm);
  return _print[0];
}

const _run = new Float64Array(2);

/**
 * Before a frame at `time`: sets `ev.history.priorLeft/Right`, walking the grid when the record
 * is not the grid frame just before `time`. `pose`: the caller's (its keyless tracks are the
 * walk's). Allocation-free but for the walker, made once at the first walk.
 */
export function beginAvoidanceFrame(animation: Animation, time: number, pose: Pose, ev: AnimationEvaluator, frames: HistoryFrames): void {
  const h = ev.history;
  if (h.walking || ev.options.collisions !== "avoid") return;
  h.current = fingerprint(animation);
  const tracks = animation.tracks;
  const p = gridBefore(time);
  const needLeft = p / HISTORY_RATE >= runStart(tracks.leftArm, time);
  const needRight = p / HISTORY_RATE >= runStart(tracks.rightArm, time);
  if (needLeft || needRight) {
    const known = h.animation === animation && h.recorded === h.current;
    if (!known || h.index !== p) walk(animation, time, p, pose, ev, frames, needLeft, needRight, known);
  }
  h.priorLeft = needLeft ? h.left : Number.NaN;
  h.priorRight = needRight ? h.right : Number.NaN;
}

/** After a frame at `time`: a grid frame is recorded (its result is that grid frame's). */
export function endAvoidanceFrame(animation: Animation, time: number, ev: AnimationEvaluator): void {
  const h = ev.history;
  if (h.walking || ev.options.collisions !== "avoid") return;
  const j = Math.round(time * HISTORY_RATE);
  if (j / HISTORY_RATE !== time) return;
  record(h, ev, j, time);
  h.animation = animation;
  h.recorded = h.current;
}

function record(h: AvoidanceHistory, from: AnimationEvaluator, j: number, time: number): void {
  const a = from.avoidance;
  h.index = j;
  h.left = a.time.left === time ? a.elevation.left : Number.NaN;
  h.right = a.time.right === time ? a.elevation.right : Number.NaN;
}

/** Where a walk to grid frame `p` starts: no arm's run began before it (so every arm starts there without a previous elevation). */
function walkStart(animation: Animation, time: number, needLeft: boolean, needRight: boolean): number {
  const tracks = animation.tracks;
  _run[0] = needLeft ? runStart(tracks.leftArm, time) : Infinity;
  _run[1] = needRight ? runStart(tracks.rightArm, time) : Infinity;
  let j = gridFrom(Math.min(_run[0], _run[1]));
  // At grid frame j an arm whose run began at or before g_(j−1) would want its history: start earlier.
  for (;;) {
    const g = j / HISTORY_RATE, before = (j - 1) / HISTORY_RATE;
    const s = Math.min(runStart(tracks.leftArm, g), runStart(tracks.rightArm, g));
    if (before < s) return j;
    j = gridFrom(s);
  }
}

function walk(animation: Animation, time: number, p: number, pose: Pose, ev: AnimationEvaluator, frames: HistoryFrames, needLeft: boolean, needRight: boolean, known: boolean): void {
  const h = ev.history;
  const tracks = animation.tracks;
  const first = walkStart(animation, time, needLeft, needRight);
  let j = first;
  if (known && h.index >= first && h.index < p) j = h.index + 1;
  else {
    h.left = Number.NaN;
    h.right = Number.NaN;
  }
  if (h.walker === null) {
    h.walker = frames.walker(ev);
    h.pose = createPose(ev.model);
  }
  const w = h.walker, wp = h.pose!;
  copyPose(wp, pose);
  for (; j <= p; j++) {
    const g = j / HISTORY_RATE, before = (j - 1) / HISTORY_RATE;
    w.history.priorLeft = before >= runStart(tracks.leftArm, g) ? h.left : Number.NaN;
    w.history.priorRight = before >= runStart(tracks.rightArm, g) ? h.right : Number.NaN;
    frames.evaluate(animation, g, wp, w);
    record(h, w, j, g);
  }
  h.index = p;
  h.animation = animation;
  h.recorded = h.current;
}
