/**
 * Reading an avatar file — `.vrm` (VRM 0.x and 1.0, through @pixiv/three-vrm) or a `.glb`/`.gltf`
 * humanoid named as Mixamo, Ready Player Me, Unreal or VRM bones — in Node and in a browser,
 * with three.js's GLTFLoader, and measuring it into the plain data the core builds the avatar's
 * model from (`createAvatarModel`).
 *
 * The frame: the file's scene frame at its rest, turned to face +Z — VRM 1.0 as it is, VRM 0.x
 * half a turn about Y (what `VRMUtils.rotateVRM0` does), a plain glTF by the quarter turn about
 * Y that brings its measured facing (left arm × up) nearest +Z (none for a file that follows
 * glTF's +Z convention). `facing` is that turn; a point of the model's world p is at
 * facing⁻¹ · p in the file's scene.
 *
 * Measured: the raw bones' rest world positions (node transforms as stored, node scales applied,
 * so a centimetre rig under a 0.01 scale reads in metres); the mesh's vertices at rest (skinned
 * by the rest bones), each given to the model bone that moves it most (a vertex of a hair, skirt
 * or leg bone to its nearest model ancestor); the ends of leaf bones (Mixamo's HeadTop_End,
 * finger _4 bones) as the top of the head and fingertips; VRM (or `LeftEye`) eye bones; the floor
 * as the lowest vertex. Textures are not decoded in Node (no image decoder there): the model
 * needs geometry only.
 */
import { type Bone, type BufferGeometry, type Mesh, type Object3D, Quaternion, type SkinnedMesh, Vector3 } from "three";
import { type GLTF, GLTFLoader, type GLTFLoaderPlugin, type GLTFParser } from "three/examples/jsm/loaders/GLTFLoader.js";
import { type VRM, VRMLoaderPlugin } from "@pixiv/three-vrm";
import { type AvatarModel, type AvatarSkeleton, type BoneName, MAX_AVATAR_VERTICES, REQUIRED_AVATAR_BONES, boneNames, createAvatarModel } from "../../core/index.ts";
import { type CapsulesFit, setCollisionOverrides } from "../../core/collision/index.ts";
import { avatarCollisionFit } from "./avatarCollisionFit.ts";
import { sha256Hex } from "../avatarRecord.ts";
import { findHumanoidBones } from "./avatarBoneNames.ts";
import { FieldError } from "../../core/fieldError.ts";

export type AvatarFormat = "vrm1" | "vrm0" | "gltf";

export interface AvatarFile {
  /** The file's name as given (for messages and the project record). */
  readonly name: string;
  readonly format: AvatarFormat;
  readonly gltf: GLTF;
  readonly vrm: VRM | null;
  /** The model bones the file has → its own (raw) nodes. */
  readonly bones: Partial<Record<BoneName, Object3D>>;
  /** The turn about Y that makes the file face +Z, [x, y, z, w] (see the module comment). */
  readonly facing: readonly [number, number, number, number];
  /** What was measured, in the +Z-facing frame. */
  readonly skeleton: AvatarSkeleton;
  /** The avatar's body model and the pose of its rest. */
  readonly avatar: AvatarModel;
  /**
   * The collision capsules fitted to the avatar's mesh (`avatarCollisionFit`) and the fit, before
   * and after; `collisionModelOf(avatar.model)` uses them unless `fitCollision` was false.
   */
  readonly collisionFit: CapsulesFit;
  readonly byteLength: number;
  /** SHA-256 of the file's bytes, hex (what a project records). */
  readonly sha256: string;
}

/** Largest file accepted: 100 MiB (a detailed VRoid avatar is 10 to 30 MB). */
export const MAX_AVATAR_BYTES = 100 * 1024 * 1024;

/** An avatar file that cannot be used: the message names the file, what is wrong and what is missing. */
export class AvatarError extends Error {
  override name = "AvatarError";
}

function fail(fileName: string, what: string): never {
  throw new AvatarError(`avatar ${fileName}: ${what}`);
}

