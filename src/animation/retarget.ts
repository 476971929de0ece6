/**
 * Retargeting by contacts: an animation made on one body model, carried onto another (other
 * stature, other proportions, an avatar's measured model) so that it keeps its meaning — a
 * fingertip that touched the chin touches the new chin, a hand path keeps its shape relative to
 * the body, holds stay held.
 *
 * 1. **Joint space.** Every key is copied with its angles (joint angles mean the same on every
 *    model: same DOFs, axes and limits relative to anatomical neutral), its interpolation, and the
 *    root moved by the ratio of the hips' rest heights. Articulators and contacts are found on the
 *    new model by landmark name (a point given as { joint, offset } is scaled with its segment).
 * 2. **Solve again.** Every arm key is solved on the new model (`solveArm`, with the key's own
 *    elevation and wrist) onto its goal:
 *    - a contact key: the contact on the new body (the new chin, the new palm) as the evaluator
 *      plays it (`contactTarget`: the articulator's skin on the body's or the other hand's, solved to its fixed point);
 *    - any other key: its target carried relative to the body — as an offset from an anchor
 *      landmark of the torso or head, in that landmark's joint frame, scaled by the ratio of the
 *      arms' reach. All keys of a run joined by `path` segments share one anchor, so a path (a
 *      line or a centripetal spline, both unchanged by a similarity) keeps its shape.
 *    Keys pinned to the other hand are solved after all others, so that hand is in place.
 *    If the solved arm breaks a joint limit that the source key did not, the solve is repeated
 *    with the limits clamped: if a feasible elevation reaches the goal it is taken (and reported);
 *    if none does, the goal is kept (the contact is the sign's meaning) and the key is reported
 *    as infeasible within the limits.
 * 3. **Report** (`RetargetReport`): per IK key and per contact the distance between the
 *    articulator and its goal before the new solve (joint-space copy) and after it, in mm; per
 *    segment the largest departure of the hand's path from the source path carried onto the new
 *    body; the worst error of each contact over every sampled frame where it is active; anything
 *    the new model lacks (`missing`) and what was done instead; the keys needing a look.
 *    Nothing is dropped silently: what cannot be carried over is listed in `missing`.
 */
import { createArmChain } from "../core/armChain.ts";
import { createArmIk, copyArmIk } from "../core/armIk.ts";
import { solveArm } from "../core/armSolver.ts";
import { type Articulator, createArticulator } from "../core/articulator.ts";
import type { BodyModel } from "../core/bodyModel.ts";
import { isRigidJoint } from "../core/avatarModel.ts";
import type { Side } from "../core/boneNames.ts";
import { type FkData, createFkData, forwardKinematics } from "../core/forwardKinematics.ts";
import { solveArmWithLimits } from "../core/limits/limitedSolve.ts";
import { type Violation, violations } from "../core/limits/violations.ts";
import { rotateVec3, rotateVec3Inverse } from "../core/math/quat.ts";
import { type ReadonlyVec3, type Vec3, add3, distance3, scale3, sub3, vec3 } from "../core/math/vec3.ts";
import { type Pose, clonePose, copyPose, createPose } from "../core/pose.ts";
import { type Animation, allKeys, animationDuration, createAnimation, insertKey } from "./animation.ts";
import { type Contact, createContact } from "./contact.ts";
import { type AnimationEvaluator, createEvaluator, evaluate, keyIndexAt } from "./evaluator.ts";
import { type ArmKeyIk, type Key, createArmKeyIk, createKey } from "./key.ts";
import { copyInterpolation } from "./interpolation.ts";
import { type TrackName, sideOfTrack, trackJoints, trackNames } from "./track.ts";
import { sameContact } from "./contact.ts";
import { contactTarget, settleOnSkin } from "./skinContact.ts";
import { FieldError } from "../core/fieldError.ts";

/** A goal error above this needs a look, mm. */
export const RETARGET_TOLERANCE_MM = 1;
/** A path departing further than this from the carried source path needs a look, mm. */
export const PATH_TOLERANCE_MM = 10;
/** An elevation moved further than this to stay within the limits needs a look, degrees. */
export const ELEVATION_CHANGE_DEG = 1;

export interface RetargetOptions {
  /** Frames per second of the sampled measurements (segments, active contacts). Default 30. */
  readonly fps?: number;
}

