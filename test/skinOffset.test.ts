// The direction-dependent skin offset of an articulator at a contact (core/collision/skinContact.ts):
// its closed form against hand-made cases, its bounds and continuity, and the contact it makes —
// the articulator's skin shape touching the body capsule without entering it.
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { createArticulator, createBodyModel, createFkData, createPose, dofIndex, forwardKinematics, rotateVec3, vec3 } from "../src/core/index.ts";
import {
  articulatorSkinOffset,
  capsuleSkinOffset,
  collisionModelOf,
  createCapsulePlacement,
  placeCapsules,
  segmentDistanceSquared,
  segmentResult,
  skinContactTarget,
} from "../src/core/collision/index.ts";
import { createContact } from "../src/animation/index.ts";
import { contactTarget } from "../src/animation/skinContact.ts";
import { createAppDocument } from "../src/app/state/appDocument.ts";
import { DocumentStore } from "../src/app/state/documentStore.ts";
import { bindTarget } from "../src/app/state/ikEdits.ts";
import { Rig } from "../src/app/state/rig.ts";

const model = createBodyModel();
const collision = collisionModelOf(model);
const deg = Math.PI / 180;

const unit = (x: number, y: number, z: number) => {
  const l = Math.hypot(x, y, z);
  return vec3(x / l, y / l, z / l);
};

describe("capsuleSkinOffset (closed form)", () => {
  // A fingertip: the last finger capsule from the joint at the origin, its cap ending on the tip
  // landmark at L (the segment stops a radius short), the articulator on the tip.
  const L = 0.024, r = 0.0086;
  const a = vec3(0, 0, 0), b = vec3(L - r, 0, 0), tip = vec3(L, 0, 0);
  it("a fingertip end-on (the body faces its axis) is its own skin: 0 (≤ 1e-18 m); θ off the axis, r(1 − cos θ) (1e-15 m)", () => {
    expect(capsuleSkinOffset(a, b, r, tip, unit(1, 0, 0))).toBeLessThanOrEqual(1e-18);
    for (const t of [1, 5, 20, 45, 80, 90]) {
      const got = capsuleSkinOffset(a, b, r, tip, unit(Math.cos(t * deg), Math.sin(t * deg), 0));
      expect(Math.abs(got - r * (1 - Math.cos(t * deg)))).toBeLessThan(1e-15);
    }
  });
  it("a fingertip across (pad or side touching) is a radius off: r to 1e-15 m; a pad on its pad side is its depth under the skin; pointing away, capped at r", () => {
    for (const u of [unit(0, -1, 0), unit(0, 0, 1), unit(0, 0.6, -0.8), unit(-1, 0, 0), unit(-0.2, 1, 0)]) expect(Math.abs(capsuleSkinOffset(a, b, r, tip, u) - r)).toBeLessThan(1e-15);
    const pad = vec3(0.6 * L, -0.007, 0);
    expect(Math.abs(capsuleSkinOffset(a, b, r, pad, unit(0, -1, 0)) - (r - 0.007))).toBeLessThan(1e-15);
  });
  it("never NaN: zero-length capsules, zero and non-finite directions, a point far outside", () => {
    const cases: [Float64Array, Float64Array][] = [
      [tip, vec3(0, 0, 0)],
      [tip, vec3(Number.NaN, 0, 0)],
      [vec3(1, 1, 1), unit(1, 0, 0)],
    ];
    for (const [p, u] of cases) {
      const got = capsuleSkinOffset(a, b, r, p, u);
      expect(Number.isFinite(got)).toBe(true);
      expect(got).toBeGreaterThanOrEqual(0);
      expect(got).toBeLessThanOrEqual(r);
    }
    expect(capsuleSkinOffset(a, a, r, a, unit(0.3, 0.4, 0.5))).toBe(r); // a sphere, its centre
    expect(capsuleSkinOffset(a, a, r, vec3(r, 0, 0), unit(1, 0, 0))).toBe(0); // on a sphere's skin, facing out
    expect(capsuleSkinOffset(a, b, Number.NaN, tip, unit(1, 0, 0))).toBe(0);
  });

  const coord = fc.double({ min: -0.03, max: 0.03, noNaN: true });
  const vec = fc.tuple(coord, coord, coord);
  const dir = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })).filter(([x, y, z]) => Math.hypot(x, y, z) > 1e-3);
  it("within [0, r] and continuous in the direction: |δ(u) − δ(u′)| ≤ max(|a − p|, |b − p|)·|u − u′| (seed 1620)", () => {
    fc.assert(
      fc.property(vec, vec, vec, fc.double({ min: 0, max: 0.02, noNaN: true }), dir, dir, fc.double({ min: 0, max: 1e-3, noNaN: true }), (a0, b0, p0, radius, u0, w0, h) => {
        const A = vec3(...a0), B = vec3(...b0), P = vec3(...p0);
        const u = unit(...u0), w = unit(...w0);
        // u′ a short step from u toward w (an arc step of about h rad).
        const v = unit(u[0] + h * w[0], u[1] + h * w[1], u[2] + h * w[2]);
        const d1 = capsuleSkinOffset(A, B, radius, P, u), d2 = capsuleSkinOffset(A, B, radius, P, v);
        expect(d1).toBeGreaterThanOrEqual(0);
        expect(d1).toBeLessThanOrEqual(radius);
        const lip = Math.max(Math.hypot(A[0] - P[0], A[1] - P[1], A[2] - P[2]), Math.hypot(B[0] - P[0], B[1] - P[1], B[2] - P[2]));
        const step = Math.hypot(u[0] - v[0], u[1] - v[1], u[2] - v[2]);
        expect(Math.abs(d1 - d2)).toBeLessThanOrEqual(lip * step + 1e-15);
      }),
      { seed: 1620, numRuns: 2000 },
    );
  });
});

