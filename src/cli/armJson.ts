/**
 * An arm's IK parameters as JSON (degrees and metres), shared by `solve` and `recover`.
 */
import type { ArmIk } from "../core/index.ts";
import { vecJson } from "./bodyJson.ts";
import { DEG } from "../formats/jsonValues.ts";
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
    elevation: ik.elevation / DEG,
    elevationMode: ik.mode,
    elbow: ik.elbow / DEG,
    wrist: [ik.wrist[0] / DEG, ik.wrist[1] / DEG, ik.wrist[2] / DEG],
    phiS: ik.phiS / DEG,
    thetaS: ik.thetaS / DEG,
    phiA: ik.phiA / DEG,
    thetaA: ik.thetaA / DEG,
    status: ik.status,
    distance: ik.distance,
  };
}