export interface RetargetKeyReport {
  readonly id: string;
  readonly time: number;
  readonly track: "leftArm" | "rightArm";
  /** What the key was solved onto: a contact, a point carried relative to an anchor, or nothing (not solved). */
  readonly goal: "contact" | "body" | "none";
  /** The contact's landmark / point, or the anchor landmark of a body-relative goal. */
  readonly anchor: string;
  /** Articulator to goal after the joint-space copy, mm. */
  readonly beforeMm: number;
  /** Articulator to goal after the new solve, mm. */
  readonly afterMm: number;
  readonly status: "ok" | "unreachable" | "limited" | "transferred";
  /** Degrees the elevation was moved to stay within the joint limits (0 when not). */
  readonly elevationChange: number;
  /** Limits of the arm the new pose breaks (degrees beyond), when no elevation keeps it within them. */
  readonly infeasible: readonly Violation[];
  /** Why an animator should look at this key; empty when nothing is wrong. */
  readonly look: readonly string[];
}

export interface RetargetContactReport {
  readonly key: string;
  readonly time: number;
  readonly track: "leftArm" | "rightArm";
  readonly contact: string;
  readonly beforeMm: number;
  readonly afterMm: number;
  /** The largest articulator-to-contact distance over the sampled frames where the contact is active (and its key time), mm. */
  readonly worstActiveMm: number;
  readonly activeFrames: number;
}

export interface RetargetSegmentReport {
  readonly track: "leftArm" | "rightArm";
  readonly from: string;
  readonly to: string;
  readonly mode: string;
  /** Largest distance of the articulator from the source path carried onto the new body, mm, over the sampled frames inside the segment. */
  readonly beforeMm: number;
  readonly afterMm: number;
  readonly frames: number;
}

export interface RetargetMissing {
  /** The key concerned, or absent for the model as a whole. */
  readonly key?: string;
  readonly field: string;
  readonly name: string;
  readonly what: "landmark" | "bone";
  /** What was done instead. */
  readonly action: string;
}

export interface RetargetReport {
  readonly keys: readonly RetargetKeyReport[];
  readonly contacts: readonly RetargetContactReport[];
  readonly segments: readonly RetargetSegmentReport[];
  readonly missing: readonly RetargetMissing[];
  /** Ids of the keys needing an animator's look, in time order. */
  readonly needsLook: readonly string[];
  /** Ratio of the arms' reach (target / source): the scale of body-relative offsets. */
  readonly scale: number;
  /** Largest `afterMm` over keys and contacts (and `worstActiveMm`), mm. */
  readonly worstMm: number;
}

export interface RetargetResult {
  readonly animation: Animation;
  readonly report: RetargetReport;
}

/** A body point given on both models: the goal of a contact or the anchor of a body-relative target. */
interface Anchor {
  readonly name: string;
  readonly srcJoint: number;
  readonly srcOffset: Vec3;
  readonly tgtJoint: number;
  readonly tgtOffset: Vec3;
}

const mm = (m: number) => m * 1000;

/** Shoulder to middle fingertip at rest, metres (or to the wrist if the fingertip is missing). */
function armReach(model: BodyModel): number {
  const j = model.jointIndex;
  let reach = 0;
  for (const name of ["rightLowerArm", "rightHand"] as const) {
    const o = model.joints[j[name]].offset;
    reach += Math.sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
  }
  const tip = model.landmarkIndex.get("rightMiddleTip");
  if (tip !== undefined) {
    const l = model.landmarks[tip];
    const p = vec3(l.offset[0], l.offset[1], l.offset[2]);
    for (let k = l.joint; k !== j.rightHand && k >= 0; k = model.joints[k].parent) add3(p, p, model.joints[k].offset);
    reach += Math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  }
  return reach;
}

/** Where each of the target's DOFs comes from in the source (by joint and DOF name; −1: none). */
function dofMap(src: BodyModel, tgt: BodyModel, missing: RetargetMissing[]): Int32Array {
  const out = new Int32Array(tgt.dofCount).fill(-1);
  for (const joint of tgt.joints) {
    if (isRigidJoint(joint)) {
      // An avatar without this bone: the model keeps a rigid stand-in that cannot turn.
      missing.push({ field: "model", name: joint.name, what: "bone", action: "the new model lacks it (a rigid stand-in): its angles are dropped from every key" });
      continue;
    }
    const s = src.jointIndex[joint.name];
    if (s === undefined) {
      if (joint.dofs.length > 0) missing.push({ field: "model", name: joint.name, what: "bone", action: "the source has no such joint: kept at rest" });
      continue;
    }
    const sj = src.joints[s];
    joint.dofs.forEach((d, k) => {
      const sk = sj.dofs.findIndex((e) => e.name === d.name);
      if (sk >= 0) out[joint.dofOffset + k] = sj.dofOffset + sk;
    });
  }
  for (const joint of src.joints) {
    if (tgt.jointIndex[joint.name] === undefined && joint.dofs.length > 0) {
      missing.push({ field: "model", name: joint.name, what: "bone", action: "the new model has no such joint: its angles are dropped from every key" });
    }
  }
  return out;
}

