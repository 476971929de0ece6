/**
 * Close-up views that follow the figure: the face from in front of the head, and each hand from
 * in front of the body and a little to its own side (so the body does not hide it). Placed from
 * the current FK when the view is chosen; orbit from there.
 */
import type { BodyModel } from "../../core/bodyModel.ts";
import type { FkData } from "../../core/forwardKinematics.ts";
import type { CameraPreset } from "../state/uiState.ts";
import type { CameraPlacement } from "./cameraPresets.ts";

export const closeUpPresets = ["face", "rightHand", "leftHand"] as const;
export type CloseUpPreset = (typeof closeUpPresets)[number];

export function isCloseUp(preset: CameraPreset): preset is CloseUpPreset {
  return (closeUpPresets as readonly string[]).includes(preset);
}

type V3 = [number, number, number];

function rotate(q: ArrayLike<number>, v: V3): V3 {
  const [x, y, z, w] = [q[0], q[1], q[2], q[3]];
  const tx = 2 * (y * v[2] - z * v[1]), ty = 2 * (z * v[0] - x * v[2]), tz = 2 * (x * v[1] - y * v[0]);
  return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
}

/** Where a close-up camera goes for the current pose (distances scale with stature). */
export function closeUpPlacement(preset: CloseUpPreset, model: BodyModel, fk: FkData): CameraPlacement {
  const s = model.stature / 1.75;
  const lm = (name: string) => fk.landmarkPosition[model.landmarkIndex.get(name)!];
  if (preset === "face") {
    const nose = lm("nose"), mouth = lm("mouth");
    const target: V3 = [(nose[0] + mouth[0]) / 2, (nose[1] + mouth[1]) / 2 + 0.012 * s, (nose[2] + mouth[2]) / 2 - 0.03 * s];
    const fwd = rotate(fk.worldRotation[model.jointIndex.head], [0, 0.02, 1]);
    const d = 0.62 * s;
    return { position: [target[0] + fwd[0] * d, target[1] + fwd[1] * d, target[2] + fwd[2] * d], target };
  }
  const side = preset === "rightHand" ? "right" : "left";
  const palm = lm(`${side}Palm`), back = lm(`${side}HandBack`), middle = lm(`${side}MiddleKnuckle`);
  const target: V3 = [(palm[0] + back[0] + middle[0]) / 3, (palm[1] + back[1] + middle[1]) / 3, (palm[2] + back[2] + middle[2]) / 3];
  const out = side === "left" ? 0.35 : -0.35;
  const dir = rotate(fk.worldRotation[model.jointIndex.hips], [out, 0.15, 1]);
  const n = Math.hypot(dir[0], dir[1], dir[2]), d = 0.5 * s;
  return { position: [target[0] + (dir[0] / n) * d, target[1] + (dir[1] / n) * d, target[2] + (dir[2] / n) * d], target };
}
