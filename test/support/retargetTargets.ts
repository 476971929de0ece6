/**
 * Body models of other proportions to retarget onto (until the avatar issue's test avatars):
 * a child of 1.2 m with a big head and short arms, a tall figure of 1.95 m with long arms, and
 * an adult with wide shoulders, a short torso and a long neck.
 */
import { type BodyModel, createBodyModel } from "../../src/core/index.ts";
import { proportionedModel } from "../../src/core/proportions.ts";
import { recordProportions } from "../../src/formats/projectDocument.ts";

export function retargetTargets(): { name: string; model: BodyModel }[] {
  const make = (stature: number, proportions: Parameters<typeof proportionedModel>[1]) =>
    recordProportions(proportionedModel(createBodyModel({ stature }), proportions), proportions);
  return [
    { name: "child 1.2 m", model: make(1.2, { head: 1.25, upperArm: 0.92, forearm: 0.92, hand: 0.95, shoulders: 0.95 }) },
    { name: "tall 1.95 m, long arms", model: make(1.95, { upperArm: 1.08, forearm: 1.08, hand: 1.05 }) },
    { name: "wide shoulders, short torso, long neck", model: make(1.75, { shoulders: 1.2, torso: 0.9, neck: 1.2, head: 0.9 }) },
  ];
}
