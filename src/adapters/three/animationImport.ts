/**
 * Import of motion from glTF binaries into clips of a body model, recovered into projects as BVH
 * import does (`projectFromClip`: keys every frame, arm IK parameters recovered by `recoverArm`).
 *
 * - `.vrma` (VRMC_vrm_animation): read by three-vrm-animation's `VRMAnimationLoaderPlugin`,
 *   which gives each humanoid bone's rotation relative to the file's T-pose rest — the model's
 *   joint rotation relative to its own rest, turned into angles by `jointAngles` (what a joint
 *   cannot make is projected away and reported) — and the hips' translation, scaled by the ratio
 *   of the model's hips height to the file's.
 * - `.glb` / `.gltf` humanoid (Mixamo, Unreal/Ready Player Me or VRM names): the first animation,
 *   played by three.js's AnimationMixer on the file's own scene and read back through the
 *   `HumanoidPoseAdapter`, which measures the file's rest (A- or T-pose, any bone axes, size,
 *   facing) from its nodes as loaded.
 * Frames: the keys' own rate when they are evenly spaced (snapped to a whole number of frames per
 * second when it is one), else `fps` (default 30); up to `MAX_IMPORT_FRAMES` frames.
 */
import { AnimationMixer, Euler, type KeyframeTrack, type Object3D, Quaternion } from "three";
import { type GLTF, GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { VRMAnimationLoaderPlugin, type VRMAnimation } from "@pixiv/three-vrm-animation";
import { type BodyModel, type Pose, createPose, isBoneName, jointAngles, quat } from "../../core/index.ts";
import { HumanoidPoseAdapter } from "./humanoidPoseAdapter.ts";
import { DocumentError } from "../../formats/documentError.ts";
import type { MotionClip } from "../../formats/bvh/motionClip.ts";
import { FieldError } from "../../core/fieldError.ts";

/** Longest motion imported: 10 minutes at 60 fps. */
export const MAX_IMPORT_FRAMES = 36_000;
/** Largest file read, bytes. */
export const MAX_IMPORT_BYTES = 64 * 1024 * 1024;

export interface AnimationImportOptions {
  /** Frames per second when the file's keys are not evenly spaced. Default 30. */
  readonly fps?: number;
}

export interface AnimationImportResult {
  readonly clip: MotionClip;
  /** Model joints the file moves, by name. */
  readonly mapped: readonly string[];
  /** Model joints with DOFs the file does not move (kept at rest). */
  readonly missing: readonly string[];
  /** The largest rotation a joint could not make and was projected away, radians. */
  readonly maxProjection: number;
  /**
   * A .vrma's look-at at each frame (radians, head frame: yaw positive towards the figure's left,
   * pitch positive up), when the file has one.
   */
  readonly lookAt?: { readonly yaw: Float64Array; readonly pitch: Float64Array };
}

function loader(): GLTFLoader {
  const l = new GLTFLoader();
  l.register((parser) => new VRMAnimationLoaderPlugin(parser));
  return l;
}

async function parse(bytes: Uint8Array, what: string): Promise<GLTF> {
  if (bytes.byteLength > MAX_IMPORT_BYTES) throw new DocumentError(what, `the file is ${bytes.byteLength} bytes, above the limit of ${MAX_IMPORT_BYTES}`);
  if (bytes.byteLength < 12) throw new DocumentError(what, `not a glTF file (${bytes.byteLength} bytes)`);
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  try {
    return await new Promise<GLTF>((resolve, reject) => loader().parse(buffer, "", resolve, reject));
  } catch (e) {
    throw new DocumentError(what, `not a readable glTF file (${(e instanceof Error ? e.message : String(e)).split("\n")[0]})`);
  }
}

/** Evenly spaced key times → their rate; otherwise `fallback`. */
function rateOf(times: ArrayLike<number>, fallback: number): number {
  if (times.length < 2) return fallback;
  const dt = (times[times.length - 1] - times[0]) / (times.length - 1);
  if (!(dt > 0)) return fallback;
  for (let i = 1; i < times.length; i++) if (Math.abs(times[i] - times[i - 1] - dt) > 1e-3 * dt + 1e-6) return fallback;
  const fps = 1 / dt;
  const whole = Math.round(fps);
  return Math.abs(fps - whole) < 1e-3 * fps ? whole : fps;
}

function frameTimes(duration: number, fps: number, what: string): number[] {
  if (!Number.isFinite(fps) || fps <= 0 || fps > 240) throw new FieldError(`fps`, `expected 1 to 240 frames per second, got ${String(fps)}`);
  const count = Math.round(duration * fps) + 1;
  if (!(count >= 1) || count > MAX_IMPORT_FRAMES) throw new DocumentError(what, `the animation has ${count} frames at ${fps} fps, above the limit of ${MAX_IMPORT_FRAMES}`);
  return Array.from({ length: count }, (_, i) => Math.min(duration, i / fps));
}

/** A track's value at `time`: the key's own values where a key is at that time (within 1e-6 s), else its interpolant. */
function valueAt(track: KeyframeTrack, time: number, out: Float64Array): Float64Array {
  const n = track.getValueSize();
  const times = track.times;
  let lo = 0, hi = times.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid] <= time + 1e-6) lo = mid;
    else hi = mid - 1;
  }
  if (Math.abs(times[lo] - time) <= 1e-6) {
    for (let c = 0; c < n; c++) out[c] = track.values[lo * n + c];
    return out;
  }
  const v = (track as unknown as { createInterpolant(): { evaluate(t: number): ArrayLike<number> } }).createInterpolant().evaluate(time);
  for (let c = 0; c < n; c++) out[c] = v[c];
  return out;
}

