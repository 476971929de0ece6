/** The math kernels: results against definitions, and gl-matrix's aliasing guarantees. */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  angleBetweenQuat,
  axisAngleQuat,
  fromRotationVector,
  multiplyConjQuat,
  multiplyQuat,
  multiplyQuatConj,
  normalizeQuat,
  quat,
  rotateVec3,
  rotateVec3Inverse,
  swingQuat,
  toRotationVector,
  vec3,
  cross3,
  distance3,
  normalize3,
} from "../src/core/index.ts";

const unitQuat = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter((q) => Math.hypot(...q) > 0.1)
  .map((q) => normalizeQuat(quat(), q));
const vector = fc.tuple(fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true })).map((v) => vec3(...v));
const unitVector = vector.filter((v) => Math.hypot(...v) > 1e-3).map((v) => normalize3(vec3(), v));

describe("quaternions", () => {
  it("multiply composes rotations: (a·b)·v = a·(b·v) (seed 11)", () => {
    fc.assert(fc.property(unitQuat, unitQuat, vector, (a, b, v) => {
      const ab = multiplyQuat(quat(), a, b);
      const lhs = rotateVec3(vec3(), ab, v);
      const rhs = rotateVec3(vec3(), a, rotateVec3(vec3(), b, v));
      expect(distance3(lhs, rhs)).toBeLessThan(1e-12);
    }), { seed: 11, numRuns: 500 });
  });

  it("multiply, multiplyConj and multiplyQuatConj allow out to alias either input, and leave the other untouched (seed 12)", () => {
    fc.assert(fc.property(unitQuat, unitQuat, (a, b) => {
      for (const f of [multiplyQuat, multiplyConjQuat, multiplyQuatConj]) {
        const expected = f(quat(), a, b);
        const a1 = a.slice(), b1 = b.slice();
        f(a1, a1, b1);
        expect(angleBetweenQuat(a1, expected)).toBeLessThan(1e-12);
        expect(Array.from(b1)).toEqual(Array.from(b));
        const a2 = a.slice(), b2 = b.slice();
        f(b2, a2, b2);
        expect(angleBetweenQuat(b2, expected)).toBeLessThan(1e-12);
        expect(Array.from(a2)).toEqual(Array.from(a));
        const a3 = a.slice();
        expect(angleBetweenQuat(f(a3, a3, a3), f(quat(), a, a))).toBeLessThan(1e-12);
      }
    }), { seed: 12, numRuns: 300 });
  });

  it("rotateVec3Inverse undoes rotateVec3, also in place (seed 13)", () => {
    fc.assert(fc.property(unitQuat, vector, (q, v) => {
      const w = v.slice();
      rotateVec3(w, q, w);
      rotateVec3Inverse(w, q, w);
      expect(distance3(w, v)).toBeLessThan(1e-12);
    }), { seed: 13, numRuns: 500 });
  });

  it("rotation vectors round-trip, exactly near zero (seed 14)", () => {
    fc.assert(fc.property(vector.filter((v) => Math.hypot(...v) < Math.PI - 1e-6), (v) => {
      const back = toRotationVector(vec3(), fromRotationVector(quat(), v[0], v[1], v[2]));
      expect(distance3(back, v)).toBeLessThan(1e-12);
    }), { seed: 14, numRuns: 500 });
    const tiny = toRotationVector(vec3(), fromRotationVector(quat(), 1e-20, -2e-20, 0));
    expect(tiny[0]).toBeCloseTo(1e-20, 30);
  });

  it("swingQuat is the minimal rotation from a to b, precise right up to the opposite direction (seed 15)", () => {
    fc.assert(fc.property(unitVector, unitVector, (a, b) => {
      fc.pre(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] > -1 + 1e-9);
      const q = quat();
      expect(swingQuat(q, a, b)).toBe(true);
      expect(distance3(rotateVec3(vec3(), q, a), b)).toBeLessThan(1e-14);
      // minimal: its axis is perpendicular to both (zero twist about a)
      const axis = vec3(q[0], q[1], q[2]);
      expect(Math.abs(axis[0] * a[0] + axis[1] * a[1] + axis[2] * a[2])).toBeLessThan(1e-14);
    }), { seed: 15, numRuns: 500 });
    const q = quat();
    const a = vec3(0, 1, 0), b = normalize3(vec3(), vec3(1e-11, -1, 0));
    expect(swingQuat(q, a, b)).toBe(true);
    expect(distance3(rotateVec3(vec3(), q, a), b)).toBeLessThan(1e-15);
    const before = q.slice();
    expect(swingQuat(q, a, vec3(0, -1, 0))).toBe(false);
    expect(Array.from(q)).toEqual(Array.from(before));
  });

  it("axisAngleQuat turns by the right-hand rule", () => {
    const v = rotateVec3(vec3(), axisAngleQuat(quat(), vec3(0, 0, 1), Math.PI / 2), vec3(1, 0, 0));
    expect(distance3(v, vec3(0, 1, 0))).toBeLessThan(1e-15);
    expect(distance3(cross3(vec3(), vec3(1, 0, 0), vec3(0, 1, 0)), vec3(0, 0, 1))).toBe(0);
  });
});
