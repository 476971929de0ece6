/**
 * BVH import: any humanoid BVH retargeted onto the model, as a clip of poses.
 *
 * 1. Joints are mapped by name and structure (`mapSkeleton`, skeletonMapping.ts: the hand above
 *    the fingers, the arm chain counted up from it, the spine between hips and the arm branch);
 *    each mapped bone reports the rule that placed it. Source joints that map to nothing are
 *    kept in the chain: their rotations pass on to the next mapped joint. Model joints that
 *    nothing maps to stay at rest.
 * 2. Rest-pose alignment. Both rest poses have every frame aligned with the world, but the
 *    bones may point elsewhere (an A-pose, a different finger spread). For each mapped bone b,
 *    parent-first, the correction A_b turns the model's rest bone direction onto the source's:
 *    A_b = swing(A_p·d_model → d_source)·A_p, with A_p the parent's correction, so a hand
 *    already turned by its arm's correction needs none of its own. Then the model's world
 *    rotation is W_b = W_source·A_b: the model's bone points where the source's points, and
 *    rotations carry over as rotations relative to rest. The elbows' corrections are then
 *    turned about the arm so the model's hinge lies on the file's, found from the motion
 *    (`fitHinges`, hingeAlignment.ts).
 * 3. Each local rotation W_parent⁻¹·W_b becomes angles by `jointAngles`; where the model has fewer
 *    DOFs than the source (the elbow is a hinge) that is a projection, and the children are
 *    solved against the parent as realised, so what one joint cannot make the next one can (an
 *    elbow's twist goes to the wrist's). `maxProjection` reports the largest angle projected away.
 * 4. Lengths: the file's unit is found from the ratio of the model's bone lengths to the
 *    source's over the mapped bones (or given as `scale`); the root position is scaled by it.
 */
import {
  type BodyModel,
  type BoneName,
  type Pose,
  boneNames,
  createPose,
  jointRotation,
  multiplyConjQuat,
  multiplyQuat,
  quat,
  vec3,
} from "../../core/index.ts";
import { jointAngles } from "../../core/jointAngles.ts";
import { bvhFrameWorld } from "./bvhFrame.ts";
import type { BvhDocument } from "./bvhParse.ts";
import { type HingeFit, fitHinges, hingeTargets } from "./hingeAlignment.ts";
import type { MotionClip } from "./motionClip.ts";
import { type OtherRest, lengthRatio, restCorrections } from "./restAlignment.ts";
import { FieldError } from "../../core/fieldError.ts";
import { type BoneMapping, mapSkeleton } from "./skeletonMapping.ts";

export interface BvhImportOptions {
  /** Metres per unit of the file; by default estimated from the bone lengths. */
  readonly scale?: number;
}

export interface BvhImportResult {
  readonly clip: MotionClip;
  /** Model bone → the source joint that drives it. */
  readonly mapping: Readonly<Partial<Record<BoneName, string>>>;
  /** Model bones nothing drives (left at rest). */
  readonly missing: readonly BoneName[];
  /** Source joints that drive nothing (their rotation passes on to their mapped children). */
  readonly ignored: readonly string[];
  /** Metres per unit of the file. */
  readonly scale: number;
  /** Largest angle (radians) a joint could not make and was projected away, over all frames. */
  readonly maxProjection: number;
  /** Per mapped bone: the source joint, the joint whose rotation drives it, the rule and why. */
  readonly rules: Readonly<Partial<Record<BoneName, BoneMapping>>>;
  /** Why each ignored joint drives nothing. */
  readonly ignoredWhy: Readonly<Record<string, string>>;
  /** The elbow hinge fits (see hingeAlignment.ts). */
  readonly hinges: readonly HingeFit[];
  /**
   * Where the file could not be matched: the joints whose worst projection over the frames is
   * above `PROJECTION_REPORT_DEGREES`, worst first, in degrees, with the frame.
   */
  readonly projections: readonly { readonly bone: BoneName; readonly joint: string; readonly degrees: number; readonly frame: number }[];
}

/** Projections below this (degrees) are not listed in `projections`. */
export const PROJECTION_REPORT_DEGREES = 0.1;

