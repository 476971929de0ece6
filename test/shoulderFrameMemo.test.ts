/**
 * Issue 17: shoulderFrame memoises the shoulder frame by the path's angles and the root
 * (chain.frameMemo). A memo hit must give exactly what the computation gives — also after `data`
 * was placed for another pose, for another FkData, or after the root or one path angle moved.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { shoulderFrame } from "../src/core/armGeometry.ts";
import { createArmChain, createBodyModel, createFkData, createPose, forwardKinematics, quat, vec3 } from "../src/core/index.ts";

const model = createBodyModel();
const unit = fc.double({ min: -1, max: 1, noNaN: true });

/** The frame computed from scratch (a fresh chain, so no memo, and fresh FkData). */
function fresh(pose: ReturnType<typeof createPose>, side: "right" | "left"): { rotation: Float64Array; shoulder: Float64Array } {
  const shoulder = vec3();
  const rotation = quat();
  rotation.set(shoulderFrame(model, createArmChain(model, side), pose, createFkData(model), shoulder));
  return { rotation, shoulder };
}

describe("shoulderFrame memo (issue 17)", () => {
  it("equals the unmemoised frame bit for bit across a sequence of torso, root and FkData changes (seed 1721)", () => {
    const chains = { right: createArmChain(model, "right"), left: createArmChain(model, "left") };
    const datas = [createFkData(model), createFkData(model)];
    const poses = [createPose(model), createPose(model)];
    const step = fc.record({
      side: fc.constantFrom<"right" | "left">("right", "left"),
      pose: fc.nat({ max: 1 }),
      data: fc.nat({ max: 1 }),
      // what changes before the call: nothing, one path angle, the root, or FK of the other pose on this data
      change: fc.constantFrom("none", "angle", "root", "fkOther"),
      value: unit,
      which: fc.nat(),
    });
    let hits = 0, calls = 0;
    fc.assert(
      fc.property(fc.array(step, { minLength: 1, maxLength: 30 }), (steps) => {
        for (const s of steps) {
          const chain = chains[s.side], pose = poses[s.pose], data = datas[s.data];
          if (s.change === "angle") pose.angles[chain.pathDofs[s.which % chain.pathDofs.length]] = 0.5 * s.value;
          else if (s.change === "root") {
            pose.rootPosition[s.which % 3] = s.value;
            const h = 0.5 * s.value;
            pose.rootRotation.set([0, Math.sin(h), 0, Math.cos(h)]);
          } else if (s.change === "fkOther") forwardKinematics(model, poses[1 - s.pose], data);
          const before = chain.frameMemo.slice();
          const shoulder = vec3();
          const rotation = shoulderFrame(model, chain, pose, data, shoulder);
          calls++;
          if (before.every((x, i) => Object.is(x, chain.frameMemo[i]))) hits++;
          const want = fresh(pose, s.side);
          expect([...rotation]).toEqual([...want.rotation]);
          expect([...shoulder]).toEqual([...want.shoulder]);
          // data holds the frame it returned
          expect([...data.worldRotation[chain.collar]]).toEqual([...want.rotation]);
        }
      }),
      { seed: 1721, numRuns: 300 },
    );
    // Both routes were taken (measured with this seed: 410 hits of 1900 calls).
    expect(hits).toBeGreaterThan(0.1 * calls);
    expect(hits).toBeLessThan(0.9 * calls);
  });
});
