/** fast-check generators shared by the core's property tests. */
import fc from "fast-check";
import {
  type ArticulatorSpec,
  type BodyModel,
  type Pose,
  type Side,
  createPose,
  handLandmarkNames,
  isInHand,
  normalizeQuat,
} from "../../src/core/index.ts";

/** Angles for every DOF of the listed joints, uniformly inside each DOF's range. */
export function anglesArb(model: BodyModel, joints: (j: number) => boolean): fc.Arbitrary<Float64Array> {
  const parts = model.joints.flatMap((j) => j.dofs.map((d) => (joints(j.index) ? fc.double({ min: d.min, max: d.max, noNaN: true }) : fc.constant(0))));
  return fc.tuple(...parts).map((a) => Float64Array.from(a));
}

/** A whole pose: root anywhere near the origin and turned any way, every joint inside its range. */
export function poseArb(model: BodyModel): fc.Arbitrary<Pose> {
  const unit = fc.double({ min: -1, max: 1, noNaN: true });
  return fc
    .record({
      angles: anglesArb(model, () => true),
      position: fc.tuple(fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: 0, max: 2, noNaN: true }), fc.double({ min: -2, max: 2, noNaN: true })),
      rotation: fc.tuple(unit, unit, unit, fc.double({ min: 0.1, max: 1, noNaN: true })),
    })
    .map(({ angles, position, rotation }) => {
      const pose = createPose(model);
      pose.angles.set(angles);
      pose.rootPosition.set(position);
      normalizeQuat(pose.rootRotation, rotation);
      return pose;
    });
}

/** A named point of the hand, or any point within 4 cm of one of the hand's joints. */
export function articulatorArb(model: BodyModel, side: Side): fc.Arbitrary<ArticulatorSpec> {
  const names = handLandmarkNames(model, side);
  const joints = model.joints.filter((j) => isInHand(model, side, j.index)).map((j) => j.name);
  const offset = fc.double({ min: -0.04, max: 0.04, noNaN: true });
  return fc.oneof(
    fc.constantFrom(...names),
    fc.record({ joint: fc.constantFrom(...joints), offset: fc.tuple(offset, offset, offset) }),
  );
}

export const sideArb: fc.Arbitrary<Side> = fc.constantFrom("left", "right");
export const modeArb = fc.constantFrom("swing" as const, "spherical" as const);
