/**
 * Drives a three.js face by name: every mesh with a `morphTargetDictionary` (the three.js standard,
 * filled by GLTFLoader from glTF `targetNames`) gets the weight of each expression it has a morph
 * target for (0 for the ones not given), and objects named `eyeLeft` / `eyeRight` turn by the gaze's
 * yaw and pitch — Euler(−pitch, yaw, 0, "YXZ") on top of their rest rotation, which is the core's
 * convention when the eye's parent frame is the head's (world-aligned at rest, +z forward).
 */
import { Euler, type Mesh, type Object3D, Quaternion } from "three";

export interface EyeTurn {
  /** Radians, positive towards the figure's left. */
  readonly yaw: number;
  /** Radians, positive up. */
  readonly pitch: number;
}

export interface GazeTurn {
  readonly left: EyeTurn;
  readonly right: EyeTurn;
}

interface Eye {
  readonly object: Object3D;
  readonly rest: Quaternion;
}

const _e = new Euler(0, 0, 0, "YXZ");
const _q = new Quaternion();

export class MorphFaceDriver {
  private meshes: Mesh[] = [];
  private eyes: Partial<Record<"left" | "right", Eye>> = {};
  /** Every expression name some mesh has a morph target for. */
  readonly expressions = new Set<string>();

  constructor(private readonly root: Object3D) {
    this.rescan();
  }

  /** Finds the face meshes and eyes again (after the avatar's meshes changed). */
  rescan(): void {
    this.meshes = [];
    this.expressions.clear();
    const eyes: typeof this.eyes = {};
    this.root.traverse((o) => {
      const mesh = o as Mesh;
      if (mesh.isMesh && mesh.morphTargetDictionary && mesh.morphTargetInfluences) {
        this.meshes.push(mesh);
        for (const name of Object.keys(mesh.morphTargetDictionary)) this.expressions.add(name);
      }
      if (o.name === "eyeLeft" || o.name === "eyeRight") {
        const side = o.name === "eyeLeft" ? "left" : "right";
        eyes[side] = this.eyes[side]?.object === o ? this.eyes[side] : { object: o, rest: o.quaternion.clone() };
      }
    });
    this.eyes = eyes;
  }

  get hasEyes(): boolean {
    return this.eyes.left !== undefined || this.eyes.right !== undefined;
  }

  /** Sets every morph target from `weights` (missing names → 0) and turns the eyes (null: straight ahead). */
  apply(weights: Readonly<Record<string, number>>, gaze: GazeTurn | null): void {
    for (const mesh of this.meshes) {
      const dict = mesh.morphTargetDictionary!, influences = mesh.morphTargetInfluences!;
      for (const name in dict) influences[dict[name]] = weights[name] ?? 0;
    }
    for (const side of ["left", "right"] as const) {
      const eye = this.eyes[side];
      if (!eye) continue;
      const turn = gaze?.[side];
      _e.set(-(turn?.pitch ?? 0), turn?.yaw ?? 0, 0, "YXZ");
      eye.object.quaternion.copy(eye.rest).multiply(_q.setFromEuler(_e));
    }
  }
}
