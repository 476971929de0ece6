/**
 * BVH export. The HIERARCHY is the model's joint tree with its rest offsets (the rest pose of the
 * file is the model's T-pose, every rotation zero), names from `bvhExportName`, End Sites at
 * the fingertips, the thumb tip and the top of the head.
 *
 * Channels: every joint `Zrotation Xrotation Yrotation` (R = Rz·Rx·Ry, the order of most
 * motion-capture files, with its gimbal lock at ±90° about X — a forward/backward bend no joint
 * of the model makes); the root also `Xposition Yposition Zposition` first. Degrees.
 * The root's OFFSET is zero and its position channels carry the hips' world position: readers
 * differ on whether position channels add to the root's offset or replace it, and with a zero
 * offset both read the same thing.
 */
import { type BodyModel, type Pose, type ReadonlyQuat, jointRotation, multiplyQuat, quat } from "../../core/index.ts";
import { bvhExportName } from "./bvhNames.ts";
import { type MotionClip, assertClip } from "./motionClip.ts";
import { FieldError } from "../../core/fieldError.ts";

export type BvhUnit = "m" | "cm";

export interface BvhExportOptions {
  /** Length unit of offsets and positions (default centimetres, what most tools expect). */
  readonly unit?: BvhUnit;
  /** Decimal places of the values (default 6: 1e-6 degrees, 1e-6 of the unit). */
  readonly precision?: number;
}

export const UNIT_SCALE: Readonly<Record<BvhUnit, number>> = { m: 1, cm: 100 };

/** End Site landmark of each leaf joint. */
function endSiteLandmark(model: BodyModel, joint: number): string | undefined {
  const name = model.joints[joint].name;
  if (name === "head") return "topOfHead";
  const finger = /^(left|right)(Thumb|Index|Middle|Ring|Little)Distal$/.exec(name);
  return finger ? `${finger[1]}${finger[2]}Tip` : undefined;
}

const _q = quat();
const ZEROS = "000000000000";
const ZERO_TEXT = Array.from({ length: 13 }, (_, d) => (0).toFixed(d));

/**
 * `v.toFixed(digits)` without its cost (the export's hot spot: a value per channel per frame):
 * the rounded value as an integer of 10^-digits units, written with the point put in. Halves are
 * rounded away from zero, and a value that rounds to zero is written without a sign. Beyond
 * 2^53 units the integer would not be exact, so it falls back to toFixed.
 */
export function formatFixed(v: number, digits: number, unit = 10 ** digits): string {
  const a = Math.abs(v) * unit;
  if (!(a < 9007199254740992)) return v.toFixed(digits);
  const n = Math.round(a);
  if (n === 0) return ZERO_TEXT[digits];
  const whole = Math.floor(n / unit);
  const frac = String(n - whole * unit);
  return `${v < 0 ? "-" : ""}${whole}.${ZEROS.slice(0, digits - frac.length)}${frac}`;
}

const DEG = 180 / Math.PI;

/**
 * Euler angles (degrees) of `q` for the channel order Z X Y, written to out[0..2] as
 * [Zrotation, Xrotation, Yrotation]. At the gimbal lock (X = ±90°) the Y angle is put into Z.
 */
export function zxyDegrees(out: Float64Array, q: ReadonlyQuat): Float64Array {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const m21 = 2 * (y * z + w * x);
  const m20 = 2 * (x * z - w * y);
  const m22 = 1 - 2 * (x * x + y * y);
  const cosX = Math.hypot(m20, m22);
  out[1] = Math.atan2(m21, cosX) * DEG;
  if (cosX > 1e-12) {
    out[0] = Math.atan2(-2 * (x * y - w * z), 1 - 2 * (x * x + z * z)) * DEG;
    out[2] = Math.atan2(-m20, m22) * DEG;
  } else {
    out[0] = Math.atan2(2 * (x * y + w * z), 1 - 2 * (y * y + z * z)) * DEG;
    out[2] = 0;
  }
  return out;
}

/** The HIERARCHY section, in `scale` units per metre. */
function hierarchy(model: BodyModel, scale: number, digits: number): string {
  const children: number[][] = model.joints.map(() => []);
  for (const j of model.joints) if (j.parent >= 0) children[j.parent].push(j.index);
  const num = (v: number) => (v * scale).toFixed(digits);
  const out: string[] = ["HIERARCHY"];
  const write = (j: number, depth: number) => {
    const pad = "\t".repeat(depth);
    const joint = model.joints[j];
    const root = joint.parent < 0;
    out.push(`${pad}${root ? "ROOT" : "JOINT"} ${bvhExportName[joint.name]}`, `${pad}{`);
    const o = root ? [0, 0, 0] : joint.offset;
    out.push(`${pad}\tOFFSET ${num(o[0])} ${num(o[1])} ${num(o[2])}`);
    out.push(`${pad}\tCHANNELS ${root ? "6 Xposition Yposition Zposition " : "3 "}Zrotation Xrotation Yrotation`);
    for (const c of children[j]) write(c, depth + 1);
    const landmark = endSiteLandmark(model, j);
    if (landmark !== undefined) {
      const l = model.landmarks[model.landmarkIndex.get(landmark)!];
      out.push(`${pad}\tEnd Site`, `${pad}\t{`, `${pad}\t\tOFFSET ${num(l.offset[0])} ${num(l.offset[1])} ${num(l.offset[2])}`, `${pad}\t}`);
    } else if (children[j].length === 0) {
      throw new Error(`model: leaf joint ${joint.name} has no End Site landmark`);
    }
    out.push(`${pad}}`);
  };
  write(0, 0);
  return out.join("\n");
}