/** Textures are not needed to measure an avatar, and Node has no image decoder: skip them there. */
class NoTextures {
  readonly name = "ELBOWROOM_no_textures";
  loadTexture(): Promise<null> {
    return Promise.resolve(null);
  }
}

const GLB_MAGIC = 0x46546c67;

export interface ReadAvatarOptions {
  /** Decode textures (default: where there is a DOM; Node has no image decoder). */
  readonly decodeTextures?: boolean;
  /**
   * three-vrm's `autoUpdateHumanBones` (default false): whether `vrm.update` copies the
   * normalized rig onto the raw bones. Elbowroom's adapter drives the raw bones, so off.
   */
  readonly autoUpdateHumanBones?: boolean;
  /** Whether the avatar's collision model uses the capsules fitted to its mesh (default true). */
  readonly fitCollision?: boolean;
}

/** Reads and measures an avatar; throws an `AvatarError` with a one-line message. */
export async function readAvatar(data: ArrayBuffer | Uint8Array, fileName: string, options: ReadAvatarOptions = {}): Promise<AvatarFile> {
  const bytes = data instanceof Uint8Array ? data : new Uint8Array(data);
  if (bytes.byteLength > MAX_AVATAR_BYTES) {
    fail(fileName, `too large: ${(bytes.byteLength / 2 ** 20).toFixed(1)} MiB, the limit is ${MAX_AVATAR_BYTES / 2 ** 20} MiB`);
  }
  if (bytes.byteLength < 12) fail(fileName, `corrupt: ${bytes.byteLength} bytes is not a glTF/VRM file`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const isGlb = view.getUint32(0, true) === GLB_MAGIC;
  const first = bytes.subarray(0, 64).find((b) => b !== 0x20 && b !== 0x0a && b !== 0x0d && b !== 0x09 && b !== 0xef && b !== 0xbb && b !== 0xbf);
  if (!isGlb && first !== 0x7b) fail(fileName, "corrupt: neither binary glTF (no glTF header) nor glTF JSON");
  if (isGlb && view.getUint32(8, true) > bytes.byteLength) fail(fileName, `corrupt: the header says ${view.getUint32(8, true)} bytes, the file has ${bytes.byteLength} (truncated?)`);

  const loader = new GLTFLoader();
  loader.register((parser: GLTFParser) => new VRMLoaderPlugin(parser, { autoUpdateHumanBones: options.autoUpdateHumanBones ?? false }));
  const decode = options.decodeTextures ?? typeof document !== "undefined";
  if (!decode) loader.register(() => new NoTextures() as unknown as GLTFLoaderPlugin);
  let gltf: GLTF;
  const buffer = bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength ? (bytes.buffer as ArrayBuffer) : bytes.slice().buffer;
  try {
    gltf = await loader.parseAsync(buffer, "");
  } catch (e) {
    const message = e instanceof Error ? e.message : String(e);
    if (/required|humanoid|bone/i.test(message)) fail(fileName, `not a humanoid: ${oneLine(message)}`);
    fail(fileName, `corrupt: ${oneLine(message)}`);
  }
  const vrm = (gltf.userData.vrm as VRM | undefined) ?? null;
  const format: AvatarFormat = vrm ? (vrm.meta?.metaVersion === "0" ? "vrm0" : "vrm1") : "gltf";

  const bones: Partial<Record<BoneName, Object3D>> = {};
  if (vrm) {
    for (const name of boneNames) {
      const node = vrm.humanoid.getRawBoneNode(name as Parameters<typeof vrm.humanoid.getRawBoneNode>[0]);
      if (node) bones[name] = node;
    }
  } else {
    Object.assign(bones, findHumanoidBones(gltf.scene));
  }
  const missing = REQUIRED_AVATAR_BONES.filter((b) => !bones[b]);
  if (missing.length > 0) {
    const found = Object.keys(bones).length;
    fail(fileName, `not a humanoid: missing ${missing.join(", ")} (${found} bone${found === 1 ? "" : "s"} recognised by VRM, Mixamo, Unreal or VRoid names)`);
  }

  gltf.scene.updateMatrixWorld(true);
  const facing = format === "vrm0" ? new Quaternion(0, 1, 0, 0) : format === "vrm1" ? new Quaternion() : measuredFacing(bones);
  let skeleton: AvatarSkeleton;
  try {
    skeleton = measureAvatar(gltf.scene, bones, facing, vrm);
  } catch (e) {
    fail(fileName, e instanceof Error ? oneLine(e.message) : String(e));
  }
  let avatar: AvatarModel;
  try {
    avatar = createAvatarModel(skeleton);
  } catch (e) {
    fail(fileName, e instanceof Error ? oneLine(e.message) : String(e));
  }
  const collisionFit = avatarCollisionFit(avatar, skeleton);
  if (options.fitCollision ?? true) setCollisionOverrides(avatar.model, collisionFit.overrides);
  const sha256 = await sha256Hex(bytes);
  return { name: fileName, format, gltf, vrm, bones, facing: [facing.x, facing.y, facing.z, facing.w], skeleton, avatar, collisionFit, byteLength: bytes.byteLength, sha256 };
}

function oneLine(s: string): string {
  const line = s.split("\n")[0].trim();
  return line.length > 200 ? line.slice(0, 200) + "…" : line;
}

/** The quarter turn about Y that brings the avatar's facing (left × up) nearest +Z. */
function measuredFacing(bones: Partial<Record<BoneName, Object3D>>): Quaternion {
  const at = (b: BoneName) => bones[b]!.getWorldPosition(new Vector3());
  const left = at("leftUpperArm").sub(at("rightUpperArm"));
  const up = at("head").sub(at("hips"));
  const forward = left.cross(up);
  const angle = Math.atan2(forward.x, forward.z); // the forward's heading from +Z
  const quarter = Math.round(angle / (Math.PI / 2)) * (Math.PI / 2);
  return new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), -quarter);
}

