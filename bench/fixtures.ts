/**
 * Shared inputs of the benchmarks: the default body, its arm chains, and seeded random poses with
 * every angle inside its DOF's range — so a target made by FK of such a pose is reachable.
 */
import {
  type ArmChain,
  type ArmIk,
  type BodyModel,
  type ElevationMode,
  type FkData,
  type Pose,
  type Side,
  createArmChain,
  createArmIk,
  createArticulator,
  createBodyModel,
  createFkData,
  createPose,
  forwardKinematics,
} from "../src/core/index.ts";
import { seededRandom } from "./harness.ts";

export interface ArmFixture {
  readonly model: BodyModel;
  readonly side: Side;
  readonly chain: ArmChain;
  readonly pose: Pose;
  readonly data: FkData;
  readonly ik: ArmIk;
  /** Index of the articulator's landmark (the index fingertip) in `data.landmarkPosition`. */
  readonly tipLandmark: number;
}

export function armFixture(side: Side = "right", mode: ElevationMode = "swing", model: BodyModel = createBodyModel()): ArmFixture {
  const tip = `${side}IndexTip`;
  return {
    model,
    side,
    chain: createArmChain(model, side),
    pose: createPose(model),
    data: createFkData(model),
    ik: createArmIk(side, createArticulator(model, side, tip), mode),
    tipLandmark: model.landmarkIndex.get(tip)!,
  };
}

export interface PoseSampler {
  /** Fills `pose` with a random in-range pose; `which` picks the joints that move. */
  (pose: Pose, which?: JointSelection): Pose;
}

/** `all`: every DOF; `arm`: only the given side's shoulder, elbow and wrist (others at rest). */
export type JointSelection = "all" | "arm";

/**
 * Random in-range poses. `fraction` shrinks each range about its middle (1 = the full range), so
 * benchmarks can stay away from the extreme corners of the shoulder's range.
 */
export function poseSampler(model: BodyModel, seed: number, side: Side = "right", fraction = 1): PoseSampler {
  const random = seededRandom(seed);
  const arm = new Set([`${side}UpperArm`, `${side}LowerArm`, `${side}Hand`]);
  return (pose, which = "all") => {
    pose.angles.fill(0);
    for (const j of model.joints) {
      if (which === "arm" && !arm.has(j.name)) continue;
      j.dofs.forEach((d, k) => {
        const mid = (d.min + d.max) / 2, half = ((d.max - d.min) / 2) * fraction;
        pose.angles[j.dofOffset + k] = mid - half + 2 * half * random();
      });
    }
    return pose;
  };
}

/** `count` reachable index-fingertip targets: FK of random in-range arm poses (torso at rest). */
export function reachableTargets(f: ArmFixture, count: number, seed: number): Float64Array {
  const sample = poseSampler(f.model, seed, f.side);
  const pose = createPose(f.model);
  const data = createFkData(f.model);
  const out = new Float64Array(count * 3);
  for (let i = 0; i < count; i++) {
    sample(pose, "arm");
    forwardKinematics(f.model, pose, data);
    out.set(data.landmarkPosition[f.tipLandmark], 3 * i);
  }
  return out;
}
