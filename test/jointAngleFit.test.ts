// The rotate gizmo's fit of joint angles to a wanted rotation.
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { angleBetweenQuat, createBodyModel, jointRotation, multiplyQuat, quat } from "../src/core/index.ts";
import { fitJointAngles } from "../src/app/scene/jointAngleFit.ts";

const model = createBodyModel();
const withDofs = model.joints.filter((j) => j.dofs.length > 0);

describe("fitJointAngles", () => {
  it("recovers in-range angles of every joint from their rotation, starting near them (1e-9 rad), seed 5", () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: withDofs.length - 1 }), fc.array(fc.double({ min: 0.1, max: 0.9, noNaN: true }), { minLength: 3, maxLength: 3 }), fc.double({ min: -0.05, max: 0.05, noNaN: true }), (ji, u, nudge) => {
        const joint = withDofs[ji];
        const angles = new Float64Array(joint.dofs.length);
        joint.dofs.forEach((d, k) => (angles[k] = d.min + u[k] * (d.max - d.min)));
        const wanted = jointRotation(quat(), joint, angles, 0);
        const guess = angles.map((a) => a + nudge);
        fitJointAngles(joint, wanted, guess);
        const got = jointRotation(quat(), joint, guess, 0);
        expect(angleBetweenQuat(got, wanted)).toBeLessThan(1e-9);
      }),
      { seed: 5, numRuns: 300 },
    );
  });

  it("gives the closest rotation the joint can make for one it cannot (a 1-DOF elbow)", () => {
    const elbow = model.joints[model.jointIndex.rightLowerArm];
    const flex = jointRotation(quat(), elbow, [0.7], 0);
    // Flexion 0.7 followed by a small twist about the forearm, which the elbow cannot make: the fit keeps the flexion.
    const off = jointRotation(quat(), model.joints[model.jointIndex.rightHand], [0.05, 0, 0], 0);
    const twisted = multiplyQuat(quat(), flex, off);
    const a = new Float64Array([0.5]);
    fitJointAngles(elbow, twisted, a);
    expect(a[0]).toBeCloseTo(0.7, 6);
  });
});
