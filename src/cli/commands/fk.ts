/**
 * `fk`: a pose → every joint's and landmark's world position, and the pose written out in full
 * (every joint with its angles and local rotation).
 */
import { bodyJson } from "../bodyJson.ts";
import { modelContext } from "../modelContext.ts";
import { parseRequest, poseField, requestPose, requirePresent, statureField } from "../requestFields.ts";
import type { Command } from "./command.ts";

export const fkCommand: Command = {
  summary: '{ "pose" } → { "pose", "positions", "landmarks" }: world positions by forward kinematics',
  run(request) {
    const req = parseRequest({ stature: statureField, pose: poseField }, `an fk request { "pose", "stature"? }`, request);
    const context = modelContext(req.stature);
    return bodyJson(context, requestPose(context, requirePresent(req.pose, "pose", "a pose { \"root\"?, \"joints\"? }")));
  },
};
