/**
 * `sample`: a project → the world position of every joint and landmark at every frame (each frame
 * shaped like the `fk` response), at the project's frame rate unless `fps` is given.
 */
import { z } from "zod";
import { createFkData, forwardKinematics } from "../../core/index.ts";
import { DocumentError } from "../../formats/documentError.ts";
import { projectFromJson } from "../../formats/projectDocument.ts";
import { sampleProject } from "../../formats/sampleProject.ts";
import { landmarksJson, positionsJson } from "../bodyJson.ts";
import { RequestError } from "../requestError.ts";
import { modelContext } from "../modelContext.ts";
import { avatarField, parseRequest, requirePresent } from "../requestFields.ts";
import type { Command } from "./command.ts";

const fpsField = z
  .number({ error: "expected frames per second" })
  .int({ error: "expected a whole number of frames per second" })
  .min(1, { error: "expected 1 to 240 frames per second" })
  .max(240, { error: "expected 1 to 240 frames per second" })
  .optional();

export const sampleCommand: Command = {
  summary: '{ "project", "fps"? } → { "frames": [{ "time", "positions", "landmarks" }] }: a project sampled frame by frame',
  run(request) {
    const req = parseRequest({ project: z.unknown().optional(), fps: fpsField, avatar: avatarField }, `a sample request { "project", "fps"?, "avatar"? }`, request);
    const json = requirePresent(req.project, "project", "a project document (as in a .elbowroom.json file)");
    let project;
    try {
      project = projectFromJson(json, req.avatar === undefined ? {} : { model: modelContext(undefined, req.avatar).model });
    } catch (e) {
      if (e instanceof DocumentError) throw new RequestError(e.path === "project" ? "project" : `project.${e.path}`, e.message.slice(e.path.length + 2));
      throw e;
    }
    const fk = createFkData(project.model);
    const frames = sampleProject(project, req.fps).map(({ time, pose }) => {
      forwardKinematics(project.model, pose, fk);
      return { time, positions: positionsJson(project.model, fk), landmarks: landmarksJson(project.model, fk) };
    });
    return { frames };
  },
};
