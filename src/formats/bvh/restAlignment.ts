/**
 * Rest-pose alignment between the model and another humanoid skeleton (a BVH file's, a three.js
 * character's), from where the other skeleton's joints are at its rest.
 *
 * For each model bone b, parent-first, the correction A_b is the world rotation that turns the
 * model's T-pose bone into the other skeleton's rest bone:
 *   A_b = swing(A_p·d_model → d_other)·A_p,
 * with d the bone's rest direction (to its main child joint, or to its tip landmark at a leaf)
 * and A_p the parent's correction. Starting from the parent's correction means a hand already
 * turned by its arm's A-pose needs no swing of its own, and only what really differs is swung;
 * a bone whose direction the other skeleton does not give keeps its parent's correction.
 *
 * A direction fixes all but the twist about the bone. Where a second direction across the bone
 * is known in both skeletons — across the knuckles for a hand (palms down or palms in), from
 * collar to collar for the upper chest — the correction is also turned about the bone until the
 * two agree; elsewhere the twist is the minimal one, what a rest pose made by swinging bones has.
 */
import {
  type BodyModel,
  type BoneName,
  type Quat,
  type ReadonlyVec3,
  axisAngleQuat,
  copy3,
  cross3,
  distance3,
  dot3,
  length3,
  multiplyQuat,
  normalize3,
  quat,
  rotateVec3,
  scale3,
  sub3,
  swingQuat,
  vec3,
} from "../../core/index.ts";

/** What alignment needs of the other skeleton, all in one world frame at its rest. */
export interface OtherRest {
  /** Rest world position of the joint that drives model bone `b`, or null if none does. */
  joint(b: number): ReadonlyVec3 | null;
  /** Rest world direction from that joint to its end (a BVH End Site), or null if unknown. */
  tip(b: number): ReadonlyVec3 | null;
  /**
   * Optionally, for bone b, a hinge axis `axis` (in the model's rest frame) that the correction
   * must carry onto the other skeleton's hinge `onto` (world, at its rest): the twist about the
   * bone is then chosen for that instead of the parent's (see hingeAlignment.ts).
   */
  hinge?(b: number): { readonly axis: ReadonlyVec3; readonly onto: ReadonlyVec3 } | null;
}

/** The point a model bone points at: its main child joint, or a landmark at a leaf. */
export function directionTarget(model: BodyModel, b: number): { joint: number } | { landmark: number } | null {
  const name = model.joints[b].name;
  const lm = (n: string) => ({ landmark: model.landmarkIndex.get(n)! });
  if (name === "head") return lm("topOfHead");
  const distal = /^(left|right)(Thumb|Index|Middle|Ring|Little)Distal$/.exec(name);
  if (distal) return lm(`${distal[1]}${distal[2]}Tip`);
  const preferred: Partial<Record<string, BoneName>> = { upperChest: "neck", leftHand: "leftMiddleProximal", rightHand: "rightMiddleProximal" };
  const wanted = preferred[name];
  if (wanted !== undefined) return { joint: model.jointIndex[wanted] };
  const child = model.joints.find((j) => j.parent === b);
  return child ? { joint: child.index } : null;
}

/** Rest world positions of the model's joints (every rest rotation is identity). */
export function modelRestPositions(model: BodyModel): Float64Array[] {
  const out = model.joints.map(() => vec3());
  for (const j of model.joints) {
    const p = j.parent < 0 ? vec3() : out[j.parent];
    out[j.index].set([p[0] + j.offset[0], p[1] + j.offset[1], p[2] + j.offset[2]]);
  }
  return out;
}

/** The corrections A_b, one per model joint (identity where nothing is known). */
export function restCorrections(model: BodyModel, other: OtherRest): Quat[] {
  const rest = modelRestPositions(model);
  const correction: Quat[] = model.joints.map(() => quat());
  const dModel = vec3(), dOther = vec3(), swing = quat();
  for (const joint of model.joints) {
    const b = joint.index;
    const parentCorrection = joint.parent < 0 ? IDENTITY : correction[joint.parent];
    correction[b].set(parentCorrection);
    const from = other.joint(b);
    const target = directionTarget(model, b);
    if (from === null || target === null) continue;
    let to: ReadonlyVec3 | null;
    if ("joint" in target) {
      sub3(dModel, rest[target.joint], rest[b]);
      const end = other.joint(target.joint);
      // Without the joint, an End Site where it stands (a hand without fingers) gives the direction.
      const tip = end === null ? other.tip(b) : null;
      to = end !== null ? sub3(dOther, end, from) : tip !== null ? copy3(dOther, tip) : null;
    } else {
      dModel.set(model.landmarks[target.landmark].offset);
      to = other.tip(b);
      if (to !== null) dOther.set(to);
    }
    if (to === null || !(distance3(dModel, ORIGIN) > 1e-12) || !(distance3(dOther, ORIGIN) > 1e-12)) continue;
    normalize3(dModel, dModel);
    normalize3(dOther, dOther);
    rotateVec3(dModel, parentCorrection, dModel);
    if (swingQuat(swing, dModel, dOther)) multiplyQuat(correction[b], swing, parentCorrection);
    alignTwist(model, other, rest, b, dOther, correction[b]);
    const hinge = other.hinge?.(b);
    if (hinge) turnOnto(correction[b], hinge.axis, dOther, hinge.onto);
  }
  return correction;
}

