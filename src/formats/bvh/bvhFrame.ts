/**
 * Forward kinematics of one frame of a BVH file: every joint's world rotation and position,
 * composing each joint's channels in the order the file lists them (any rotation order per
 * joint; position channels add to the OFFSET, as in the original spec and three.js's BVHLoader).
 * Allocates nothing per call.
 */
import { type Quat, type Vec3, add3, axisAngleQuat, multiplyQuat, quat, rotateVec3, vec3 } from "../../core/index.ts";
import type { BvhDocument } from "./bvhParse.ts";

const AXIS_INDEX = { X: 0, Y: 1, Z: 2 } as const;
const AXES = { X: vec3(1, 0, 0), Y: vec3(0, 1, 0), Z: vec3(0, 0, 1) } as const;
const _local = quat(), _step = quat(), _translation = vec3();

/** World rotations and positions (file units) of every joint at frame `f`, into `world` and `position`. */
export function bvhFrameWorld(doc: BvhDocument, f: number, world: Quat[], position: Vec3[]): void {
  const row = f * doc.channelCount;
  doc.joints.forEach((joint, s) => {
    _local.set([0, 0, 0, 1]);
    _translation.set(joint.offset);
    joint.channels.forEach((c, k) => {
      const v = doc.values[row + joint.channelOffset + k];
      if (c.endsWith("position")) _translation[AXIS_INDEX[c[0] as "X" | "Y" | "Z"]] += v;
      else multiplyQuat(_local, _local, axisAngleQuat(_step, AXES[c[0] as "X" | "Y" | "Z"], (v * Math.PI) / 180));
    });
    if (joint.parent < 0) {
      world[s].set(_local);
      position[s].set(_translation);
    } else {
      multiplyQuat(world[s], world[joint.parent], _local);
      rotateVec3(_translation, world[joint.parent], _translation);
      add3(position[s], position[joint.parent], _translation);
    }
  });
}
