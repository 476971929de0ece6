/**
 * The project's face as VRMA expression channels: each expression's weight at every frame of the
 * clip (VRM presets and custom names alike), or undefined when the face has no keys. Shared by
 * `export --format vrma` on elbowroom's skeleton and onto an avatar.
 */
import { faceKeyCount } from "../../animation/index.ts";
import type { MotionClip } from "../bvh/motionClip.ts";
import type { Project } from "../projectDocument.ts";
import { createFaceSampler } from "../sampleFace.ts";

export function vrmaExpressionWeights(project: Project, clip: MotionClip): Record<string, Float64Array> | undefined {
  if (faceKeyCount(project.face) === 0) return undefined;
  const sample = createFaceSampler(project);
  const out: Record<string, Float64Array> = {};
  clip.frames.forEach((_, i) => {
    for (const [name, weight] of Object.entries(sample(i / clip.fps).expressions)) (out[name] ??= new Float64Array(clip.frames.length))[i] = weight;
  });
  return out;
}
