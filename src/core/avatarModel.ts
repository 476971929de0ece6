/**
 * A body model from an avatar's skeleton: plain data in (rest world positions of the avatar's
 * humanoid bones, the vertices of its mesh grouped by bone, measured points), a `BodyModel` and
 * the pose of the avatar's own rest out. No three.js here: the loaders (`src/formats/avatar`)
 * measure the file and hand over this data.
 *
 * How the avatar's rest is represented. The model stays T-pose-referenced like the default
 * figure: its zero pose is the anatomical neutral (arms out, palms down, every joint frame aligned
 * with the world), its DOFs, axes and ranges are the default figure's (`defaultBodySpec`), so an
 * angle or a limit means the same on every avatar. Only the offsets and landmarks are the
 * avatar's. The file's rest (T-pose, A-pose, bent elbows, any bone roll) is a *pose* of that
 * model, `restPose`: FK of `restPose` puts every joint the avatar has exactly at its bone.
 *
 * Construction, parent-first. Each joint's anatomical frame at the avatar's rest, Q_j, is its
 * parent's frame swung (minimal rotation) so that the reference figure's bone direction (to its
 * main child joint, or to its tip landmark at a leaf) lies along the avatar's, then turned about
 * the bone so that a direction across it agrees (knuckles for a hand, collars or upper arms for
 * the hips and upper chest, the eyes for the head). Where the joint has fewer DOFs than that needs
 * (an elbow bent out of its flexion plane, a finger kinked sideways), Q_j is the nearest rotation
 * the joint can make (`jointAngles`), and `restProjection` reports the angle left over. The
 * offsets are then the avatar's bone vectors in those frames, offset_j = Q_p⁻¹ · (P_j − P_p), so
 * positions are exact whatever the frames are. The bone roll of the file plays no part: only bone
 * positions are read, and the adapter maps each bone's own axes (`restFrames`).
 *
 * What an avatar may lack (VRM makes chest, upperChest, neck, shoulders and fingers optional): a
 * missing joint is rigid — its DOFs keep their names but get the range [0, 0] — and sits at its
 * parent (offset zero) when something below it is present (a missing upperChest or shoulder), or
 * where the reference figure puts it when nothing below it is (fingers of a hand without finger
 * bones: a rigid hand whose fingertip landmarks come from the mesh).
 */
import type { BodyModel, JointDef } from "./bodyModel.ts";
import { createBodyModel } from "./bodyModel.ts";
import { buildBodyModel } from "./bodyModelBuilder.ts";
import type { BodySpec, JointSpec, LandmarkSpec } from "./bodySpec.ts";
import { type BoneName, boneNames } from "./boneNames.ts";
import { jointAngles } from "./jointAngles.ts";
import { jointRotation } from "./jointRotation.ts";
import { measureLandmarks, measureTips } from "./avatarLandmarks.ts";
import { type Quat, axisAngleQuat, multiplyConjQuat, multiplyQuat, quat, rotateVec3, rotateVec3Inverse, swingQuat } from "./math/quat.ts";
import { type ReadonlyVec3, type Vec3, add3, cross3, distance3, dot3, length3, normalize3, scale3, sub3, vec3 } from "./math/vec3.ts";
import type { Pose } from "./pose.ts";
import { FieldError } from "./fieldError.ts";

/** What the core needs of an avatar, in one frame: metres, Y up, facing +Z, the avatar's left +X. */
export interface AvatarSkeleton {
  /** Rest world position of each humanoid bone the avatar has (VRM names). */
  readonly bones: Partial<Record<BoneName, ReadonlyVec3>>;
  /** VRM eye bones, where present (eyeball centres). */
  readonly eyes?: { readonly left?: ReadonlyVec3; readonly right?: ReadonlyVec3 };
  /** Rest world positions of the mesh's vertices, flat xyz, grouped by the model bone that moves them most. */
  readonly mesh?: Partial<Record<BoneName, ArrayLike<number>>>;
  /** The mesh's triangles at rest, flat (9 numbers a triangle): landmarks are put where rays meet them. */
  readonly surface?: ArrayLike<number>;
  /** Points measured by the caller (a leaf bone's end, …), by landmark name; they win over the mesh. */
  readonly landmarks?: Readonly<Record<string, ReadonlyVec3>>;
  /** Standing height in metres (0.5 to 2.5); default: from the top of the head and the feet, else the hips. */
  readonly stature?: number;
  /** Lowest point of the avatar (the floor under its feet), for the stature. */
  readonly floor?: number;
}

