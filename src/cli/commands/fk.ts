/**
 * `fk`: a pose → every joint's and landmark's world position, and the pose written out in full
 * (every joint with its angles and local rotation).
 */
import { bodyJson } from "../bodyJson.ts";
import { violationsJson } from "../limitsJson.ts";
import { modelContext } from "../modelContext.ts";
import { parseRequest, poseField, requestPose, requirePresent, statureField, avatarField } from "../requestFields.ts";
import type { Command } from "./command.ts";

export const fkCommand: Command = {
  summary: '{ "pose" } → { "pose", "positions", "landmarks", "violations" }: world positions by forward kinematics',
  run(request) {
    const req = parseRequest({ stature: statureField, avatar: avatarField, pose: poseField }, `an fk request { "pose", "stature"?, "avatar"? }`, request);
    const context = modelContext(req.stature, req.avatar);
    const pose = requestPose(context, requirePresent(req.pose, "pose", "a pose { \"root\"?, \"joints\"? }"));
    return { ...bodyJson(context, pose), violations: violationsJson(context, pose) };
  },
};
