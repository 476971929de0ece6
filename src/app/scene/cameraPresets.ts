/** Camera presets: where each view looks from. The figure faces +Z, its left is +X. */
import type { CameraPreset } from "../state/uiState.ts";

export interface CameraPlacement {
  readonly position: readonly [number, number, number];
  readonly target: readonly [number, number, number];
}

/** The point views orbit about: the middle of the upper body at 1.75 m. */
export const FOCUS: readonly [number, number, number] = [0, 1.3, 0];

export const cameraPresets: Readonly<Record<CameraPreset, CameraPlacement>> = {
  front: { position: [0, 1.3, 3.4], target: FOCUS },
  side: { position: [3.4, 1.3, 0], target: FOCUS },
  top: { position: [0, 4.6, 0.001], target: [0, 1.2, 0] },
  perspective: { position: [2.2, 1.9, 3.1], target: FOCUS },
  // Close-ups at rest on a 1.75 m figure; the app places them from the current pose (closeUps.ts).
  face: { position: [0, 1.62, 0.6], target: [0, 1.6, 0.07] },
  rightHand: { position: [-0.9, 1.45, 0.4], target: [-0.83, 1.4, 0] },
  leftHand: { position: [0.9, 1.45, 0.4], target: [0.83, 1.4, 0] },
};

export const cameraPresetNames: readonly CameraPreset[] = ["front", "side", "top", "perspective"];
