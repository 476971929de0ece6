/**
 * Issue 17: the solve's atan2-free aim (aimRotationScaled) against the atan2 form (swingQuat) it
 * replaced, up to the singular direction straight behind the shoulder (−y), where a plain
 * half-angle form (y × u, 1 + y·u) loses digits — and the two swing–twist decompositions.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { aimRotationScaled } from "../src/core/armGeometry.ts";
import { createArmChain, createArmIk, createBodyModel, quat, swingQuat, swingTwistAngles, vec3 } from "../src/core/index.ts";

describe("aimRotationScaled (issue 17)", () => {
  it("equals the atan2 form within 1e-15 from 0.1 rad down to 1e-13 rad from the singular direction, any azimuth and distance", () => {
    const ik = createArmIk("right", { joint: 0, offset: vec3() });
    const t = new Float64Array(4), out = quat(), ref = quat();
    let worst = 0, worstNaive = 0;
    for (const eps of [1e-1, 1e-3, 1e-5, 1e-7, 1e-9, 1e-11, 1e-13]) {
      for (let k = 0; k < 200; k++) {
        const az = (2 * Math.PI * k) / 200, d = 0.3 + 0.001 * k;
        t[0] = d * Math.sin(eps) * Math.cos(az);
        t[1] = -d * Math.cos(eps);
        t[2] = d * Math.sin(eps) * Math.sin(az);
        t[3] = Math.hypot(t[0], t[1], t[2]);
        aimRotationScaled(t, ik, out);
        const u = vec3(t[0] / t[3], t[1] / t[3], t[2] / t[3]);
        expect(swingQuat(ref, vec3(0, 1, 0), u)).toBe(true);
        for (let i = 0; i < 4; i++) worst = Math.max(worst, Math.abs(out[i] - ref[i]));
        const n = Math.hypot(u[2], u[0], 1 + u[1]);
        worstNaive = Math.max(worstNaive, Math.abs((1 + u[1]) / n - ref[3]));
      }
    }
    // Measured: 3.3e-16; the plain half-angle form 2.3e-9 (at 1e-7 rad).
    expect(worst).toBeLessThanOrEqual(1e-15);
    expect(worstNaive).toBeGreaterThan(1e-9);
  });
});

describe("aimRotationScaled, spherical mode (issue 17)", () => {
  /** The paper's form R_z(θa)·R_x(φa) from the angles, as aimRotation computes it. */
  function reference(out: Float64Array, t: Float64Array): void {
    const d = t[3], dx = t[0] / d, dy = t[1] / d, dz = t[2] / d;
    const phi = Math.atan2(dz, Math.hypot(dx, dy)), theta = Math.atan2(-dx, dy);
    const az = Math.sin(0.5 * theta), aw = Math.cos(0.5 * theta), bx = Math.sin(0.5 * phi), bw = Math.cos(0.5 * phi);
    out.set([aw * bx, az * bx, az * bw, aw * bw]);
  }
  it("equals the angle form within 4.5e-16 from 0.1 rad down to 1e-11 rad from the poles (±z) and from θa = ±π (−y), any azimuth and distance", () => {
    const ik = createArmIk("right", { joint: 0, offset: vec3() }, "spherical");
    const t = new Float64Array(4), out = quat(), ref = quat();
    let worst = 0;
    for (const eps of [1e-1, 1e-3, 1e-5, 1e-7, 1e-9, 1e-11]) {
      for (let k = 0; k < 200; k++) {
        const az = (2 * Math.PI * k) / 200, d = 0.3 + 0.001 * k;
        for (const where of ["up", "down", "behind"] as const) {
          if (where === "behind") {
            // θa near ±π: the target behind the shoulder (t_y < 0), just off the y–z plane
            t[0] = d * Math.sin(eps) * Math.cos(az);
            t[1] = -d * Math.cos(eps);
            t[2] = d * Math.sin(eps) * Math.sin(az);
          } else {
            const s = where === "up" ? -1 : 1;
            t[0] = d * Math.sin(eps) * Math.cos(az);
            t[1] = d * Math.sin(eps) * Math.sin(az);
            t[2] = s * d * Math.cos(eps);
          }
          t[3] = Math.hypot(t[0], t[1], t[2]);
          aimRotationScaled(t, ik, out);
          reference(ref, t);
          // A rotation's quaternion up to sign (at θa = ±π exactly the two forms may take either).
          const sign = out[0] * ref[0] + out[1] * ref[1] + out[2] * ref[2] + out[3] * ref[3] < 0 ? -1 : 1;
          for (let i = 0; i < 4; i++) worst = Math.max(worst, Math.abs(sign * out[i] - ref[i]));
          expect(Math.hypot(out[0], out[1], out[2], out[3])).toBeCloseTo(1, 15);
          expect(Math.abs(ik.thetaA - Math.atan2(-t[0], t[1]))).toBeLessThanOrEqual(1e-15);
        }
      }
    }
    // Measured: 2.2e-16 (one unit in the last place).
    expect(worst).toBeLessThanOrEqual(4.5e-16);
  });
  it("keeps the previous θa straight above the shoulder, never NaN", () => {
    const ik = createArmIk("right", { joint: 0, offset: vec3() }, "spherical");
    ik.thetaA = 0.7;
    const out = quat(), ref = quat();
    const t = Float64Array.of(0, 0, -0.4, 0.4);
    aimRotationScaled(t, ik, out);
    expect(ik.thetaA).toBe(0.7);
    expect(ik.phiA).toBeCloseTo(-Math.PI / 2, 15);
    const az = Math.sin(0.35), aw = Math.cos(0.35), bx = Math.sin(-Math.PI / 4), bw = Math.cos(-Math.PI / 4);
    ref.set([aw * bx, az * bx, az * bw, aw * bw]);
    for (let i = 0; i < 4; i++) expect(Math.abs(out[i] - ref[i])).toBeLessThanOrEqual(1e-15);
  });
});

