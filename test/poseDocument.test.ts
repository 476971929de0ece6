import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { createBodyModel, createFkData, createPose, forwardKinematics } from "../src/core/index.ts";
import { DocumentError } from "../src/formats/documentError.ts";
import { parsePoseDocument, poseToDocument, readPose } from "../src/formats/poseDocument.ts";

const model = createBodyModel();

function errorOf(value: unknown): string {
  try {
    readPose(model, value);
  } catch (e) {
    expect(e).toBeInstanceOf(DocumentError);
    return (e as Error).message;
  }
  throw new Error("expected a DocumentError");
}

describe("pose document → Pose", () => {
  it("converts degrees to radians in DOF order; missing joints and root are at rest", () => {
    const pose = readPose(model, { joints: { leftLowerArm: { angles: [90] }, spine: { angles: [10, -5, 20] } } });
    const rest = createPose(model);
    const elbow = model.joints[model.jointIndex.leftLowerArm].dofOffset;
    const spine = model.joints[model.jointIndex.spine].dofOffset;
    expect(pose.angles[elbow]).toBeCloseTo(Math.PI / 2, 15);
    expect(Array.from(pose.angles.subarray(spine, spine + 3))).toEqual([10, -5, 20].map((d) => (d * Math.PI) / 180));
    let others = 0;
    pose.angles.forEach((a, i) => {
      if (i !== elbow && (i < spine || i >= spine + 3)) others += Math.abs(a);
    });
    expect(others).toBe(0);
    expect(Array.from(pose.rootPosition)).toEqual(Array.from(rest.rootPosition));
    expect(Array.from(pose.rootRotation)).toEqual([0, 0, 0, 1]);
    expect(Array.from(readPose(model, {}).angles)).toEqual(Array.from(rest.angles));
  });

  it("accepts angles outside the anatomical range (the limits report them) up to ±360°", () => {
    const pose = readPose(model, { joints: { leftLowerArm: { angles: [-360] }, rightLowerArm: { angles: [359.5] } } });
    expect(pose.angles[model.joints[model.jointIndex.leftLowerArm].dofOffset]).toBeCloseTo(-2 * Math.PI, 14);
  });

  it("normalises a nearly unit root quaternion and rejects a zero or clearly non-unit one", () => {
    const pose = readPose(model, { root: { position: [1, 2, 3], rotation: [0, 0, 0, 1.0005] } });
    expect(Array.from(pose.rootRotation)).toEqual([0, 0, 0, 1]);
    expect(Array.from(pose.rootPosition)).toEqual([1, 2, 3]);
    expect(errorOf({ root: { rotation: [0, 0, 0, 0] } })).toBe("pose.root.rotation: expected a unit quaternion [x, y, z, w], got one of length 0");
    expect(errorOf({ root: { rotation: [0, 1, 0, 1] } })).toMatch(/^pose\.root\.rotation: expected a unit quaternion .* length 1\.414/);
  });

  it("names the exact field and what was expected", () => {
    expect(errorOf({ joints: { leftUpperArm: { angles: [1, 2] } } })).toBe(
      "pose.joints.leftUpperArm.angles: expected 3 numbers (swingForward, swingUp, twist), got 2",
    );
    expect(errorOf({ joints: { leftUpperArmm: { angles: [1, 2, 3] } } })).toBe('pose.joints: unknown joint "leftUpperArmm" (did you mean "leftUpperArm"?)');
    expect(errorOf({ joints: { leftHand: { angles: [1, "2", 3] } } })).toBe('pose.joints.leftHand.angles[1]: expected a finite number of degrees, got "2"');
    expect(errorOf({ joints: { leftHand: { angles: [1, Number.NaN, 3] } } })).toBe("pose.joints.leftHand.angles[1]: expected a finite number of degrees, got NaN");
    expect(errorOf({ joints: { leftHand: { angles: [Infinity, 0, 3] } } })).toBe("pose.joints.leftHand.angles[0]: expected a finite number of degrees, got Infinity");
    expect(errorOf({ joints: { leftHand: { angles: [361, 0, 0] } } })).toBe("pose.joints.leftHand.angles[0]: expected degrees within ±360, got 361");
    expect(errorOf({ joints: { leftHand: {} } })).toMatch(/^pose\.joints\.leftHand\.angles: expected an array of 3 numbers \(twist, flexion, deviation\), got nothing/);
    expect(errorOf({ root: { position: [0, 1] } })).toMatch(/^pose\.root\.position: expected 3 numbers .*, got 2$/);
    expect(errorOf({ root: { position: [0, 2e4, 0] } })).toBe("pose.root.position[1]: expected metres within ±10000, got 20000");
    expect(errorOf({ rot: {} })).toMatch(/^pose: unknown field "rot" \(did you mean "root"\?\)/);
    expect(errorOf(null)).toMatch(/^pose: expected a pose .*got null$/);
    expect(errorOf({ joints: { hips: { angles: [0] } } })).toMatch(/^pose\.joints\.hips\.angles: expected an empty array/);
  });

  it("uses the caller's path as the prefix", () => {
    expect(() => parsePoseDocument({ joints: 3 }, "project.keys[2].pose")).toThrow(/^project\.keys\[2\]\.pose\.joints: expected/);
  });
});

describe("Pose → pose document", () => {
  it("writes the shortest degrees that read back to exactly the same radians", () => {
    for (let tenths = -3600; tenths <= 3600; tenths++) {
      const degrees = tenths / 10;
      const pose = readPose(model, { joints: { leftLowerArm: { angles: [degrees] } } });
      const written = poseToDocument(model, pose).joints.leftLowerArm.angles[0];
      expect(written).toBe(degrees);
    }
  });

  it("lists every joint with degrees and its FK local rotation, and reads back to the same angles (seed 11)", () => {
    const data = createFkData(model);
    fc.assert(
      fc.property(fc.array(fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), { minLength: model.dofCount, maxLength: model.dofCount }), (angles) => {
        const pose = createPose(model);
        pose.angles.set(angles);
        forwardKinematics(model, pose, data);
        const doc = poseToDocument(model, pose);
        expect(Object.keys(doc.joints)).toEqual(model.joints.map((j) => j.name));
        for (const joint of model.joints) {
          const q = doc.joints[joint.name].rotation;
          const local = data.localRotation[joint.index];
          for (let k = 0; k < 4; k++) expect(Math.abs(q[k] - local[k])).toBeLessThanOrEqual(1e-15);
        }
        const back = readPose(model, JSON.parse(JSON.stringify(doc)));
        for (let i = 0; i < model.dofCount; i++) expect(Math.abs(back.angles[i] - pose.angles[i])).toBeLessThanOrEqual(1e-15);
      }),
      { seed: 11, numRuns: 200 },
    );
  });
});
