/**
 * The joint angles that best give a wanted local rotation — what a free-rotation gizmo needs,
 * since most joints turn about fewer or differently ordered axes than a free rotation has.
 * Swing–twist joints invert exactly; Euler joints take a few damped Gauss–Newton steps from the
 * current angles (so the answer stays on the branch the user is on).
 */
import type { JointDef } from "../../core/bodyModel.ts";
import { jointRotation, swingTwistAngles } from "../../core/jointRotation.ts";
import { type ReadonlyQuat, multiplyConjQuat, quat, toRotationVector } from "../../core/math/quat.ts";
import { vec3 } from "../../core/math/vec3.ts";

const _q = quat();
const _d = quat();
const _r = vec3();
const _rh = vec3();
const STEP = 1e-6;

function residual(joint: JointDef, angles: Float64Array, wanted: ReadonlyQuat, out: Float64Array): void {
  jointRotation(_q, joint, angles, 0);
  multiplyConjQuat(_d, _q, wanted);
  toRotationVector(out, _d);
}

/** Writes into `angles` (the joint's own, starting at 0; holds the starting guess) the fitted angles. */
export function fitJointAngles(joint: JointDef, wanted: ReadonlyQuat, angles: Float64Array): void {
  const n = joint.dofs.length;
  if (n === 0) return;
  if (joint.rotation === "swingTwist") {
    swingTwistAngles(angles, joint, wanted, 0);
    return;
  }
  const J = new Float64Array(3 * n);
  for (let iter = 0; iter < 12; iter++) {
    residual(joint, angles, wanted, _r);
    if (Math.hypot(_r[0], _r[1], _r[2]) < 1e-10) return;
    for (let k = 0; k < n; k++) {
      angles[k] += STEP;
      residual(joint, angles, wanted, _rh);
      angles[k] -= STEP;
      for (let i = 0; i < 3; i++) J[i * n + k] = (_rh[i] - _r[i]) / STEP;
    }
    // Solve (JᵀJ + λI) Δ = −Jᵀ r by Gaussian elimination (n ≤ 3).
    const A = new Float64Array(n * (n + 1));
    for (let a = 0; a < n; a++) {
      for (let b = 0; b < n; b++) {
        let s = a === b ? 1e-9 : 0;
        for (let i = 0; i < 3; i++) s += J[i * n + a] * J[i * n + b];
        A[a * (n + 1) + b] = s;
      }
      let g = 0;
      for (let i = 0; i < 3; i++) g -= J[i * n + a] * _r[i];
      A[a * (n + 1) + n] = g;
    }
    for (let c = 0; c < n; c++) {
      const pivot = A[c * (n + 1) + c];
      if (Math.abs(pivot) < 1e-15) return;
      for (let r = 0; r < n; r++) {
        if (r === c) continue;
        const f = A[r * (n + 1) + c] / pivot;
        for (let k = c; k <= n; k++) A[r * (n + 1) + k] -= f * A[c * (n + 1) + k];
      }
    }
    for (let k = 0; k < n; k++) angles[k] += A[k * (n + 1) + n] / A[k * (n + 1) + k];
  }
}
