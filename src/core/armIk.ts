/**
 * The IK parameters of one arm — the state the paper keeps consistent with the pose. `solveArm`
 * turns them into joint angles; `recoverArm` recomputes them from any pose, so the next IK edit
 * starts exactly where the pose is.
 */
import type { Articulator } from "./articulator.ts";
import type { Side } from "./boneNames.ts";
import { type Quat, quat } from "./math/quat.ts";
import { type Vec3, vec3 } from "./math/vec3.ts";

/**
 * How the elevation angle is referenced:
 * - `swing` (default): the aim is the minimal rotation from straight ahead of the shoulder to the
 *   target direction; singular only for a target straight behind the shoulder, at the very edge
 *   of the workspace (arm extended back, elbow bent: hands inside the joint limits come within
 *   about 3° of it). Some singular direction there must be (a hairy-ball fact), and with this
 *   limit model no direction is more than about 9° from every reachable hand direction
 *   (`npx tsx scripts/swing-reference.ts`), so straight behind is as good a place as any.
 * - `spherical`: the paper's φa, θa; singular for targets straight below or above the shoulder
 *   (the hanging arm is one of them). Kept as the published baseline.
 */
export type ElevationMode = "swing" | "spherical";

export type ArmStatus = "ok" | "unreachable";

export interface ArmIk {
  readonly side: Side;
  mode: ElevationMode;
  articulator: Articulator;
  /** World position the articulator is put on, metres. */
  readonly target: Vec3;
  /** Radians; positive swings the elbow up and out, away from the body, on both arms. */
  elevation: number;
  /** Wrist angles [twist, flexion, deviation], radians (the pose's own after a recovery). */
  readonly wrist: Vec3;
  /** Elbow flexion γ, radians (an output of the solve). */
  elbow: number;
  /** The align angles φs, θs (radians): they carry the articulator onto the canonical y axis. */
  phiS: number;
  thetaS: number;
  /** Spherical aim angles φa, θa of the target direction (radians), in either mode. */
  phiA: number;
  thetaA: number;
  /** The aim rotation R_t in the canonical shoulder frame (mirrored to the right arm's form). */
  readonly aim: Quat;
  status: ArmStatus;
  /** Distance from the articulator to the target after the solve, metres (0 when reached). */
  distance: number;
  /**
   * After a recovery: the size of the off-axis part of R_t⁻¹·M·R_s⁻¹, which the derivation
   * makes a pure rotation about y (so this is rounding only). Kept for checking.
   */
  elevationResidual: number;
}

export function createArmIk(side: Side, articulator: Articulator, mode: ElevationMode = "swing"): ArmIk {
  return {
    side,
    mode,
    articulator,
    target: vec3(),
    elevation: 0,
    wrist: vec3(),
    elbow: 0,
    phiS: 0,
    thetaS: 0,
    phiA: 0,
    thetaA: 0,
    aim: quat(),
    status: "ok",
    distance: 0,
    elevationResidual: 0,
  };
}

export function copyArmIk(out: ArmIk, a: ArmIk): ArmIk {
  out.mode = a.mode;
  out.articulator = a.articulator;
  out.target.set(a.target);
  out.elevation = a.elevation;
  out.wrist.set(a.wrist);
  out.elbow = a.elbow;
  out.phiS = a.phiS;
  out.thetaS = a.thetaS;
  out.phiA = a.phiA;
  out.thetaA = a.thetaA;
  out.aim.set(a.aim);
  out.status = a.status;
  out.distance = a.distance;
  out.elevationResidual = a.elevationResidual;
  return out;
}
