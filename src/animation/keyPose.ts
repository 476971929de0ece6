/**
 * Keying: the current pose (and each arm's articulator, elevation mode and contact) becomes keys
 * at a time, one per track of the chosen part. Arm keys get IK parameters by recovery from the
 * pose, so they describe the keyed pose exactly; a key with a contact is first solved onto the
 * contact's skin target (`contactTarget`, as the evaluator plays it), so that the stored pose is
 * the pinned one. The skin target depends on the hand's orientation (a fingertip end-on needs no
 * stand-off, across it a radius), which the solve changes: it is solved again from the pose it
 * reached until the target stops moving (`SKIN_STEPS`, to `SKIN_TOLERANCE`), so the stored pose is
 * one the evaluator, seeded by it, re-solves to itself.
 */
import { createArmChain } from "../core/armChain.ts";
import { type ElevationMode, createArmIk } from "../core/armIk.ts";
import { recoverArm } from "../core/armRecovery.ts";
import { solveArm } from "../core/armSolver.ts";
import { type Articulator, createArticulator } from "../core/articulator.ts";
import type { Side } from "../core/boneNames.ts";
import { createFkData } from "../core/forwardKinematics.ts";
import { type Pose, clonePose } from "../core/pose.ts";
import { type Animation, insertKey, newKeyId } from "./animation.ts";
import { contactTarget, settleOnSkin } from "./skinContact.ts";
import { type Contact, contactPoint } from "./contact.ts";
import { type Key, createArmKeyIk, createKey } from "./key.ts";
import { type Interpolation, copyInterpolation } from "./interpolation.ts";
import { type BodyPart, type TrackName, isArmTrack, sideOfTrack, tracksOfPart } from "./track.ts";
import { FieldError } from "../core/fieldError.ts";

export interface ArmKeySettings {
  /** Default: the middle fingertip of that hand. */
  readonly articulator?: Articulator;
  readonly mode?: ElevationMode;
  /** Pin the articulator to this body point at the key. */
  readonly contact?: Contact | null;
}

export interface KeyPoseOptions {
  readonly part: BodyPart;
  /** Seconds. */
  readonly time: number;
  readonly pose: Pose;
  readonly arms?: Partial<Record<Side, ArmKeySettings>>;
  /** Contacts put the articulator's skin on the body's (default true), as `createEvaluator`'s option. */
  readonly skinContacts?: boolean;
  /** Outgoing segment settings per track (default: joint, inOut). */
  readonly interpolation?: Partial<Record<TrackName, Partial<Interpolation>>>;
}


/** Adds keys of `options.part` made from `options.pose` (the pose is not changed); returns them. */
export function keyPose(animation: Animation, options: KeyPoseOptions): Key[] {
  const model = animation.model;
  const fk = createFkData(model);
  const pose = clonePose(options.pose);
  const keys: Key[] = [];
  const tracks = tracksOfPart(options.part);
  for (const track of tracks) {
    let arm = null;
    if (isArmTrack(track)) {
      const side = sideOfTrack(track);
      const settings = options.arms?.[side] ?? {};
      const articulator = settings.articulator ?? createArticulator(model, side, `${side}MiddleTip`);
      const ik = createArmIk(side, articulator, settings.mode ?? "swing");
      const chain = createArmChain(model, side);
      recoverArm(model, chain, pose, fk, ik);
      if (settings.contact) {
        if (options.skinContacts === false) {
          contactPoint(model, pose, fk, settings.contact, ik.target);
          solveArm(model, chain, pose, fk, ik);
        } else {
          contactTarget(model, pose, fk, settings.contact, articulator, ik.target);
          solveArm(model, chain, pose, fk, ik);
          const contact = settings.contact;
          settleOnSkin(
            ik,
            (out) => contactTarget(model, pose, fk, contact, articulator, out),
            () => solveArm(model, chain, pose, fk, ik),
          );
        }
        if (ik.status !== "ok") {
          throw new FieldError(`arms.${side}.contact`, `the ${side} arm cannot reach the contact point (${ik.distance.toFixed(3)} m short)`);
        }
      }
      arm = createArmKeyIk(articulator, ik.mode);
      arm.target.set(ik.target);
      arm.elevation = ik.elevation;
      arm.wrist.set(ik.wrist);
      arm.contact = settings.contact ?? null;
    }
    const key = createKey(newKeyId(animation), options.time, track, animation.tracks[track].dofs.length, arm);
    const dofs = animation.tracks[track].dofs;
    for (let i = 0; i < dofs.length; i++) key.angles[i] = pose.angles[dofs[i]];
    if (key.root) {
      key.root.position.set(pose.rootPosition);
      key.root.rotation.set(pose.rootRotation);
    }
    const interpolation = options.interpolation?.[track];
    if (interpolation) copyInterpolation(key.interpolation, { ...key.interpolation, ...interpolation });
    if (key.interpolation.mode === "path" && !isArmTrack(track)) {
      throw new FieldError(`interpolation.${track}.mode`, `"path" is for arm tracks only`);
    }
    keys.push(key);
  }
  for (const key of keys) insertKey(animation, key);
  return keys;
}
