/**
 * The pose the app opens with and resets to: arms lowered with the elbows bent and the hands in
 * front of the body, where signing happens — a T-pose is the model's rest, not a working pose.
 */
import type { BodyModel } from "../../core/bodyModel.ts";
import { type Pose, resetPose, setAngle } from "../../core/pose.ts";
import { findHandshape, writeHandshape } from "../../animation/handshapes.ts";

const deg = Math.PI / 180;

export function defaultPose(model: BodyModel, pose: Pose): Pose {
  resetPose(model, pose);
  for (const side of ["left", "right"] as const) {
    setAngle(model, pose, `${side}UpperArm`, "swingUp", -68 * deg);
    setAngle(model, pose, `${side}UpperArm`, "swingForward", 20 * deg);
    setAngle(model, pose, `${side}UpperArm`, "twist", 10 * deg);
    setAngle(model, pose, `${side}LowerArm`, "flexion", 88 * deg);
    setAngle(model, pose, `${side}Hand`, "twist", 55 * deg);
    writeHandshape(model, side, findHandshape("B"), pose.angles);
  }
  return pose;
}
