/** Which arm a joint belongs to, for the rules that keep bindings from chasing their own arm. */
import { type BodyModel } from "../../core/bodyModel.ts";
import type { Side } from "../../core/boneNames.ts";

/** Whether joint `j` is moved by `side`'s IK solve: the upper arm, forearm, hand or a finger. */
export function movedByArm(model: BodyModel, side: Side, j: number): boolean {
  const upper = model.jointIndex[side === "left" ? "leftUpperArm" : "rightUpperArm"];
  for (let k = j; k >= 0; k = model.joints[k].parent) if (k === upper) return true;
  return false;
}

/** Whether joint `j` is one of the joints the solve writes (shoulder, elbow, wrist) of `side`. */
export function solvedByArm(model: BodyModel, side: Side, j: number): boolean {
  const names = side === "left" ? (["leftUpperArm", "leftLowerArm", "leftHand"] as const) : (["rightUpperArm", "rightLowerArm", "rightHand"] as const);
  return names.some((n) => model.jointIndex[n] === j);
}
