// The capsule resting on a contact: which hand capsule carries an articulator, and the penetration
// report that leaves that capsule's pairs with the body out (a fingertip on the lips is not a
// penetration) while still reporting the rest of the hand.
import { describe, expect, it } from "vitest";
import { createArmChain, createArmIk, createArticulator, createBodyModel, createFkData, createPose, forwardKinematics, solveArm } from "../src/core/index.ts";
import { articulatorCapsule, collisionModelOf, penetrations } from "../src/core/collision/index.ts";

const model = createBodyModel({ stature: 1.75 });
const collision = collisionModelOf(model);
const name = (i: number) => collision.capsules[i].name;

describe("the capsule resting on a contact", () => {
  it("is the distal phalanx for a fingertip, the palm for the palm landmark", () => {
    expect(name(articulatorCapsule(collision, "right", createArticulator(model, "right", "rightIndexTip")))).toBe("rightIndexDistal");
    expect(name(articulatorCapsule(collision, "right", createArticulator(model, "right", "rightThumbTip")))).toBe("rightThumbDistal");
    expect(name(articulatorCapsule(collision, "left", createArticulator(model, "left", "leftLittleTip")))).toBe("leftLittleDistal");
    expect(name(articulatorCapsule(collision, "right", createArticulator(model, "right", "rightPalm")))).toBe("rightPalm");
  });

  it("is left out of the report against the body, and only it: the index tip's bone end put on the mouth sinks its phalanx in the head", () => {
    const pose = createPose(model);
    const data = createFkData(model);
    forwardKinematics(model, pose, data);
    const art = createArticulator(model, "right", "rightIndexTip");
    const ik = createArmIk("right", art);
    ik.target.set(data.landmarkPosition[model.landmarkIndex.get("mouth")!]);
    ik.elevation = -0.3;
    solveArm(model, createArmChain(model, "right"), pose, data, ik);
    expect(ik.status).toBe("ok");
    const all = penetrations(model, pose, data);
    const distal = all.find((p) => p.a === "rightIndexDistal" && p.b === "head");
    // The bone end on the skin: the phalanx goes in by about its radius (8.6 mm for the index).
    expect(distal?.depth).toBeGreaterThan(5);
    const resting = penetrations(model, pose, data, collision, [articulatorCapsule(collision, "right", art)]);
    expect(resting.find((p) => p.a === "rightIndexDistal")).toBeUndefined();
    // Everything else is reported as before.
    expect(resting).toEqual(all.filter((p) => p.a !== "rightIndexDistal"));
    expect(resting.length).toBe(all.length - 1);
  });
});
