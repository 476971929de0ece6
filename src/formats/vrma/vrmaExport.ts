/**
 * VRM Animation export (`.vrma`, the glTF extension VRMC_vrm_animation 1.0): a glb whose nodes
 * are the model's joints under their VRM 1.0 humanoid names in the model's T-pose rest (every
 * frame aligned with the world — what the spec requires of a VRMA's rest), and one animation with
 * a rotation channel per joint (its rotation relative to rest; the hips' also carries the root
 * rotation) and the hips' translation. Readers (three-vrm-animation's `VRMAnimationLoaderPlugin`
 * and `createVRMAnimationClip`) turn these into rotations of any VRM's normalized bones and scale
 * the hips' translation by the ratio of the avatar's hips height to this file's.
 *
 * Expressions: `options.expressions` maps VRM expression names (presets such as `aa`, `blink`,
 * `happy`; anything else is written as custom) to one weight per frame, 0 to 1; each becomes a
 * node whose translation.x is the weight, as the spec says. This is the hook for the non-manual
 * channels (a `sampleFace`-style API, when the project has one, fills it). Look-at is not written.
 */
import { Group, Object3D, VectorKeyframeTrack, AnimationClip } from "three";
import { GLTFExporter } from "three/examples/jsm/exporters/GLTFExporter.js";
import type { BodyModel } from "../../core/index.ts";
import type { MotionClip } from "../bvh/motionClip.ts";
import { animationClip } from "../gltf/figureScene.ts";
import { installFileReaderShim } from "../gltf/nodeShims.ts";
import { FieldError } from "../../core/fieldError.ts";

export const VRMA_EXTENSION = "VRMC_vrm_animation";

/** The VRM 1.0 expression presets; other names are custom expressions. */
export const VRM_EXPRESSION_PRESETS = [
  "happy", "angry", "sad", "relaxed", "surprised", "aa", "ih", "ou", "ee", "oh",
  "blink", "blinkLeft", "blinkRight", "lookUp", "lookDown", "lookLeft", "lookRight", "neutral",
] as const;

export interface VrmaExportOptions {
  /** Expression name → weight per frame (as many as the clip's frames), each 0 to 1. */
  readonly expressions?: Readonly<Record<string, ArrayLike<number>>>;
}

const NAME = /^[A-Za-z][A-Za-z0-9_]{0,63}$/;

function checkExpressions(expressions: Readonly<Record<string, ArrayLike<number>>>, frames: number): void {
  for (const [name, weights] of Object.entries(expressions)) {
    if (!NAME.test(name)) throw new FieldError(`expressions`, `expected a name of letters, digits and _ (up to 64), got ${JSON.stringify(name)}`);
    if (weights.length !== frames) throw new FieldError(`expressions.${name}`, `expected ${frames} weights (one per frame), got ${weights.length}`);
    for (let i = 0; i < weights.length; i++) {
      const w = weights[i];
      if (!Number.isFinite(w) || w < 0 || w > 1) throw new FieldError(`expressions.${name}[${i}]`, `expected a weight from 0 to 1, got ${String(w)}`);
    }
  }
}

/** The clip as a .vrma file. */
export async function exportVrma(model: BodyModel, clip: MotionClip, options: VrmaExportOptions = {}): Promise<ArrayBuffer> {
  installFileReaderShim();
  const expressions = options.expressions ?? {};
  checkExpressions(expressions, clip.frames.length);
  const animation = animationClip(model, clip, "elbowroom");
  const root = new Group();
  root.name = "elbowroom-vrma";
  const nodes: Object3D[] = [];
  for (const j of model.joints) {
    const node = new Object3D();
    node.name = j.name;
    node.position.fromArray(j.offset);
    (j.parent >= 0 ? nodes[j.parent] : root).add(node);
    nodes.push(node);
  }
  const expressionNodes = new Map<string, Object3D>();
  const times = Float32Array.from({ length: clip.frames.length }, (_, i) => i / clip.fps);
  const tracks = [...animation.tracks];
  for (const [name, weights] of Object.entries(expressions)) {
    const node = new Object3D();
    node.name = `expression_${name}`;
    root.add(node);
    expressionNodes.set(name, node);
    const values = new Float32Array(weights.length * 3);
    for (let i = 0; i < weights.length; i++) values[i * 3] = weights[i];
    tracks.push(new VectorKeyframeTrack(`${node.name}.position`, times, values));
  }
  const withExpressions = new AnimationClip(animation.name, animation.duration, tracks);
  root.updateMatrixWorld(true);

  const exporter = new GLTFExporter();
  exporter.register((writer) => ({
    afterParse() {
      const w = writer as unknown as { json: { extensions?: Record<string, unknown> }; extensionsUsed: Record<string, boolean>; nodeMap: Map<Object3D, number> };
      const humanBones: Record<string, { node: number }> = {};
      model.joints.forEach((j) => (humanBones[j.name] = { node: w.nodeMap.get(nodes[j.index])! }));
      const extension: Record<string, unknown> = { specVersion: "1.0", humanoid: { humanBones } };
      if (expressionNodes.size > 0) {
        const preset: Record<string, { node: number }> = {};
        const custom: Record<string, { node: number }> = {};
        for (const [name, node] of expressionNodes) {
          ((VRM_EXPRESSION_PRESETS as readonly string[]).includes(name) ? preset : custom)[name] = { node: w.nodeMap.get(node)! };
        }
        extension.expressions = { preset, custom };
      }
      w.json.extensions = { ...(w.json.extensions ?? {}), [VRMA_EXTENSION]: extension };
      w.extensionsUsed[VRMA_EXTENSION] = true;
    },
  }) as never);
  const result = await exporter.parseAsync(root, { binary: true, animations: [withExpressions], onlyVisible: false });
  if (!(result instanceof ArrayBuffer)) throw new Error("GLTFExporter: expected binary output");
  return result;
}
