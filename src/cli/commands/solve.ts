/**
 * `solve`: put an arm's articulator on a target. The given pose's own IK parameters are
 * recovered first and only what the request sets is changed, so omitting `elevation` and
 * `wrist` keeps the pose's own and moving the target moves only what it must; omitting `target`
 * keeps the articulator where it is (so `wrist` or `elevation` alone turn the arm about it).
 */
import { z } from "zod";
import { type ArmIk, type LimitedArmStatus, type Pose, add3, forwardKinematics, rotateVec3, solveArmWithLimits, vec3 } from "../../core/index.ts";
import { DEG } from "../../formats/jsonValues.ts";
import { ikJson } from "../armJson.ts";
import { recoveredArmIk } from "../armRequest.ts";
import { bodyJson, vecJson } from "../bodyJson.ts";
import { feasibleElevationJson, violationsJson } from "../limitsJson.ts";
import { type ModelContext, modelContext } from "../modelContext.ts";
import {
  armField,
  articulatorField,
  elevationField,
  elevationModeField,
  parseRequest,
  poseField,
  requestPose,
  resolveTarget,
  statureField,
  avatarField,
  targetField,
  wristField,
} from "../requestFields.ts";
import type { Command } from "./command.ts";

export const solveRequestShape = {
  stature: statureField,
  avatar: avatarField,
  pose: poseField.optional(),
  arm: armField,
  articulator: articulatorField,
  target: targetField,
  elevation: elevationField,
  elevationMode: elevationModeField,
  wrist: wristField,
  /** Joint limits: "off" (default) ignores them, "clamp" keeps the arm within them (core `solveArmWithLimits`). */
  limits: z.enum(["off", "clamp"], { error: 'expected "off" or "clamp"' }).optional(),
};

const _p = vec3();

/**
 * The solved arm's response: status, the posed body, the IK parameters (with the feasible
 * elevation intervals), the articulator's world point, and the limits the pose breaks.
 */
export function solveResponse(context: ModelContext, pose: Pose, ik: ArmIk, status: LimitedArmStatus = ik.status) {
  const body = bodyJson(context, pose);
  const fk = context.fk;
  const a = ik.articulator;
  add3(_p, rotateVec3(_p, fk.worldRotation[a.joint], a.offset), fk.worldPosition[a.joint]);
  const ikOut = { ...ikJson(ik), status, feasibleElevation: feasibleElevationJson(context, pose, ik) };
  return {
    status,
    distance: ik.distance,
    pose: body.pose,
    ik: ikOut,
    articulator: vecJson(_p),
    positions: body.positions,
    landmarks: body.landmarks,
    violations: violationsJson(context, pose),
  };
}

export const solveCommand: Command = {
  summary: '{ "pose"?, "arm", "articulator", "target", "elevation"?, "elevationMode"?, "wrist"?, "limits"? } → the solved pose',
  run(request) {
    const req = parseRequest(
      solveRequestShape,
      `a solve request { "pose"?, "arm", "articulator", "target", "elevation"?, "elevationMode"?, "wrist"?, "limits"?, "stature"?, "avatar"? }`,
      request,
    );
    const context = modelContext(req.stature, req.avatar);
    const { model, fk } = context;
    const pose = requestPose(context, req.pose);
    const ik = recoveredArmIk(context, pose, req.arm, req.articulator, req.elevationMode);
    forwardKinematics(model, pose, fk);
    ik.target.set(req.target === undefined ? ik.target : resolveTarget(context, fk, req.arm, req.target));
    if (req.elevation !== undefined) ik.elevation = req.elevation * DEG;
    if (req.wrist !== undefined) for (let k = 0; k < 3; k++) ik.wrist[k] = req.wrist[k] * DEG;
    const status = solveArmWithLimits(model, context.chains[req.arm], pose, fk, ik, { limits: req.limits ?? "off" });
    return solveResponse(context, pose, ik, status);
  },
};
