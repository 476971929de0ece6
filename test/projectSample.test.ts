import { describe, expect, it } from "vitest";
import { createFkData, createPose, forwardKinematics, setAngle } from "../src/core/index.ts";
import { evaluate, createEvaluator, keyPose } from "../src/animation/index.ts";
import { commands } from "../src/cli/commands/index.ts";
import { RequestError } from "../src/cli/requestError.ts";
import { createProject, projectToJson } from "../src/formats/projectDocument.ts";
import { sampleProject } from "../src/formats/sampleProject.ts";

function twoKeyProject() {
  const project = createProject();
  const pose = createPose(project.model);
  keyPose(project.animation, { part: "body", time: 0, pose });
  setAngle(project.model, pose, "rightLowerArm", "flexion", 1.2);
  setAngle(project.model, pose, "spine", "flexion", 0.1);
  keyPose(project.animation, { part: "body", time: 0.5, pose });
  return project;
}

describe("sampling a project", () => {
  it("gives uniform frames from 0 to the last key, each the evaluated pose", () => {
    const project = twoKeyProject();
    const frames = sampleProject(project, 10);
    expect(frames.map((f) => f.time)).toEqual([0, 0.1, 0.2, 0.3, 0.4, 0.5]);
    const out = createPose(project.model);
    evaluate(project.animation, 0.3, out, createEvaluator(project.model));
    expect(Array.from(frames[3].pose.angles)).toEqual(Array.from(out.angles));
    expect(sampleProject(project).length).toBe(16); // the project's own 30 fps
    expect(sampleProject(project, 7).at(-1)!.time).toBeGreaterThanOrEqual(0.5);
  });

  it("`sample` answers frames shaped like `fk`, at the requested rate", () => {
    const project = twoKeyProject();
    const response = commands.sample.run(JSON.parse(JSON.stringify({ project: projectToJson(project), fps: 4 }))) as {
      frames: { time: number; positions: Record<string, number[]>; landmarks: Record<string, number[]> }[];
    };
    expect(response.frames.map((f) => f.time)).toEqual([0, 0.25, 0.5]);
    const fk = commands.fk.run({ pose: {} }) as { positions: Record<string, number[]>; landmarks: Record<string, number[]> };
    expect(Object.keys(response.frames[0].positions)).toEqual(Object.keys(fk.positions));
    expect(Object.keys(response.frames[0].landmarks)).toEqual(Object.keys(fk.landmarks));
    const data = createFkData(project.model);
    forwardKinematics(project.model, sampleProject(project, 4)[2].pose, data);
    expect(response.frames[2].positions.rightHand).toEqual(Array.from(data.worldPosition[project.model.jointIndex.rightHand]));
  });

  it("`sample` names a bad field inside the project", () => {
    const json = JSON.parse(JSON.stringify(projectToJson(twoKeyProject())));
    json.keys[0].time = "soon";
    expect(() => commands.sample.run({ project: json })).toThrow(RequestError);
    expect(() => commands.sample.run({ project: json })).toThrow(/^project\.keys\[0\]\.time: expected a time in seconds, got "soon"/);
    expect(() => commands.sample.run({ project: { version: 9 } })).toThrow(/^project\.version: this file is version 9/);
    expect(() => commands.sample.run({})).toThrow(/^project: expected a project document/);
    expect(() => commands.sample.run({ project: { version: 1 }, fps: 0 })).toThrow(/^fps: expected 1 to 240/);
  });
});
