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
 * channels (`export --format vrma` fills it from the project's expression tracks).
 *
 * Look-at: `options.lookAt` (one yaw and pitch per frame, radians, in the head's frame: yaw
 * positive towards the figure's left, pitch positive up — elbowroom's gaze convention) becomes
 * the spec's `lookAt` node, a child of the head placed at `offsetFromHeadBone` (between the eyes),
 * whose local rotation carries the gaze: Euler YXZ with y = yaw and x = −pitch (VRM's pitch is
 * positive down), so it turns the head's forward (+Z) onto the gaze direction
 * (sin yaw · cos pitch, sin pitch, cos yaw · cos pitch). This is what VRMC_vrm_animation 1.0
 * settled on (the node's rotation; the draft's model-space position is gone) and what
 * three-vrm-animation reads (`VRMLookAtQuaternionProxy` → `vrm.lookAt.yaw/pitch`).
 */
import { Group, Object3D, VectorKeyframeTrack, AnimationClip, Euler, Quaternion, QuaternionKeyframeTrack } from "three";
import { GLTFExporter } from "three/examples/jsm/exporters/GLTFExporter.js";
import { type BodyModel, type Pose, conjugateQuat, createFkData, forwardKinematics, multiplyQuat, quat } from "../../core/index.ts";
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

export interface VrmaLookAt {
  /** Radians per frame (as many as the clip's frames), positive towards the figure's left. */
  readonly yaw: ArrayLike<number>;
  /** Radians per frame, positive up. */
  readonly pitch: ArrayLike<number>;
  /** The look-at origin (between the eyes) in the head's frame, metres. */
  readonly offsetFromHeadBone: ArrayLike<number>;
}

export interface VrmaExportOptions {
  /** Expression name → weight per frame (as many as the clip's frames), each 0 to 1. */
  readonly expressions?: Readonly<Record<string, ArrayLike<number>>>;
  /** The gaze per frame (the spec's look-at). */
  readonly lookAt?: VrmaLookAt;
  /**
   * The rest the animation is to be played from, as a pose of `model` (an avatar's `restPose`).
   * A VRM's normalized bones take the file's own rest as the T-pose, so on an avatar whose rest is
   * not the model's T-pose (arms a little down, an A-pose) the rotations are written relative to
   * that rest: each joint's world rotation W becomes W · R⁻¹ (R its world rotation at rest), so the
   * avatar's bones, turned from its rest, land where the model's FK puts them. Default: the T-pose.
   */
  readonly rest?: Pose;
}

/** Each joint's rotation track relative to `rest` (see `VrmaExportOptions.rest`), replacing the T-pose-relative ones. */
function restRelativeTracks(model: BodyModel, clip: MotionClip, rest: Pose, times: Float32Array): QuaternionKeyframeTrack[] {
  const fk = createFkData(model);
  forwardKinematics(model, rest, fk);
  const restInv = model.joints.map((j) => conjugateQuat(quat(), fk.worldRotation[j.index]));
  const n = clip.frames.length;
  const values = model.joints.map(() => new Float32Array(n * 4));
  const world = model.joints.map(() => quat());
  const parentInv = quat(), local = quat();
  clip.frames.forEach((pose, f) => {
    forwardKinematics(model, pose, fk);
    for (const j of model.joints) {
      multiplyQuat(world[j.index], fk.worldRotation[j.index], restInv[j.index]);
      if (j.parent < 0) local.set(world[j.index]);
      else multiplyQuat(local, conjugateQuat(parentInv, world[j.parent]), world[j.index]);
      values[j.index].set(local, f * 4);
    }
  });
  return model.joints.map((j) => new QuaternionKeyframeTrack(`${j.name}.quaternion`, times, values[j.index]));
}

function checkLookAt(lookAt: VrmaLookAt, frames: number): void {
  for (const k of ["yaw", "pitch"] as const) {
    const a = lookAt[k];
    if (a.length !== frames) throw new FieldError(`lookAt.${k}`, `expected ${frames} angles (one per frame), got ${a.length}`);
    for (let i = 0; i < a.length; i++) {
      if (!Number.isFinite(a[i]) || Math.abs(a[i]) > Math.PI / 2) throw new FieldError(`lookAt.${k}[${i}]`, `expected radians from −π/2 to π/2, got ${String(a[i])}`);
    }
  }
  const o = lookAt.offsetFromHeadBone;
  if (o.length !== 3 || ![0, 1, 2].every((c) => Number.isFinite(o[c]) && Math.abs(o[c]) <= 10)) throw new FieldError(`lookAt.offsetFromHeadBone`, `expected [x, y, z], three finite numbers within ±10 m`);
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
  if (options.lookAt) checkLookAt(options.lookAt, clip.frames.length);
  if (options.rest && options.rest.angles.length !== model.dofCount) throw new FieldError("rest", `expected a pose of the model (${model.dofCount} angles), got ${options.rest.angles.length}`);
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
  const tracks = options.rest
    ? [animation.tracks.find((t) => t.name.endsWith(".position"))!, ...restRelativeTracks(model, clip, options.rest, times)]
    : [...animation.tracks];
  for (const [name, weights] of Object.entries(expressions)) {
    const node = new Object3D();
    node.name = `expression_${name}`;
    root.add(node);
    expressionNodes.set(name, node);
    const values = new Float32Array(weights.length * 3);
    for (let i = 0; i < weights.length; i++) values[i * 3] = weights[i];
    tracks.push(new VectorKeyframeTrack(`${node.name}.position`, times, values));
  }
  let lookAtNode: Object3D | undefined;
  if (options.lookAt) {
    const { yaw, pitch, offsetFromHeadBone: o } = options.lookAt;
    lookAtNode = new Object3D();
    lookAtNode.name = "lookAt";
    lookAtNode.position.set(o[0], o[1], o[2]);
    nodes[model.jointIndex.head].add(lookAtNode);
    const values = new Float32Array(yaw.length * 4);
    const e = new Euler(0, 0, 0, "YXZ"), q = new Quaternion();
    for (let i = 0; i < yaw.length; i++) {
      q.setFromEuler(e.set(-pitch[i], yaw[i], 0, "YXZ"));
      q.toArray(values, i * 4);
    }
    tracks.push(new QuaternionKeyframeTrack(`${lookAtNode.name}.quaternion`, times, values));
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
      if (lookAtNode) {
        const o = lookAtNode.position;
        extension.lookAt = { node: w.nodeMap.get(lookAtNode)!, offsetFromHeadBone: [o.x, o.y, o.z] };
      }
      w.json.extensions = { ...(w.json.extensions ?? {}), [VRMA_EXTENSION]: extension };
      w.extensionsUsed[VRMA_EXTENSION] = true;
    },
  }) as never);
  const result = await exporter.parseAsync(root, { binary: true, animations: [withExpressions], onlyVisible: false });
  if (!(result instanceof ArrayBuffer)) throw new Error("GLTFExporter: expected binary output");
  return result;
}
