/**
 * BVH import: any humanoid BVH retargeted onto the model, as a clip of poses.
 *
 * 1. Joints are mapped by name (`boneForBvhName`: this exporter's names, the VRM names, Mixamo,
 *    CMU, Unreal, 3ds Max Biped); the source root stands for the hips if nothing is named so.
 *    Source joints that map to nothing are kept in the chain: their rotations pass on to the
 *    next mapped joint. Model joints that nothing maps to stay at rest.
 * 2. Rest-pose alignment. Both rest poses have every frame aligned with the world, but the
 *    bones may point elsewhere (an A-pose, a different finger spread). For each mapped bone b,
 *    parent-first, the correction A_b turns the model's rest bone direction onto the source's:
 *    A_b = swing(A_p·d_model → d_source)·A_p, with A_p the parent's correction, so a hand
 *    already turned by its arm's correction needs none of its own. Then the model's world
 *    rotation is W_b = W_source·A_b: the model's bone points where the source's points, and
 *    rotations carry over as rotations relative to rest.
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
  add3,
  axisAngleQuat,
  boneNames,
  createPose,
  jointRotation,
  multiplyConjQuat,
  multiplyQuat,
  quat,
  rotateVec3,
  vec3,
} from "../../core/index.ts";
import { jointAngles } from "../../core/jointAngles.ts";
import { boneForBvhName } from "./bvhNames.ts";
import type { BvhDocument } from "./bvhParse.ts";
import type { MotionClip } from "./motionClip.ts";
import { type OtherRest, lengthRatio, restCorrections } from "./restAlignment.ts";
import { FieldError } from "../../core/fieldError.ts";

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
}

function isAncestor(parents: ArrayLike<number>, ancestor: number, j: number): boolean {
  for (let k = parents[j]; k >= 0; k = parents[k]) if (k === ancestor) return true;
  return false;
}

const AXIS_INDEX = { X: 0, Y: 1, Z: 2 } as const;
const AXES = { X: vec3(1, 0, 0), Y: vec3(0, 1, 0), Z: vec3(0, 0, 1) } as const;

export function importBvh(model: BodyModel, doc: BvhDocument, options: BvhImportOptions = {}): BvhImportResult {
  const src = doc.joints;
  const nModel = model.joints.length;
  const modelParents = model.joints.map((j) => j.parent);
  const srcParents = src.map((j) => j.parent);

  // 1. Mapping: first joint of a name wins, and it must sit below the joint its model parent maps to.
  const srcOf = new Int32Array(nModel).fill(-1);
  const ignored: string[] = [];
  src.forEach((joint, s) => {
    const bone = boneForBvhName(joint.name);
    const b = bone === undefined ? -1 : model.jointIndex[bone];
    let ok = b >= 0 && srcOf[b] < 0;
    for (let a = ok ? modelParents[b] : -1; ok && a >= 0; a = modelParents[a]) {
      if (srcOf[a] >= 0) {
        ok = isAncestor(srcParents, srcOf[a], s);
        break;
      }
    }
    if (ok) srcOf[b] = s;
    else ignored.push(joint.name);
  });
  if (srcOf[0] < 0) {
    const r = ignored.indexOf(src[0].name);
    if (r >= 0) ignored.splice(r, 1);
    srcOf[0] = 0;
  }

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
  const correction = restCorrections(model, other);

  // 3. Frames.
  const srcWorld = src.map(() => quat());
  const srcPos = src.map(() => vec3());
  const local = quat(), step = quat(), wanted = quat();
  const translation = vec3();
  const realised = model.joints.map(() => quat());
  const frames: Pose[] = [];
  let maxProjection = 0;
  for (let f = 0; f < doc.frameCount; f++) {
    const row = f * doc.channelCount;
    src.forEach((joint, s) => {
      local.set([0, 0, 0, 1]);
      translation.set(joint.offset);
      joint.channels.forEach((c, k) => {
        const v = doc.values[row + joint.channelOffset + k];
        if (c.endsWith("position")) translation[AXIS_INDEX[c[0] as "X" | "Y" | "Z"]] += v;
        else multiplyQuat(local, local, axisAngleQuat(step, AXES[c[0] as "X" | "Y" | "Z"], (v * Math.PI) / 180));
      });
      if (joint.parent < 0) {
        srcWorld[s].set(local);
        srcPos[s].set(translation);
      } else {
        multiplyQuat(srcWorld[s], srcWorld[joint.parent], local);
        rotateVec3(translation, srcWorld[joint.parent], translation);
        add3(srcPos[s], srcPos[joint.parent], translation);
      }
    });

    const pose = createPose(model);
    const hips = srcOf[0];
    multiplyQuat(pose.rootRotation, srcWorld[hips], correction[0]);
    pose.rootPosition.set([srcPos[hips][0] * scale, srcPos[hips][1] * scale, srcPos[hips][2] * scale]);
    realised[0].set(pose.rootRotation);
    for (let b = 1; b < nModel; b++) {
      const joint = model.joints[b];
      const parent = realised[joint.parent];
      if (srcOf[b] < 0) {
        realised[b].set(parent);
        continue;
      }
      multiplyQuat(wanted, srcWorld[srcOf[b]], correction[b]);
      multiplyConjQuat(local, parent, wanted);
      maxProjection = Math.max(maxProjection, jointAngles(pose.angles, joint, local));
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
  return { clip: { fps: frameRate(doc.frameTime), frames }, mapping, missing, ignored, scale, maxProjection };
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