/** Length of the segment a joint's offsets lie in, target over source (for { joint, offset } points). */
function segmentScale(src: BodyModel, tgt: BodyModel, srcJoint: number, fallback: number): number {
  const name = src.joints[srcJoint].name;
  const t = tgt.jointIndex[name];
  if (t === undefined) return fallback;
  // A joint's children's offsets measure its segment; with none, the joint's own offset.
  let ls = 0, lt = 0;
  for (const c of src.joints) {
    if (c.parent !== srcJoint) continue;
    const ct = tgt.jointIndex[c.name];
    if (ct === undefined) continue;
    ls += Math.sqrt(c.offset[0] ** 2 + c.offset[1] ** 2 + c.offset[2] ** 2);
    const o = tgt.joints[ct].offset;
    lt += Math.sqrt(o[0] ** 2 + o[1] ** 2 + o[2] ** 2);
  }
  if (ls === 0) {
    const a = src.joints[srcJoint].offset, b = tgt.joints[t].offset;
    ls = Math.sqrt(a[0] ** 2 + a[1] ** 2 + a[2] ** 2);
    lt = Math.sqrt(b[0] ** 2 + b[1] ** 2 + b[2] ** 2);
  }
  return ls > 1e-9 && lt > 1e-9 ? lt / ls : fallback;
}

/** The nearest landmark of the same joint, for carrying a { joint, offset } point. */
function nearestLandmarkOn(src: BodyModel, tgt: BodyModel, joint: number, offset: ReadonlyVec3): number {
  let best = -1, bestD = Infinity;
  for (const l of src.landmarks) {
    if (l.joint !== joint || !tgt.landmarkIndex.has(l.name)) continue;
    const d = distance3(l.offset, offset);
    if (d < bestD) {
      bestD = d;
      best = l.index;
    }
  }
  return best;
}

interface Carried {
  readonly joint: number;
  readonly offset: Vec3;
  readonly note?: string;
}

/**
 * A point of the source model (joint + offset, or a landmark) on the target: the same landmark
 * if the target has it; else the offset from the nearest landmark of the same joint that both
 * have, scaled by `scale`; else the offset scaled with its segment. Null if the joint is missing.
 */
function carryPoint(src: BodyModel, tgt: BodyModel, joint: number, offset: ReadonlyVec3, landmark: string | undefined, scale: number): Carried | null {
  if (landmark !== undefined) {
    const t = tgt.landmarkIndex.get(landmark);
    if (t !== undefined) {
      const l = tgt.landmarks[t];
      return { joint: l.joint, offset: vec3(l.offset[0], l.offset[1], l.offset[2]) };
    }
  }
  const tj = tgt.jointIndex[src.joints[joint].name];
  if (tj === undefined) return null;
  const near = nearestLandmarkOn(src, tgt, joint, offset);
  if (near >= 0) {
    const ls = src.landmarks[near], lt = tgt.landmarks[tgt.landmarkIndex.get(ls.name)!];
    const d = scale3(vec3(), sub3(vec3(), offset, ls.offset), scale);
    return { joint: tj, offset: add3(d, d, lt.offset), note: `kept as a point ${ls.name === landmark ? "" : `beside ${ls.name} `}on ${src.joints[joint].name}` };
  }
  const s = segmentScale(src, tgt, joint, scale);
  return { joint: tj, offset: scale3(vec3(), offset, s), note: `kept as a point on ${src.joints[joint].name}, scaled with its segment` };
}

function contactName(model: BodyModel, c: Contact): string {
  return c.landmark ?? `${model.joints[c.joint].name} [${Array.from(c.offset, (v) => v.toFixed(4)).join(", ")}]`;
}

/** World position of a point of joint `joint` (FK in `fk` already done). */
function pointOf(fk: FkData, joint: number, offset: ReadonlyVec3, out: Vec3): Vec3 {
  rotateVec3(out, fk.worldRotation[joint], offset);
  return add3(out, out, fk.worldPosition[joint]);
}

const _d = vec3();
const _q = vec3();

/** A source world point `p` (source FK in `sfk`) carried relative to `anchor` onto the target (target FK in `tfk`). */
function carryRelative(anchor: Anchor, sfk: FkData, tfk: FkData, p: ReadonlyVec3, scale: number, out: Vec3): Vec3 {
  pointOf(sfk, anchor.srcJoint, anchor.srcOffset, _q);
  sub3(_d, p, _q);
  rotateVec3Inverse(_d, sfk.worldRotation[anchor.srcJoint], _d);
  scale3(_d, _d, scale);
  rotateVec3(_d, tfk.worldRotation[anchor.tgtJoint], _d);
  pointOf(tfk, anchor.tgtJoint, anchor.tgtOffset, out);
  return add3(out, out, _d);
}

