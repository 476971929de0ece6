/**
 * Elbowroom poses on any three.js humanoid skeleton, and back — `setPose` / `getPose` /
 * `resetPose`, the shape of @pixiv/three-vrm's humanoid rig, with elbowroom's `Pose` as the pose.
 *
 * Bones are found by VRM humanoid name (or a name map, or the BVH/Mixamo names `boneForBvhName`
 * knows). The character's rest is the pose its bones are in when the adapter is made: any rest
 * (A-pose or T-pose), any bone axes, any facing, any size. From it the adapter computes, once:
 * - the character's frame R (left, up, forward from its shoulders and spine) and its size s
 *   (bone lengths against the model's), so the model's world maps to the character's;
 * - per bone the rest correction A_b (`restCorrections`: the model's T-pose bone swung onto the
 *   character's rest bone) and C_b = A_b⁻¹·R⁻¹·Rest_b, with Rest_b the bone's rest world rotation.
 * Then a model world rotation W_b becomes the bone's world rotation R·W_b·C_b (at the
 * character's rest, R·A_b·C_b = Rest_b), and `getPose` inverts it, joint by joint, with
 * `jointAngles` (projecting what a joint cannot make; `lastProjection` reports the largest).
 * `setPose` creates no objects (module scratch; the bench sees ~140 bytes a call, the boxed
 * numbers the core's FK also leaves).
 */
import { type Bone, Matrix4, type Object3D, Quaternion, Vector3 } from "three";
import {
  type BodyModel,
  type BoneName,
  type FkData,
  type Pose,
  type Quat,
  boneNames,
  createFkData,
  createPose,
  forwardKinematics,
  jointRotation,
  multiplyConjQuat,
  multiplyQuat,
  quat,
} from "../../core/index.ts";
import { jointAngles } from "../../core/jointAngles.ts";
import { boneForBvhName } from "../../formats/bvh/bvhNames.ts";
import { type OtherRest, lengthRatio, modelRestPositions, restCorrections } from "../../formats/bvh/restAlignment.ts";

/** Model bone → the three.js object that is that bone. */
export type HumanoidBones = Partial<Record<BoneName, Object3D>>;

/**
 * The alignment of a character whose model was measured from it: `frame` R (model world →
 * the character's world), `scale` s (character units per metre), and per joint the correction A_b
 * (the world rotation of the joint's frame at the character's rest, in the model's world:
 * `AvatarModel.restFrames`).
 */
export interface AdapterRest {
  readonly frame: ArrayLike<number>;
  readonly scale: number;
  readonly corrections: readonly Quat[];
}

interface BoneRest {
  readonly joint: number;
  readonly node: Object3D;
  readonly position: Vector3;
  readonly quaternion: Quaternion;
  /** C_b and its inverse. */
  readonly correction: Quaternion;
  readonly inverseCorrection: Quaternion;
}

const _q = new Quaternion();
const _parent = new Quaternion();
const _v = new Vector3();
const _m = quat();
const _local = quat();

export class HumanoidPoseAdapter {
  readonly model: BodyModel;
  /** Units of the character's world per metre of the model. */
  readonly scale: number;
  /** The character's frame: model world directions → the character's world. */
  readonly frame: Quaternion;
  /** Model bones no bone of the character stands for (they stay at rest in `getPose`). */
  readonly missing: readonly BoneName[];
  /** Largest angle (radians) `getPose` had to project away in its last call. */
  lastProjection = 0;

  private readonly bones: BoneRest[];
  private readonly byJoint: (BoneRest | null)[];
  private readonly fk: FkData;
  private readonly realised: Quat[];
  private readonly hipsRest: Vector3;
  private readonly modelHipsRest: Float64Array;

