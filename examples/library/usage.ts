/**
 * The README's library example, as a type-checked file that a test runs (test/usage.test.ts):
 * solve the right index fingertip onto a point ahead of the chest, bend the elbow by FK, recover,
 * and show that the next IK edit starts from the pose on screen.
 */
import {
  createArmChain,
  createArmIk,
  createArticulator,
  createBodyModel,
  createFkData,
  createPose,
  distance3,
  forwardKinematics,
  recoverArm,
  solveArm,
} from "../../src/core/index.ts";

export function runUsageExample() {
  const model = createBodyModel({ stature: 1.75 });
  const pose = createPose(model);
  const fk = createFkData(model);
  const right = createArmChain(model, "right");
  const ik = createArmIk("right", createArticulator(model, "right", "rightIndexTip"));

  ik.target.set([-0.1, 1.35, 0.35]); // world, metres; Y up, the figure faces +Z
  ik.elevation = 0.3; // radians; positive lifts the elbow up and out
  solveArm(model, right, pose, fk, ik);
  const solved = { status: ik.status, distance: ik.distance };

  pose.angles[model.joints[right.elbow].dofOffset] = 0.2; // an FK edit …
  recoverArm(model, right, pose, fk, ik); // … then recover
  forwardKinematics(model, pose, fk);
  const tip = fk.landmarkPosition[model.landmarkIndex.get("rightIndexTip")!].slice();

  const before = pose.angles.slice();
  solveArm(model, right, pose, fk, ik); // the next IK edit starts from here: nothing moves
  let moved = 0;
  for (let i = 0; i < before.length; i++) moved = Math.max(moved, Math.abs(before[i] - pose.angles[i]));
  return { solved, recoveredTargetError: distance3(ik.target, tip), moved };
}
