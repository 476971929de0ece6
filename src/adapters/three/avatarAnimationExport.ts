/**
 * Motion exported onto the user's avatar (issue 11), through the avatar's own pose adapter
 * (`createAvatarPoseAdapter`: every raw bone where the model's FK puts its joint):
 *
 * - `exportAvatarGlb`: the avatar's own scene — its skinned meshes and skeleton, as read — with
 *   one animation on its own (raw) bones: a rotation channel per bone the avatar has and the hips'
 *   translation, one key per frame, in the file's scene frame (a VRM 0.x stays facing −Z). The
 *   VRM extension is not written back (the result is a plain glTF humanoid); in Node textures are
 *   not decoded when the avatar is read, so none are written.
 * - `exportAvatarBvh`: a BVH with the avatar's bone names and rest pose: the hierarchy of the
 *   bones the avatar has, their rest offsets from the file (so channels at zero are the file's own
 *   rest, A-pose or T-pose), and per frame each bone's rotation relative to its rest, in BVH's
 *   world-aligned joint frames (Z X Y, degrees; centimetres by default), End Sites at the tip
 *   landmarks of leaf bones.
 * The clip must be of the avatar's model (`file.avatar.model`): retarget a project onto it first.
 * The avatar is left at its rest.
 */
import { AnimationClip, type Object3D, Quaternion, QuaternionKeyframeTrack, Vector3, VectorKeyframeTrack } from "three";
import { GLTFExporter } from "three/examples/jsm/exporters/GLTFExporter.js";
import { type BoneName, createFkData, forwardKinematics } from "../../core/index.ts";
import type { AvatarFile } from "../../formats/avatar/avatarFile.ts";
import { formatFixed, zxyDegrees } from "../../formats/bvh/bvhExport.ts";
import { type MotionClip, assertClip } from "../../formats/bvh/motionClip.ts";
import { installFileReaderShim } from "../../formats/gltf/nodeShims.ts";
import { createAvatarPoseAdapter } from "./avatarPoseAdapter.ts";
import { FieldError } from "../../core/fieldError.ts";

type AvatarInput = Pick<AvatarFile, "gltf" | "bones" | "facing" | "avatar" | "name">;

/** The avatar's bones in model order (parents first), each with its nearest present ancestor. */
function presentBones(file: AvatarInput): { name: BoneName; node: Object3D; parent: number; joint: number }[] {
  const model = file.avatar.model;
  const out: { name: BoneName; node: Object3D; parent: number; joint: number }[] = [];
  const at = new Map<number, number>();
  for (const j of model.joints) {
    const node = file.bones[j.name];
    if (!node) continue;
    let p = j.parent;
    while (p >= 0 && !at.has(p)) p = model.joints[p].parent;
    at.set(j.index, out.length);
    out.push({ name: j.name, node, parent: p < 0 ? -1 : at.get(p)!, joint: j.index });
  }
  return out;
}

/** Plays `clip` through the adapter and hands each frame's posed bones to `frame`; the avatar ends at rest. */
function playOnAvatar(file: AvatarInput, clip: MotionClip, frame: (f: number) => void): void {
  assertClip(clip, file.avatar.model.dofCount);
  const adapter = createAvatarPoseAdapter(file);
  try {
    clip.frames.forEach((pose, f) => {
      adapter.setPose(pose);
      file.gltf.scene.updateMatrixWorld(true);
      frame(f);
    });
  } finally {
    adapter.resetPose();
    file.gltf.scene.updateMatrixWorld(true);
  }
}

/** The avatar's scene with the clip on its own bones, as a .glb. */
export async function exportAvatarGlb(file: AvatarInput, clip: MotionClip): Promise<ArrayBuffer> {
  installFileReaderShim();
  const bones = presentBones(file);
  // Track names address nodes by name: make the animated ones unique (GLTFLoader already sanitised them).
  const seen = new Map<string, number>();
  file.gltf.scene.traverse((o) => seen.set(o.name, (seen.get(o.name) ?? 0) + 1));
  for (const b of bones) {
    if ((seen.get(b.node.name) ?? 0) > 1 || b.node.name === "") b.node.name = `${b.name}_${b.node.id}`;
  }
  const n = clip.frames.length;
  const rotations = bones.map(() => new Float32Array(n * 4));
  const hips = new Float32Array(n * 3);
  playOnAvatar(file, clip, (f) => {
    bones.forEach((b, i) => b.node.quaternion.toArray(rotations[i], f * 4));
    bones[0].node.position.toArray(hips, f * 3);
  });
  const times = Float32Array.from({ length: n }, (_, i) => i / clip.fps);
  const tracks = [
    new VectorKeyframeTrack(`${bones[0].node.name}.position`, times, hips),
    ...bones.map((b, i) => new QuaternionKeyframeTrack(`${b.node.name}.quaternion`, times, rotations[i])),
  ];
  const animation = new AnimationClip("elbowroom", n > 1 ? (n - 1) / clip.fps : 0, tracks);
  const result = await new GLTFExporter().parseAsync(file.gltf.scene, { binary: true, animations: [animation], onlyVisible: false });
  if (!(result instanceof ArrayBuffer)) throw new Error("GLTFExporter: expected binary output");
  return result;
}

