/**
 * The static description of one arm for the solver, derived once from the model.
 *
 * The solver works in the paper's canonical shoulder frame: origin at the shoulder, z down the
 * body, y out of the chest, x = y × z, fixed to the collar. The left arm is solved as the mirror
 * image of a right arm (S = diag(−1, 1, 1)), so its constants are stored here already reflected:
 * one solver serves both arms, and equal angles give mirrored poses.
 */
import type { BodyModel, JointDef } from "./bodyModel.ts";
import type { Side } from "./boneNames.ts";
import { type Quat, multiplyConjQuat, multiplyQuatConj, quat, quatFromBasis, rotationXQuat } from "./math/quat.ts";
import { type Vec3, cross3, dot3, length3, normalize3, vec3 } from "./math/vec3.ts";

export interface ArmChain {
  readonly side: Side;
  /** True for the left arm: its geometry is reflected into the right arm's form. */
  readonly mirrored: boolean;
  readonly collar: number;
  readonly shoulder: number;
  readonly elbow: number;
  readonly wrist: number;
  /** Joints from the root to the collar, parent-first: what the target is expressed through. */
  readonly pathToCollar: Int32Array;
  /** The angle indices of those joints, in order (the key of `frameMemo`). */
  readonly pathDofs: Int32Array;
  /**
   * The last shoulder frame `shoulderFrame` computed, keyed by what it depends on: the path's
   * angles (pathDofs.length), the root position (3) and rotation (4); then the collar's world
   * rotation (4) and position (3) it gave and the shoulder's world position (3). Scratch
   * (mutable contents), NaN until the first call.
   */
  readonly frameMemo: Float64Array;
  /**
   * The last forearm vector b `forearmVectorPosed` computed, keyed by what it depends on: the
   * articulator's joint (1) and offset (3), the count c of angles it reads (1), then the values
   * of those angles (room for the longest wrist-and-finger chain), then b (3). Scratch (mutable
   * contents), NaN until the first call. `handDofs` holds the indices of those c angles (the
   * wrist's, then the finger joints' from the articulator up to the wrist).
   */
  readonly handMemo: Float64Array;
  readonly handDofs: Int32Array;
  /** The shoulder, elbow and wrist joints in right-arm form (axes and offsets reflected if mirrored). */
  readonly shoulderJoint: JointDef;
  readonly wristJoint: JointDef;
  /** Upper-arm length L1 = |shoulder → elbow|. */
  readonly upperArm: number;
  /** Elbow → wrist offset in the forearm frame (right-arm form). */
  readonly forearm: Vec3;
  readonly elbowMin: number;
  readonly elbowMax: number;
  /** K: canonical frame → collar frame (right-arm form). */
  readonly canonical: Quat;
  /**
   * G = K⁻¹·B: upper-arm frame → canonical "child" coordinates, where B turns the rest upper arm
   * down the body with the elbow axis along −x; then shoulder rotation q = K · M · G.
   */
  readonly childToCanonical: Quat;
}

function reflectJoint(j: JointDef): JointDef {
  return {
    ...j,
    offset: vec3(-j.offset[0], j.offset[1], j.offset[2]),
    dofs: j.dofs.map((d) => ({ ...d, axis: vec3(d.axis[0], -d.axis[1], -d.axis[2]) })),
  };
}

export function createArmChain(model: BodyModel, side: Side): ArmChain {
  const name = (suffix: string) => model.jointIndex[`${side}${suffix}` as keyof typeof model.jointIndex];
  const collar = name("Shoulder"), shoulder = name("UpperArm"), elbow = name("LowerArm"), wrist = name("Hand");
  const mirrored = side === "left";
  const form = (j: JointDef) => (mirrored ? reflectJoint(j) : j);
  const shoulderJoint = form(model.joints[shoulder]);
  const elbowJoint = form(model.joints[elbow]);
  const wristJoint = form(model.joints[wrist]);

  const path: number[] = [];
  for (let j = collar; j >= 0; j = model.joints[j].parent) path.unshift(j);

  // B maps the rest upper-arm direction to down (−Y) and the elbow axis to −X, where the
  // canonical frame's flexion E(γ) = R_x(−γ) swings the forearm forward.
  const down = normalize3(vec3(), elbowJoint.offset);
  const axis = elbowJoint.dofs[0].axis;
  if (Math.abs(dot3(down, axis)) > 1e-9) throw new Error(`model: ${side} elbow axis is not perpendicular to the upper arm`);
  const third = cross3(vec3(), down, axis);
  const rest = quatFromBasis(quat(), down, axis, third); // columns: arm dir, elbow axis, their cross
  const target = quatFromBasis(quat(), vec3(0, -1, 0), vec3(-1, 0, 0), cross3(vec3(), vec3(0, -1, 0), vec3(-1, 0, 0)));
  const B = multiplyQuatConj(quat(), target, rest); // B · rest = target
  const K = rotationXQuat(quat(), Math.PI / 2); // canonical (x, y, z) → (X, Z, −Y)
  const G = multiplyConjQuat(quat(), K, B);

  // The most angles b can depend on: the wrist's and those of the longest finger chain below it.
  let handAngles = 0;
  for (let j = 0; j < model.joints.length; j++) {
    let n = 0, k = j;
    for (; k > wrist; k = model.joints[k].parent) n += model.joints[k].dofs.length;
    if (k === wrist) handAngles = Math.max(handAngles, n + model.joints[wrist].dofs.length);
  }

  return {
    side,
    mirrored,
    collar,
    shoulder,
    elbow,
    wrist,
    pathToCollar: Int32Array.from(path),
    pathDofs: Int32Array.from(path.flatMap((j) => model.joints[j].dofs.map((_, k) => model.joints[j].dofOffset + k))),
    frameMemo: new Float64Array(path.reduce((n, j) => n + model.joints[j].dofs.length, 0) + 17).fill(Number.NaN),
    handMemo: new Float64Array(5 + handAngles + 3).fill(Number.NaN),
    handDofs: new Int32Array(handAngles),
    shoulderJoint,
    wristJoint,
    upperArm: length3(elbowJoint.offset),
    forearm: wristJoint.offset,
    elbowMin: elbowJoint.dofs[0].min,
    elbowMax: elbowJoint.dofs[0].max,
    canonical: K,
    childToCanonical: G,
  };
}