/** The key whose contact pins the track's articulator at `time` (as the evaluator does), or null. */
export function activeContactKey(keys: readonly Key[], time: number): Key | null {
  if (keys.length === 0) return null;
  const i = keyIndexAt(keys, time);
  const a = keys[Math.max(0, i)];
  const contact = a.arm?.contact ?? null;
  if (i < 0 || i === keys.length - 1 || a.interpolation.mode === "hold") return contact ? a : null;
  if (!contact) return null;
  const b = keys[i + 1];
  const cb = b.arm?.contact ?? null;
  const sameArticulator = a.arm!.articulator.joint === b.arm!.articulator.joint && distance3(a.arm!.articulator.offset, b.arm!.articulator.offset) === 0;
  if (cb && sameContact(contact, cb) && sameArticulator) return a;
  return time === a.time ? a : null;
}

/** Keys of one arm track grouped into runs joined by `path` segments. */
function pathRuns(keys: readonly Key[]): Key[][] {
  const runs: Key[][] = [];
  let run: Key[] = [];
  keys.forEach((k, i) => {
    run.push(k);
    if (k.interpolation.mode !== "path" || i === keys.length - 1) {
      runs.push(run);
      run = [];
    }
  });
  return runs;
}

/** A frame evaluator for one animation, with its own pose and FK. */
interface Sampler {
  readonly animation: Animation;
  readonly ev: AnimationEvaluator;
  readonly pose: Pose;
  readonly fk: FkData;
}

function sampler(animation: Animation): Sampler {
  return { animation, ev: createEvaluator(animation.model), pose: createPose(animation.model), fk: createFkData(animation.model) };
}

function at(s: Sampler, time: number): Sampler {
  evaluate(s.animation, time, s.pose, s.ev);
  forwardKinematics(s.animation.model, s.pose, s.fk);
  return s;
}

function armJointNames(model: BodyModel, side: Side): Set<string> {
  return new Set(trackJoints(model, `${side}Arm`).map((j) => model.joints[j].name));
}

function worse(after: readonly Violation[], before: readonly Violation[]): boolean {
  return after.some((v) => {
    const b = before.find((w) => w.joint === v.joint && w.limit === v.limit);
    return b === undefined || v.by > b.by + 0.5;
  });
}