  /**
   * Adapts `bones`, which must be in the character's rest pose now. `rest`, when the model was
   * built from this very character (`createAvatarModel`), gives the alignment instead of
   * estimating it: then every bone follows the model exactly, in every pose.
   */
  constructor(model: BodyModel, bones: HumanoidBones, rest?: AdapterRest) {
    this.model = model;
    const world = new Map<number, { position: Vector3; rotation: Quaternion; tip: Vector3 | null }>();
    for (const name of boneNames) {
      const node = bones[name];
      if (!node) continue;
      node.updateWorldMatrix(true, true);
      // A leaf's end bone (a Mixamo "_End", a Blender tail), if it has one, gives its direction.
      const child = node.children.find((c) => (c as Bone).isBone);
      world.set(model.jointIndex[name], {
        position: node.getWorldPosition(new Vector3()),
        rotation: node.getWorldQuaternion(new Quaternion()),
        tip: child ? child.getWorldPosition(new Vector3()) : null,
      });
    }
    if (!world.has(0)) throw new RangeError("bones.hips: the character needs a hips bone");

    this.frame = rest ? new Quaternion(rest.frame[0], rest.frame[1], rest.frame[2], rest.frame[3]) : characterFrame(model, world);
    const inverseFrame = this.frame.clone().invert();
    const inModel = (p: Vector3) => Float64Array.from(p.clone().applyQuaternion(inverseFrame).toArray());
    const other: OtherRest = {
      joint: (b) => {
        const w = world.get(b);
        return w ? inModel(w.position) : null;
      },
      tip: (b) => {
        const w = world.get(b);
        const isLeaf = !model.joints.some((j) => j.parent === b);
        return w && w.tip && isLeaf ? inModel(w.tip.clone().sub(w.position)) : null;
      },
    };
    this.scale = rest ? rest.scale : 1 / lengthRatio(model, other);
    const corrections = rest ? rest.corrections : restCorrections(model, other);

    this.bones = [];
    this.byJoint = model.joints.map(() => null);
    for (const [joint, w] of [...world.entries()].sort((a, b) => a[0] - b[0])) {
      const node = bones[model.joints[joint].name]!;
      const a = corrections[joint];
      // C_b = A_b⁻¹ · R⁻¹ · Rest_b
      const correction = new Quaternion(a[0], a[1], a[2], a[3]).invert().multiply(inverseFrame).multiply(w.rotation);
      const rest: BoneRest = {
        joint,
        node,
        position: node.position.clone(),
        quaternion: node.quaternion.clone(),
        correction,
        inverseCorrection: correction.clone().invert(),
      };
      this.bones.push(rest);
      this.byJoint[joint] = rest;
    }
    this.missing = boneNames.filter((n) => !world.has(model.jointIndex[n]));
    this.fk = createFkData(model);
    this.realised = model.joints.map(() => quat());
    this.hipsRest = world.get(0)!.position.clone();
    this.modelHipsRest = modelRestPositions(model)[0];
  }

  /** Finds the bones under `root` by VRM name, by `nameMap`, or by a known BVH/Mixamo name. */
  static fromObject(model: BodyModel, root: Object3D, nameMap: Partial<Record<BoneName, string>> = {}): HumanoidPoseAdapter {
    const bones: HumanoidBones = {};
    const wanted = new Map<string, BoneName>(Object.entries(nameMap).map(([bone, name]) => [name, bone as BoneName]));
    root.traverse((node) => {
      const bone = wanted.get(node.name) ?? boneForBvhName(node.name);
      if (bone !== undefined && !bones[bone] && (nameMap[bone] === undefined || nameMap[bone] === node.name)) bones[bone] = node;
    });
    return new HumanoidPoseAdapter(model, bones);
  }

  /** A point of the model's world (metres) in the character's world: rest + s·R·(p − p_rest). */
  modelToCharacter(p: ArrayLike<number>, out: Vector3): Vector3 {
    const r = this.modelHipsRest;
    return out.set(p[0] - r[0], p[1] - r[1], p[2] - r[2]).applyQuaternion(this.frame).multiplyScalar(this.scale).add(this.hipsRest);
  }

