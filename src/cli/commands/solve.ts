/**
 * `solve`: put an arm's articulator on a target. The given pose's own IK parameters are
 * recovered first and only what the request sets is changed, so omitting `elevation` and
 * `wrist` keeps the pose's own and moving the target moves only what it must; omitting `target`
 * keeps the articulator where it is (so `wrist` or `elevation` alone turn the arm about it).
 */
import { z } from "zod";
import { type ArmIk, type AvoidanceReport,
  type AvoidingArmStatus, type Pose, add3, forwardKinematics, rotateVec3, solveArmWithLimits, vec3 } from "../../core/index.ts";
import { DEG } from "../../formats/jsonValues.ts";
import { ikJson } from "../armJson.ts";
import { recoveredArmIk } from "../armRequest.ts";
import { bodyJson, vecJson } from "../bodyJson.ts";
import { feasibleElevationJson, violationsJson } from "../limitsJson.ts";
import { penetrationsJson } from "../collisionJson.ts";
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
  /** Collisions: "ignore" (default), or "avoid": keep the upper arm and forearm outside the torso, neck and head. */
  collisions: z.enum(["ignore", "avoid"], { error: 'expected "ignore" or "avoid"' }).optional(),
};

const _p = vec3();

/**
 * The solved arm's response: status, the posed body, the IK parameters (with the feasible
 * elevation intervals), the articulator's world point, and the limits the pose breaks.
 */
export function solveResponse(context: ModelContext, pose: Pose, ik: ArmIk, status: AvoidingArmStatus = ik.status, avoidance?: AvoidanceReport) {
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
    penetrations: penetrationsJson(context.model, pose, fk),
    ...(avoidance ? { avoidance: { free: avoidance.free, depth: Number.isNaN(avoidance.depth) ? null : avoidance.depth * 1000 } } : {}),
  };
}

export const solveCommand: Command = {
  summary: '{ "pose"?, "arm", "articulator", "target", "elevation"?, "elevationMode"?, "wrist"?, "limits"?, "collisions"? } → the solved pose',
  run(request) {
    const req = parseRequest(
      solveRequestShape,
      `a solve request { "pose"?, "arm", "articulator", "target", "elevation"?, "elevationMode"?, "wrist"?, "limits"?, "collisions"?, "stature"?, "avatar"? }`,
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
    const avoidance: AvoidanceReport | undefined = req.collisions === "avoid" ? { free: false, depth: 0 } : undefined;
    const status = solveArmWithLimits(model, context.chains[req.arm], pose, fk, ik, { limits: req.limits ?? "off", collisions: req.collisions ?? "ignore", avoidance });
    return solveResponse(context, pose, ik, status, avoidance);
  },
};
