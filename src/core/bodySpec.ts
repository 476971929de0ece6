/**
 * A body model as data: what `buildBodyModel` turns into a `BodyModel`. The default figure's
 * spec is `defaultBodySpec` (defaultProportions.ts); an avatar's is made by `avatarBodySpec`
 * (avatarModel.ts) from the avatar's measured skeleton.
 */
import type { RotationKind } from "./bodyModel.ts";
import type { BoneName } from "./boneNames.ts";
import type { ReadonlyVec3 } from "./math/vec3.ts";

export interface DofSpec {
  readonly name: string;
  /** Axis in the joint's frame (normalised by the builder). */
  readonly axis: ReadonlyVec3;
  /** Range in radians. */
  readonly min: number;
  readonly max: number;
}

export interface JointSpec {
  readonly name: BoneName;
  readonly parent: BoneName | null;
  /** Rest offset from the parent joint in the parent's frame (the root: its rest world position). */
  readonly offset: ReadonlyVec3;
  readonly dofs: readonly DofSpec[];
  readonly rotation?: RotationKind;
}

/** A landmark given by its position in the world at rest (the zero pose), or in its joint's frame. */
export type LandmarkSpec = { readonly name: string; readonly joint: BoneName } & ({ readonly restWorld: ReadonlyVec3 } | { readonly local: ReadonlyVec3 });

export interface BodySpec {
  /** Standing height in metres. */
  readonly stature: number;
  /** Parents before children. With `mirror`, only the centre and right side (the left is their mirror image). */
  readonly joints: readonly JointSpec[];
  /** With `mirror`, only centre and right-side landmarks (each right one is followed by its mirror). */
  readonly landmarks: readonly LandmarkSpec[];
  /** Segment lengths in metres (the right arm's), for display and reach figures. */
  readonly lengths: { readonly upperArm: number; readonly forearm: number; readonly hand: number };
  /**
   * true: the left side is built as the mirror image of the right (the default figure);
   * false: `joints` and `landmarks` list both sides (an avatar, which need not be symmetric),
   * ordered centre, right, left, with left axes the mirror of the right's.
   */
  readonly mirror: boolean;
}
