/**
 * Rest alignment that keeps the elbow hinge on the source's hinge.
 *
 * A bone's rest direction fixes its correction A_b up to a twist about the bone; rest alignment
 * (`restCorrections`) takes the twist its parent's correction implies. That is right for a rest
 * made by swinging bones, and wrong where the file's rest is not: a CMU spine that leans back
 * 5.4° at rest would tilt the arms' corrections by 5.4° about the arm, so the model's elbow hinge
 * no longer lies on the file's and part of every elbow bend is projected away (3.3° at the
 * forearm).
 *
 * The file says where its hinge is through its motion: the elbow's local rotations
 * W_upper⁻¹·W_lower turn about one axis h (in the upper arm's rest frame, which BVH aligns with
 * the world). h is the principal axis of their rotation vectors (the part along the forearm, a
 * twist the wrist takes, left out). When the motion bends the elbow enough (RMS ≥ 3°) and about
 * one axis (≤ 10 % of the squared rotation off it), rest alignment is run again with the
 * upper-arm and forearm corrections turned about their source bones until they carry the model's
 * hinge axis m onto h (`hingeTargets`; the hand and fingers below inherit the turn): then
 * A_upper⁻¹·R(h, θ)·A_lower is a rotation about m, which the hinge makes exactly. Otherwise the
 * rest alignment stays and the report says so. The sign of h is the one nearer the current
 * alignment, so no correction turns by more than 90°.
 */
import {
  type BodyModel,
  type BoneName,
  type Quat,
  type ReadonlyVec3,
  dot3,
  length3,
  multiplyConjQuat,
  normalize3,
  quat,
  rotateVec3,
  scale3,
  sub3,
  toRotationVector,
  vec3,
} from "../../core/index.ts";
import { bvhFrameWorld } from "./bvhFrame.ts";
import type { BvhDocument } from "./bvhParse.ts";
import { turnOnto } from "./restAlignment.ts";
import type { SkeletonMapping } from "./skeletonMapping.ts";

export interface HingeFit {
  /** The hinge joint (`leftLowerArm`, `rightLowerArm`). */
  readonly bone: BoneName;
  /** Whether the motion fixed the hinge axis; false keeps the rest alignment. */
  readonly fromMotion: boolean;
  /** Degrees the forearm correction was turned about the forearm (0 if not from motion). */
  readonly turnDegrees: number;
  /** RMS elbow rotation over the sampled frames, degrees. */
  readonly rmsDegrees: number;
  /** Share of the squared rotation off the fitted axis (0 for a perfect hinge). */
  readonly spread: number;
  /** The upper arm above it, turned with it. */
  readonly upper: BoneName;
  /** The fitted hinge axis in the file's rest frame, or null. */
  readonly onto: ReadonlyVec3 | null;
}

/** At most this many frames are sampled for the fit (evenly spread). */
export const HINGE_SAMPLE_FRAMES = 2000;
const MIN_RMS = (3 * Math.PI) / 180;
const MAX_SPREAD = 0.1;

export function fitHinges(model: BodyModel, doc: BvhDocument, mapping: SkeletonMapping, srcRest: readonly ReadonlyVec3[], correction: Quat[]): HingeFit[] {
  const sides = (["left", "right"] as const).flatMap((side) => {
    const u = model.jointIndex[`${side}UpperArm`], l = model.jointIndex[`${side}LowerArm`], h = model.jointIndex[`${side}Hand`];
    const [pu, pl, ph] = [u, l, h].map((b) => mapping.positionOf[b]);
    if (pu < 0 || pl < 0 || ph < 0) return [];
    const dUpper = normalize3(vec3(), sub3(vec3(), srcRest[pl], srcRest[pu]));
    const dLower = normalize3(vec3(), sub3(vec3(), srcRest[ph], srcRest[pl]));
    if (!(length3(dUpper) > 0.5 && length3(dLower) > 0.5)) return [];
    return [{ side, u, l, ru: mapping.rotationOf[u], rl: mapping.rotationOf[l], dUpper, dLower, m: new Float64Array(9) }];
  });
  if (sides.length === 0) return [];

  const world = doc.joints.map(() => quat());
  const position = doc.joints.map(() => vec3());
  const local = quat(), v = vec3();
  const stride = Math.max(1, Math.ceil(doc.frameCount / HINGE_SAMPLE_FRAMES));
  let count = 0;
  for (let f = 0; f < doc.frameCount; f += stride) {
    bvhFrameWorld(doc, f, world, position);
    count++;
    for (const s of sides) {
      multiplyConjQuat(local, world[s.ru], world[s.rl]);
      toRotationVector(v, local);
      sub3(v, v, scale3(_along, s.dLower, dot3(v, s.dLower)));
      for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) s.m[3 * i + j] += v[i] * v[j];
    }
  }

  return sides.map((s) => {
    const bone = model.joints[s.l].name;
    const hingeAxis = model.joints[s.l].dofs[0].axis;
    const x = rotateVec3(vec3(), correction[s.l], hingeAxis);
    const y = vec3();
    for (let k = 0; k < 50; k++) {
      for (let i = 0; i < 3; i++) y[i] = s.m[3 * i] * x[0] + s.m[3 * i + 1] * x[1] + s.m[3 * i + 2] * x[2];
      if (!(length3(y) > 1e-300)) break;
      normalize3(x, y);
    }
    const trace = s.m[0] + s.m[4] + s.m[8];
    let lambda = 0;
    for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) lambda += x[i] * s.m[3 * i + j] * x[j];
    const rms = Math.sqrt(Math.max(0, lambda) / count);
    const spread = trace > 0 ? Math.max(0, 1 - lambda / trace) : 1;
    const report = { bone, upper: model.joints[s.u].name, rmsDegrees: (rms * 180) / Math.PI, spread };
    if (!(rms >= MIN_RMS && spread <= MAX_SPREAD)) return { ...report, fromMotion: false, turnDegrees: 0, onto: null };
    const turn = turnOnto(quat(), rotateVec3(vec3(), correction[s.l], hingeAxis), s.dLower, x);
    return { ...report, fromMotion: true, turnDegrees: (turn * 180) / Math.PI, onto: [x[0], x[1], x[2]] };
  });
}

/** The `hinge` of an `OtherRest` from the fits: the elbow's axis onto the fitted one, for the forearm and the upper arm. */
export function hingeTargets(model: BodyModel, fits: readonly HingeFit[]): (b: number) => { axis: ReadonlyVec3; onto: ReadonlyVec3 } | null {
  const byJoint = new Map<number, { axis: ReadonlyVec3; onto: ReadonlyVec3 }>();
  for (const fit of fits) {
    if (!fit.onto) continue;
    const l = model.jointIndex[fit.bone];
    const target = { axis: model.joints[l].dofs[0].axis, onto: fit.onto };
    byJoint.set(l, target);
    byJoint.set(model.jointIndex[fit.upper], target);
  }
  return (b) => byJoint.get(b) ?? null;
}

const _along = vec3();