/** The clip as a BVH file (text, "\n" line ends). */
export function exportBvh(model: BodyModel, clip: MotionClip, options: BvhExportOptions = {}): string {
  assertClip(clip, model.dofCount);
  return Array.from(bvhChunks(model, clipFrames(clip), options)).join("");
}

/**
 * Frames to write, one at a time: `frame(i)` may return the same pose object each call (valid
 * until the next), so a long export holds one pose, not all of them.
 */
export interface FrameSource {
  readonly fps: number;
  readonly count: number;
  frame(index: number): Pose;
}

/** A clip's frames as a FrameSource. */
export function clipFrames(clip: MotionClip): FrameSource {
  return { fps: clip.fps, count: clip.frames.length, frame: (i) => clip.frames[i] };
}

/** Characters of text a chunk of `bvhChunks` gathers before it is handed on. */
const CHUNK_CHARS = 1 << 16;

function assertFiniteFrame(pose: Pose, i: number): void {
  for (const [field, values] of [["angles", pose.angles], ["rootPosition", pose.rootPosition], ["rootRotation", pose.rootRotation]] as const) {
    for (let k = 0; k < values.length; k++) {
      if (!Number.isFinite(values[k])) throw new FieldError(`clip.frames[${i}].${field}[${k}]`, `expected a finite number, got ${String(values[k])}`);
    }
  }
}

/**
 * The BVH file as chunks of text (about 64 KB each, whole lines), the frames read from `source`
 * one at a time: memory stays bounded whatever the length (an hour at 240 fps streams in a few
 * megabytes). Joined, the chunks are `exportBvh`'s text.
 */
export function* bvhChunks(model: BodyModel, source: FrameSource, options: BvhExportOptions = {}): Generator<string, void, undefined> {
  if (!(source.fps > 0) || !Number.isFinite(source.fps)) throw new FieldError("clip.fps", `expected a positive number, got ${String(source.fps)}`);
  if (!(source.count >= 1) || !Number.isInteger(source.count)) throw new FieldError("clip.frames", "expected at least one frame, got none");
  if (!((options.unit ?? "cm") in UNIT_SCALE)) throw new FieldError("unit", `expected "m" or "cm", got ${JSON.stringify(options.unit)}`);
  const digits = options.precision ?? 6;
  if (!Number.isInteger(digits) || digits < 1 || digits > 12) throw new FieldError("precision", `expected a whole number from 1 to 12, got ${String(digits)}`);
  const scale = UNIT_SCALE[options.unit ?? "cm"];
  const unit = 10 ** digits;
  const joints = model.joints;
  // A frame's values follow the hierarchy's depth-first walk, not the model's joint order.
  const order: number[] = [];
  const children: number[][] = joints.map(() => []);
  for (const j of joints) if (j.parent >= 0) children[j.parent].push(j.index);
  const visit = (j: number) => {
    order.push(j);
    for (const c of children[j]) visit(c);
  };
  visit(0);

  let chunk = [hierarchy(model, scale, digits), "MOTION", `Frames: ${source.count}`, `Frame Time: ${1 / source.fps}`].join("\n") + "\n";
  const euler = new Float64Array(3);
  const row: string[] = new Array(3 + 3 * order.length);
  for (let f = 0; f < source.count; f++) {
    const pose = source.frame(f);
    if (pose.angles.length !== model.dofCount) throw new FieldError(`clip.frames[${f}].angles`, `expected ${model.dofCount} angles, got ${pose.angles.length}`);
    assertFiniteFrame(pose, f);
    const p = pose.rootPosition;
    row[0] = formatFixed(p[0] * scale, digits, unit);
    row[1] = formatFixed(p[1] * scale, digits, unit);
    row[2] = formatFixed(p[2] * scale, digits, unit);
    for (let k = 0; k < order.length; k++) {
      const joint = joints[order[k]];
      jointRotation(_q, joint, pose.angles);
      if (joint.parent < 0) multiplyQuat(_q, pose.rootRotation, _q);
      zxyDegrees(euler, _q);
      row[3 + 3 * k] = formatFixed(euler[0], digits, unit);
      row[4 + 3 * k] = formatFixed(euler[1], digits, unit);
      row[5 + 3 * k] = formatFixed(euler[2], digits, unit);
    }
    chunk += row.join(" ") + "\n";
    if (chunk.length >= CHUNK_CHARS) {
      yield chunk;
      chunk = "";
    }
  }
  if (chunk !== "") yield chunk;
}