export interface AvatarModel {
  readonly model: BodyModel;
  /** The pose that reproduces the avatar's rest: FK puts every bone it has where the file has it. */
  readonly restPose: Pose;
  /** World rotation of each joint's anatomical frame at the avatar's rest (FK of `restPose`). */
  readonly restFrames: readonly Quat[];
  /** Model bones the avatar lacks (rigid: range [0, 0]). */
  readonly missing: readonly BoneName[];
  /** Largest angle (radians) a joint's rest could not make with its DOFs (positions stay exact). */
  readonly restProjection: number;
  /** Landmarks measured from the avatar (the others are the default figure's, scaled). */
  readonly measured: readonly string[];
}

/** Bones a humanoid must have for this model (VRM's required upper-body bones). */
export const REQUIRED_AVATAR_BONES: readonly BoneName[] = [
  "hips", "spine", "head", "leftUpperArm", "leftLowerArm", "leftHand", "rightUpperArm", "rightLowerArm", "rightHand",
];

/** Largest coordinate accepted, metres: an avatar is a few metres across at most. */
export const MAX_AVATAR_EXTENT = 20;
const MIN_SEGMENT = 1e-3;
/** Points closer than this count as coincident (metres). */
const COINCIDENT = 1e-6;
/** Mesh vertices the model reads, at most (a 10 MB avatar has a few hundred thousand). */
export const MAX_AVATAR_VERTICES = 2_000_000;

function finitePoint(p: unknown, field: string): ReadonlyVec3 {
  const a = p as ArrayLike<number> | null;
  if (!a || typeof a !== "object" || a.length !== 3) throw new FieldError(`${field}`, `expected [x, y, z] in metres`);
  for (let c = 0; c < 3; c++) {
    if (typeof a[c] !== "number" || !Number.isFinite(a[c])) throw new FieldError(`${field}`, `expected finite numbers, got ${String(a[c])}`);
    if (Math.abs(a[c]) > MAX_AVATAR_EXTENT) throw new FieldError(`${field}`, `${a[c]} m is beyond ${MAX_AVATAR_EXTENT} m from the origin (wrong units?)`);
  }
  return a as ReadonlyVec3;
}

/** The main child a bone points at in the reference figure, then its main child, and so on. */
function mainChild(model: BodyModel, j: number): number {
  const name = model.joints[j].name;
  const preferred: Partial<Record<string, BoneName>> = { upperChest: "neck", leftHand: "leftMiddleProximal", rightHand: "rightMiddleProximal" };
  const wanted = preferred[name];
  if (wanted !== undefined) return model.jointIndex[wanted];
  const child = model.joints.find((c) => c.parent === j);
  return child ? child.index : -1;
}

/** The landmark a leaf (or a hand without fingers) points at. */
function tipLandmark(name: BoneName): string | null {
  if (name === "head" || name === "neck") return "topOfHead";
  const finger = /^(left|right)(Thumb|Index|Middle|Ring|Little)/.exec(name);
  if (finger) return `${finger[1]}${finger[2]}Tip`;
  const hand = /^(left|right)Hand$/.exec(name);
  return hand ? `${hand[1]}MiddleTip` : null;
}

/** Point pairs whose difference runs across a bone, to fix its turn about itself (first pair found wins). */
function acrossPairs(name: BoneName): [string, string][] {
  const hand = /^(left|right)Hand$/.exec(name);
  if (hand) {
    const f = (finger: string) => `${hand[1]}${finger}Proximal`;
    const t = (finger: string) => `lm:${hand[1]}${finger}Tip`;
    return [[f("Little"), f("Index")], [f("Ring"), f("Index")], [f("Little"), f("Middle")], [f("Middle"), f("Index")], [t("Little"), t("Index")]];
  }
  if (name === "hips" || name === "upperChest") return [["rightShoulder", "leftShoulder"], ["rightUpperArm", "leftUpperArm"]];
  if (name === "head") return [["lm:rightEye", "lm:leftEye"]];
  return [];
}

