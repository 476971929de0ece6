/**
 * An avatar's collision capsules fitted to its mesh: the vertices `measureAvatar` grouped by the
 * bone that moves them most, placed in the joints' frames at the avatar's rest (FK of
 * `restPose`), and `fitCapsules` on the landmark-built capsules (its criterion: the least
 * overshoot covering 95 % of the counted vertices). Every part is fitted: the torso's four
 * capsules, the head (with an added `face` capsule) and the palms (two capsules added beside each)
 * shaped to the mesh, the neck, arms and finger bones by radius.
 */
import { type AvatarModel, type AvatarSkeleton, type BoneName, createFkData, forwardKinematics } from "../../core/index.ts";
import { type CapsulesFit, type FitCapsulesOptions, createCollisionModel, fitCapsules } from "../../core/collision/index.ts";

export const AVATAR_FIT_PARTS = ["torso", "neck", "head", "upperArm", "forearm", "hand", "finger"] as const;
/** What session 3 fitted (radii only, no torso or fingers): the "before" of docs/collision.md. */
export const RADIUS_ONLY_FIT = { parts: ["neck", "head", "upperArm", "forearm", "hand"], shapes: false } as const;

export function avatarCollisionFit(avatar: AvatarModel, skeleton: AvatarSkeleton, options: FitCapsulesOptions = {}): CapsulesFit {
  const model = avatar.model;
  const fk = forwardKinematics(model, avatar.restPose, createFkData(model));
  const vertices: (ArrayLike<number> | undefined)[] = model.joints.map(() => undefined);
  for (const [bone, pts] of Object.entries(skeleton.mesh ?? {}) as [BoneName, ArrayLike<number>][]) {
    const j = model.jointIndex[bone];
    if (j !== undefined) vertices[j] = pts;
  }
  return fitCapsules(createCollisionModel(model, null), fk, vertices, { parts: AVATAR_FIT_PARTS, ...options });
}