describe("skinContactTarget on the default figure", () => {
  const fk = createFkData(model);
  const placement = createCapsulePlacement(collision);
  const seg = new Float64Array(6), body = new Float64Array(6);

  /**
   * The articulator's capsule (its finger's last one, the cap ending on the tip) moved with the hand so that the articulator is on `target`, against the body capsule nearest
   * `point`: the gap between them (m; < 0 inside).
   */
  function gap(pose: ReturnType<typeof createPose>, tip: string, target: Float64Array): number {
    forwardKinematics(model, pose, fk);
    placeCapsules(collision, fk, placement);
    const art = createArticulator(model, "right", tip);
    const world = vec3();
    rotateVec3(world, fk.worldRotation[art.joint], art.offset);
    for (let k = 0; k < 3; k++) world[k] += fk.worldPosition[art.joint][k];
    const c = collision.capsules.find((c) => c.name === tip.replace("Tip", "Distal"))!;
    const e = placement.ends, o = 6 * c.index;
    for (let k = 0; k < 3; k++) {
      const shift = target[k] - world[k];
      seg[k] = e[o + k] + shift;
      seg[k + 3] = e[o + 3 + k] + shift;
    }
    let best = Infinity;
    for (const j of collision.body) {
      for (let k = 0; k < 6; k++) body[k] = e[6 * j + k];
      segmentDistanceSquared(seg, 0, body, 0);
      best = Math.min(best, Math.sqrt(segmentResult[0]) - c.radius - collision.capsules[j].radius);
    }
    return best;
  }

  it("the fingertip's skin touches the body capsule at the mouth and never enters it, however the hand is turned (seed 1621): gap in [−1e-9 m, 0.5 mm] (measured 0 to 0.395 mm, the head's curvature under the finger's side)", () => {
    const mouth = model.landmarkIndex.get("mouth")!;
    const art = createArticulator(model, "right", "rightMiddleTip");
    const wrist = ["twist", "flexion", "deviation"].map((d) => dofIndex(model, "rightHand", d));
    const elbow = dofIndex(model, "rightLowerArm", "flexion");
    let worst = 0, count = 0, least = 0;
    fc.assert(
      fc.property(fc.double({ min: -1.2, max: 1.2, noNaN: true }), fc.double({ min: -1.2, max: 1.2, noNaN: true }), fc.double({ min: -0.5, max: 0.5, noNaN: true }), fc.double({ min: 0, max: 2.4, noNaN: true }), (tw, fl, dv, el) => {
        const pose = createPose(model);
        pose.angles[wrist[0]] = tw;
        pose.angles[wrist[1]] = fl;
        pose.angles[wrist[2]] = dv;
        pose.angles[elbow] = el;
        forwardKinematics(model, pose, fk);
        const point = fk.landmarkPosition[mouth].slice();
        const target = skinContactTarget(model, pose, fk, collision, point, "right", art, vec3());
        const g = gap(pose, "rightMiddleTip", target);
        // The finger's axis against the body's normal: pointing away from the body (the far end of
        // the finger toward it, not a contact of the tip) the offset is capped at r and the shape does enter.
        const c = collision.capsules.find((c) => c.name === "rightMiddleDistal")!;
        const axis = vec3();
        rotateVec3(axis, fk.worldRotation[c.joint], unit(c.b[0] - c.a[0], c.b[1] - c.a[1], c.b[2] - c.a[2]));
        const off = Math.hypot(target[0] - point[0], target[1] - point[1], target[2] - point[2]);
        const along = [0, 1, 2].reduce((t, k) => t + axis[k] * (target[k] - point[k]), 0) / off;
        if (along > 0) return;
        least = Math.min(least, g);
        worst = Math.max(worst, g);
        count++;
        expect(g).toBeGreaterThanOrEqual(-1e-9);
        expect(g).toBeLessThanOrEqual(0.0005);
      }),
      { seed: 1621, numRuns: 400 },
    );
    expect(count).toBeGreaterThan(50);
    console.log(`skin shape to body capsule at the mouth: gap ≥ ${least} m, ≤ ${(worst * 1000).toFixed(3)} mm over ${count} hand orientations`);
  });

  it("end-on: a fingertip pointing into the head along the mouth's normal stands 0 off (≤ 1e-9 m), across it the finger's radius", () => {
    const pose = createPose(model);
    forwardKinematics(model, pose, fk);
    const art = createArticulator(model, "right", "rightIndexTip");
    const c = collision.capsules.find((c) => c.name === "rightIndexDistal")!;
    const axis = vec3();
    rotateVec3(axis, fk.worldRotation[c.joint], unit(c.b[0] - c.a[0], c.b[1] - c.a[1], c.b[2] - c.a[2]));
    const normal = vec3(-axis[0], -axis[1], -axis[2]);
    expect(articulatorSkinOffset(fk, collision, "right", art, normal)).toBeLessThanOrEqual(1e-9);
    const across = unit(axis[1], -axis[0], 0);
    expect(Math.abs(articulatorSkinOffset(fk, collision, "right", art, across) - c.radius)).toBeLessThan(1e-12);
  });
});

