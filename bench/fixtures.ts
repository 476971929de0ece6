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
  type ReadonlyVec3,
  type Side,
  createArmChain,
  createArmIk,
  createArticulator,
  createBodyModel,
  createFkData,
  clonePose,
  copyPose,
  createPose,
  forwardKinematics,
  solveArm,
} from "../src/core/index.ts";
import { type Animation, createAnimation, keyPose } from "../src/animation/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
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

/**
 * `count` index-fingertip targets reachable with the wrist at `wrist` (default: at rest) and the
 * fingers at rest: FK of random in-range shoulder and elbow angles with the wrist set to `wrist`,
 * torso at rest. A target made with another wrist than the one the solve uses may be out of reach
 * (with random wrists and a solve at wrist 0, about 3 % are), so pass the wrist the solve uses.
 */
export function reachableTargets(f: ArmFixture, count: number, seed: number, wrist: ReadonlyVec3 = [0, 0, 0]): Float64Array {
  const sample = poseSampler(f.model, seed, f.side);
  const pose = createPose(f.model);
  const data = createFkData(f.model);
  const wristOffset = f.model.joints[f.chain.wrist].dofOffset;
  const out = new Float64Array(count * 3);
  for (let i = 0; i < count; i++) {
    sample(pose, "arm");
    pose.angles[wristOffset] = wrist[0];
    pose.angles[wristOffset + 1] = wrist[1];
    pose.angles[wristOffset + 2] = wrist[2];
    forwardKinematics(f.model, pose, data);
    out.set(data.landmarkPosition[f.tipLandmark], 3 * i);
  }
  return out;
}

/**
 * How many of `targets` the plain solve reports `unreachable` for, solved once each on a fresh
 * copy of `f`'s setup (same model, side, articulator, mode) with the wrist at `wrist` and the
 * elevation `elevation(k)` — the check that a benchmark times the solve it means to time and not
 * the clamp path. Writes a line to stderr when any is unreachable.
 */
export function countUnreachable(
  f: ArmFixture,
  targets: Float64Array,
  name: string,
  wrist: ReadonlyVec3 = [0, 0, 0],
  elevation: (k: number) => number = () => 0,
): number {
  const g = armFixture(f.side, f.ik.mode, f.model);
  g.ik.articulator = f.ik.articulator;
  let unreachable = 0;
  const count = targets.length / 3;
  for (let k = 0; k < count; k++) {
    g.ik.target[0] = targets[3 * k];
    g.ik.target[1] = targets[3 * k + 1];
    g.ik.target[2] = targets[3 * k + 2];
    g.ik.wrist.set(wrist);
    g.ik.elevation = elevation(k);
    if (solveArm(g.model, g.chain, g.pose, g.data, g.ik).status === "unreachable") unreachable++;
  }
  if (unreachable > 0) process.stderr.write(`bench: ${name}: ${unreachable} of ${count} targets unreachable (the clamp path is timed for those)\n`);
  return unreachable;
}

/**
 * Seeded solve requests with everything above and below the arm posed: each picks an arm at
 * random, a random in-range full-body pose (torso, collar, both arms, wrists, fingers) and puts
 * the target where that pose has the arm's index fingertip, with that pose's wrist — so every
 * target is reachable. The pose the request is solved in (`poses[k]`) is that pose with the arm's
 * shoulder and elbow from another random pose, so that the solve has work to do.
 */
export interface PosedRequests {
  readonly count: number;
  readonly sides: readonly Side[];
  readonly poses: readonly Pose[];
  /** x, y, z per request (world, metres). */
  readonly targets: Float64Array;
  /** twist, flexion, deviation per request (radians). */
  readonly wrists: Float64Array;
  readonly elevations: Float64Array;
}

export function posedRequests(model: BodyModel, count: number, seed: number): PosedRequests {
  const sample = poseSampler(model, seed);
  const random = seededRandom(seed + 1);
  const data = createFkData(model);
  const other = createPose(model);
  const sides: Side[] = [];
  const poses: Pose[] = [];
  const targets = new Float64Array(3 * count);
  const wrists = new Float64Array(3 * count);
  const elevations = new Float64Array(count);
  for (let k = 0; k < count; k++) {
    const side: Side = random() < 0.5 ? "right" : "left";
    const chain = createArmChain(model, side);
    const pose = sample(createPose(model));
    forwardKinematics(model, pose, data);
    targets.set(data.landmarkPosition[model.landmarkIndex.get(`${side}IndexTip`)!], 3 * k);
    const wrist = model.joints[chain.wrist].dofOffset;
    wrists.set(pose.angles.subarray(wrist, wrist + 3), 3 * k);
    sample(other);
    for (const j of [chain.shoulder, chain.elbow]) {
      const first = model.joints[j].dofOffset, end = first + model.joints[j].dofs.length;
      pose.angles.set(other.angles.subarray(first, end), first);
    }
    elevations[k] = -1 + 2 * random();
    sides.push(side);
    poses.push(pose);
  }
  return { count, sides, poses, targets, wrists, elevations };
}

