/**
 * An arm's IK parameters as JSON (degrees and metres), shared by `solve` and `recover`.
 */
import type { ArmIk } from "../core/index.ts";
import { vecJson } from "./bodyJson.ts";
import { toDegrees } from "../formats/jsonValues.ts";
import type { Vec3Json } from "../formats/poseDocument.ts";

export interface IkJson {
  /** World point the articulator is on (solve) or at (recover), metres. */
  target: Vec3Json;
  /** Degrees; positive raises the elbow up and out, on both arms. */
  elevation: number;
  elevationMode: ArmIk["mode"];
  /** Elbow flexion, degrees. */
  elbow: number;
  /** [twist, flexion, deviation], degrees. */
  wrist: Vec3Json;
  phiS: number;
  thetaS: number;
  phiA: number;
  thetaA: number;
  status: ArmIk["status"];
  /** Articulator-to-target distance after the solve, metres (0 for a recovery). */
  distance: number;
}

export function ikJson(ik: ArmIk): IkJson {
  return {
    target: vecJson(ik.target),
    elevation: toDegrees(ik.elevation),
    elevationMode: ik.mode,
    elbow: toDegrees(ik.elbow),
    wrist: [toDegrees(ik.wrist[0]), toDegrees(ik.wrist[1]), toDegrees(ik.wrist[2])],
    phiS: toDegrees(ik.phiS),
    thetaS: toDegrees(ik.thetaS),
    phiA: toDegrees(ik.phiA),
    thetaA: toDegrees(ik.thetaA),
    status: ik.status,
    distance: ik.distance,
  };
}
