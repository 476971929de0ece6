/**
 * BVH export of 10 000 frames (issue 5: under 1 s). The frames are seeded random poses of the
 * whole body (every joint inside its range), so every value is a non-trivial number to format.
 * Also the parse of the same file, and the import (parse + retarget) of it, for scale; and, as
 * the other per-frame path of interchange, the three.js adapter's setPose / getPose on the
 * A-pose example character (its claim: setPose allocates nothing).
 */
import fc from "fast-check";
import { clonePose, createBodyModel } from "../src/core/index.ts";
import { exportBvh } from "../src/formats/bvh/bvhExport.ts";
import { importBvh } from "../src/formats/bvh/bvhImport.ts";
import { parseBvh } from "../src/formats/bvh/bvhParse.ts";
import { poseArb } from "../test/support/arbitraries.ts";
import { HumanoidPoseAdapter } from "../src/adapters/three/humanoidPoseAdapter.ts";
import { createAPoseCharacter } from "../examples/adapter/aPoseCharacter.ts";
import { bench } from "./harness.ts";

const FRAMES = 10_000;
const model = createBodyModel();
const poses = fc.sample(poseArb(model), { seed: 5, numRuns: 500 }).map(clonePose);
const clip = { fps: 30, frames: Array.from({ length: FRAMES }, (_, i) => poses[i % poses.length]) };
const text = exportBvh(model, clip);
const group = "BVH (10 000 frames)";

bench("exportBvh", () => void exportBvh(model, clip), { group, note: `${FRAMES} frames, ${(text.length / 1e6).toFixed(1)} MB of text`, timeMs: 4000, allocationCalls: 2 });
bench("parseBvh", () => void parseBvh(text), { group, note: `${FRAMES} frames`, timeMs: 4000, allocationCalls: 2 });
bench("parseBvh + importBvh", () => void importBvh(model, parseBvh(text)), { group, note: "retargeted onto the model", timeMs: 4000, allocationCalls: 2 });

const adapter = new HumanoidPoseAdapter(model, createAPoseCharacter(model).bones);
const readBack = clonePose(poses[0]);
const adapterGroup = "three.js adapter (A-pose character)";
bench("setPose", (i) => adapter.setPose(poses[i % poses.length]), { group: adapterGroup, note: "45 bones" });
bench("getPose", () => void adapter.getPose(readBack), { group: adapterGroup, note: "45 bones, into a given pose" });