/**
 * Issue 17's "torso held" inputs for one arm: one random in-range full-body pose `held` (torso,
 * collar, both wrists, fingers; seed `heldSeed`) and `count` poses that are `held` with the arm's
 * shoulder and elbow angles taken from random in-range poses of that arm (seed `armSeed`) — what
 * an IK drag or an FK edit of the arm changes while everything else stays. `targets`: where each
 * pose puts the fixture's articulator (so each is reachable with `held`'s wrist, which `wrist`
 * holds). FK of each pose is run here into a scratch FkData, not into `f.data`.
 */
export interface HeldTorso {
  readonly held: Pose;
  readonly poses: readonly Pose[];
  /** x, y, z per pose (world, metres). */
  readonly targets: Float64Array;
  /** The held wrist's twist, flexion, deviation (radians). */
  readonly wrist: Float64Array;
}

export function heldTorsoPoses(f: ArmFixture, count: number, heldSeed = 31, armSeed = 32): HeldTorso {
  const held = poseSampler(f.model, heldSeed)(createPose(f.model));
  const wristOffset = f.model.joints[f.chain.wrist].dofOffset;
  const arm = poseSampler(f.model, armSeed, f.side);
  const scratch = createPose(f.model);
  const data = createFkData(f.model);
  const targets = new Float64Array(3 * count);
  const poses: Pose[] = [];
  for (let k = 0; k < count; k++) {
    arm(scratch, "arm");
    const keep = scratch.angles.slice();
    copyPose(scratch, held);
    for (const j of [f.chain.shoulder, f.chain.elbow]) {
      const first = f.model.joints[j].dofOffset, end = first + f.model.joints[j].dofs.length;
      scratch.angles.set(keep.subarray(first, end), first);
    }
    forwardKinematics(f.model, scratch, data);
    targets.set(data.landmarkPosition[f.tipLandmark], 3 * k);
    poses.push(clonePose(scratch));
  }
  return { held, poses, targets, wrist: held.angles.slice(wristOffset, wristOffset + 3) };
}

/** The elevation the torso-held IK drag solves target k of `count` (a power of two) with. */
export function heldDragElevation(k: number, count: number): number {
  return -1 + (2 * ((k * 7) & (count - 1))) / count;
}

/**
 * Both arms in path mode through four body keys, the torso, collar, wrists and fingers posed
 * (random in-range angles at 40 % of each range): `held` keys them the same at every key (a
 * frame finds them memoised), `moving` gives each key its own (every frame's torso is new).
 */
export function posedPathClip(torso: "held" | "moving"): Animation {
  const project = parseProject('{ "version": 1 }');
  const { model } = project;
  const animation = createAnimation(model);
  const sample = poseSampler(model, 51, "right", 0.4);
  const armSample = poseSampler(model, 52, "right", 0.4);
  const armSampleLeft = poseSampler(model, 53, "left", 0.4);
  const base = sample(createPose(model));
  const arms = createPose(model);
  const path = { mode: "path", curve: "line", ease: "inOut" } as const;
  for (let k = 0; k < 4; k++) {
    const pose = torso === "held" ? clonePose(base) : sample(createPose(model));
    for (const [side, s] of [["right", armSample], ["left", armSampleLeft]] as const) {
      s(arms, "arm");
      for (const j of [`${side}UpperArm`, `${side}LowerArm`]) {
        const joint = model.joints[model.jointIndex[j as keyof typeof model.jointIndex]];
        for (let d = 0; d < joint.dofs.length; d++) pose.angles[joint.dofOffset + d] = arms.angles[joint.dofOffset + d];
      }
    }
    keyPose(animation, { part: "body", time: 0.4 * k, pose, interpolation: { leftArm: path, rightArm: path } });
  }
  return animation;
}
