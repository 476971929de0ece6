// FROZEN ORACLE — the pre-optimisation solver and recovery (see the header of each file here).
export { solveArm as oracleSolveArm } from "./armSolver.ts";
export { recoverArm as oracleRecoverArm } from "./armRecovery.ts";
export { createFkData as createOracleFkData, forwardKinematics as oracleForwardKinematics } from "./forwardKinematics.ts";