  /** Puts the character in `pose`; creates no objects. */
  setPose(pose: Pose): void {
    forwardKinematics(this.model, pose, this.fk);
    const frame = this.frame;
    for (const b of this.bones) {
      const node = b.node;
      const parent = node.parent;
      if (parent) parent.updateWorldMatrix(true, false);
      if (b.joint === 0) {
        this.modelToCharacter(pose.rootPosition, _v);
        node.position.copy(parent ? parent.worldToLocal(_v) : _v);
      }
      const w = this.fk.worldRotation[b.joint];
      _q.set(w[0], w[1], w[2], w[3]).premultiply(frame).multiply(b.correction); // R · W_b · C_b
      if (parent) _q.premultiply(parent.getWorldQuaternion(_parent).invert());
      node.quaternion.copy(_q);
      node.updateWorldMatrix(false, false);
    }
    this.bones[0].node.updateMatrixWorld(true);
  }

  /** Reads the character's pose (joints it lacks at rest) into `out` or a new pose. */
  getPose(out: Pose = createPose(this.model)): Pose {
    const model = this.model;
    const inverseFrame = _parent.copy(this.frame).invert();
    let projection = 0;
    for (const joint of model.joints) {
      const b = this.byJoint[joint.index];
      const realised = this.realised[joint.index];
      const parent = joint.parent < 0 ? IDENTITY : this.realised[joint.parent];
      if (!b) {
        if (joint.parent < 0) {
          out.rootPosition.set(this.modelHipsRest);
          out.rootRotation.set(IDENTITY);
        }
        realised.set(parent);
        continue;
      }
      b.node.updateWorldMatrix(true, false);
      b.node.getWorldQuaternion(_q).premultiply(inverseFrame).multiply(b.inverseCorrection); // R⁻¹ · world · C_b⁻¹
      _m[0] = _q.x;
      _m[1] = _q.y;
      _m[2] = _q.z;
      _m[3] = _q.w;
      if (joint.parent < 0) {
        out.rootRotation.set(_m);
        b.node.getWorldPosition(_v).sub(this.hipsRest).multiplyScalar(1 / this.scale).applyQuaternion(inverseFrame);
        out.rootPosition[0] = this.modelHipsRest[0] + _v.x;
        out.rootPosition[1] = this.modelHipsRest[1] + _v.y;
        out.rootPosition[2] = this.modelHipsRest[2] + _v.z;
        realised.set(_m);
        continue;
      }
      multiplyConjQuat(_local, parent, _m);
      projection = Math.max(projection, jointAngles(out.angles, joint, _local));
      jointRotation(_local, joint, out.angles);
      multiplyQuat(realised, parent, _local);
    }
    this.lastProjection = projection;
    return out;
  }

  /** Puts every bone back in the character's rest pose. */
  resetPose(): void {
    for (const b of this.bones) {
      b.node.position.copy(b.position);
      b.node.quaternion.copy(b.quaternion);
    }
    this.bones[0].node.updateMatrixWorld(true);
  }
}

const IDENTITY = quat();

/**
 * The rotation from the model's world to the character's: the one that carries the model's
 * rest "up" (hips to the highest spine bone both have) and "left" (right arm to left arm, made
 * perpendicular to up) onto the character's. Identity if the character lacks those bones.
 */
function characterFrame(model: BodyModel, world: Map<number, { position: Vector3 }>): Quaternion {
  const rest = modelRestPositions(model);
  const pick = (names: BoneName[]) => names.map((n) => model.jointIndex[n]).find((j) => world.has(j));
  const top = pick(["head", "neck", "upperChest", "chest", "spine"]);
  const left = pick(["leftUpperArm", "leftShoulder", "leftLowerArm", "leftHand"]);
  const right = pick(["rightUpperArm", "rightShoulder", "rightLowerArm", "rightHand"]);
  if (top === undefined || left === undefined || right === undefined) return new Quaternion();
  const basisOf = (at: (j: number) => Vector3) => {
    const up = at(top).sub(at(0)).normalize();
    const x = at(left).sub(at(right));
    x.addScaledVector(up, -x.dot(up)).normalize();
    const m = new Matrix4().makeBasis(x, up, new Vector3().crossVectors(x, up));
    return new Quaternion().setFromRotationMatrix(m);
  };
  const character = basisOf((j) => world.get(j)!.position.clone());
  const own = basisOf((j) => new Vector3().fromArray(rest[j]));
  return character.multiply(own.invert());
}
