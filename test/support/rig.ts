/** A model with its per-pose scratch and both arm chains, for tests. */
import {
  type ArmChain,
  type BodyModel,
  type FkData,
  type Pose,
  type Side,
  createArmChain,
  createBodyModel,
  createFkData,
  forwardKinematics,
  rotateVec3,
  add3,
  vec3,
} from "../../src/core/index.ts";
import type { Articulator } from "../../src/core/index.ts";

export interface Rig {
  model: BodyModel;
  data: FkData;
  chains: Record<Side, ArmChain>;
}

export function createRig(stature?: number): Rig {
  const model = createBodyModel(stature === undefined ? {} : { stature });
  return { model, data: createFkData(model), chains: { left: createArmChain(model, "left"), right: createArmChain(model, "right") } };
}

/** World position of an articulator for `pose`, by full FK (independent of the solver). */
export function articulatorWorld(rig: Rig, pose: Pose, articulator: Articulator): Float64Array {
  forwardKinematics(rig.model, pose, rig.data);
  const out = vec3();
  rotateVec3(out, rig.data.worldRotation[articulator.joint], articulator.offset);
  return add3(out, out, rig.data.worldPosition[articulator.joint]);
}

export function jointWorld(rig: Rig, pose: Pose, joint: number): Float64Array {
  forwardKinematics(rig.model, pose, rig.data);
  return rig.data.worldPosition[joint].slice();
}