describe("contacts on the other hand and the app's snapping (the two bugs of the first skin contacts)", () => {
  it("a fingertip on the other palm is moved off that hand's capsules, not off the torso's: the target is the palm landmark moved along the palm capsule's normal by the tip's offset (1e-12 m)", () => {
    const fk = createFkData(model);
    const pose = createPose(model);
    pose.angles[dofIndex(model, "leftLowerArm", "flexion")] = 80 * deg;
    pose.angles[dofIndex(model, "rightLowerArm", "flexion")] = 80 * deg;
    const contact = createContact(model, { landmark: "leftPalm" }, "contact", "right");
    expect(contact.hand).toBe("left");
    const art = createArticulator(model, "right", "rightIndexTip");
    const target = contactTarget(model, pose, fk, contact, art, vec3());
    // The palm capsule's outward normal at the landmark and the offset along it.
    forwardKinematics(model, pose, fk);
    const placement = createCapsulePlacement(collision);
    placeCapsules(collision, fk, placement);
    const palm = collision.arms.left.palm, e = placement.ends;
    const point = fk.landmarkPosition[model.landmarkIndex.get("leftPalm")!];
    segmentDistanceSquared(e, 6 * palm, Float64Array.of(...point, ...point), 0);
    const t = segmentResult[1];
    const centre = [0, 1, 2].map((k) => e[6 * palm + k] + t * (e[6 * palm + 3 + k] - e[6 * palm + k]));
    const normal = unit(...([0, 1, 2].map((k) => point[k] - centre[k]) as [number, number, number]));
    const offset = articulatorSkinOffset(fk, collision, "right", art, normal);
    expect(offset).toBeGreaterThan(0.001);
    // The landmark is the other hand's skin (it is not pushed out to the round palm capsule): the
    // target is it moved along the palm capsule's normal by the tip's offset.
    for (let k = 0; k < 3; k++) expect(Math.abs(target[k] - (point[k] + offset * normal[k]))).toBeLessThan(1e-12);
  });

  it("a target snapped to the chin puts the articulator's skin on it: on its skin target at the pose it reached (1e-9 m), not the bare landmark", () => {
    const s = new DocumentStore(model, new Rig(model), createAppDocument(model));
    s.apply(bindTarget, { side: "right", binding: { kind: "landmark", name: "chin" } });
    const fk = createFkData(model);
    const art = s.rig.ik.right.articulator;
    const chin = createContact(model, { landmark: "chin" });
    const goal = contactTarget(model, s.doc.pose, fk, chin, art, vec3());
    const at = s.rig.articulatorPosition.right;
    expect(Math.hypot(at[0] - goal[0], at[1] - goal[1], at[2] - goal[2])).toBeLessThan(1e-9);
    const landmark = fk.landmarkPosition[model.landmarkIndex.get("chin")!];
    forwardKinematics(model, s.doc.pose, fk);
    expect(Math.hypot(at[0] - landmark[0], at[1] - landmark[1], at[2] - landmark[2])).toBeGreaterThan(0.002);
  });
});