/** Pairs of joints whose difference runs across bone `name` (first pair both skeletons have). */
function acrossPairs(name: BoneName): [BoneName, BoneName][] {
  const hand = /^(left|right)Hand$/.exec(name);
  if (hand) {
    const f = (finger: string) => `${hand[1]}${finger}Proximal` as BoneName;
    return [[f("Little"), f("Index")], [f("Ring"), f("Index")], [f("Little"), f("Middle")], [f("Middle"), f("Index")]];
  }
  return name === "upperChest" ? [["rightShoulder", "leftShoulder"]] : [];
}

const _across = vec3(), _otherAcross = vec3(), _along = vec3(), _twist = quat(), _cross = vec3();

/** Turns `correction` about the unit bone direction `axis` so that the bone's across-direction matches. */
function alignTwist(model: BodyModel, other: OtherRest, rest: Float64Array[], b: number, axis: ReadonlyVec3, correction: Quat): void {
  for (const [from, to] of acrossPairs(model.joints[b].name)) {
    const i = model.jointIndex[from], j = model.jointIndex[to];
    const p = other.joint(i), q = other.joint(j);
    if (p === null || q === null) continue;
    rotateVec3(_across, correction, sub3(_across, rest[j], rest[i]));
    sub3(_otherAcross, q, p);
    // Both across-directions made perpendicular to the bone; the turn is the angle between them.
    const u = sub3(_across, _across, scale3(_along, axis, dot3(_across, axis)));
    const w = sub3(_otherAcross, _otherAcross, scale3(_along, axis, dot3(_otherAcross, axis)));
    if (!(length3(u) > 1e-9 && length3(w) > 1e-9)) continue;
    const angle = Math.atan2(dot3(axis, cross3(_cross, u, w)), dot3(u, w));
    multiplyQuat(correction, axisAngleQuat(_twist, axis, angle), correction);
    return;
  }
}

const _a = vec3(), _w = vec3(), _c = vec3(), _turn = quat();

/**
 * Turns `correction` about the unit `bone` so that it carries `axis` onto ±`onto` (both taken
 * perpendicular to the bone; the sign nearer, so the turn is at most 90°). Returns the angle.
 */
export function turnOnto(correction: Quat, axis: ReadonlyVec3, bone: ReadonlyVec3, onto: ReadonlyVec3): number {
  rotateVec3(_a, correction, axis);
  sub3(_a, _a, scale3(_along, bone, dot3(_a, bone)));
  sub3(_w, onto, scale3(_along, bone, dot3(onto, bone)));
  if (!(length3(_a) > 1e-9 && length3(_w) > 1e-9)) return 0;
  if (dot3(_a, _w) < 0) scale3(_w, _w, -1);
  const angle = Math.atan2(dot3(bone, cross3(_c, _a, _w)), dot3(_a, _w));
  multiplyQuat(correction, axisAngleQuat(_turn, bone, angle), correction);
  return angle;
}

/**
 * Metres of the model per unit of the other skeleton: the ratio of the summed lengths of the
 * bones both have (from each driven bone to its nearest driven ancestor); 1 if there are none.
 */
export function lengthRatio(model: BodyModel, other: OtherRest): number {
  const rest = modelRestPositions(model);
  let modelLength = 0, otherLength = 0;
  for (const joint of model.joints) {
    const p = other.joint(joint.index);
    if (p === null) continue;
    let a = joint.parent;
    while (a >= 0 && other.joint(a) === null) a = model.joints[a].parent;
    if (a < 0) continue;
    modelLength += distance3(rest[joint.index], rest[a]);
    otherLength += distance3(p, other.joint(a)!);
  }
  return modelLength > 0 && otherLength > 0 ? modelLength / otherLength : 1;
}

const IDENTITY = quat();
const ORIGIN = vec3();