export interface AvatarBvhOptions {
  /** Default "cm". */
  readonly unit?: "m" | "cm";
  /** Decimals, default 6. */
  readonly precision?: number;
}

/** BVH names may not hold spaces or braces in most readers: those become underscores. */
function bvhName(name: string): string {
  return name.replace(/[\s{}]/g, "_") || "bone";
}

/** The clip on the avatar's bones as BVH text with the avatar's names and rest pose. */
export function exportAvatarBvh(file: AvatarInput, clip: MotionClip, options: AvatarBvhOptions = {}): string {
  const unit = options.unit ?? "cm";
  if (unit !== "m" && unit !== "cm") throw new FieldError(`unit`, `expected "m" or "cm", got ${JSON.stringify(unit)}`);
  const digits = options.precision ?? 6;
  if (!Number.isInteger(digits) || digits < 1 || digits > 12) throw new FieldError(`precision`, `expected a whole number from 1 to 12, got ${String(digits)}`);
  const scale = unit === "cm" ? 100 : 1;
  const model = file.avatar.model;
  const bones = presentBones(file);
  const scene = file.gltf.scene;
  scene.updateMatrixWorld(true);
  const restPos = bones.map((b) => b.node.getWorldPosition(new Vector3()));
  const restRotInv = bones.map((b) => b.node.getWorldQuaternion(new Quaternion()).invert());
  // Tip landmarks of leaf bones at rest, in the file's frame.
  const fk = forwardKinematics(model, file.avatar.restPose, createFkData(model));
  const facingInv = new Quaternion(...file.facing).invert();
  const children = bones.map(() => [] as number[]);
  bones.forEach((b, i) => b.parent >= 0 && children[b.parent].push(i));
  const tipOf = (joint: number): Vector3 | null => {
    const name = model.joints[joint].name;
    const m = /^(left|right)(Thumb|Index|Middle|Ring|Little)/.exec(name);
    const hand = /^(left|right)Hand$/.exec(name);
    const landmark = name === "head" ? "topOfHead" : m ? `${m[1]}${m[2]}Tip` : hand ? `${hand[1]}MiddleTip` : null;
    const li = landmark === null ? undefined : model.landmarkIndex.get(landmark);
    return li === undefined ? null : new Vector3().fromArray(fk.landmarkPosition[li]).applyQuaternion(facingInv);
  };
  const num = (v: number) => (v * scale).toFixed(digits);
  const lines: string[] = ["HIERARCHY"];
  const order: number[] = [];
  const write = (i: number, depth: number) => {
    order.push(i);
    const pad = "\t".repeat(depth);
    const b = bones[i];
    const root = b.parent < 0;
    const o = root ? new Vector3() : restPos[i].clone().sub(restPos[b.parent]);
    lines.push(`${pad}${root ? "ROOT" : "JOINT"} ${bvhName(b.node.name)}`, `${pad}{`, `${pad}\tOFFSET ${num(o.x)} ${num(o.y)} ${num(o.z)}`);
    lines.push(`${pad}\tCHANNELS ${root ? "6 Xposition Yposition Zposition " : "3 "}Zrotation Xrotation Yrotation`);
    for (const c of children[i]) write(c, depth + 1);
    if (children[i].length === 0) {
      const tip = tipOf(b.joint);
      const e = tip ? tip.sub(restPos[i]) : new Vector3(0, 0.05, 0);
      lines.push(`${pad}\tEnd Site`, `${pad}\t{`, `${pad}\t\tOFFSET ${num(e.x)} ${num(e.y)} ${num(e.z)}`, `${pad}\t}`);
    }
    lines.push(`${pad}}`);
  };
  write(0, 0);
  lines.push("MOTION", `Frames: ${clip.frames.length}`, `Frame Time: ${1 / clip.fps}`);
  const unitInt = 10 ** digits;
  const euler = new Float64Array(3);
  const world = bones.map(() => new Quaternion());
  const local = new Quaternion();
  const q = new Float64Array(4);
  const p = new Vector3();
  playOnAvatar(file, clip, () => {
    // BVH joint frames are world-aligned at rest: a bone's frame is its world rotation relative to its rest one.
    bones.forEach((b, i) => b.node.getWorldQuaternion(world[i]).multiply(restRotInv[i]));
    bones[0].node.getWorldPosition(p);
    const row: string[] = [formatFixed(p.x * scale, digits, unitInt), formatFixed(p.y * scale, digits, unitInt), formatFixed(p.z * scale, digits, unitInt)];
    for (const i of order) {
      const b = bones[i];
      local.copy(world[i]);
      if (b.parent >= 0) local.premultiply(world[b.parent].clone().invert());
      local.toArray(q);
      zxyDegrees(euler, q);
      row.push(formatFixed(euler[0], digits, unitInt), formatFixed(euler[1], digits, unitInt), formatFixed(euler[2], digits, unitInt));
    }
    lines.push(row.join(" "));
  });
  return lines.join("\n") + "\n";
}
