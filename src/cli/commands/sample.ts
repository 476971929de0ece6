/**
 * `sample`: a project → the world position of every joint and landmark at every frame (each frame
 * shaped like the `fk` response), at the project's frame rate unless `fps` is given. A project
 * with face keys also reports each frame's expression weights and gaze (see sampleFace.ts).
 */
import { z } from "zod";
import { createFkData, forwardKinematics } from "../../core/index.ts";
import { FieldError } from "../../core/fieldError.ts";
import { projectFromJson } from "../../formats/projectDocument.ts";
import { projectFrameCount, sampleProject } from "../../formats/sampleProject.ts";
import { faceKeyCount } from "../../animation/index.ts";
import { INPUT_BOUNDS, assertFrameCount } from "../../formats/inputBounds.ts";
import { createFaceSampler } from "../../formats/sampleFace.ts";
import { landmarksJson, positionsJson } from "../bodyJson.ts";
import { penetrationsJson } from "../collisionJson.ts";
import { modelContext } from "../modelContext.ts";
import { playbackCollisionsField, playbackOptions } from "../playbackCollisions.ts";
import { avatarField, parseRequest, requirePresent } from "../requestFields.ts";
import type { Command } from "./command.ts";

const fpsField = z
  .number({ error: "expected frames per second" })
  .int({ error: "expected a whole number of frames per second" })
  .min(1, { error: "expected 1 to 240 frames per second" })
  .max(240, { error: "expected 1 to 240 frames per second" })
  .optional();

export const sampleCommand: Command = {
  summary: '{ "project", "fps"?, "collisions"? } → { "frames": [{ "time", "positions", "landmarks", "penetrations", "expressions"?, "gaze"? }] }: a project sampled frame by frame',
  run(request) {
    const req = parseRequest({ project: z.unknown().optional(), fps: fpsField, avatar: avatarField, collisions: playbackCollisionsField }, `a sample request { "project", "fps"?, "avatar"?, "collisions"? }`, request);
    const json = requirePresent(req.project, "project", "a project document (as in a .elbowroom.json file)");
    let project;
    try {
      project = projectFromJson(json, req.avatar === undefined ? {} : { model: modelContext(undefined, req.avatar).model });
    } catch (e) {
      if (e instanceof FieldError) throw e.field === "project" ? e : e.under("project");
      throw e;
    }
    const rate = req.fps ?? project.fps;
    const count = projectFrameCount(project, rate);
    assertFrameCount(count, INPUT_BOUNDS.sampleFrames, req.fps === undefined ? "project" : "fps", `the sampling (${(count - 1) / rate} s at ${rate} fps)`);
    const fk = createFkData(project.model);
    const face = faceKeyCount(project.face) > 0 ? createFaceSampler(project) : null;
    const frames = sampleProject(project, req.fps, playbackOptions(req.collisions)).map(({ time, pose, resting }) => {
      forwardKinematics(project.model, pose, fk);
      const body = { time, positions: positionsJson(project.model, fk), landmarks: landmarksJson(project.model, fk), penetrations: penetrationsJson(project.model, pose, fk, resting) };
      if (!face) return body;
      const { expressions, gaze } = face(time);
      return { ...body, expressions, gaze };
    });
    return { frames };
  },
};
