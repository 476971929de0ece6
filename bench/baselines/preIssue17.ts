/**
 * BASELINE, not today's elbowroom: the arm solve, the recovery and FK as they were before issue 17's
 * optimisation — the frozen copy in test/oracle/ (commit 7aaf815), which test/armOracle.test.ts
 * checks the live code against within 1e-12. Benchmarked beside today's code in the same run
 * (core.bench.ts, core-transcendentals.bench.ts), so docs/benchmarks.md shows the old figures
 * beside the new ones on the same machine and load. Goes when test/oracle/ goes.
 */
export {
  createOracleFkData as createPreIssue17FkData,
  oracleForwardKinematics as preIssue17ForwardKinematics,
  oracleRecoverArm as preIssue17RecoverArm,
  oracleSolveArm as preIssue17SolveArm,
} from "../../test/oracle/index.ts";
