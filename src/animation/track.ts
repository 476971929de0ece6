/**
 * The tracks of an animation: each owns a disjoint set of the pose's DOFs, so tracks evaluate
 * independently and a key of one part never fights a key of another. Keying the whole body
 * writes one key on every track at the same time.
 */
import type { BodyModel } from "../core/bodyModel.ts";
import { isInHand } from "../core/bodyModel.ts";
import type { Side } from "../core/boneNames.ts";

export const trackNames = ["torso", "leftArm", "rightArm", "leftHand", "rightHand"] as const;
export type TrackName = (typeof trackNames)[number];

/** What a key can be made of: the whole body, or one track's part. */
export type BodyPart = "body" | TrackName;
export const bodyParts: readonly BodyPart[] = ["body", ...trackNames];

export function isTrackName(name: string): name is TrackName {
  return (trackNames as readonly string[]).includes(name);
}

/** The tracks a key of `part` writes. */
export function tracksOfPart(part: BodyPart): readonly TrackName[] {
  return part === "body" ? trackNames : [part];
}

export function isArmTrack(track: TrackName): track is "leftArm" | "rightArm" {
  return track === "leftArm" || track === "rightArm";
}

export function sideOfTrack(track: "leftArm" | "rightArm" | "leftHand" | "rightHand"): Side {
  return track.startsWith("left") ? "left" : "right";
}

/**
 * Joint indices of a track, parent-first: torso = spine to head (and the root placement);
 * arm = collar, shoulder, elbow, wrist; hand = the thumb and finger joints.
 */
export function trackJoints(model: BodyModel, track: TrackName): number[] {
  const out: number[] = [];
  for (const j of model.joints) {
    if (j.dofs.length === 0) continue;
    if (track === "torso") {
      if (j.side === "center") out.push(j.index);
      continue;
    }
    const side = sideOfTrack(track);
    if (j.side !== side) continue;
    const hand = model.jointIndex[side === "left" ? "leftHand" : "rightHand"];
    const inFingers = j.index !== hand && isInHand(model, side, j.index);
    if (isArmTrack(track) !== inFingers) out.push(j.index);
  }
  return out;
}

/** Indices into `Pose.angles` of a track's DOFs, in joint order. */
export function trackDofs(model: BodyModel, track: TrackName): Int32Array {
  const dofs: number[] = [];
  for (const j of trackJoints(model, track)) {
    const joint = model.joints[j];
    for (let k = 0; k < joint.dofs.length; k++) dofs.push(joint.dofOffset + k);
  }
  return Int32Array.from(dofs);
}