/** The animation carried onto `target` and re-solved there, with the report. `source` is unchanged. */
export function retargetAnimation(source: Animation, target: BodyModel, options: RetargetOptions = {}): RetargetResult {
  const fps = options.fps ?? 30;
  if (!Number.isFinite(fps) || fps <= 0 || fps > 1000) throw new FieldError(`fps`, `expected frames per second above 0 and up to 1000, got ${String(fps)}`);
  const src = source.model;
  const missing: RetargetMissing[] = [];
  const map = dofMap(src, target, missing);
  const scale = armReach(target) / armReach(src);
  const hipsS = src.joints[0].offset, hipsT = target.joints[0].offset;
  const rootScale = hipsS[1] > 1e-9 ? hipsT[1] / hipsS[1] : scale;

  // 1. Joint space.
  const out = createAnimation(target);
  out.nextKeyNumber = source.nextKeyNumber;
  const anchors = new Map<Key, Anchor | null>(); // target key → its body-relative anchor (contact keys: null)
  const contactAnchors = new Map<Key, Anchor>(); // contact key → its contact on both models
  const sourceOf = new Map<Key, Key>();
  const unsolvable = new Set<Key>();
  for (const key of allKeys(source)) {
    const dofsT = out.tracks[key.track].dofs, dofsS = source.tracks[key.track].dofs;
    const indexInSource = new Map<number, number>();
    dofsS.forEach((d, k) => indexInSource.set(d, k));
    let arm: ArmKeyIk | null = null;
    let contactAnchor: Anchor | null = null;
    let notSolvable = false;
    if (key.arm) {
      const side = sideOfTrack(key.track as "leftArm" | "rightArm");
      const a = key.arm;
      const art = carryPoint(src, target, a.articulator.joint, a.articulator.offset, a.articulator.landmark, segmentScale(src, target, a.articulator.joint, scale));
      let articulator: Articulator;
      if (art === null) {
        missing.push({ key: key.id, field: "ik.articulator", name: src.joints[a.articulator.joint].name, what: "bone", action: "the key keeps its angles (not solved) with the middle fingertip as articulator" });
        articulator = createArticulator(target, side, target.landmarkIndex.has(`${side}MiddleTip`) ? `${side}MiddleTip` : { joint: `${side}Hand`, offset: [0, 0, 0] });
        notSolvable = true;
      } else {
        const name = a.articulator.landmark;
        articulator = name !== undefined && art.note === undefined ? createArticulator(target, side, name) : { joint: art.joint, offset: art.offset };
        if (art.note !== undefined && name !== undefined) missing.push({ key: key.id, field: "ik.articulator", name, what: "landmark", action: art.note });
      }
      arm = createArmKeyIk(articulator, a.mode);
      arm.target.set(a.target);
      arm.elevation = a.elevation;
      arm.wrist.set(a.wrist);
      if (a.contact) {
        const c = a.contact;
        const carried = carryPoint(src, target, c.joint, c.offset, c.landmark, scale);
        if (carried === null) {
          missing.push({ key: key.id, field: "ik.contact", name: src.joints[c.joint].name, what: "bone", action: `contact on ${contactName(src, c)} removed from the key; the target is carried relative to the body instead` });
        } else {
          if (carried.note !== undefined && c.landmark !== undefined) missing.push({ key: key.id, field: "ik.contact", name: c.landmark, what: "landmark", action: carried.note });
          const spec = c.landmark !== undefined && carried.note === undefined ? { landmark: c.landmark } : { joint: target.joints[carried.joint].name, offset: carried.offset };
          arm.contact = createContact(target, spec, "contact", side);
          contactAnchor = { name: contactName(src, c), srcJoint: c.joint, srcOffset: c.offset, tgtJoint: carried.joint, tgtOffset: carried.offset };
        }
      }
    }
    if (arm) {
      for (const [field, joint] of [["ik.articulator", arm.articulator.joint], ["ik.contact", arm.contact?.joint]] as const) {
        if (joint === undefined || !isRigidJoint(target.joints[joint])) continue;
        let carrier = target.joints[joint].parent;
        while (carrier >= 0 && isRigidJoint(target.joints[carrier])) carrier = target.joints[carrier].parent;
        missing.push({ key: key.id, field, name: target.joints[joint].name, what: "bone", action: `the new model lacks it: the point rides rigidly on ${carrier >= 0 ? target.joints[carrier].name : "the root"}` });
      }
    }
    const k2 = createKey(key.id, key.time, key.track, dofsT.length, arm);
    dofsT.forEach((d, k) => {
      const from = map[d];
      const ks = from < 0 ? undefined : indexInSource.get(from);
      k2.angles[k] = ks === undefined ? 0 : key.angles[ks];
    });
    if (key.root && k2.root) {
      for (let c = 0; c < 3; c++) k2.root.position[c] = hipsT[c] + (key.root.position[c] - hipsS[c]) * rootScale;
      k2.root.rotation.set(key.root.rotation);
    }
    copyInterpolation(k2.interpolation, key.interpolation);
    insertKey(out, k2);
    sourceOf.set(k2, key);
    if (contactAnchor) {
      anchors.set(k2, null);
      contactAnchors.set(k2, contactAnchor);
    }
    if (notSolvable) unsolvable.add(k2);
  }
  const transferred = cloneAnimation(out);

  // Anchors of body-relative goals: per path run, the torso/head landmark nearest the run's targets.
  const srcS = sampler(source);
  const centre = src.landmarks.filter((l) => src.joints[l.joint].side === "center" && target.landmarkIndex.has(l.name));
  for (const track of ["leftArm", "rightArm"] as const) {
    for (const run of pathRuns(out.tracks[track].keys)) {
      const free = run.filter((k) => !anchors.has(k));
      if (free.length === 0) continue;
      let best: Anchor | null = null, bestD = Infinity;
      const targets = free.map((k) => {
        at(srcS, k.time);
        return { key: k, fkPositions: centre.map((l) => srcS.fk.landmarkPosition[l.index].slice()) };
      });
      centre.forEach((l, i) => {
        let d = 0;
        for (const t of targets) d += distance3(t.fkPositions[i], sourceOf.get(t.key)!.arm!.target);
        if (d < bestD) {
          bestD = d;
          const lt = target.landmarks[target.landmarkIndex.get(l.name)!];
          best = { name: l.name, srcJoint: l.joint, srcOffset: l.offset, tgtJoint: lt.joint, tgtOffset: lt.offset };
        }
      });
      if (best === null) {
        missing.push({ key: free[0].id, field: "ik.target", name: "torso or head landmarks", what: "landmark", action: "no landmark both models have to carry the target by: the keys keep their angles" });
        for (const k of free) unsolvable.add(k);
      }
      for (const k of free) anchors.set(k, best);
    }
  }

  // 2. Solve again, keys on the other hand last (that hand must be in place first).
  const outS = sampler(out);
  const chains = { left: createArmChain(target, "left"), right: createArmChain(target, "right") };
  const armKeys = [...out.tracks.leftArm.keys, ...out.tracks.rightArm.keys].sort((a, b) => a.time - b.time);
  const order = [...armKeys.filter((k) => k.arm!.contact?.hand === undefined), ...armKeys.filter((k) => k.arm!.contact?.hand !== undefined)];
  const keyReports = new Map<Key, RetargetKeyReport>();
  const goal = vec3(), art = vec3();
  const srcPose = createPose(src);
  const srcEv = createEvaluator(src);
  for (const k of order) {
    const side = sideOfTrack(k.track as "leftArm" | "rightArm");
    const arm = k.arm!;
    const sk = sourceOf.get(k)!;
    const dofs = out.tracks[k.track].dofs;
    at(outS, k.time);
    const pose = outS.pose;
    for (let i = 0; i < dofs.length; i++) pose.angles[dofs[i]] = k.angles[i];
    forwardKinematics(target, pose, outS.fk);
    const anchor = anchors.get(k);
    const look: string[] = [];
    let goalKind: RetargetKeyReport["goal"] = "none";
    let anchorName = "";
    if (arm.contact) {
      goalKind = "contact";
      anchorName = contactName(target, arm.contact);
      contactTarget(target, pose, outS.fk, arm.contact, arm.articulator, goal);
    } else if (anchor) {
      goalKind = "body";
      anchorName = anchor.name;
      at(srcS, k.time);
      carryRelative(anchor, srcS.fk, outS.fk, sk.arm!.target, scale, goal);
    }
    pointOf(outS.fk, arm.articulator.joint, arm.articulator.offset, art);
    const beforeMm = goalKind === "none" ? 0 : mm(distance3(art, goal));
    if (goalKind === "none" || unsolvable.has(k)) {
      keyReports.set(k, { id: k.id, time: k.time, track: k.track as "leftArm" | "rightArm", goal: "none", anchor: anchorName, beforeMm, afterMm: beforeMm, status: "transferred", elevationChange: 0, infeasible: [], look: ["not solved: see missing"] });
      continue;
    }
    const chain = chains[side];
    const seed = clonePose(pose);
    const ik = createArmIk(side, arm.articulator, arm.mode);
    ik.target.set(goal);
    ik.elevation = arm.elevation;
    ik.wrist.set(arm.wrist);
    solveArm(target, chain, pose, outS.fk, ik);
    if (arm.contact) {
      // The skin target turns with the hand: solved again from the pose reached until it settles (as keying does).
      const contact = arm.contact;
      settleOnSkin(
        ik,
        (out) => contactTarget(target, pose, outS.fk, contact, arm.articulator, out),
        () => solveArm(target, chain, pose, outS.fk, ik),
      );
      goal.set(ik.target);
    }
    if (ik.status === "unreachable") {
      // Too close or too far for this wrist on the new arm: the nearest wrist that reaches.
      const wristChange = reachWithWrist(target, chain, pose, seed, outS.fk, ik, arm.wrist);
      if (wristChange > 0) look.push(`wrist turned ${wristChange.toFixed(0)}° (largest angle) to reach the goal on the new arm`);
    }
    let status: RetargetKeyReport["status"] = ik.status;
    let elevationChange = 0;
    let infeasible: Violation[] = [];
    const armNames = armJointNames(target, side);
    const newViolations = violations(target, pose).filter((v) => armNames.has(v.joint));
    if (newViolations.length > 0) {
      // What the source key itself broke is the animator's choice, not the retarget's doing.
      evaluate(source, sk.time, srcPose, srcEv);
      const sdofs = source.tracks[sk.track].dofs;
      for (let i = 0; i < sdofs.length; i++) srcPose.angles[sdofs[i]] = sk.angles[i];
      const srcNames = armJointNames(src, side);
      const sourceViolations = violations(src, srcPose).filter((v) => srcNames.has(v.joint));
      if (worse(newViolations, sourceViolations)) {
        const clampPose = copyPose(createPose(target), seed);
        const ikC = copyArmIk(createArmIk(side, arm.articulator), ik);
        ikC.elevation = arm.elevation;
        ikC.wrist.set(arm.wrist);
        ikC.target.set(goal);
        const clamped = solveArmWithLimits(target, chain, clampPose, outS.fk, ikC, { limits: "clamp" });
        if (clamped === "ok") {
          copyPose(pose, clampPose);
          copyArmIk(ik, ikC);
          elevationChange = ((ikC.elevation - arm.elevation) * 180) / Math.PI;
          if (Math.abs(elevationChange) > ELEVATION_CHANGE_DEG) look.push(`elevation moved ${elevationChange.toFixed(1)}° to stay within the joint limits`);
        } else {
          infeasible = newViolations;
          look.push(`no elevation reaches the goal within the joint limits (${newViolations.map((v) => `${v.joint} ${v.limit} by ${v.by.toFixed(1)}°`).join(", ")}); the goal is kept`);
        }
      }
    }
    forwardKinematics(target, pose, outS.fk);
    pointOf(outS.fk, arm.articulator.joint, arm.articulator.offset, art);
    const afterMm = mm(distance3(art, goal));
    if (ik.status === "unreachable") {
      status = "unreachable";
      look.push(`the goal is out of the new arm's reach by ${afterMm.toFixed(1)} mm`);
    } else if (afterMm > RETARGET_TOLERANCE_MM) look.push(`${afterMm.toFixed(2)} mm off its goal`);
    for (let i = 0; i < dofs.length; i++) k.angles[i] = pose.angles[dofs[i]];
    arm.target.set(goal);
    arm.elevation = ik.elevation;
    arm.wrist.set(ik.wrist);
    keyReports.set(k, { id: k.id, time: k.time, track: k.track as "leftArm" | "rightArm", goal: goalKind, anchor: anchorName, beforeMm, afterMm, status, elevationChange, infeasible, look });
  }

  // 3. Measure: contacts at every active frame, segments against the carried source path.
  const trS = sampler(transferred);
  const duration = animationDuration(out);
  const frames = Math.ceil(duration * fps - 1e-9) + 1;
  const contactReports: RetargetContactReport[] = [];
  const segmentReports: RetargetSegmentReport[] = [];
  const worstActive = new Map<Key, { worst: number; frames: number }>();
  const segmentWorst = new Map<Key, { before: number; after: number; frames: number }>();
  const times: number[] = [];
  for (let f = 0; f < frames; f++) times.push(Math.min(f / fps, duration));
  for (const k of armKeys) times.push(k.time);
  times.sort((a, b) => a - b);
  const p = vec3(), q = vec3(), carried = vec3(), carried2 = vec3();
  for (const time of times) {
    at(outS, time);
    let sourced = false, tr = false;
    for (const track of ["leftArm", "rightArm"] as const) {
      const keys = out.tracks[track].keys;
      const active = activeContactKey(keys, time);
      if (active) {
        const c = active.arm!.contact!;
        contactTarget(target, outS.pose, outS.fk, c, active.arm!.articulator, p);
        pointOf(outS.fk, active.arm!.articulator.joint, active.arm!.articulator.offset, q);
        const e = worstActive.get(active) ?? { worst: 0, frames: 0 };
        e.worst = Math.max(e.worst, mm(distance3(p, q)));
        e.frames++;
        worstActive.set(active, e);
      }
      const i = keyIndexAt(keys, time);
      if (i < 0 || i >= keys.length - 1 || time <= keys[i].time) continue;
      const a = keys[i], b = keys[i + 1];
      const anchorA = anchors.get(a) ?? contactAnchors.get(a), anchorB = anchors.get(b) ?? contactAnchors.get(b);
      if (!anchorA || !anchorB || unsolvable.has(a) || unsolvable.has(b)) continue;
      if (!sourced) {
        at(srcS, time);
        sourced = true;
      }
      if (!tr) {
        at(trS, time);
        tr = true;
      }
      const sa = sourceOf.get(a)!.arm!;
      pointOf(srcS.fk, sa.articulator.joint, sa.articulator.offset, p);
      const s = (time - a.time) / (b.time - a.time);
      carryRelative(anchorA, srcS.fk, outS.fk, p, scale, carried);
      carryRelative(anchorB, srcS.fk, outS.fk, p, scale, carried2);
      for (let c = 0; c < 3; c++) carried[c] = (1 - s) * carried[c] + s * carried2[c];
      const artA = a.arm!.articulator;
      pointOf(outS.fk, artA.joint, artA.offset, q);
      const after = mm(distance3(q, carried));
      // The joint-space copy, against the same carried path (its torso is the same).
      carryRelative(anchorA, srcS.fk, trS.fk, p, scale, carried);
      carryRelative(anchorB, srcS.fk, trS.fk, p, scale, carried2);
      for (let c = 0; c < 3; c++) carried[c] = (1 - s) * carried[c] + s * carried2[c];
      pointOf(trS.fk, artA.joint, artA.offset, q);
      const before = mm(distance3(q, carried));
      const e = segmentWorst.get(a) ?? { before: 0, after: 0, frames: 0 };
      e.before = Math.max(e.before, before);
      e.after = Math.max(e.after, after);
      e.frames++;
      segmentWorst.set(a, e);
    }
  }
  for (const track of ["leftArm", "rightArm"] as const) {
    const keys = out.tracks[track].keys;
    keys.forEach((k, i) => {
      const r = keyReports.get(k)!;
      if (k.arm!.contact) {
        const w = worstActive.get(k) ?? { worst: r.afterMm, frames: 0 };
        contactReports.push({ key: k.id, time: k.time, track, contact: contactName(target, k.arm!.contact), beforeMm: r.beforeMm, afterMm: r.afterMm, worstActiveMm: w.worst, activeFrames: w.frames });
        if (w.worst > RETARGET_TOLERANCE_MM) (r.look as string[]).push(`the contact is ${w.worst.toFixed(2)} mm off at a frame where it is active`);
      }
      if (i + 1 < keys.length) {
        const seg = segmentWorst.get(k);
        if (seg) {
          segmentReports.push({ track, from: k.id, to: keys[i + 1].id, mode: k.interpolation.mode, beforeMm: seg.before, afterMm: seg.after, frames: seg.frames });
          if (k.interpolation.mode === "path" && seg.after > PATH_TOLERANCE_MM) (r.look as string[]).push(`the path to ${keys[i + 1].id} departs ${seg.after.toFixed(1)} mm from the source's shape`);
        }
      }
    });
  }
  for (const m of missing) {
    if (m.key === undefined) continue;
    const k = armKeys.find((x) => x.id === m.key);
    const r = k && keyReports.get(k);
    if (r && !r.look.some((l) => l.startsWith("missing"))) (r.look as string[]).push(`missing on the new model: ${m.name} (${m.action})`);
  }
  const keys = armKeys.map((k) => keyReports.get(k)!);
  const worstMm = Math.max(0, ...keys.filter((r) => r.goal !== "none").map((r) => r.afterMm), ...contactReports.map((c) => c.worstActiveMm));
  const report: RetargetReport = {
    keys,
    contacts: contactReports,
    segments: segmentReports,
    missing,
    needsLook: keys.filter((r) => r.look.length > 0).map((r) => r.id),
    scale,
    worstMm,
  };
  return { animation: out, report };
}