describe("swingTwistAngles without sin/cos (issue 17)", () => {
  const model = createBodyModel();
  const joint = createArmChain(model, "right").shoulderJoint;
  it("matches the geometric decomposition (swing from the turned twist axis) within 1e-14 rad for any rotation, also unnormalised (seed 1707)", () => {
    const q = quat(), n = quat(), a = new Float64Array(3), b = new Float64Array(3);
    const unit = fc.double({ min: -1, max: 1, noNaN: true });
    fc.assert(
      fc.property(unit, unit, unit, unit, fc.double({ min: 1e-3, max: 1e3, noNaN: true }), (x, y, z, w, scale) => {
        const len = Math.hypot(x, y, z, w);
        fc.pre(len > 1e-3);
        n.set([x / len, y / len, z / len, w / len]);
        // Keep away from the 180° swing, where the decomposition itself is ill-conditioned.
        const p = n[0] * joint.dofs[2].axis[0] + n[1] * joint.dofs[2].axis[1] + n[2] * joint.dofs[2].axis[2];
        fc.pre(p * p + n[3] * n[3] > 1e-6);
        q.set([n[0] * scale, n[1] * scale, n[2] * scale, n[3] * scale]);
        swingTwistAngles(a, joint, q, 0);
        reference(b, n);
        for (let k = 0; k < 3; k++) expect(Math.abs(a[k] - b[k])).toBeLessThanOrEqual(1e-14);
      }),
      { seed: 1707, numRuns: 3000 },
    );
  });

  /** Swing = the minimal rotation from the twist axis t to q·t; twist = swing⁻¹·q (the pre-issue-17 route). */
  function reference(out: Float64Array, q: Float64Array): void {
    const [a0, a1, t] = [joint.dofs[0].axis, joint.dofs[1].axis, joint.dofs[2].axis];
    const [x, y, z, w] = q;
    const tx = 2 * (y * t[2] - z * t[1]), ty = 2 * (z * t[0] - x * t[2]), tz = 2 * (x * t[1] - y * t[0]);
    const d = [t[0] + w * tx + (y * tz - z * ty), t[1] + w * ty + (z * tx - x * tz), t[2] + w * tz + (x * ty - y * tx)];
    const s = quat();
    swingQuat(s, t, d);
    // twist = s⁻¹·q
    const tw = [
      s[3] * x - s[0] * w - s[1] * z + s[2] * y,
      s[3] * y + s[0] * z - s[1] * w - s[2] * x,
      s[3] * z - s[0] * y + s[1] * x - s[2] * w,
      s[3] * w + s[0] * x + s[1] * y + s[2] * z,
    ];
    const sn = Math.hypot(s[0], s[1], s[2]);
    const angle = 2 * Math.atan2(sn, s[3]);
    const k = sn > 0 ? angle / sn : 2;
    out[0] = k * (s[0] * a0[0] + s[1] * a0[1] + s[2] * a0[2]);
    out[1] = k * (s[0] * a1[0] + s[1] * a1[1] + s[2] * a1[2]);
    let tw2 = 2 * Math.atan2(tw[0] * t[0] + tw[1] * t[1] + tw[2] * t[2], tw[3]);
    if (tw2 > Math.PI) tw2 -= 2 * Math.PI;
    else if (tw2 <= -Math.PI) tw2 += 2 * Math.PI;
    out[2] = tw2;
  }
});
