/**
 * `recover`: the IK parameters of an arm in a pose — what `solve` would need to reproduce it,
 * so the next IK edit starts exactly where the pose is.
 */
import { ikJson } from "../armJson.ts";
import { recoveredArmIk } from "../armRequest.ts";
import { feasibleElevationJson, violationsJson } from "../limitsJson.ts";
import { modelContext } from "../modelContext.ts";
import { armField, articulatorField, elevationModeField, parseRequest, poseField, requestPose, requirePresent, statureField, avatarField } from "../requestFields.ts";
import type { Command } from "./command.ts";

export const recoverCommand: Command = {
  summary: '{ "pose", "arm", "articulator", "elevationMode"? } → { "ik", "violations" }: the IK parameters of a pose',
  run(request) {
    const req = parseRequest(
      { stature: statureField, avatar: avatarField, pose: poseField, arm: armField, articulator: articulatorField, elevationMode: elevationModeField },
      `a recover request { "pose", "arm", "articulator", "elevationMode"?, "stature"?, "avatar"? }`,
      request,
    );
    const context = modelContext(req.stature, req.avatar);
    const pose = requestPose(context, requirePresent(req.pose, "pose", 'a pose { "root"?, "joints"? }'));
    const ik = recoveredArmIk(context, pose, req.arm, req.articulator, req.elevationMode);
    return { ik: { ...ikJson(ik), feasibleElevation: feasibleElevationJson(context, pose, ik) }, violations: violationsJson(context, pose) };
  },
};
