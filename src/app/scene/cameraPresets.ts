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
};

export const cameraPresetNames: readonly CameraPreset[] = ["front", "side", "top", "perspective"];
