import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { angleBetweenQuat, axisAngleQuat, createBodyModel, jointRotation, multiplyQuat, normalizeQuat, quat } from "../src/core/index.ts";
import { jointAngles } from "../src/core/jointAngles.ts";
import { anglesArb } from "./support/arbitraries.ts";

const model = createBodyModel();

describe("jointAngles", () => {
  it("inverts jointRotation for every joint inside its range (seed 11)", () => {
    fc.assert(
      fc.property(anglesArb(model, () => true), (angles) => {
        const q = quat();
        const back = new Float64Array(model.dofCount);
        for (const joint of model.joints) {
          jointRotation(q, joint, angles);
          const residual = jointAngles(back, joint, q);
          expect(residual).toBeLessThan(1e-9);
          for (let k = 0; k < joint.dofs.length; k++) {
            expect(Math.abs(back[joint.dofOffset + k] - angles[joint.dofOffset + k])).toBeLessThan(1e-9);
          }
        }
      }),
      { seed: 11, numRuns: 200 },
    );
  });

  it("projects a rotation a joint cannot make onto a nearest one it can (seed 12)", () => {
    const unit = fc.double({ min: -1, max: 1, noNaN: true });
    const rotation = fc.tuple(unit, unit, unit, fc.double({ min: 0.3, max: 1, noNaN: true })).map((r) => normalizeQuat(quat(), r));
    const limited = model.joints.filter((j) => j.dofs.length > 0 && j.dofs.length < 3);
    fc.assert(
      fc.property(rotation, fc.constantFrom(...limited), (q, joint) => {
        const angles = new Float64Array(model.dofCount);
        const residual = jointAngles(angles, joint, q);
        expect(Number.isFinite(residual)).toBe(true);
        // No nearby representable rotation is closer: nudging any angle never lowers the residual.
        const made = quat();
        for (let k = 0; k < joint.dofs.length; k++) {
          for (const step of [-1e-4, 1e-4]) {
            const nudged = angles.slice();
            nudged[joint.dofOffset + k] += step;
            jointRotation(made, joint, nudged);
            expect(angleBetweenQuat(made, q)).toBeGreaterThan(residual - 1e-12);
          }
        }
      }),
      { seed: 12, numRuns: 300 },
    );
  });

  it("reports the part of a rotation an elbow cannot make", () => {
    const elbow = model.joints[model.jointIndex.rightLowerArm];
    const q = quat();
    const sideways = quat();
    axisAngleQuat(q, elbow.dofs[0].axis, 0.7);
    axisAngleQuat(sideways, [1, 0, 0], 0.2); // about the forearm: no elbow angle makes it
    multiplyQuat(q, q, sideways);
    const angles = new Float64Array(model.dofCount);
    const residual = jointAngles(angles, elbow, q);
    expect(angles[elbow.dofOffset]).toBeCloseTo(0.7, 2);
    expect(residual).toBeGreaterThan(0.19);
    expect(residual).toBeLessThan(0.21);
  });

  it("refuses a rotation that is not one, naming it", () => {
    const elbow = model.joints[model.jointIndex.rightLowerArm];
    const angles = new Float64Array(model.dofCount);
    expect(() => jointAngles(angles, elbow, [0, 0, 0, 0])).toThrow(/^rotation: /);
    expect(() => jointAngles(angles, elbow, [NaN, 0, 0, 1])).toThrow(/^rotation: /);
    // A quaternion off unit length is the same rotation.
    expect(jointAngles(angles, elbow, [0, 2 * Math.sin(0.3), 0, 2 * Math.cos(0.3)])).toBeLessThan(1e-12);
    expect(angles[elbow.dofOffset]).toBeCloseTo(0.6, 12);
  });
});
