import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  type Articulator,
  type Pose,
  clonePose,
  createArmIk,
  createArticulator,
  createPose,
  distance3,
  forwardKinematics,
  jointRotation,
  quat,
  recoverArm,
  setAngle,
  slerpQuat,
  solveArm,
  angleBetweenQuat,
} from "../src/core/index.ts";
import {
  type Animation,
  type Easing,
  type Interpolation,
  type InterpolationMode,
  createAnimation,
  createContact,
  createEvaluator,
  ease,
  evaluate,
  findKey,
  keyPose,
  linePoint,
  removeKey,
  retimeKey,
  trackDofs,
  trackNames,
} from "../src/animation/index.ts";
import { anglesArb } from "./support/arbitraries.ts";
import { articulatorWorld, createRig } from "./support/rig.ts";
import { skinGoalOn } from "./support/skinGoal.ts";

const rig = createRig();
const { model } = rig;
const easingArb = fc.constantFrom<Easing>("linear", "in", "out", "inOut");
const modeArb = fc.constantFrom<InterpolationMode>("joint", "path", "hold");
const rightArm = trackDofs(model, "rightArm");
const rightIndexTip = createArticulator(model, "right", "rightIndexTip");

/** Angles in the middle part of every range: away from the limits the arm can still move. */
function moderateAngles(scale: number) {
  return anglesArb(model, () => true).map((a) => {
    const out = a.slice();
    for (const j of model.joints) {
      j.dofs.forEach((d, k) => {
        const mid = (d.min + d.max) / 2;
        out[j.dofOffset + k] = mid + (a[j.dofOffset + k] - mid) * scale;
      });
    }
    return out;
  });
}

function poseFrom(angles: Float64Array): Pose {
  const pose = createPose(model);
  pose.angles.set(angles);
  return pose;
}

function sampleTimes(end: number, count: number): number[] {
  return Array.from({ length: count + 1 }, (_, i) => (end * i) / count);
}

/** A pose with the right hand in front of the face (index tip a few cm from the mouth). */
function handAtFace(): Pose {
  const pose = createPose(model);
  setAngle(model, pose, "rightUpperArm", "swingForward", 1.0);
  setAngle(model, pose, "rightLowerArm", "flexion", 1.9);
  const ik = createArmIk("right", rightIndexTip);
  recoverArm(model, rig.chains.right, pose, rig.data, ik);
  forwardKinematics(model, pose, rig.data);
  ik.target.set(rig.data.landmarkPosition[model.landmarkIndex.get("mouth")!]);
  ik.target[2] += 0.05;
  solveArm(model, rig.chains.right, pose, rig.data, ik);
  return pose;
}

describe("animation edits", () => {
  it("keeps tracks time-sorted, ids unique, replaces a key at the same time, retimes and removes", () => {
    const animation = createAnimation(model);
    const pose = createPose(model);
    const body = keyPose(animation, { part: "body", time: 1, pose });
    expect(body.map((k) => k.track)).toEqual([...trackNames]);
    expect(new Set(body.map((k) => k.id)).size).toBe(5);
    keyPose(animation, { part: "rightArm", time: 0.5, pose });
    const replacing = keyPose(animation, { part: "rightArm", time: 1, pose })[0];
    expect(animation.tracks.rightArm.keys.map((k) => k.time)).toEqual([0.5, 1]);
    expect(animation.tracks.rightArm.keys[1].id).toBe(replacing.id);
    retimeKey(animation, replacing.id, 0.2);
    expect(animation.tracks.rightArm.keys.map((k) => k.id)[0]).toBe(replacing.id);
    expect(removeKey(animation, replacing.id)?.id).toBe(replacing.id);
    expect(findKey(animation, replacing.id)).toBeUndefined();
    expect(() => retimeKey(animation, body[0].id, -1)).toThrow(/^time:/);
  });

  it("rejects path interpolation on a track that has no IK", () => {
    const animation = createAnimation(model);
    expect(() => keyPose(animation, { part: "torso", time: 0, pose: createPose(model), interpolation: { torso: { mode: "path" } } })).toThrow(
      /interpolation\.torso\.mode/,
    );
  });

  it("eases from exactly 0 to exactly 1, monotonically", () => {
    for (const e of ["linear", "in", "out", "inOut"] as const) {
      expect(ease(e, 0)).toBe(0);
      expect(ease(e, 1)).toBe(1);
      for (let u = 0; u < 1; u += 0.01) expect(ease(e, u + 0.01)).toBeGreaterThanOrEqual(ease(e, u));
    }
  });
});

