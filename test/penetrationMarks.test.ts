// The timeline's penetration marks (src/app/timeline/penetrationMarks.ts, DOM-free) leave out the
// hand capsule that rests on a contact at that frame, as the playback evaluator reports it: a
// fingertip held on the lips is a contact, not the body being entered.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { animationDuration, createEvaluator, evaluate } from "../src/animation/index.ts";
import { collisionModelOf } from "../src/core/collision/index.ts";
import { createPose } from "../src/core/index.ts";
import { parseProject } from "../src/formats/projectDocument.ts";
import { penetrationMarks } from "../src/app/timeline/penetrationMarks.ts";

describe("penetration marks", () => {
  it("FOOD: no mark names the capsule resting on the lips at its own frame, while the taps still rest on one (default playback: on the skin, so the resting fingertip touches without entering)", () => {
    const p = parseProject(readFileSync(new URL("../examples/signs/food.json", import.meta.url), "utf8"));
    const marks = penetrationMarks(p.animation, p.model, p.model, createPose(p.model), animationDuration(p.animation), p.fps);
    const capsules = collisionModelOf(p.model).capsules;
    let restingFrames = 0;
    const ev = createEvaluator(p.model);
    for (let frame = 0; frame <= Math.round(animationDuration(p.animation) * p.fps); frame++) {
      evaluate(p.animation, frame / p.fps, createPose(p.model), ev);
      const resting = [ev.avoidance.excused.left, ev.avoidance.excused.right].filter((i) => i >= 0).map((i) => capsules[i].name);
      if (resting.length > 0) restingFrames++;
      for (const m of marks.filter((m) => m.frame === frame)) for (const name of resting) expect([m.a, m.b], `frame ${frame}`).not.toContain(name);
    }
    expect(restingFrames).toBeGreaterThan(0);
  });
});
