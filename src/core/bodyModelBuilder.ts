/**
 * The generic builder: a `BodySpec` (joints, offsets, DOFs, ranges, landmarks) → a `BodyModel`
 * with indices, DOF offsets, mirror pairs and landmark offsets in their joints' frames. The
 * default figure (`createBodyModel`) and every avatar's model (`createAvatarModel`) are built here.
 */
import type { BodyModel, JointDef, JointSide, LandmarkDef } from "./bodyModel.ts";
import { BoneName } from "./boneNames.ts";
import type { BodySpec, JointSpec, LandmarkSpec } from "./bodySpec.ts";
import { type ReadonlyVec3, type Vec3, dot3, normalize3, sub3, vec3 } from "./math/vec3.ts";

export function mirrorName(name: string): string {
  if (name.startsWith("right")) return "left" + name.slice(5);
  if (name.startsWith("left")) return "right" + name.slice(4);
  return name;
}

export function sideOf(name: string): JointSide {
  return name.startsWith("right") ? "right" : name.startsWith("left") ? "left" : "center";
}

/** Axis of the mirror-image DOF: a rotation about a reflects to one about −S·a (S = diag(−1, 1, 1)). */
export function mirrorAxis(a: ReadonlyVec3): Vec3 {
  return vec3(a[0], -a[1], -a[2]);
}

/** The mirror image of a right-side joint spec (the left one). */
export function mirrorJointSpec(j: JointSpec): JointSpec {
  return {
    name: mirrorName(j.name) as BoneName,
    parent: (j.parent && mirrorName(j.parent)) as BoneName,
    offset: [-j.offset[0], j.offset[1], j.offset[2]],
    rotation: j.rotation ?? "euler",
    dofs: j.dofs.map((d) => ({ ...d, axis: mirrorAxis(d.axis) })),
  };
}

export function buildBodyModel(spec: BodySpec): BodyModel {
  // Order: centre chain, right side, left side (parents stay before children).
  const ordered: JointSpec[] = [...spec.joints];
  if (spec.mirror) for (const j of spec.joints) if (sideOf(j.name) === "right") ordered.push(mirrorJointSpec(j));

  const jointIndex = {} as Record<BoneName, number>;
  const joints: JointDef[] = [];
  let dofOffset = 0;
  for (const j of ordered) {
    const parent = j.parent === null ? -1 : jointIndex[j.parent];
    if (parent === undefined) throw new Error(`model: parent ${String(j.parent)} of ${j.name} is not defined before it`);
    if (jointIndex[j.name] !== undefined) throw new Error(`model: joint ${j.name} is defined twice`);
    const index = joints.length;
    jointIndex[j.name] = index;
    joints.push({
      index,
      name: j.name,
      parent,
      offset: vec3(j.offset[0], j.offset[1], j.offset[2]),
      dofs: j.dofs.map((d) => ({ name: d.name, axis: normalize3(vec3(), d.axis), min: d.min, max: d.max })),
      rotation: j.rotation ?? "euler",
      dofOffset,
      side: sideOf(j.name),
      mirror: -1,
    });
    dofOffset += j.dofs.length;
  }
  for (const name of Object.values(BoneName)) {
    if (jointIndex[name] === undefined) throw new Error(`model: bone ${name} is missing`);
  }
  for (const j of joints) (j as { mirror: number }).mirror = jointIndex[mirrorName(j.name) as BoneName];

  // Rest world positions (all rest rotations are identity, so offsets simply add up).
  const restWorld = joints.map(() => vec3());
  for (const j of joints) {
    const p = j.parent < 0 ? vec3() : restWorld[j.parent];
    restWorld[j.index] = vec3(p[0] + j.offset[0], p[1] + j.offset[1], p[2] + j.offset[2]);
  }

  const landmarkSpecs: { name: string; joint: BoneName; local: Vec3 }[] = [];
  const local = (l: LandmarkSpec): Vec3 => {
    const jointIdx = jointIndex[l.joint];
    if (jointIdx === undefined) throw new Error(`model: landmark ${l.name} is on unknown joint ${l.joint}`);
    return "local" in l ? vec3(l.local[0], l.local[1], l.local[2]) : sub3(vec3(), l.restWorld, restWorld[jointIdx]);
  };
  for (const l of spec.landmarks) {
    const offset = local(l);
    landmarkSpecs.push({ name: l.name, joint: l.joint, local: offset });
    if (spec.mirror && sideOf(l.name) === "right") {
      landmarkSpecs.push({ name: mirrorName(l.name), joint: mirrorName(l.joint) as BoneName, local: vec3(-offset[0], offset[1], offset[2]) });
    }
  }
  const landmarkIndex = new Map<string, number>();
  const landmarks: LandmarkDef[] = landmarkSpecs.map((l, index) => {
    if (landmarkIndex.has(l.name)) throw new Error(`model: landmark ${l.name} is defined twice`);
    landmarkIndex.set(l.name, index);
    return { index, name: l.name, joint: jointIndex[l.joint], offset: l.local, side: sideOf(l.name), mirror: -1 };
  });
  for (const l of landmarks) {
    const m = landmarkIndex.get(mirrorName(l.name));
    if (m === undefined) throw new Error(`model: landmark ${l.name} has no mirror ${mirrorName(l.name)}`);
    (l as { mirror: number }).mirror = m;
  }

  const dofMirrorIndex = new Int32Array(dofOffset);
  const dofMirrorSign = new Float64Array(dofOffset);
  for (const j of joints) {
    const m = joints[j.mirror];
    if (m.dofs.length !== j.dofs.length) throw new Error(`model: ${j.name} and ${m.name} have different DOFs`);
    j.dofs.forEach((d, k) => {
      const md = m.dofs[k];
      const reflected = mirrorAxis(md.axis);
      // Paired joints were built with mirrored axes (sign +1); a centre joint's axis maps to ±itself.
      dofMirrorIndex[j.dofOffset + k] = m.dofOffset + k;
      dofMirrorSign[j.dofOffset + k] = dot3(reflected, d.axis) > 0 ? 1 : -1;
    });
  }

  return {
    stature: spec.stature,
    joints,
    landmarks,
    dofCount: dofOffset,
    jointIndex,
    landmarkIndex,
    dofMirrorIndex,
    dofMirrorSign,
    lengths: { upperArm: spec.lengths.upperArm, forearm: spec.lengths.forearm, hand: spec.lengths.hand },
  };
}
