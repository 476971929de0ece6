// Two hands pinned to each other over overlapping segments (a hand-over), not only at the same key time.
import { describe, expect, it } from "vitest";
import { createArmChain, createArmIk, createArticulator, createFkData, createPose, distance3, forwardKinematics, maxAngleDifference, setAngle, solveArm } from "../src/core/index.ts";
import { createContact, createEvaluator, evaluate, handContactIntervals, handContactOverlaps, keyPose } from "../src/animation/index.ts";
import { type Project, createProject, parseProject, serializeProject } from "../src/formats/projectDocument.ts";
import { skinGoal } from "./support/skinGoal.ts";

const deg = Math.PI / 180;

/**
 * The right index tip on the left palm at 0 s and 0.5 s; at 1 s the hands swap: the left index
 * tip on the right palm, the right arm free. Between 0.5 s and 1 s each arm's segment ends on
 * the other hand: a cycle.
 */
function handOver(): Project {
  const project = createProject();
  const { model, animation } = project;
  const fk = createFkData(model);
  const pose = createPose(model);
  for (const side of ["left", "right"] as const) {
    setAngle(model, pose, `${side}UpperArm`, "swingUp", -62 * deg);
    setAngle(model, pose, `${side}UpperArm`, "swingForward", 18 * deg);
    setAngle(model, pose, `${side}LowerArm`, "flexion", 75 * deg);
  }
  const leftIk = createArmIk("left", createArticulator(model, "left", "leftPalm"));
  const chain = createArmChain(model, "left");
  const onLeftPalm = createContact(model, { landmark: "leftPalm" }, "contact", "right");
  const onRightPalm = createContact(model, { landmark: "rightPalm" }, "contact", "left");
  const rightTip = createArticulator(model, "right", "rightIndexTip");
  const leftTip = createArticulator(model, "left", "leftIndexTip");
  [[0.12, 1.05, 0.3], [0.05, 1.2, 0.35], [0.1, 1.15, 0.3]].forEach((p, i) => {
    forwardKinematics(model, pose, fk);
    leftIk.target.set(p);
    leftIk.elevation = 0.2;
    leftIk.wrist.set([-80 * deg, 0, 0]);
    solveArm(model, chain, pose, fk, leftIk);
    expect(leftIk.status).toBe("ok");
    const last = i === 2;
    keyPose(animation, {
      part: "body",
      time: i * 0.5,
      pose,
      arms: last ? { left: { articulator: leftTip, contact: onRightPalm }, right: { articulator: rightTip } } : { left: { articulator: leftIk.articulator }, right: { articulator: rightTip, contact: onLeftPalm } },
    });
  });
  return project;
}

describe("both hands pinned to each other over overlapping segments", () => {
  it("the intervals: the right arm on the left hand from the start to 1 s, the left on the right from 0.5 s on; they overlap in [0.5, 1) s", () => {
    const { animation } = handOver();
    expect(handContactIntervals(animation.tracks.rightArm.keys)).toEqual([{ from: -Infinity, to: 1 }]);
    expect(handContactIntervals(animation.tracks.leftArm.keys)).toEqual([{ from: 0.5, to: Infinity }]);
    expect(handContactOverlaps(animation)).toEqual([{ from: 0.5, to: 1 }]);
  });

  it("the project saves and opens (nothing refused), and every frame in the overlap is the same whatever the pose held before (within 1e-15 rad), the right index tip on the left palm at its key inside it (1e-9 m)", () => {
    const project = parseProject(serializeProject(handOver()));
    const { model, animation } = project;
    const ev = createEvaluator(model);
    const fk = createFkData(model);
    const tip = model.landmarkIndex.get("rightIndexTip")!;
    let worstDifference = 0;
    for (const t of [0.5, 0.6, 0.75, 0.9]) {
      const fresh = evaluate(animation, t, createPose(model), ev);
      // The same frame after other frames, and after a pose with the arms somewhere else entirely.
      const played = createPose(model);
      for (const u of [0, 0.3, 0.99, 1.2, t - 0.05]) evaluate(animation, u, played, ev);
      evaluate(animation, t, played, ev);
      const scrambled = createPose(model);
      for (let i = 0; i < scrambled.angles.length; i++) scrambled.angles[i] = 0.3 * Math.sin(7 * i + 1);
      evaluate(animation, t, scrambled, ev);
      worstDifference = Math.max(worstDifference, maxAngleDifference(fresh, played), maxAngleDifference(fresh, scrambled));
    }
    // At 0.5 s (a key of the right arm on the left palm, inside the overlap) the contact holds.
    const atKey = evaluate(animation, 0.5, createPose(model), ev);
    forwardKinematics(model, atKey, fk);
    // On the skin: the tip on its skin target on the palm (contactTarget at the played pose).
    const worstContact = distance3(fk.landmarkPosition[tip], skinGoal(model, atKey, createContact(model, { landmark: "leftPalm" }, "contact", "right"), createArticulator(model, "right", "rightIndexTip")));
    // Not bit-exact since the solver reuses FK's cached elbow and wrist sines and cosines (issue 17):
    // a cache hit can differ from a fresh computation in the last bit (measured 2.2e-16 rad).
    // Without the cycle-breaking the frames differed by up to 4.75 rad.
    expect(worstDifference).toBeLessThan(1e-15);
    expect(worstContact).toBeLessThan(1e-9);
  });
});