/** A .vrma file → a clip of `model`. Throws a DocumentError naming what is wrong with the file. */
export async function importVrma(model: BodyModel, bytes: Uint8Array, options: AnimationImportOptions = {}): Promise<AnimationImportResult> {
  const what = "vrma";
  const gltf = await parse(bytes, what);
  const animations = gltf.userData.vrmAnimations as VRMAnimation[] | undefined;
  if (!animations || animations.length === 0) throw new DocumentError(what, "no VRM animation in the file (it has no VRMC_vrm_animation extension, or no animation)");
  const anim = animations[0];
  const rotations = anim.humanoidTracks.rotation;
  const hipsTrack = anim.humanoidTracks.translation.get("hips");
  if (rotations.size === 0 && !hipsTrack) throw new DocumentError(what, "the VRM animation moves no humanoid bone");
  const first = rotations.values().next().value ?? hipsTrack!;
  const fps = rateOf(first.times, options.fps ?? 30);
  const times = frameTimes(anim.duration, fps, what);
  const restY = anim.restHipsPosition.y;
  const hipsRest = model.joints[0].offset;
  const scale = restY > 1e-6 ? hipsRest[1] / restY : 1;
  const mapped: string[] = [];
  const used = new Map<number, KeyframeTrack>();
  for (const [name, track] of rotations) {
    if (!isBoneName(name)) continue;
    used.set(model.jointIndex[name], track);
    mapped.push(name);
  }
  const q = quat(), v = new Float64Array(4), p = new Float64Array(3);
  let maxProjection = 0;
  const frames: Pose[] = times.map((t) => {
    const pose = createPose(model);
    for (const [j, track] of used) {
      valueAt(track, t, v);
      q.set(v);
      const joint = model.joints[j];
      if (joint.parent < 0) pose.rootRotation.set(v);
      else maxProjection = Math.max(maxProjection, jointAngles(pose.angles, joint, q));
    }
    if (hipsTrack) {
      valueAt(hipsTrack, t, p);
      for (let c = 0; c < 3; c++) pose.rootPosition[c] = p[c] * scale;
    }
    return pose;
  });
  const missing = model.joints.filter((j) => j.dofs.length > 0 && !used.has(j.index)).map((j) => j.name);
  const result = { clip: { fps, frames }, mapped, missing, maxProjection };
  return anim.lookAtTrack ? { ...result, lookAt: lookAtAngles(anim.lookAtTrack, times) } : result;
}

/**
 * The look-at node's rotation at each time as gaze angles: VRM's Euler YXZ (y = yaw, x = pitch
 * positive down, as three-vrm-animation's VRMLookAtQuaternionProxy reads it).
 */
function lookAtAngles(track: KeyframeTrack, times: readonly number[]): { yaw: Float64Array; pitch: Float64Array } {
  const yaw = new Float64Array(times.length), pitch = new Float64Array(times.length);
  const v = new Float64Array(4), q = new Quaternion(), e = new Euler();
  times.forEach((t, i) => {
    valueAt(track, t, v);
    e.setFromQuaternion(q.set(v[0], v[1], v[2], v[3]).normalize(), "YXZ");
    yaw[i] = e.y;
    pitch[i] = -e.x;
  });
  return { yaw, pitch };
}

/** The first animation of a glTF humanoid → a clip of `model`. Throws a DocumentError naming what is wrong. */
export async function importGltfAnimation(model: BodyModel, bytes: Uint8Array, options: AnimationImportOptions = {}): Promise<AnimationImportResult> {
  const what = "glb";
  const gltf = await parse(bytes, what);
  const clip = gltf.animations[0];
  if (!clip) throw new DocumentError(what, "the file has no animation");
  const scene: Object3D = gltf.scene;
  scene.updateMatrixWorld(true);
  let adapter: HumanoidPoseAdapter;
  try {
    adapter = HumanoidPoseAdapter.fromObject(model, scene);
  } catch (e) {
    throw new DocumentError(what, `not a humanoid the importer can map (${e instanceof Error ? e.message : String(e)})`);
  }
  const track = clip.tracks[0];
  const fps = rateOf(track ? track.times : [], options.fps ?? 30);
  const times = frameTimes(clip.duration, fps, what);
  const mixer = new AnimationMixer(scene);
  mixer.clipAction(clip).play();
  let maxProjection = 0;
  const frames = times.map((t) => {
    mixer.setTime(t);
    scene.updateMatrixWorld(true);
    const pose = adapter.getPose(createPose(model));
    maxProjection = Math.max(maxProjection, adapter.lastProjection);
    return pose;
  });
  const lacking = new Set<string>(adapter.missing);
  return {
    clip: { fps, frames },
    mapped: model.joints.filter((j) => !lacking.has(j.name)).map((j) => j.name),
    missing: model.joints.filter((j) => j.dofs.length > 0 && lacking.has(j.name)).map((j) => j.name),
    maxProjection,
  };
}