/** Builds the model of an avatar and the pose of its rest; throws a one-line error naming what is wrong. */
export function createAvatarModel(skeleton: AvatarSkeleton): AvatarModel {
  if (!skeleton || typeof skeleton !== "object" || !skeleton.bones || typeof skeleton.bones !== "object") {
    throw new FieldError("bones", "expected the rest positions of the avatar's humanoid bones by VRM name");
  }
  const missingRequired = REQUIRED_AVATAR_BONES.filter((b) => skeleton.bones[b] === undefined);
  if (missingRequired.length > 0) throw new FieldError(`bones`, `not a humanoid — missing ${missingRequired.join(", ")}`);
  const given = new Map<BoneName, ReadonlyVec3>();
  for (const [name, p] of Object.entries(skeleton.bones)) {
    if (p === undefined) continue;
    if (!boneNames.includes(name as BoneName)) throw new FieldError(`bones.${name}`, `not a humanoid bone of the model`);
    given.set(name as BoneName, finitePoint(p, `bones.${name}`));
  }
  for (const [a, b] of [["UpperArm", "LowerArm"], ["LowerArm", "Hand"]] as const) {
    for (const side of ["left", "right"] as const) {
      const d = distance3(given.get(`${side}${a}`)!, given.get(`${side}${b}`)!);
      if (!(d > MIN_SEGMENT)) throw new FieldError(`bones.${side}${b}`, `lies on ${side}${a} (${d} m apart): the arm has no length`);
    }
  }
  let vertexCount = 0;
  for (const [name, pts] of Object.entries(skeleton.mesh ?? {})) {
    if (!pts) continue;
    if (pts.length % 3 !== 0) throw new FieldError(`mesh.${name}`, `expected flat xyz triples`);
    vertexCount += pts.length / 3;
  }
  if (vertexCount > MAX_AVATAR_VERTICES) throw new FieldError(`mesh`, `${vertexCount} vertices, more than the ${MAX_AVATAR_VERTICES} an avatar may have`);
  if (skeleton.surface && (skeleton.surface.length % 9 !== 0 || skeleton.surface.length / 9 > 2 * MAX_AVATAR_VERTICES)) {
    throw new FieldError(`surface`, `expected at most ${2 * MAX_AVATAR_VERTICES} triangles of 9 numbers, got ${skeleton.surface.length} numbers`);
  }

  // Points measured where the caller gives them, else from the mesh, in world: the tips decide directions.
  const points = new Map<string, ReadonlyVec3>();
  for (const [name, p] of Object.entries(skeleton.landmarks ?? {})) points.set(name, finitePoint(p, `landmarks.${name}`));
  if (skeleton.eyes?.left) points.set("leftEyeBall", finitePoint(skeleton.eyes.left, "eyes.left"));
  if (skeleton.eyes?.right) points.set("rightEyeBall", finitePoint(skeleton.eyes.right, "eyes.right"));
  for (const [name, p] of measureTips(given, skeleton.mesh ?? {})) if (!points.has(name)) points.set(name, p);

  const hips = given.get("hips")!;
  const top = points.get("topOfHead");
  let stature = skeleton.stature;
  if (stature === undefined) {
    const floor = skeleton.floor ?? 0;
    stature = top ? top[1] - floor : (hips[1] - floor) / 0.53;
  }
  if (!Number.isFinite(stature) || stature < 0.5 || stature > 2.5) {
    throw new FieldError(`stature`, `the avatar is ${Number.isFinite(stature) ? stature.toFixed(3) : String(stature)} m tall; expected 0.5 to 2.5 m (wrong units or not standing?)`);
  }

  // The anatomical reference: the default figure of the same height (DOFs, axes, ranges, neutral directions).
  const ref = createBodyModel({ stature });
  const n = ref.joints.length;
  const refRest = ref.joints.map(() => vec3());
  for (const j of ref.joints) if (j.parent >= 0) add3(refRest[j.index], refRest[j.parent], j.offset); else refRest[j.index].set(j.offset);
  const refLandmark = (name: string): Vec3 | null => {
    const i = ref.landmarkIndex.get(name);
    if (i === undefined) return null;
    const l = ref.landmarks[i];
    return add3(vec3(), refRest[l.joint], l.offset);
  };

  const has = ref.joints.map((j) => given.has(j.name));
  const hasBelow = new Array<boolean>(n).fill(false);
  for (let j = n - 1; j >= 0; j--) {
    const p = ref.joints[j].parent;
    if (p >= 0 && (has[j] || hasBelow[j])) hasBelow[p] = true;
  }

  // Rest positions: the avatar's where it has the bone (all set now: twists look at children), others below.
  const P = ref.joints.map((j) => (given.has(j.name) ? vec3(...(given.get(j.name)! as [number, number, number])) : vec3()));
  const Q = ref.joints.map(() => quat());
  const angles = new Float64Array(ref.dofCount);
  const qStar = quat(), swing = quat(), local = quat(), turn = quat();
  const u = vec3(), f = vec3(), a = vec3(), b = vec3(), c = vec3();
  let restProjection = 0;

  // Where a point named by a pair entry is, in the reference (at rest) and on the avatar (null if unknown).
  const refPoint = (key: string): Vec3 | null => (key.startsWith("lm:") ? refLandmark(key.slice(3)) : refRest[ref.jointIndex[key as BoneName]]);
  const avatarPoint = (key: string): ReadonlyVec3 | null => {
    if (key.startsWith("lm:")) return points.get(key.slice(3)) ?? null;
    const j = ref.jointIndex[key as BoneName];
    return has[j] ? P[j] : null;
  };

  /** Turns `qStar` about the bone (unit `axis`; null: the frame's up) until a direction across it agrees. */
  const alignTwist = (name: BoneName, axis: Vec3 | null): void => {
    for (const [from, to] of acrossPairs(name)) {
      const rf = refPoint(from), rt = refPoint(to), af = avatarPoint(from), at = avatarPoint(to);
      if (!rf || !rt || !af || !at) continue;
      const about = axis ?? rotateVec3(vec3(), qStar, UP);
      rotateVec3(a, qStar, sub3(a, rt, rf));
      sub3(b, at, af);
      sub3(a, a, scale3(c, about, dot3(a, about)));
      sub3(b, b, scale3(c, about, dot3(b, about)));
      if (!(length3(a) > 1e-9 && length3(b) > 1e-9)) continue;
      const angle = Math.atan2(dot3(about, cross3(c, a, b)), dot3(a, b));
      multiplyQuat(qStar, axisAngleQuat(turn, about, angle), qStar);
      return;
    }
  };

  for (const joint of ref.joints) {
    const j = joint.index, p = joint.parent;
    const parentFrame = p < 0 ? IDENTITY : Q[p];
    if (!has[j]) {
      // Rigid: at its parent if it only carries present bones, else where the reference puts it.
      Q[j].set(parentFrame);
      if (hasBelow[j]) P[j].set(P[p]);
      else add3(P[j], P[p], rotateVec3(a, parentFrame, joint.offset));
      continue;
    }
    // The bone's direction in the reference figure and on the avatar.
    let found = false;
    for (let k = mainChild(ref, j); k >= 0 && !found; k = mainChild(ref, k)) {
      if (!has[k] || distance3(given.get(ref.joints[k].name)!, P[j]) < COINCIDENT) continue;
      sub3(u, refRest[k], refRest[j]);
      sub3(f, given.get(ref.joints[k].name)!, P[j]);
      found = true;
    }
    const tip = tipLandmark(joint.name);
    if (!found && tip !== null && points.has(tip) && distance3(points.get(tip)!, P[j]) > COINCIDENT) {
      sub3(u, refLandmark(tip)!, refRest[j]);
      sub3(f, points.get(tip)!, P[j]);
      found = true;
    }
    qStar.set(parentFrame);
    if (found && length3(u) > COINCIDENT) {
      normalize3(u, rotateVec3(u, parentFrame, u));
      normalize3(f, f);
      if (swingQuat(swing, u, f)) multiplyQuat(qStar, swing, parentFrame);
      alignTwist(joint.name, f);
    } else if (p < 0) {
      alignTwist(joint.name, null);
    }
    if (p < 0) {
      Q[j].set(qStar);
      continue;
    }
    multiplyConjQuat(local, parentFrame, qStar);
    restProjection = Math.max(restProjection, jointAngles(angles, joint, local));
    jointRotation(local, joint, angles);
    multiplyQuat(Q[j], parentFrame, local);

  }

  // Landmarks: measured ones in their joints' frames at rest; the rest the reference's.
  const measured = measureLandmarks(ref, P, Q, has, skeleton.mesh ?? {}, points, skeleton.surface);
  const landmarks: LandmarkSpec[] = ref.landmarks.map((l) => {
    const m = measured.get(l.name);
    if (!m) return { name: l.name, joint: ref.joints[l.joint].name, local: l.offset };
    const d = sub3(vec3(), m, P[l.joint]);
    return { name: l.name, joint: ref.joints[l.joint].name, local: rotateVec3Inverse(d, Q[l.joint], d) };
  });

  const joints: JointSpec[] = ref.joints.map((joint) => {
    const j = joint.index, p = joint.parent;
    const offset = p < 0 ? vec3(P[j][0], P[j][1], P[j][2]) : rotateVec3Inverse(vec3(), Q[p], sub3(vec3(), P[j], P[p]));
    const dofs = joint.dofs.map((d) => (has[j] ? d : { ...d, min: 0, max: 0 }));
    return { name: joint.name, parent: p < 0 ? null : ref.joints[p].name, offset, dofs, rotation: joint.rotation };
  });
  const right = (x: BoneName, y: BoneName) => distance3(P[ref.jointIndex[x]], P[ref.jointIndex[y]]);
  const spec: BodySpec = {
    stature,
    joints,
    landmarks,
    mirror: false,
    lengths: {
      upperArm: right("rightUpperArm", "rightLowerArm"),
      forearm: right("rightLowerArm", "rightHand"),
      hand: distance3(P[ref.jointIndex.rightHand], measured.get("rightMiddleTip") ?? addLocal(P, Q, ref, "rightMiddleTip")),
    },
  };
  const model = buildBodyModel(spec);
  const restPose: Pose = { rootPosition: vec3(P[0][0], P[0][1], P[0][2]), rootRotation: Q[0].slice(), angles };
  return {
    model,
    restPose,
    restFrames: Q,
    missing: ref.joints.filter((j) => !has[j.index]).map((j) => j.name),
    restProjection,
    measured: [...measured.keys()].filter((k) => ref.landmarkIndex.has(k)),
  };
}

