/** Rest-pose world positions of the model's joints and landmarks (rest frames are world-aligned). */
import * as THREE from "three";
import type { BodyModel } from "../../../core/bodyModel.ts";

export class RestFrame {
  readonly joints: THREE.Vector3[] = [];
  /** Stature scale: 1 at 1.75 m. */
  readonly s: number;

  constructor(readonly model: BodyModel) {
    this.s = model.stature / 1.75;
    for (const j of model.joints) {
      const p = new THREE.Vector3(j.offset[0], j.offset[1], j.offset[2]);
      if (j.parent >= 0) p.add(this.joints[j.parent]);
      this.joints.push(p);
    }
  }

  index(name: string): number {
    const i = (this.model.jointIndex as Record<string, number>)[name];
    if (i === undefined) throw new Error(`figure: the body model has no joint ${name}`);
    return i;
  }

  joint(name: string): THREE.Vector3 {
    return this.joints[this.index(name)].clone();
  }

  landmark(name: string): THREE.Vector3 {
    const i = this.model.landmarkIndex.get(name);
    if (i === undefined) throw new Error(`figure: the body model has no landmark ${name}`);
    const l = this.model.landmarks[i];
    return this.joints[l.joint].clone().add(new THREE.Vector3(l.offset[0], l.offset[1], l.offset[2]));
  }

  /** A landmark's offset in its joint's frame. */
  landmarkLocal(name: string): THREE.Vector3 {
    const l = this.model.landmarks[this.model.landmarkIndex.get(name)!];
    return new THREE.Vector3(l.offset[0], l.offset[1], l.offset[2]);
  }
}
