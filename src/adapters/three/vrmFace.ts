/**
 * The face on a VRM avatar (three-vrm): expression weights through `vrm.expressionManager`
 * (presets and custom expressions by name), the gaze through `vrm.lookAt` as yaw/pitch in
 * degrees. three-vrm's yaw has the core's sign (towards the model's left), its pitch the opposite
 * (positive looks down), so pitch is negated here; three-vrm then applies the avatar's own
 * look-at range maps. Returns the names the avatar has no expression for (their keys stay in the
 * project; the app shows a notice).
 */

/** What this needs of three-vrm's VRMExpressionManager and VRMLookAt (so tests can pass the real ones). */
export interface VrmFaceTarget {
  readonly expressionManager?: { getExpression(name: string): unknown; setValue(name: string, weight: number): void } | null;
  readonly lookAt?: { autoUpdate: boolean; target?: unknown; yaw: number; pitch: number } | null;
}

export interface VrmFaceSample {
  readonly expressions: Readonly<Record<string, number>>;
  /** Degrees, core convention (yaw to the model's left, pitch up); null leaves the look-at alone. */
  readonly lookAt: { readonly yaw: number; readonly pitch: number } | null;
}

export function applyFaceToVrm(vrm: VrmFaceTarget, face: VrmFaceSample): string[] {
  const missing: string[] = [];
  const manager = vrm.expressionManager;
  for (const [name, weight] of Object.entries(face.expressions)) {
    if (manager?.getExpression(name)) manager.setValue(name, weight);
    else missing.push(name);
  }
  if (face.lookAt && vrm.lookAt) {
    vrm.lookAt.autoUpdate = false;
    vrm.lookAt.target = undefined;
    vrm.lookAt.yaw = face.lookAt.yaw;
    vrm.lookAt.pitch = -face.lookAt.pitch;
  }
  return missing;
}
