import { describe, expect, it } from "vitest";
import { createBodyModel, createFkData, createPose, forwardKinematics, multiplyQuat, quat, rotateVec3, swingQuat, vec3 } from "../src/core/index.ts";
import { commands } from "../src/cli/commands/index.ts";
import { respond } from "../src/cli/main.ts";
import { RequestError } from "../src/cli/requestError.ts";
import { readPose } from "../src/formats/poseDocument.ts";

type Json = Record<string, unknown> & { [key: string]: any }; // eslint-disable-line @typescript-eslint/no-explicit-any

const run = (name: string, request: unknown): Json => commands[name].run(JSON.parse(JSON.stringify(request))) as Json;

function errorOf(name: string, request: unknown): RequestError {
  try {
    commands[name].run(request);
  } catch (e) {
    expect(e).toBeInstanceOf(RequestError);
    return e as RequestError;
  }
  throw new Error("expected a RequestError");
}

const model = createBodyModel();
/** The 1e-9 rad tolerance of recover → solve, in the degrees of the JSON interface. */
const ONE_NANORADIAN_IN_DEGREES = (1e-9 * 180) / Math.PI;
const dist = (a: number[], b: number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** A pose with a bent torso, collar, elbow, wrist and fingers, as a document. */
const bentPose = {
  root: { position: [0.1, 0.95, -0.2], rotation: [0, Math.sin(0.2), 0, Math.cos(0.2)] },
  joints: {
    spine: { angles: [10, 3, -8] },
    upperChest: { angles: [5, -2, 6] },
    leftShoulder: { angles: [12, 5, 0] },
    leftUpperArm: { angles: [40, -30, 10] },
    leftLowerArm: { angles: [70] },
    leftHand: { angles: [20, 30, -10] },
    leftIndexProximal: { angles: [5, 30] },
    rightUpperArm: { angles: [30, -40, 0] },
    rightLowerArm: { angles: [50] },
  },
};

describe("skeleton", () => {
  it("lists joints parent-first with rest offsets that add up to the FK rest positions", () => {
    const res = run("skeleton", {});
    const fk = run("fk", { pose: {} });
    const names: string[] = res.joints.map((j: Json) => j.name);
    expect(names).toEqual(model.joints.map((j) => j.name));
    const world: Record<string, number[]> = {};
    for (const j of res.joints) {
      if (j.parent === null) world[j.name] = j.offset;
      else {
        expect(names.indexOf(j.parent)).toBeLessThan(names.indexOf(j.name));
        world[j.name] = world[j.parent].map((v: number, k: number) => v + j.offset[k]);
      }
      expect(dist(world[j.name], fk.positions[j.name])).toBeLessThanOrEqual(1e-15);
    }
    const upperArm = res.joints.find((j: Json) => j.name === "leftUpperArm");
    expect(upperArm.dofs.map((d: Json) => [d.name, d.min, d.max])).toEqual([["swingForward", -90, 140], ["swingUp", -100, 100], ["twist", -90, 70]]);
    expect(res.landmarks.find((l: Json) => l.name === "mouth").joint).toBe("head");
  });

  it("scales with stature and rejects an impossible one", () => {
    const tall = run("skeleton", { stature: 2 });
    expect(tall.joints[0].offset[1]).toBeCloseTo(0.53 * 2, 12);
    expect(errorOf("skeleton", { stature: 3 }).message).toBe("stature: expected metres between 0.5 and 2.5, got 3");
    expect(errorOf("skeleton", { stature: "tall" }).message).toBe('stature: expected the stature in metres, got "tall"');
    expect(errorOf("skeleton", { statur: 2 }).message).toMatch(/^request: unknown field "statur" \(did you mean "stature"\?\)/);
  });
});

describe("fk", () => {
  it("gives positions that world_j = world_parent · T(offset_j) · R(rotation_j) reproduces from the response", () => {
    const res = run("fk", { pose: bentPose });
    const skeleton = run("skeleton", {});
    const rot: Record<string, Float64Array> = {};
    const pos: Record<string, number[]> = {};
    for (const j of skeleton.joints) {
      const local = quat(...(res.pose.joints[j.name].rotation as [number, number, number, number]));
      if (j.parent === null) {
        rot[j.name] = multiplyQuat(quat(), quat(...(res.pose.root.rotation as [number, number, number, number])), local);
        pos[j.name] = res.pose.root.position;
      } else {
        const off = rotateVec3(new Float64Array(3), rot[j.parent], j.offset);
        pos[j.name] = pos[j.parent].map((v, k) => v + off[k]);
        rot[j.name] = multiplyQuat(quat(), rot[j.parent], local);
      }
      expect(dist(pos[j.name], res.positions[j.name])).toBeLessThanOrEqual(1e-14);
    }
    expect(res.pose.joints.leftLowerArm.angles).toEqual([70]);
    expect(Object.keys(res.landmarks)).toHaveLength(model.landmarks.length);
  });

  it("matches the core's FK", () => {
    const pose = readPose(model, bentPose);
    const data = forwardKinematics(model, pose, createFkData(model));
    const res = run("fk", { pose: bentPose });
    for (const l of model.landmarks) expect(dist(res.landmarks[l.name], Array.from(data.landmarkPosition[l.index]))).toBe(0);
  });

  it("requires the pose", () => {
    expect(errorOf("fk", {}).message).toMatch(/^pose: expected a pose .*got nothing/);
  });
});

describe("solve", () => {
  it("puts the articulator on a point and reports the IK parameters in degrees", () => {
    const res = run("solve", { pose: bentPose, arm: "left", articulator: "leftIndexTip", target: [0.35, 1.25, 0.25], elevation: 20, wrist: [10, -20, 5] });
    expect(res.status).toBe("ok");
    expect(dist(res.articulator, [0.35, 1.25, 0.25])).toBeLessThanOrEqual(1e-9);
    expect(dist(res.landmarks.leftIndexTip, [0.35, 1.25, 0.25])).toBeLessThanOrEqual(1e-9);
    expect(res.ik.elevation).toBe(20);
    expect(res.ik.wrist).toEqual([10, -20, 5]);
    expect(res.pose.joints.leftHand.angles).toEqual([10, -20, 5]);
    expect(res.ik.elbow).toBeCloseTo(res.pose.joints.leftLowerArm.angles[0], 12);
    expect(Object.keys(res.ik).sort()).toEqual(["distance", "elbow", "elevation", "elevationMode", "feasibleElevation", "phiA", "phiS", "status", "target", "thetaA", "thetaS", "wrist"]);
    // Fingers and the other arm are held.
    expect(res.pose.joints.leftIndexProximal.angles).toEqual([5, 30]);
    expect(res.pose.joints.rightUpperArm.angles).toEqual([30, -40, 0]);
  });

  it("keeps the pose's own elevation and wrist when they are omitted: re-solving to where the articulator is changes nothing", () => {
    const before = run("fk", { pose: bentPose });
    for (const elevationMode of ["swing", "spherical"]) {
      const res = run("solve", { pose: bentPose, arm: "left", articulator: "leftIndexTip", target: before.landmarks.leftIndexTip, elevationMode });
      expect(res.status).toBe("ok");
      for (const name of ["leftUpperArm", "leftLowerArm", "leftHand"]) {
        res.pose.joints[name].angles.forEach((a: number, k: number) => expect(Math.abs(a - before.pose.joints[name].angles[k])).toBeLessThanOrEqual(ONE_NANORADIAN_IN_DEGREES));
      }
    }
    const moved = run("solve", { pose: bentPose, arm: "left", articulator: "leftIndexTip", target: [0.3, 1.2, 0.3] });
    const recovered = run("recover", { pose: bentPose, arm: "left", articulator: "leftIndexTip" });
    expect(moved.pose.joints.leftHand.angles).toEqual(bentPose.joints.leftHand.angles);
    expect(moved.ik.elevation).toBeCloseTo(recovered.ik.elevation, 12);
  });

  it("keeps the articulator on its point when only the wrist changes (target omitted)", () => {
    const before = run("fk", { pose: bentPose });
    const res = run("solve", { pose: bentPose, arm: "left", articulator: "leftMiddleTip", wrist: [0, 40, 0] });
    expect(res.status).toBe("ok");
    expect(dist(res.articulator, before.landmarks.leftMiddleTip)).toBeLessThanOrEqual(1e-9);
    expect(res.pose.joints.leftHand.angles).toEqual([0, 40, 0]);
  });

  it("resolves a landmark target through FK of the given pose, and refuses one on the hand being solved", () => {
    const res = run("solve", { pose: bentPose, arm: "right", articulator: "rightThumbPad", target: { landmark: "chin" } });
    const fk = run("fk", { pose: bentPose });
    expect(res.status).toBe("ok");
    expect(dist(res.articulator, fk.landmarks.chin)).toBeLessThanOrEqual(1e-9);
    const contact = run("solve", { pose: bentPose, arm: "right", articulator: "rightIndexTip", target: { landmark: "leftPalm" } });
    expect(dist(contact.articulator, fk.landmarks.leftPalm)).toBeLessThanOrEqual(1e-9);
    expect(errorOf("solve", { arm: "right", articulator: "rightIndexTip", target: { landmark: "rightThumbTip" } }).field).toBe("target.landmark");
    expect(errorOf("solve", { arm: "right", articulator: "rightIndexTip", target: { landmark: "chinn" } }).message).toBe(
      'target.landmark: unknown landmark "chinn" (did you mean "chin"?)',
    );
  });

  it("accepts an articulator as a point in a finger joint's frame", () => {
    const res = run("solve", { arm: "left", articulator: { joint: "leftIndexDistal", offset: [0.01, 0, 0] }, target: [0.4, 1.1, 0.3] });
    expect(res.status).toBe("ok");
    expect(dist(res.articulator, [0.4, 1.1, 0.3])).toBeLessThanOrEqual(1e-9);
    expect(errorOf("solve", { arm: "left", articulator: { joint: "rightHand", offset: [0, 0, 0] }, target: [0, 1, 0] }).field).toBe("articulator.joint");
  });

  it("reports an unreachable target with the remaining distance and points the arm at it", () => {
    const res = run("solve", { arm: "right", articulator: "rightPalm", target: [-3, 1.4, 2] });
    expect(res.status).toBe("unreachable");
    expect(res.distance).toBeGreaterThan(1);
    expect(Math.abs(dist(res.articulator, [-3, 1.4, 2]) - res.distance)).toBeLessThanOrEqual(1e-9);
    const shoulder = res.positions.rightUpperArm;
    expect(Math.abs(dist(shoulder, res.articulator) + res.distance - dist(shoulder, [-3, 1.4, 2]))).toBeLessThanOrEqual(1e-9);
  });

  it("gives mirrored poses for mirrored requests", () => {
    const left = run("solve", { arm: "left", articulator: "leftIndexTip", target: [0.3, 1.3, 0.35], elevation: 15, wrist: [10, 20, -5] });
    const right = run("solve", { arm: "right", articulator: "rightIndexTip", target: [-0.3, 1.3, 0.35], elevation: 15, wrist: [10, 20, -5] });
    for (const name of ["UpperArm", "LowerArm", "Hand"]) {
      left.pose.joints[`left${name}`].angles.forEach((a: number, k: number) => expect(a).toBeCloseTo(right.pose.joints[`right${name}`].angles[k], 9));
    }
    expect(dist(left.positions.leftLowerArm, [-right.positions.rightLowerArm[0], right.positions.rightLowerArm[1], right.positions.rightLowerArm[2]])).toBeLessThanOrEqual(1e-12);
  });

  it("names the field of bad input", () => {
    const ok = { arm: "left", articulator: "leftIndexTip", target: [0.3, 1.3, 0.3] };
    const cases: [object, string][] = [
      [{ ...ok, arm: "middle" }, 'arm: expected "left" or "right", got "middle"'],
      [{ ...ok, target: [0.3, 1.3] }, "target: expected 3 numbers ([x, y, z], a world point in metres), got 2"],
      [{ ...ok, target: [0.3, "1", 0.3] }, 'target[1]: expected a finite number of metres, got "1"'],
      [{ ...ok, target: [1e300, 0, 0] }, "target[0]: expected metres within ±10000, got 1e+300"],
      [{ ...ok, target: "mouth" }, 'target: expected [x, y, z] in metres or { "landmark": name }, got "mouth"'],
      [{ ...ok, elevation: Number.NaN }, "elevation: expected the elevation in degrees, got NaN"],
      [{ ...ok, elevation: 720 }, "elevation: expected degrees within ±360, got 720"],
      [{ ...ok, wrist: [1, 2] }, "wrist: expected 3 numbers (twist, flexion, deviation), got 2"],
      [{ ...ok, elevationMode: "polar" }, 'elevationMode: expected "swing" or "spherical", got "polar"'],
      [{ ...ok, articulator: "leftIndexTipp" }, 'articulator: unknown landmark "leftIndexTipp" (did you mean "leftIndexTip"?)'],
      [{ ...ok, articulator: { joint: "leftHand", offset: [0, 0] } }, "articulator.offset: expected 3 numbers ([x, y, z] in metres, in that joint's frame), got 2"],
      [{ ...ok, pose: { joints: { leftHand: { angles: [0, 0] } } } }, "pose.joints.leftHand.angles: expected 3 numbers (twist, flexion, deviation), got 2"],
      [{ ...ok, targte: [0, 0, 0] }, 'request: unknown field "targte" (did you mean "target"?)'],
      [[1, 2], "request: expected a solve request"],
    ];
    for (const [request, message] of cases) expect(errorOf("solve", request).message.startsWith(message), `${errorOf("solve", request).message} ≠ ${message}`).toBe(true);
    expect(errorOf("solve", { arm: "left", target: [0, 1, 0] }).message).toMatch(/^articulator: expected a left-hand landmark name .*got nothing/);
  });
});

describe("subnormal input (a counterexample of the fuzz test, seed 20261214)", () => {
  it("solves an upside-down figure whose root quaternion has a subnormal component without NaN", () => {
    const pose = { root: { rotation: [1, 0, 5e-323, 0] } };
    const shoulder = run("fk", { pose }).positions.rightUpperArm;
    // Straight ahead in the world is straight behind the shoulder of the upside-down figure.
    const res = run("solve", { pose, arm: "right", articulator: { joint: "rightHand", offset: [0, 0, 0] }, target: [shoulder[0], shoulder[1], shoulder[2] + 4.17] });
    expect(res.status).toBe("unreachable");
    expect(res.pose.joints.rightUpperArm.angles.every(Number.isFinite)).toBe(true);
    expect(Math.abs(dist(res.articulator, [shoulder[0], shoulder[1], shoulder[2] + 4.17]) - res.distance)).toBeLessThanOrEqual(1e-9);
  });

  it("swingQuat turns by a subnormal cross product into a unit quaternion", () => {
    const q = quat();
    expect(swingQuat(q, vec3(0, 0, 1), vec3(5e-323, 0, -1))).toBe(true);
    expect(Math.hypot(q[0], q[1], q[2], q[3])).toBeCloseTo(1, 15);
    expect(Array.from(q).map((v) => Math.abs(v))).toEqual([0, 1, 0, Math.abs(q[3])]);
  });
});

describe("recover", () => {
  it("returns IK parameters that solve turns back into the same pose", () => {
    for (const elevationMode of ["swing", "spherical"]) {
      const { ik } = run("recover", { pose: bentPose, arm: "left", articulator: "leftRingTip", elevationMode });
      expect(ik.elevationMode).toBe(elevationMode);
      expect(ik.distance).toBe(0);
      const res = run("solve", { pose: { ...bentPose, joints: { ...bentPose.joints, leftUpperArm: { angles: [0, 0, 0] } } }, arm: "left", articulator: "leftRingTip", elevationMode, target: ik.target, elevation: ik.elevation, wrist: ik.wrist });
      for (const name of ["leftUpperArm", "leftLowerArm", "leftHand"]) {
        res.pose.joints[name].angles.forEach((a: number, k: number) => expect(Math.abs(a - (bentPose.joints as Json)[name].angles[k])).toBeLessThanOrEqual(ONE_NANORADIAN_IN_DEGREES));
      }
    }
  });

  it("gives the rest pose's parameters without a pose field being optional", () => {
    expect(errorOf("recover", { arm: "left", articulator: "leftIndexTip" }).field).toBe("pose");
    const rest = createPose(model);
    expect(rest.angles.every((a) => a === 0)).toBe(true);
    const { ik } = run("recover", { pose: {}, arm: "right", articulator: "rightPalm" });
    expect(ik.elbow).toBe(0);
    expect(ik.wrist).toEqual([0, 0, 0]);
  });
});

describe("the final output check", () => {
  it("refuses to write a non-finite number, naming where it is (a bug, not output)", () => {
    const broken = { summary: "", run: () => ({ ik: { wrist: [0, Number.NaN, 0] } }) };
    expect(() => respond(broken, "{}")).toThrow("internal error: response.ik.wrist[1] is not a finite number");
    expect(() => respond(broken, "{}")).not.toThrow(RequestError);
  });
});