describe("interpolation modes", () => {
  it("every mode passes through its keys exactly (seed 11)", () => {
    const interp = fc.record({ mode: modeArb, curve: fc.constantFrom("line" as const, "spline" as const), ease: easingArb });
    fc.assert(
      fc.property(fc.array(fc.tuple(moderateAngles(0.6), interp), { minLength: 2, maxLength: 4 }), (keys) => {
        const animation = createAnimation(model);
        const poses = keys.map(([angles]) => poseFrom(angles));
        keys.forEach(([, i], n) => {
          const interpolation = { leftArm: i, rightArm: i, torso: { ...i, mode: i.mode === "path" ? "joint" : i.mode } as Interpolation };
          keyPose(animation, { part: "body", time: n * 0.4, pose: poses[n], interpolation });
        });
        const ev = createEvaluator(model);
        const out = createPose(model);
        poses.forEach((p, n) => {
          evaluate(animation, n * 0.4, out, ev);
          for (let i = 0; i < out.angles.length; i++) expect(Math.abs(out.angles[i] - p.angles[i])).toBeLessThan(1e-9);
        });
      }),
      { seed: 11, numRuns: 60 },
    );
  });

  it("path mode keeps the articulator on the straight segment within 1e-9 m at every frame, torso moving (seed 12)", () => {
    const delta = fc.double({ min: -0.12, max: 0.12, noNaN: true });
    fc.assert(
      fc.property(
        moderateAngles(0.5),
        fc.tuple(delta, delta, delta),
        fc.double({ min: -0.5, max: 0.5, noNaN: true }),
        fc.double({ min: -0.1, max: 0.1, noNaN: true }),
        easingArb,
        (angles, move, elevationChange, spineTurn, easing) => {
          const a = poseFrom(angles);
          const ik = createArmIk("right", rightIndexTip);
          recoverArm(model, rig.chains.right, a, rig.data, ik);
          const b = clonePose(a);
          ik.target[0] += move[0];
          ik.target[1] += move[1];
          ik.target[2] += move[2];
          ik.elevation += elevationChange;
          setAngle(model, b, "spine", "twist", a.angles[model.joints[model.jointIndex.spine].dofOffset + 2] + spineTurn);
          solveArm(model, rig.chains.right, b, rig.data, ik);
          fc.pre(ik.status === "ok");
          const animation = createAnimation(model);
          const interpolation = { rightArm: { mode: "path" as const, curve: "line" as const, ease: easing } };
          const [, , ka] = keyPose(animation, { part: "body", time: 0, pose: a, arms: { right: { articulator: rightIndexTip } }, interpolation });
          const [, , kb] = keyPose(animation, { part: "body", time: 1, pose: b, arms: { right: { articulator: rightIndexTip } } });
          const ev = createEvaluator(model);
          const out = createPose(model);
          const onLine = new Float64Array(3);
          for (const t of sampleTimes(1, 40)) {
            evaluate(animation, t, out, ev);
            expect(ev.status.right).toBe("ok"); // with avoidance (the default) the last key too is placed by its IK
            linePoint(onLine, ka.arm!.target, kb.arm!.target, ease(easing, t));
            expect(distance3(articulatorWorld(rig, out, rightIndexTip), onLine)).toBeLessThan(1e-9);
          }
        },
      ),
      { seed: 12, numRuns: 40 },
    );
  });

  it("joint mode is the angle interpolation; it equals the slerp of local rotations for one-axis motion (seed 13)", () => {
    // For each joint only one DOF differs between the keys (for the shoulder: its twist), by less than π.
    const changes = fc.array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: model.joints.length, maxLength: model.joints.length });
    fc.assert(
      fc.property(moderateAngles(0.5), changes, fc.double({ min: 0, max: 1, noNaN: true }), easingArb, (angles, change, u, easing) => {
        const a = poseFrom(angles);
        const b = clonePose(a);
        for (const j of model.joints) {
          if (j.dofs.length === 0) continue;
          const k = j.rotation === "swingTwist" ? 2 : Math.floor(Math.abs(change[j.index]) * 7) % j.dofs.length;
          const d = j.dofs[k];
          const i = j.dofOffset + k;
          b.angles[i] = Math.min(d.max, Math.max(d.min, a.angles[i] + change[j.index] * 0.8));
        }
        const animation = createAnimation(model);
        keyPose(animation, { part: "body", time: 0, pose: a, interpolation: { leftArm: { ease: easing }, rightArm: { ease: easing }, torso: { ease: easing }, leftHand: { ease: easing }, rightHand: { ease: easing } } });
        keyPose(animation, { part: "body", time: 2, pose: b });
        const out = createPose(model);
        evaluate(animation, 2 * u, out, createEvaluator(model));
        const s = ease(easing, u);
        const qa = quat(), qb = quat(), qs = quat(), q = quat();
        for (const j of model.joints) {
          for (let k = 0; k < j.dofs.length; k++) {
            const i = j.dofOffset + k;
            expect(out.angles[i]).toBeCloseTo((1 - s) * a.angles[i] + s * b.angles[i], 14);
          }
          jointRotation(qa, j, a.angles);
          jointRotation(qb, j, b.angles);
          slerpQuat(qs, qa, qb, s);
          jointRotation(q, j, out.angles);
          expect(angleBetweenQuat(q, qs)).toBeLessThan(1e-9);
        }
      }),
      { seed: 13, numRuns: 60 },
    );
  });

  it("hold keeps the first key's values until the next key", () => {
    const animation = createAnimation(model);
    const a = handAtFace();
    const b = createPose(model);
    keyPose(animation, { part: "rightArm", time: 0, pose: a, interpolation: { rightArm: { mode: "hold" } } });
    keyPose(animation, { part: "rightArm", time: 1, pose: b });
    const out = createPose(model);
    // Without avoidance: the keyed angles exactly (with it, a held key is placed by its IK, outside the body).
    evaluate(animation, 0.999, out, createEvaluator(model, { collisions: "ignore" }));
    for (const i of rightArm) expect(out.angles[i]).toBe(a.angles[i]);
  });

  it("the spline passes through every keyed target and leaves the straight line between them", () => {
    const animation = createAnimation(model);
    const base = handAtFace();
    const targets: Float64Array[] = [];
    const ik = createArmIk("right", rightIndexTip);
    recoverArm(model, rig.chains.right, base, rig.data, ik);
    const start = ik.target.slice();
    for (let n = 0; n < 4; n++) {
      const p = clonePose(base);
      ik.target[0] = start[0] + 0.08 * Math.cos(n);
      ik.target[1] = start[1] + 0.08 * Math.sin(n);
      solveArm(model, rig.chains.right, p, rig.data, ik);
      targets.push(ik.target.slice());
      keyPose(animation, { part: "rightArm", time: n * 0.5, pose: p, arms: { right: { articulator: rightIndexTip } }, interpolation: { rightArm: { mode: "path", curve: "spline", ease: "linear" } } });
    }
    const ev = createEvaluator(model);
    const out = createPose(model);
    targets.forEach((t, n) => {
      evaluate(animation, n * 0.5, out, ev);
      expect(distance3(articulatorWorld(rig, out, rightIndexTip), t)).toBeLessThan(1e-9);
    });
    evaluate(animation, 0.75, out, ev);
    const mid = new Float64Array(3);
    linePoint(mid, targets[1], targets[2], 0.5);
    expect(distance3(articulatorWorld(rig, out, rightIndexTip), mid)).toBeGreaterThan(1e-3);
  });
});

