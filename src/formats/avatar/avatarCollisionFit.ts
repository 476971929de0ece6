/**
 * An avatar's collision capsules fitted to its mesh: the vertices `measureAvatar` grouped by the
 * bone that moves them most, placed in the joints' frames at the avatar's rest (FK of
 * `restPose`), and `fitCapsules` on the landmark-built capsules. Fitted by default: the neck,
 * head, upper arms, forearms and palms. The finger capsules stay landmark-built, because the
 * fingertip contacts (`skinContact`) are taken on them; so do the torso's, because a horizontal
 * round capsule fitted alone to its slice of a flat torso (the slice's top and bottom edges far
 * from its axis) stands 100–180 mm out of the front and back (measured on the test avatars): the
 * torso needs a fit of the union of its four capsules, not done yet.
 */
import { type AvatarModel, type AvatarSkeleton, type BoneName, createFkData, forwardKinematics } from "../../core/index.ts";
import { type CapsulesFit, type FitCapsulesOptions, createCollisionModel, fitCapsules } from "../../core/collision/index.ts";

export const AVATAR_FIT_PARTS = ["neck", "head", "upperArm", "forearm", "hand"] as const;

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
