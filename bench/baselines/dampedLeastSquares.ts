/**
 * BASELINE, not part of elbowroom: a textbook damped-least-squares (Levenberg–Marquardt) IK for
 * the same arm, written here because no maintained npm package provides one for a custom chain.
 * It follows Buss, "Introduction to Inverse Kinematics with Jacobian Transpose, Pseudoinverse and
 * Damped Least Squares methods" (2004), §5: Δθ = Jᵀ(J·Jᵀ + λ²I)⁻¹·e, with the error e clamped to
 * a maximum step.
 *
 * Unknowns: the shoulder's rotation (3 DOF, updated by a rotation vector in the collar frame) and
 * the elbow's flexion (1 DOF, clamped to its range); the wrist and fingers stay as posed, like in
 * the analytic solve. The geometry (offsets, axes, the articulator's point in the hand frame) is
 * taken from the core's FK of the start pose, so both describe exactly the same arm.
 */
import {
  type BodyModel,
  type FkData,
  type Pose,
  type Side,
  forwardKinematics,
  jointRotation,
  multiplyQuat,
  quat,
  rotateVec3,
  rotateVec3Inverse,
  swingTwistAngles,
  vec3,
} from "../../src/core/index.ts";

export interface DlsOptions {
  /** Damping λ, metres (default 0.05). */
  readonly lambda?: number;
  /** Largest error used per step, metres (default 0.1). */
  readonly maxStep?: number;
  /** Stop when the error is below this, metres (default 1e-10). */
  readonly tolerance?: number;
  readonly maxIterations?: number;
}

export interface DlsSolver {
  /** Sets the arm's start state and geometry from `pose` (torso, collar, wrist, fingers as posed). */
  start(pose: Pose): void;
  /** Changes the held wrist angles [twist, flexion, deviation] without touching the arm's state. */
  setWrist(angles: ArrayLike<number>): void;
  /** Iterates towards world point (x, y, z); returns the remaining distance, metres. */
  solve(x: number, y: number, z: number): number;
  /** Iterations the last solve took. */
  readonly iterations: number;
  /** Writes the shoulder and elbow of the last solve into `pose`. */
  writePose(pose: Pose): void;
}

/**
 * exp of a rotation vector, with Math.sqrt rather than Math.hypot: V8 11 (Node 20) runs
 * Math.hypot as a slow allocating builtin, which would make this baseline look worse than it is.
 */
function rotationVectorQuat(out: Float64Array, x: number, y: number, z: number): void {
  const angle = Math.sqrt(x * x + y * y + z * z);
  const k = angle > 1e-8 ? Math.sin(0.5 * angle) / angle : 0.5 - (angle * angle) / 48;
  out[0] = x * k;
  out[1] = y * k;
  out[2] = z * k;
  out[3] = Math.cos(0.5 * angle);
}