/** Wrist offsets tried when the keyed wrist cannot reach, degrees [twist, flexion, deviation], nearest first. */
const WRIST_TRIES: readonly (readonly [number, number, number])[] = (() => {
  const out: [number, number, number][] = [];
  for (let t = -40; t <= 40; t += 5) for (let f = -40; f <= 40; f += 5) for (let d = -20; d <= 20; d += 5) if (t || f || d) out.push([t, f, d]);
  const size = (v: readonly number[]) => Math.max(Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2])) + 1e-3 * (Math.abs(v[0]) + Math.abs(v[1]) + Math.abs(v[2]));
  return out.sort((a, b) => size(a) - size(b));
})();

/**
 * Solves again with the wrist moved from `wrist` by the smallest offset (largest angle first,
 * within the wrist's ranges) that reaches `ik.target`; returns that largest angle in degrees, or 0
 * if none reaches (the pose and `ik` are then the plain solve's).
 */
function reachWithWrist(model: BodyModel, chain: ReturnType<typeof createArmChain>, pose: Pose, seed: Pose, fk: FkData, ik: ReturnType<typeof createArmIk>, wrist: ReadonlyVec3): number {
  const dofs = model.joints[chain.wrist].dofs;
  const deg = Math.PI / 180;
  for (const d of WRIST_TRIES) {
    let inRange = true;
    for (let c = 0; c < 3; c++) {
      const w = wrist[c] + d[c] * deg;
      if (w < dofs[c].min || w > dofs[c].max) inRange = false;
      ik.wrist[c] = w;
    }
    if (!inRange) continue;
    copyPose(pose, seed);
    solveArm(model, chain, pose, fk, ik);
    if (ik.status === "ok") return Math.max(Math.abs(d[0]), Math.abs(d[1]), Math.abs(d[2]));
  }
  ik.wrist.set(wrist);
  copyPose(pose, seed);
  solveArm(model, chain, pose, fk, ik);
  return 0;
}

/** A deep copy of an animation (same model). */
export function cloneAnimation(a: Animation): Animation {
  const out = createAnimation(a.model);
  out.nextKeyNumber = a.nextKeyNumber;
  for (const name of trackNames as readonly TrackName[]) {
    for (const k of a.tracks[name].keys) {
      const arm = k.arm && { ...k.arm, target: k.arm.target.slice(), wrist: k.arm.wrist.slice() };
      const c = createKey(k.id, k.time, k.track, k.angles.length, arm);
      c.angles.set(k.angles);
      if (k.root && c.root) {
        c.root.position.set(k.root.position);
        c.root.rotation.set(k.root.rotation);
      }
      copyInterpolation(c.interpolation, k.interpolation);
      insertKey(out, c);
    }
  }
  return out;
}

