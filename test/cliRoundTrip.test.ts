/**
 * The JSON interface keeps the paper's promise end to end: what `recover` reports, `solve` turns
 * back into the same pose, and a solve that changes nothing moves nothing — through degrees and
 * JSON text, over random poses, both arms and both elevation modes.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { createBodyModel, handLandmarkNames } from "../src/core/index.ts";
import { commands } from "../src/cli/commands/index.ts";
import { respond } from "../src/cli/main.ts";

type Json = any; // eslint-disable-line @typescript-eslint/no-explicit-any

const model = createBodyModel();
const call = (name: string, request: unknown): Json => JSON.parse(respond(commands[name], JSON.stringify(request)));
/** 1e-9 rad in the degrees of the documents. */
const TOLERANCE_DEG = (1e-9 * 180) / Math.PI;

/** A pose document with every joint somewhere inside its anatomical range. */
const poseArb = fc
  .tuple(...model.joints.flatMap((j) => j.dofs.map((d) => fc.double({ min: (d.min * 180) / Math.PI, max: (d.max * 180) / Math.PI, noNaN: true }))))
  .map((values) => {
    const joints: Record<string, { angles: number[] }> = {};
    for (const j of model.joints) joints[j.name] = { angles: values.slice(j.dofOffset, j.dofOffset + j.dofs.length) };
    return { joints };
  });

const requestArb = fc.record({
  pose: poseArb,
  arm: fc.constantFrom("left", "right"),
  landmark: fc.nat(handLandmarkNames(model, "left").length - 1),
  elevationMode: fc.constantFrom("swing", "spherical"),
});

function armDifference(a: Json, b: Json, arm: string): number {
  let worst = 0;
  for (const joint of ["UpperArm", "LowerArm", "Hand"]) {
    const x = a.joints[`${arm}${joint}`].angles, y = b.joints[`${arm}${joint}`].angles;
    for (let k = 0; k < x.length; k++) worst = Math.max(worst, Math.abs(x[k] - y[k]));
  }
  return worst;
}

describe("recover → solve through JSON", () => {
  it("solve with the recovered target, elevation and wrist, started from the rest arm, gives the pose back within 1e-9 rad (seed 77)", () => {
    let worst = 0;
    fc.assert(
      fc.property(requestArb, ({ pose, arm, landmark, elevationMode }) => {
        const articulator = handLandmarkNames(model, arm as "left")[landmark];
        const { ik } = call("recover", { pose, arm, articulator, elevationMode });
        const start = { joints: { ...pose.joints, [`${arm}UpperArm`]: { angles: [0, 0, 0] }, [`${arm}LowerArm`]: { angles: [pose.joints[`${arm}LowerArm`].angles[0]] } } };
        const res = call("solve", { pose: start, arm, articulator, elevationMode, target: ik.target, elevation: ik.elevation, wrist: ik.wrist });
        expect(res.status).toBe("ok");
        const d = armDifference(res.pose, pose, arm);
        worst = Math.max(worst, d);
        expect(d).toBeLessThanOrEqual(TOLERANCE_DEG);
      }),
      { seed: 77, numRuns: 300 },
    );
    console.log(`recover → solve: worst joint difference ${(worst * Math.PI / 180).toExponential(2)} rad`);
  });

  it("a solve to where the articulator already is, with elevation and wrist omitted, changes nothing (seed 78)", () => {
    fc.assert(
      fc.property(requestArb, ({ pose, arm, landmark, elevationMode }) => {
        const articulator = handLandmarkNames(model, arm as "left")[landmark];
        const here = call("fk", { pose }).landmarks[articulator];
        const res = call("solve", { pose, arm, articulator, elevationMode, target: here });
        expect(res.status).toBe("ok");
        expect(armDifference(res.pose, pose, arm)).toBeLessThanOrEqual(TOLERANCE_DEG);
      }),
      { seed: 78, numRuns: 300 },
    );
  });
});