export function createDlsSolver(model: BodyModel, side: Side, data: FkData, options: DlsOptions = {}): DlsSolver {
  const lambda2 = (options.lambda ?? 0.05) ** 2;
  const maxStep = options.maxStep ?? 0.1;
  const tolerance = options.tolerance ?? 1e-10;
  const maxIterations = options.maxIterations ?? 100;
  const shoulderJ = model.jointIndex[`${side}UpperArm`];
  const elbowJ = model.jointIndex[`${side}LowerArm`];
  const wristJ = model.jointIndex[`${side}Hand`];
  const collarJ = model.jointIndex[`${side}Shoulder`];
  const tipL = model.landmarkIndex.get(`${side}IndexTip`)!;
  const elbowDof = model.joints[elbowJ].dofs[0];
  const elbowAxis = elbowDof.axis;
  const upper = model.joints[elbowJ].offset; // shoulder → elbow, in the upper-arm frame
  const fore = model.joints[wristJ].offset; // elbow → wrist, in the forearm frame

  const collarRot = quat();
  const shoulderPos = vec3();
  const handLocal = vec3(); // wrist → articulator in the hand's frame (fingers as posed)
  const hand = vec3(); // the same in the forearm's frame (the held wrist applied)
  const qw = quat();
  const qs = quat(); // shoulder local rotation
  let gamma = 0;
  let iterations = 0;

  const t = vec3(), p = vec3(), e = vec3(), elbowPos = vec3(), axis = vec3(), tmp = vec3();
  const qe = quat(), qf = quat(), dq = quat();

  /** Articulator and elbow in the collar frame, relative to the shoulder. */
  function forward(): void {
    rotateVec3(elbowPos, qs, upper);
    const ch = Math.cos(0.5 * gamma), sh = Math.sin(0.5 * gamma);
    qe[0] = elbowAxis[0] * sh;
    qe[1] = elbowAxis[1] * sh;
    qe[2] = elbowAxis[2] * sh;
    qe[3] = ch;
    multiplyQuat(qf, qs, qe);
    tmp[0] = fore[0] + hand[0];
    tmp[1] = fore[1] + hand[1];
    tmp[2] = fore[2] + hand[2];
    rotateVec3(p, qf, tmp);
    p[0] += elbowPos[0];
    p[1] += elbowPos[1];
    p[2] += elbowPos[2];
  }

  return {
    get iterations() {
      return iterations;
    },
    start(pose) {
      forwardKinematics(model, pose, data);
      collarRot.set(data.worldRotation[collarJ]);
      shoulderPos.set(data.worldPosition[shoulderJ]);
      // The articulator from the wrist, in the forearm's frame: hand rotation applied, fingers as posed.
      const wristPos = data.worldPosition[wristJ];
      const tip = data.landmarkPosition[tipL];
      tmp[0] = tip[0] - wristPos[0];
      tmp[1] = tip[1] - wristPos[1];
      tmp[2] = tip[2] - wristPos[2];
      rotateVec3Inverse(handLocal, data.worldRotation[wristJ], tmp);
      rotateVec3Inverse(hand, data.worldRotation[elbowJ], tmp);
      jointRotation(qs, model.joints[shoulderJ], pose.angles);
      gamma = pose.angles[model.joints[elbowJ].dofOffset];
    },
    setWrist(angles) {
      jointRotation(qw, model.joints[wristJ], angles, 0);
      rotateVec3(hand, qw, handLocal);
    },
    solve(x, y, z) {
      tmp[0] = x - shoulderPos[0];
      tmp[1] = y - shoulderPos[1];
      tmp[2] = z - shoulderPos[2];
      rotateVec3Inverse(t, collarRot, tmp);
      let error = Infinity;
      for (iterations = 0; iterations <= maxIterations; iterations++) {
        forward();
        e[0] = t[0] - p[0];
        e[1] = t[1] - p[1];
        e[2] = t[2] - p[2];
        error = Math.sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
        if (error < tolerance || iterations === maxIterations) break;
        if (error > maxStep) {
          const k = maxStep / error;
          e[0] *= k;
          e[1] *= k;
          e[2] *= k;
        }
        // Jacobian columns: shoulder rotation about the collar frame's x, y, z (k × p), and the
        // elbow about its world axis through the elbow (a × (p − elbow)).
        rotateVec3(axis, qs, elbowAxis);
        const rx = p[0] - elbowPos[0], ry = p[1] - elbowPos[1], rz = p[2] - elbowPos[2];
        const j30 = axis[1] * rz - axis[2] * ry, j31 = axis[2] * rx - axis[0] * rz, j32 = axis[0] * ry - axis[1] * rx;
        // Columns 0..2 of J: e_k × p, i.e. J_s = [p]ₓᵀ = −[p]ₓ.
        const px = p[0], py = p[1], pz = p[2];
        // A = J·Jᵀ + λ²I = (|p|² I − p pᵀ) + j3 j3ᵀ + λ² I
        const pp = px * px + py * py + pz * pz;
        const a00 = pp - px * px + j30 * j30 + lambda2, a01 = -px * py + j30 * j31, a02 = -px * pz + j30 * j32;
        const a11 = pp - py * py + j31 * j31 + lambda2, a12 = -py * pz + j31 * j32;
        const a22 = pp - pz * pz + j32 * j32 + lambda2;
        // y = A⁻¹ e (A symmetric positive definite; Cramer's rule on its cofactors).
        const c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22, c02 = a01 * a12 - a02 * a11;
        const c11 = a00 * a22 - a02 * a02, c12 = a01 * a02 - a00 * a12, c22 = a00 * a11 - a01 * a01;
        const det = a00 * c00 + a01 * c01 + a02 * c02;
        const y0 = (c00 * e[0] + c01 * e[1] + c02 * e[2]) / det;
        const y1 = (c01 * e[0] + c11 * e[1] + c12 * e[2]) / det;
        const y2 = (c02 * e[0] + c12 * e[1] + c22 * e[2]) / det;
        // Δθ = Jᵀ y: shoulder ω = p × y (since J_sᵀ = [p]ₓ), elbow = j3 · y.
        const wx = py * y2 - pz * y1, wy = pz * y0 - px * y2, wz = px * y1 - py * y0;
        const dg = j30 * y0 + j31 * y1 + j32 * y2;
        rotationVectorQuat(dq, wx, wy, wz);
        multiplyQuat(qs, dq, qs);
        const n = 1 / Math.sqrt(qs[0] * qs[0] + qs[1] * qs[1] + qs[2] * qs[2] + qs[3] * qs[3]);
        qs[0] *= n;
        qs[1] *= n;
        qs[2] *= n;
        qs[3] *= n;
        gamma = Math.min(elbowDof.max, Math.max(elbowDof.min, gamma + dg));
      }
      return error;
    },
    writePose(pose) {
      swingTwistAngles(pose.angles, model.joints[shoulderJ], qs, model.joints[shoulderJ].dofOffset);
      pose.angles[model.joints[elbowJ].dofOffset] = gamma;
    },
  };
}
