/**
 * The CLI's commands by name. A new command is one file in this folder and one line here.
 */
import type { Command } from "./command.ts";
import { exportCommand } from "./export.ts";
import { fkCommand } from "./fk.ts";
import { importCommand } from "./import.ts";
import { recoverCommand } from "./recover.ts";
import { retargetCommand } from "./retarget.ts";
import { sampleCommand } from "./sample.ts";
import { simplifyCommand } from "./simplify.ts";
import { skeletonCommand } from "./skeleton.ts";
import { solveCommand } from "./solve.ts";

export type { Command } from "./command.ts";

export const commands: Readonly<Record<string, Command>> = {
  skeleton: skeletonCommand,
  fk: fkCommand,
  solve: solveCommand,
  recover: recoverCommand,
  sample: sampleCommand,
  export: exportCommand,
  import: importCommand,
  simplify: simplifyCommand,
  retarget: retargetCommand,
};