/**
 * What a project records of an avatar's model: enough to rebuild it exactly without the file
 * (the DOFs and ranges are the default figure's; missing joints rigid).
 */
export interface AvatarMeasurements {
  readonly stature: number;
  /** Every model joint's offset in its parent's frame (the root: its rest position), metres. */
  readonly offsets: Readonly<Record<string, ArrayLike<number>>>;
  /** Every landmark's offset in its joint's frame, metres. */
  readonly landmarks: Readonly<Record<string, ArrayLike<number>>>;
  readonly missing: readonly string[];
  readonly lengths: { readonly upperArm: number; readonly forearm: number; readonly hand: number };
}

/** The measurements of an avatar's model, for a project to record. */
export function avatarMeasurements(model: BodyModel, missing: readonly BoneName[]): AvatarMeasurements {
  return {
    stature: model.stature,
    offsets: Object.fromEntries(model.joints.map((j) => [j.name, Array.from(j.offset)])),
    landmarks: Object.fromEntries(model.landmarks.map((l) => [l.name, Array.from(l.offset)])),
    missing: [...missing],
    lengths: { ...model.lengths },
  };
}

/** Rebuilds an avatar's model from recorded measurements; throws naming a missing or bad entry. */
export function modelFromAvatarMeasurements(m: AvatarMeasurements): BodyModel {
  if (!Number.isFinite(m.stature) || m.stature < 0.5 || m.stature > 2.5) throw new FieldError(`stature`, `expected metres between 0.5 and 2.5, got ${String(m.stature)}`);
  const ref = createBodyModel({ stature: m.stature });
  const missing = new Set(m.missing);
  for (const name of missing) if (!boneNames.includes(name as BoneName)) throw new FieldError(`missing`, `"${name}" is not a bone of the model`);
  const joints: JointSpec[] = ref.joints.map((joint) => {
    const o = m.offsets[joint.name];
    if (!o) throw new FieldError(`offsets.${joint.name}`, `missing`);
    const offset = finitePoint(Array.from(o), `offsets.${joint.name}`);
    return {
      name: joint.name,
      parent: joint.parent < 0 ? null : ref.joints[joint.parent].name,
      offset,
      dofs: joint.dofs.map((d) => (missing.has(joint.name) ? { ...d, min: 0, max: 0 } : d)),
      rotation: joint.rotation,
    };
  });
  const landmarks: LandmarkSpec[] = ref.landmarks.map((l) => {
    const o = m.landmarks[l.name];
    if (!o) throw new FieldError(`landmarks.${l.name}`, `missing`);
    return { name: l.name, joint: ref.joints[l.joint].name, local: finitePoint(Array.from(o), `landmarks.${l.name}`) };
  });
  return buildBodyModel({ stature: m.stature, joints, landmarks, lengths: m.lengths, mirror: false });
}

function addLocal(P: Vec3[], Q: Quat[], ref: BodyModel, landmark: string): Vec3 {
  const l = ref.landmarks[ref.landmarkIndex.get(landmark)!];
  return add3(vec3(), P[l.joint], rotateVec3(vec3(), Q[l.joint], l.offset));
}

const IDENTITY = quat();
const UP = vec3(0, 1, 0);

/** Whether a joint is one an avatar lacks (DOFs locked at [0, 0]). */
export function isRigidJoint(joint: JointDef): boolean {
  return joint.dofs.length > 0 && joint.dofs.every((d) => d.min === 0 && d.max === 0);
}
