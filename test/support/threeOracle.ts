/**
 * An FK oracle independent of the core's FK: the model's joints as a three.js Object3D tree
 * (position = rest offset, quaternion = the joint's local rotation), placed by three.js's own
 * matrix composition. Tests compare the core's solve and recovery against it.
 */
import { Object3D, Quaternion, Vector3 } from "three";
import { type Articulator, type BodyModel, type Pose, jointRotation, quat } from "../../src/core/index.ts";

export interface Oracle {
  /** Poses the tree; then `point` gives world positions. */
  set(pose: Pose): void;
  /** World position of a point fixed in joint `j`'s frame (its origin by default). */
  point(j: number, offset?: ArrayLike<number>): [number, number, number];
  articulator(a: Articulator): [number, number, number];
}

export function createOracle(model: BodyModel): Oracle {
  const nodes = model.joints.map(() => new Object3D());
  model.joints.forEach((j, i) => {
    if (j.parent >= 0) {
      nodes[j.parent].add(nodes[i]);
      nodes[i].position.set(j.offset[0], j.offset[1], j.offset[2]);
    }
  });
  const q = quat();
  const root = new Quaternion();
  const v = new Vector3();
  return {
    set(pose) {
      model.joints.forEach((j, i) => {
        jointRotation(q, j, pose.angles);
        nodes[i].quaternion.set(q[0], q[1], q[2], q[3]);
      });
      root.set(pose.rootRotation[0], pose.rootRotation[1], pose.rootRotation[2], pose.rootRotation[3]);
      nodes[0].quaternion.premultiply(root);
      nodes[0].position.set(pose.rootPosition[0], pose.rootPosition[1], pose.rootPosition[2]);
      nodes[0].updateMatrixWorld(true);
    },
    point(j, offset = [0, 0, 0]) {
      nodes[j].localToWorld(v.set(offset[0], offset[1], offset[2]));
      return [v.x, v.y, v.z];
    },
    articulator(a) {
      return this.point(a.joint, a.offset);
    },
  };
}

export function distance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}