export function importBvh(model: BodyModel, doc: BvhDocument, options: BvhImportOptions = {}): BvhImportResult {
  const src = doc.joints;
  const nModel = model.joints.length;

  // 1. Mapping by name and structure.
  const map = mapSkeleton(model, src);
  const srcOf = map.positionOf, rotOf = map.rotationOf;
  const ignored = map.ignored.map((i) => i.joint);

  // Rest world positions of the source (world-aligned frames: offsets add up).
  const srcRest = src.map(() => vec3());
  src.forEach((j, s) => {
    const p = j.parent < 0 ? vec3() : srcRest[j.parent];
    srcRest[s].set([p[0] + j.offset[0], p[1] + j.offset[1], p[2] + j.offset[2]]);
  });
  const other: OtherRest = {
    joint: (b) => (srcOf[b] < 0 ? null : srcRest[srcOf[b]]),
    tip: (b) => (srcOf[b] < 0 ? null : src[srcOf[b]].endSite),
  };
  const scale = options.scale ?? lengthRatio(model, other);
  if (!(scale > 0 && Number.isFinite(scale))) throw new FieldError("scale", `expected a positive number of metres per unit, got ${String(scale)}`);
  let correction = restCorrections(model, other);
  const hinges = fitHinges(model, doc, map, srcRest, correction);
  if (hinges.some((h) => h.fromMotion)) correction = restCorrections(model, { ...other, hinge: hingeTargets(model, hinges) });

  // 3. Frames.
  const srcWorld = src.map(() => quat());
  const srcPos = src.map(() => vec3());
  const local = quat(), wanted = quat();
  const realised = model.joints.map(() => quat());
  const frames: Pose[] = [];
  let maxProjection = 0;
  const worst = new Float64Array(nModel), worstFrame = new Int32Array(nModel);
  for (let f = 0; f < doc.frameCount; f++) {
    bvhFrameWorld(doc, f, srcWorld, srcPos);

    const pose = createPose(model);
    const hips = srcOf[0];
    multiplyQuat(pose.rootRotation, srcWorld[rotOf[0]], correction[0]);
    pose.rootPosition.set([srcPos[hips][0] * scale, srcPos[hips][1] * scale, srcPos[hips][2] * scale]);
    realised[0].set(pose.rootRotation);
    for (let b = 1; b < nModel; b++) {
      const joint = model.joints[b];
      const parent = realised[joint.parent];
      if (srcOf[b] < 0) {
        realised[b].set(parent);
        continue;
      }
      multiplyQuat(wanted, srcWorld[rotOf[b]], correction[b]);
      multiplyConjQuat(local, parent, wanted);
      const projection = jointAngles(pose.angles, joint, local);
      maxProjection = Math.max(maxProjection, projection);
      if (projection > worst[b]) {
        worst[b] = projection;
        worstFrame[b] = f;
      }
      jointRotation(local, joint, pose.angles);
      multiplyQuat(realised[b], parent, local);
    }
    frames.push(pose);
  }

  const mapping: Partial<Record<BoneName, string>> = {};
  const missing: BoneName[] = [];
  boneNames.forEach((name) => {
    const s = srcOf[model.jointIndex[name]];
    if (s >= 0) mapping[name] = src[s].name;
    else missing.push(name);
  });
  const projections = model.joints
    .filter((j) => (worst[j.index] * 180) / Math.PI > PROJECTION_REPORT_DEGREES)
    .map((j) => ({ bone: j.name, joint: src[srcOf[j.index]].name, degrees: (worst[j.index] * 180) / Math.PI, frame: worstFrame[j.index] }))
    .sort((a, b) => b.degrees - a.degrees);
  const ignoredWhy = Object.fromEntries(map.ignored.map((i) => [i.joint, i.why]));
  return { clip: { fps: frameRate(doc.frameTime), frames }, mapping, missing, ignored, scale, maxProjection, rules: map.bones, ignoredWhy, hinges, projections };
}

/**
 * Frames per second from a frame time, snapped to a whole number when it is one to rounding,
 * else kept to 3 decimals as files state the broadcast rates: Frame Time 0.0333667 is 29.97 fps
 * (not 29.970000029970002), 0.0166833 is 59.94, 0.0417083 is 23.976.
 */
export function frameRate(frameTime: number): number {
  const fps = 1 / frameTime;
  const whole = Math.round(fps);
  return Math.abs(fps - whole) < 1e-4 * fps ? whole : Math.round(fps * 1000) / 1000;
}