describe("contacts", () => {
  const mouth = createContact(model, { landmark: "mouth" });
  const torsoArb = fc.array(moderateAngles(0.35), { minLength: 3, maxLength: 3 });

  function withTorso(animation: Animation, torsos: Float64Array[], end: number): void {
    torsos.forEach((angles, n) => {
      const p = poseFrom(angles);
      p.rootPosition[0] = 0.1 * n;
      keyPose(animation, { part: "torso", time: (end * n) / (torsos.length - 1), pose: p });
    });
  }

  function expectPinned(animation: Animation, articulator: Articulator, end: number): void {
    const ev = createEvaluator(model);
    const out = createPose(model);
    for (const t of sampleTimes(end, 30)) {
      evaluate(animation, t, out, ev);
      expect(ev.status.right).toBe("ok"); // every frame is solved onto the contact
      const at = articulatorWorld(rig, out, articulator);
      // On the skin: the fingertip's skin on the lips (contactTarget at the played pose).
      expect(distance3(at, skinGoalOn(model, out, "mouth", articulator))).toBeLessThan(1e-9);
    }
  }

  it("a pin between two keys holds within 1e-9 m while torso and head move, in joint and path mode (seed 14)", () => {
    fc.assert(
      fc.property(torsoArb, modeArb.filter((m) => m !== "hold"), easingArb, (torsos, mode, easing) => {
        const animation = createAnimation(model);
        const arms = { right: { articulator: rightIndexTip, contact: mouth } };
        keyPose(animation, { part: "rightArm", time: 0, pose: handAtFace(), arms, interpolation: { rightArm: { mode, ease: easing } } });
        keyPose(animation, { part: "rightArm", time: 1, pose: handAtFace(), arms });
        withTorso(animation, torsos, 1);
        expectPinned(animation, rightIndexTip, 1);
      }),
      { seed: 14, numRuns: 30 },
    );
  });

  it("a held contact key keeps the pin while the torso moves (seed 15)", () => {
    fc.assert(
      fc.property(torsoArb, (torsos) => {
        const animation = createAnimation(model);
        keyPose(animation, { part: "rightArm", time: 0, pose: handAtFace(), arms: { right: { articulator: rightIndexTip, contact: mouth } } });
        withTorso(animation, torsos, 2);
        expectPinned(animation, rightIndexTip, 2);
      }),
      { seed: 15, numRuns: 20 },
    );
  });

  it("leaving a contact in joint mode starts exactly at the contact though the torso moved since keying", () => {
    const animation = createAnimation(model);
    keyPose(animation, { part: "rightArm", time: 1, pose: handAtFace(), arms: { right: { articulator: rightIndexTip, contact: mouth } } });
    keyPose(animation, { part: "rightArm", time: 2, pose: createPose(model) });
    const bent = createPose(model);
    setAngle(model, bent, "chest", "flexion", 0.2);
    setAngle(model, bent, "neck", "twist", 0.3);
    keyPose(animation, { part: "torso", time: 0, pose: bent });
    const out = createPose(model);
    const ev = createEvaluator(model);
    evaluate(animation, 1, out, ev);
    expect(distance3(articulatorWorld(rig, out, rightIndexTip), skinGoalOn(model, out, "mouth", rightIndexTip))).toBeLessThan(1e-9);
    evaluate(animation, 1.5, out, ev);
    expect(distance3(articulatorWorld(rig, out, rightIndexTip), rig.data.landmarkPosition[model.landmarkIndex.get("mouth")!])).toBeGreaterThan(0.01);
  });

  it("names the field of a bad contact", () => {
    expect(() => createContact(model, { landmark: "elbowTip" })).toThrow(/^contact\.landmark: unknown landmark/);
    expect(() => createContact(model, { landmark: "rightIndexTip" })).toThrow(/not on the torso or head/);
    expect(() => createContact(model, { joint: "leftHand", offset: [0, 0, 0] })).toThrow(/^contact\.joint:/);
  });
});