const END = /end|top|tip|nub|_?4$/i;

/** Measures the scene at rest into the core's plain data, in the +Z-facing frame. */
export function measureAvatar(scene: Object3D, bones: Partial<Record<BoneName, Object3D>>, facing: Quaternion, vrm: VRM | null = null): AvatarSkeleton {
  const turned = (v: Vector3): [number, number, number] => {
    v.applyQuaternion(facing);
    return [v.x, v.y, v.z];
  };
  const positions: Partial<Record<BoneName, [number, number, number]>> = {};
  const byNode = new Map<Object3D, BoneName>();
  for (const [name, node] of Object.entries(bones) as [BoneName, Object3D][]) {
    positions[name] = turned(node.getWorldPosition(new Vector3()));
    byNode.set(node, name);
  }
  const up = new Vector3(...positions.head!).sub(new Vector3(...positions.hips!));
  if (!(up.y > 0.5 * up.length())) throw new FieldError(`bones.head`, `not above the hips in the file's rest (the avatar is not upright)`);

  // Ends of leaf bones: the top of the head and fingertips.
  const landmarks: Record<string, [number, number, number]> = {};
  const endOf = (bone: BoneName): Object3D | undefined => {
    const node = bones[bone];
    return node?.children.find((c) => (c as Bone).isBone && !byNode.has(c) && END.test(c.name));
  };
  const head = endOf("head");
  if (head) landmarks.topOfHead = turned(head.getWorldPosition(new Vector3()));
  for (const side of ["left", "right"] as const) {
    for (const finger of ["Thumb", "Index", "Middle", "Ring", "Little"] as const) {
      const tip = endOf(`${side}${finger}Distal`);
      if (tip) landmarks[`${side}${finger}Tip`] = turned(tip.getWorldPosition(new Vector3()));
    }
  }

  // Eyes: VRM eye bones, or nodes named as eyes.
  const eyes: { left?: [number, number, number]; right?: [number, number, number] } = {};
  for (const side of ["left", "right"] as const) {
    let node: Object3D | null = vrm ? vrm.humanoid.getRawBoneNode(`${side}Eye`) : null;
    if (!node) {
      const pattern = side === "left" ? /^(mixamorig:)?(left_?eye|eye_?l|lefteye|J_Adj_L_FaceEye)$/i : /^(mixamorig:)?(right_?eye|eye_?r|righteye|J_Adj_R_FaceEye)$/i;
      scene.traverse((o) => {
        if (!node && pattern.test(o.name)) node = o;
      });
    }
    if (node) eyes[side] = turned((node as Object3D).getWorldPosition(new Vector3()));
  }

  // The mesh at rest, vertex by vertex, grouped by the model bone that moves it most.
  const meshes: Mesh[] = [];
  let vertexCount = 0;
  scene.traverse((o) => {
    const m = o as Mesh;
    if (m.isMesh && m.geometry?.getAttribute("position")) {
      meshes.push(m);
      vertexCount += m.geometry.getAttribute("position").count;
    }
  });
  if (vertexCount > MAX_AVATAR_VERTICES) throw new FieldError(`mesh`, `${vertexCount} vertices, more than the ${MAX_AVATAR_VERTICES} an avatar may have`);
  const modelBoneOf = (node: Object3D | null): BoneName | undefined => {
    for (let n = node; n; n = n.parent) {
      const b = byNode.get(n);
      if (b) return b;
    }
    return undefined;
  };
  const groups = new Map<BoneName, number[]>();
  const triangles: number[] = [];
  let floor = Infinity;
  const v = new Vector3();
  for (const mesh of meshes) {
    const geometry = mesh.geometry as BufferGeometry;
    const count = geometry.getAttribute("position").count;
    const skinned = (mesh as SkinnedMesh).isSkinnedMesh ? (mesh as SkinnedMesh) : null;
    const skinIndex = skinned ? geometry.getAttribute("skinIndex") : null;
    const skinWeight = skinned ? geometry.getAttribute("skinWeight") : null;
    const rigid = modelBoneOf(mesh);
    const jointBone = skinned ? skinned.skeleton.bones.map((b) => modelBoneOf(b)) : [];
    if (skinned) skinned.skeleton.update();
    const at = new Float64Array(count * 3);
    for (let i = 0; i < count; i++) {
      mesh.getVertexPosition(i, v);
      v.applyMatrix4(mesh.matrixWorld);
      const p = turned(v);
      at[3 * i] = p[0];
      at[3 * i + 1] = p[1];
      at[3 * i + 2] = p[2];
      floor = Math.min(floor, p[1]);
      let bone = rigid;
      if (skinIndex && skinWeight) {
        let best = -1, weight = 0;
        for (let k = 0; k < skinIndex.itemSize; k++) {
          const w = skinWeight.getComponent(i, k);
          if (w > weight) {
            weight = w;
            best = skinIndex.getComponent(i, k);
          }
        }
        bone = best >= 0 ? jointBone[best] : undefined;
      }
      if (bone === undefined) continue;
      let g = groups.get(bone);
      if (!g) groups.set(bone, (g = []));
      g.push(p[0], p[1], p[2]);
    }
    // Triangles (mode TRIANGLES: what avatars use), for landmarks on the drawn surface.
    const index = geometry.index;
    const corners = index ? index.count : count;
    if ((mesh as Mesh & { isPoints?: boolean }).isPoints || (mesh as Mesh & { isLine?: boolean }).isLine) continue;
    for (let c = 0; c + 2 < corners; c += 3) {
      for (let k = 0; k < 3; k++) {
        const i = index ? index.getX(c + k) : c + k;
        triangles.push(at[3 * i], at[3 * i + 1], at[3 * i + 2]);
      }
    }
  }
  const mesh: Partial<Record<BoneName, Float64Array>> = {};
  for (const [bone, pts] of groups) mesh[bone] = Float64Array.from(pts);
  return { bones: positions, eyes, mesh, landmarks, surface: Float64Array.from(triangles), ...(Number.isFinite(floor) ? { floor } : {}) };
}
