/**
 * The static model of the upper body: the joint tree (parent-first), rest offsets, degrees of
 * freedom with their axes and anatomical ranges, and the landmarks that signs and contacts use.
 * Nothing here changes with the pose; per-pose data lives in `Pose` and `FkData`. A model is data
 * (a `BodySpec`: `defaultProportions.ts` for the default figure, `avatarModel.ts` for an avatar)
 * plus the generic builder (`bodyModelBuilder.ts`).
 *
 * Conventions (three.js / glTF): world Y up, metres, the figure faces +Z, its left is +X.
 * The rest pose is a T-pose with every joint frame aligned with the world axes, so a joint's
 * rotation is its rotation relative to rest and world_j = world_parent · T(offset_j) · R(q_j).
 * Angles are radians in the library and degrees in JSON documents.
 */
import type { BoneName, Side } from "./boneNames.ts";
import { buildBodyModel } from "./bodyModelBuilder.ts";
import { DEFAULT_STATURE, defaultBodySpec } from "./defaultProportions.ts";
import type { Vec3 } from "./math/vec3.ts";

/** One rotational degree of freedom: a rotation by its angle about a fixed axis of the joint's frame. */
export interface DofDef {
  readonly name: string;
  /** Unit axis in the joint's local frame; positive angles turn by the right-hand rule about it. */
  readonly axis: Vec3;
  /** Anatomical range in radians. */
  readonly min: number;
  readonly max: number;
}

/**
 * How a joint's angles make its rotation:
 * - `euler`: the product of the DOF rotations in their listed order, q = R(d0)·R(d1)·R(d2);
 * - `swingTwist` (the shoulder): d0 and d1 are the components of a swing rotation vector about
 *   their axes, d2 is a twist about its axis (the bone's long axis); q = swing · twist. Its only
 *   singularity is a swing of 180°, which for the T-pose reference means the upper arm pointing
 *   straight through the chest — a place the arm cannot go. Euler angles would put a gimbal lock
 *   at 90° from rest, where arms go all the time.
 */
export type RotationKind = "euler" | "swingTwist";

export type JointSide = Side | "center";

export interface JointDef {
  readonly index: number;
  readonly name: BoneName;
  /** Index of the parent joint, −1 for the root (hips). Parents always come before children. */
  readonly parent: number;
  /** Rest offset from the parent joint, in the parent's frame (for the root: its rest world position). */
  readonly offset: Vec3;
  readonly dofs: readonly DofDef[];
  readonly rotation: RotationKind;
  /** Index of this joint's first angle in `Pose.angles`. */
  readonly dofOffset: number;
  readonly side: JointSide;
  /** Index of the mirror-image joint (itself for centre joints). */
  readonly mirror: number;
}

export interface LandmarkDef {
  readonly index: number;
  readonly name: string;
  readonly joint: number;
  /** Offset in the joint's local frame. */
  readonly offset: Vec3;
  readonly side: JointSide;
  /** Index of the mirror-image landmark (itself for centre ones). */
  readonly mirror: number;
}

export interface BodyModel {
  readonly stature: number;
  readonly joints: readonly JointDef[];
  readonly landmarks: readonly LandmarkDef[];
  readonly dofCount: number;
  readonly jointIndex: Readonly<Record<BoneName, number>>;
  readonly landmarkIndex: ReadonlyMap<string, number>;
  /** For mirroring a pose: angle i of the mirrored pose = sign[i] · angle[index[i]]. */
  readonly dofMirrorIndex: Int32Array;
  readonly dofMirrorSign: Float64Array;
  /** Segment lengths in metres, for display and reach figures. */
  readonly lengths: { readonly upperArm: number; readonly forearm: number; readonly hand: number };
}

export interface BodyModelOptions {
  /** Standing height in metres; every length scales with it. Default 1.75. */
  readonly stature?: number;
}

export { DEFAULT_STATURE } from "./defaultProportions.ts";

/** The default figure: `defaultBodySpec(stature)` (defaultProportions.ts) built by `buildBodyModel`. */
export function createBodyModel(options: BodyModelOptions = {}): BodyModel {
  const stature = options.stature ?? DEFAULT_STATURE;
  if (!Number.isFinite(stature) || stature < 0.5 || stature > 2.5) {
    throw new RangeError(`stature: expected metres between 0.5 and 2.5, got ${String(stature)}`);
  }
  return buildBodyModel(defaultBodySpec(stature));
}

/** Names of a hand's landmarks (fingertips, pads, knuckles, thumb tip and pad, palm, back). */
export function handLandmarkNames(model: BodyModel, side: Side): string[] {
  return model.landmarks.filter((l) => l.side === side && isInHand(model, side, l.joint)).map((l) => l.name);
}

/** Whether joint `j` is the hand of `side` or one of its finger joints. */
export function isInHand(model: BodyModel, side: Side, j: number): boolean {
  const hand = model.jointIndex[side === "left" ? "leftHand" : "rightHand"];
  for (let k = j; k >= 0; k = model.joints[k].parent) if (k === hand) return true;
  return false;
}

