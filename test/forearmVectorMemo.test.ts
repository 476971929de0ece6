/**
 * Issue 17: forearmVectorPosed memoises the forearm vector b by the articulator and the wrist and
 * finger angles it depends on (chain.handMemo). A memo hit must give exactly what the computation
 * gives — across changes of the wrist, the articulator's finger joints, other fingers, the
 * articulator (another landmark, another joint, an offset edited in place), the FkData and the arm.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { forearmVectorPosed } from "../src/core/armGeometry.ts";
import { type Articulator, createArmChain, createArmIk, createArticulator, createBodyModel, createFkData, createPose, vec3 } from "../src/core/index.ts";

const model = createBodyModel();
const unit = fc.double({ min: -1, max: 1, noNaN: true });
type Side = "right" | "left";

/** b computed from scratch (a fresh chain, so no memo, and fresh FkData). */
function fresh(pose: ReturnType<typeof createPose>, side: Side, articulator: Articulator): number[] {
  const ik = createArmIk(side, articulator);
  return [...forearmVectorPosed(model, createArmChain(model, side), pose, createFkData(model), ik, vec3())];
}

/** The DOF indices of a joint and of every joint below it. */
function dofsBelow(joint: number): number[] {
  const out: number[] = [];
  model.joints.forEach((j, i) => {
    for (let k = i; k >= joint; k = model.joints[k].parent) if (k === joint) j.dofs.forEach((_, d) => out.push(j.dofOffset + d));
  });
  return out;
}

describe("forearmVectorPosed memo (issue 17)", () => {
  it("equals the unmemoised b bit for bit across wrist, finger, articulator, FkData and arm changes (seed 1731)", () => {
    const chains = { right: createArmChain(model, "right"), left: createArmChain(model, "left") };
    const articulators = (side: Side) => [
      createArticulator(model, side, `${side}IndexTip`),
      createArticulator(model, side, `${side}ThumbTip`),
      createArticulator(model, side, { joint: `${side}IndexIntermediate`, offset: [0.001, 0.002, 0.003] }),
      createArticulator(model, side, { joint: `${side}Hand`, offset: [0.01, -0.02, 0.03] }),
      // the same offset as the third, in another finger's joint (the key's joint matters)
      createArticulator(model, side, { joint: `${side}MiddleDistal`, offset: [0.001, 0.002, 0.003] }),
    ];
    const hand = { right: dofsBelow(chains.right.wrist), left: dofsBelow(chains.left.wrist) };
    const datas = [createFkData(model), createFkData(model)];
    const pose = createPose(model);
    const step = fc.record({
      side: fc.constantFrom<Side>("right", "left"),
      art: fc.nat({ max: 4 }),
      data: fc.nat({ max: 1 }),
      // what changes before the call: nothing, one wrist or finger angle, or an articulator's offset in place
      change: fc.constantFrom("none", "none", "angle", "angle", "offset"),
      value: unit,
      which: fc.nat(),
    });
    let hits = 0, calls = 0;
    fc.assert(
      fc.property(fc.array(step, { minLength: 1, maxLength: 30 }), (steps) => {
        // new articulators each run, so that offsets edited in place start equal again
        const arts = { right: articulators("right"), left: articulators("left") };
        for (const s of steps) {
          const chain = chains[s.side], articulator = arts[s.side][s.art];
          if (s.change === "angle") pose.angles[hand[s.side][s.which % hand[s.side].length]] = 0.5 * s.value;
          else if (s.change === "offset") articulator.offset[s.which % 3] = 0.01 * s.value;
          const before = chain.handMemo.slice();
          const ik = createArmIk(s.side, articulator);
          const b = [...forearmVectorPosed(model, chain, pose, datas[s.data], ik, vec3())];
          calls++;
          if (before.every((x, i) => Object.is(x, chain.handMemo[i]))) hits++;
          expect(b).toEqual(fresh(pose, s.side, articulator));
        }
      }),
      { seed: 1731, numRuns: 300 },
    );
    // Both routes were taken (measured with this seed: 277 hits of 1858 calls). Checked: with the
    // memo's finger angles, its offset or its joint left out of the key, this test fails.
    expect(hits).toBeGreaterThan(0.1 * calls);
    expect(hits).toBeLessThan(0.9 * calls);
  });
});
