/** The shape of bench/results.json, and the machine description it carries. */
import os from "node:os";
import type { BenchResult, ReportResult } from "./harness.ts";

export interface MachineInfo {
  readonly cpu: string;
  readonly cores: number;
  readonly memoryGiB: number;
  readonly node: string;
  readonly v8: string;
  readonly platform: string;
  readonly arch: string;
  /** 1-minute load average when the run started: other work on the machine skews timings. */
  readonly loadAverage: number;
}

export interface Results {
  readonly machine: MachineInfo;
  readonly date: string;
  readonly quick: boolean;
  readonly filter: string | null;
  readonly benches: readonly BenchResult[];
  /** Benchmark files that failed to load and reports that threw. */
  readonly failures: readonly { readonly where: string; readonly error: string }[];
  readonly reports: readonly (ReportResult & { readonly id: string; readonly title: string; readonly file: string; readonly seconds: number })[];
}

export function machineInfo(): MachineInfo {
  const cpus = os.cpus();
  return {
    cpu: cpus[0]?.model.trim() ?? "unknown",
    cores: cpus.length,
    memoryGiB: Math.round((os.totalmem() / 2 ** 30) * 10) / 10,
    node: process.version,
    v8: process.versions.v8,
    platform: `${os.type()} ${os.release()}`,
    arch: process.arch,
    loadAverage: Math.round(os.loadavg()[0] * 100) / 100,
  };
}
