/**
 * A key: at a time, the FK values of one track's part and, on an arm track, the arm's IK
 * parameters (target, elevation, wrist, articulator, elevation mode, and an optional contact).
 * The FK values and the IK parameters describe the same arm — `keyPose` makes them by recovery
 * from one pose — so joint mode (which uses the angles) and path mode (which solves from the IK
 * parameters) pass through the same pose at the key.
 */
import type { ElevationMode } from "../core/armIk.ts";
import type { Articulator } from "../core/articulator.ts";
import { type Quat, quat } from "../core/math/quat.ts";
import { type Vec3, vec3 } from "../core/math/vec3.ts";
import type { Contact } from "./contact.ts";
import { type Interpolation, copyInterpolation, defaultInterpolation } from "./interpolation.ts";
import type { TrackName } from "./track.ts";
import { FieldError } from "../core/fieldError.ts";

export interface ArmKeyIk {
  articulator: Articulator;
  mode: ElevationMode;
  /** World position of the articulator, metres (for a contact key: the contact point when keyed). */
  readonly target: Vec3;
  /** Radians; positive raises the elbow up and out. */
  elevation: number;
  /** Wrist angles [twist, flexion, deviation], radians. */
  readonly wrist: Vec3;
  /** While set, the articulator is pinned to this body point (recomputed every frame). */
  contact: Contact | null;
}

export interface RootPlacement {
  readonly position: Vec3;
  readonly rotation: Quat;
}

export interface Key {
  readonly id: string;
  /** Seconds from the start. */
  time: number;
  readonly track: TrackName;
  /** The track's angles in radians, in `trackDofs` order. */
  readonly angles: Float64Array;
  /** The hips' placement (torso keys only). */
  readonly root: RootPlacement | null;
  /** The arm's IK parameters (arm keys only). */
  readonly arm: ArmKeyIk | null;
  /** The outgoing segment, to the next key of the track. */
  readonly interpolation: Interpolation;
}

export function createArmKeyIk(articulator: Articulator, mode: ElevationMode = "swing"): ArmKeyIk {
  return { articulator, mode, target: vec3(), elevation: 0, wrist: vec3(), contact: null };
}

/** A key of `track` with zero angles (and rest root / zero IK where the track has them). */
export function createKey(id: string, time: number, track: TrackName, dofCount: number, arm: ArmKeyIk | null = null): Key {
  if (!Number.isFinite(time) || time < 0) throw new FieldError("time", `expected seconds ≥ 0, got ${String(time)}`);
  return {
    id,
    time,
    track,
    angles: new Float64Array(dofCount),
    root: track === "torso" ? { position: vec3(), rotation: quat() } : null,
    arm,
    interpolation: defaultInterpolation(),
  };
}

/** A deep copy under a new id and time (what pasting a key makes). */
export function cloneKey(key: Key, id: string, time: number): Key {
  const arm = key.arm && { ...key.arm, target: key.arm.target.slice(), wrist: key.arm.wrist.slice() };
  const root = key.root && { position: key.root.position.slice(), rotation: key.root.rotation.slice() };
  const out: Key = { id, time, track: key.track, angles: key.angles.slice(), root, arm, interpolation: defaultInterpolation() };
  copyInterpolation(out.interpolation, key.interpolation);
  return out;
}
