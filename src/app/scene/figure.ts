/**
 * The figure: one `Group` per joint, placed straight from the FK world transforms (no scene-graph
 * parenting, so an update is one matrix compose per joint and allocates nothing). Segments are
 * capsules and rounded boxes sized from the model, so the figure stays true to the kinematics:
 * what you click is the joint that moves it. Every pickable mesh carries `userData.joint`.
 */
import * as THREE from "three";
import { RoundedBoxGeometry } from "three/examples/jsm/geometries/RoundedBoxGeometry.js";
import type { BodyModel } from "../../core/bodyModel.ts";
import type { FkData } from "../../core/forwardKinematics.ts";

const Y_UP = new THREE.Vector3(0, 1, 0);
const _pos = new THREE.Vector3();
const _quat = new THREE.Quaternion();
const _one = new THREE.Vector3(1, 1, 1);

export interface FigureMaterials {
  readonly skin: THREE.MeshStandardMaterial;
  readonly selected: THREE.MeshStandardMaterial;
}

function restWorldPositions(model: BodyModel): THREE.Vector3[] {
  const out: THREE.Vector3[] = [];
  for (const j of model.joints) {
    const p = new THREE.Vector3(j.offset[0], j.offset[1], j.offset[2]);
    if (j.parent >= 0) p.add(out[j.parent]);
    out.push(p);
  }
  return out;
}

/** Finger radii in metres, from typical adult finger widths. */
function fingerRadius(name: string): number {
  if (name.includes("Thumb")) return 0.0105;
  if (name.includes("Little")) return 0.0075;
  if (name.includes("Ring")) return 0.0083;
  return 0.0088;
}

export class Figure {
  readonly root = new THREE.Group();
  readonly jointObjects: THREE.Group[] = [];
  /** Meshes that picking tests, each with `userData.joint`. */
  readonly pickables: THREE.Mesh[] = [];
  private readonly meshesByJoint: THREE.Mesh[][] = [];
  private selected = -1;

  constructor(
    private readonly model: BodyModel,
    readonly materials: FigureMaterials,
  ) {
    this.root.name = "figure";
    const rest = restWorldPositions(model);
    for (const j of model.joints) {
      const g = new THREE.Group();
      g.name = j.name;
      g.matrixAutoUpdate = false;
      this.jointObjects.push(g);
      this.meshesByJoint.push([]);
      this.root.add(g);
    }
    this.buildTorso(rest);
    this.buildHead(rest);
    this.buildLimbs(rest);
    this.buildLegs(rest);
  }

  /** Places every joint group from FK world transforms. */
  update(fk: FkData): void {
    for (let j = 0; j < this.jointObjects.length; j++) {
      const p = fk.worldPosition[j], q = fk.worldRotation[j];
      _pos.set(p[0], p[1], p[2]);
      _quat.set(q[0], q[1], q[2], q[3]);
      const g = this.jointObjects[j];
      g.matrix.compose(_pos, _quat, _one);
      g.matrixWorldNeedsUpdate = true;
    }
  }

  setSelected(joint: number): void {
    if (joint === this.selected) return;
    if (this.selected >= 0) for (const m of this.meshesByJoint[this.selected]) m.material = this.materials.skin;
    this.selected = joint;
    if (joint >= 0) for (const m of this.meshesByJoint[joint]) m.material = this.materials.selected;
  }

  dispose(): void {
    this.root.traverse((o) => {
      if (o instanceof THREE.Mesh) o.geometry.dispose();
    });
  }

  private add(joint: number, geometry: THREE.BufferGeometry, position: THREE.Vector3, quaternion?: THREE.Quaternion, scale?: THREE.Vector3): THREE.Mesh {
    const mesh = new THREE.Mesh(geometry, this.materials.skin);
    mesh.position.copy(position);
    if (quaternion) mesh.quaternion.copy(quaternion);
    if (scale) mesh.scale.copy(scale);
    mesh.castShadow = true;
    mesh.userData.joint = joint;
    this.jointObjects[joint].add(mesh);
    this.meshesByJoint[joint].push(mesh);
    this.pickables.push(mesh);
    return mesh;
  }

  /** A capsule in joint `joint`'s frame from its origin along `v` (rest frames are world-aligned). */
  private capsule(joint: number, v: THREE.Vector3, radius: number, from = new THREE.Vector3()): THREE.Mesh {
    const len = v.length();
    const geom = new THREE.CapsuleGeometry(radius, Math.max(1e-4, len), 6, 14);
    const q = new THREE.Quaternion().setFromUnitVectors(Y_UP, v.clone().normalize());
    return this.add(joint, geom, from.clone().addScaledVector(v, 0.5), q);
  }

  private jointNamed(name: string): number {
    return this.model.jointIndex[name as keyof typeof this.model.jointIndex];
  }

  private buildTorso(rest: THREE.Vector3[]): void {
    const H = this.model.stature;
    const blocks: [string, number, number][] = [
      // joint, width, depth (metres at 1.75 m, scaled)
      ["hips", 0.33, 0.2],
      ["spine", 0.29, 0.19],
      ["chest", 0.31, 0.2],
      ["upperChest", 0.35, 0.21],
    ];
    const s = H / 1.75;
    for (const [name, w, d] of blocks) {
      const j = this.jointNamed(name);
      const child = this.model.joints.find((c) => c.parent === j && c.side === "center");
      const h = child ? child.offset[1] : 0.1 * H;
      const height = name === "hips" ? 0.15 * H : h * 1.3;
      const y = name === "hips" ? 0 : h / 2;
      const geom = new RoundedBoxGeometry(w * s, height, d * s, 3, Math.min(0.05 * s, height / 2.2));
      this.add(j, geom, new THREE.Vector3(0, y, name === "upperChest" ? 0.005 : 0));
    }
    const neck = this.jointNamed("neck");
    const head = this.jointNamed("head");
    this.capsule(neck, new THREE.Vector3().subVectors(rest[head], rest[neck]), 0.045 * s);
  }

  private buildHead(rest: THREE.Vector3[]): void {
    const H = this.model.stature;
    const s = H / 1.75;
    const head = this.jointNamed("head");
    const base = rest[head];
    const skull = this.add(head, new THREE.SphereGeometry(1, 28, 20), new THREE.Vector3(0, 0.935 * H - base.y, 0.015 * s - base.z), undefined, new THREE.Vector3(0.076 * s, 0.112 * s, 0.096 * s));
    skull.name = "skull";
    const noseL = this.model.landmarkIndex.get("nose");
    if (noseL !== undefined) {
      const l = this.model.landmarks[noseL];
      const q = new THREE.Quaternion().setFromUnitVectors(Y_UP, new THREE.Vector3(0, 0, 1));
      this.add(head, new THREE.ConeGeometry(0.014 * s, 0.04 * s, 12), new THREE.Vector3(l.offset[0], l.offset[1] + 0.005 * s, l.offset[2] - 0.012 * s), q);
    }
    const eye = new THREE.MeshStandardMaterial({ color: 0x2b2b33, roughness: 0.4 });
    for (const name of ["leftEye", "rightEye"]) {
      const i = this.model.landmarkIndex.get(name);
      if (i === undefined) continue;
      const l = this.model.landmarks[i];
      const m = new THREE.Mesh(new THREE.SphereGeometry(0.011 * s, 12, 8), eye);
      m.position.set(l.offset[0], l.offset[1], l.offset[2] - 0.004 * s);
      this.jointObjects[head].add(m);
    }
  }

  private buildLimbs(rest: THREE.Vector3[]): void {
    const s = this.model.stature / 1.75;
    for (const j of this.model.joints) {
      if (j.side === "center") continue;
      const base = j.name.replace(/^(left|right)/, "");
      const children = this.model.joints.filter((c) => c.parent === j.index);
      if (base === "Shoulder") {
        const upper = children.find((c) => c.name.endsWith("UpperArm"))!;
        this.capsule(j.index, new THREE.Vector3().subVectors(rest[upper.index], rest[j.index]), 0.038 * s);
        this.add(j.index, new THREE.SphereGeometry(0.055 * s, 18, 12), new THREE.Vector3().subVectors(rest[upper.index], rest[j.index]));
      } else if (base === "UpperArm") {
        this.capsule(j.index, new THREE.Vector3().subVectors(rest[children[0].index], rest[j.index]), 0.046 * s);
      } else if (base === "LowerArm") {
        this.capsule(j.index, new THREE.Vector3().subVectors(rest[children[0].index], rest[j.index]), 0.036 * s);
      } else if (base === "Hand") {
        this.buildPalm(j.index, rest);
      } else {
        const child = children[0];
        const tip = child ? new THREE.Vector3().subVectors(rest[child.index], rest[j.index]) : this.tipOffset(j.index);
        this.capsule(j.index, tip, fingerRadius(j.name) * s);
      }
    }
  }

  /** The distal phalanx runs to its tip landmark. */
  private tipOffset(joint: number): THREE.Vector3 {
    const l = this.model.landmarks.find((m) => m.joint === joint && m.name.endsWith("Tip"));
    return l ? new THREE.Vector3(l.offset[0], l.offset[1], l.offset[2]) : new THREE.Vector3(0.015, 0, 0);
  }

  private buildPalm(hand: number, rest: THREE.Vector3[]): void {
    const s = this.model.stature / 1.75;
    const name = this.model.joints[hand].name;
    const side = name.startsWith("left") ? "left" : "right";
    const knuckles = ["Index", "Little"].map((f) => rest[this.jointNamed(`${side}${f}Proximal`)].clone().sub(rest[hand]));
    const middle = rest[this.jointNamed(`${side}MiddleProximal`)].clone().sub(rest[hand]);
    const length = Math.abs(middle.x) * 1.02;
    const width = Math.abs(knuckles[0].z - knuckles[1].z) + 0.024 * s;
    const centre = new THREE.Vector3(middle.x / 2, 0, (knuckles[0].z + knuckles[1].z) / 2);
    this.add(hand, new RoundedBoxGeometry(length, 0.028 * s, width, 3, 0.011 * s), centre);
    const wrist = new THREE.CapsuleGeometry(0.02 * s, 0.03 * s, 4, 12);
    this.add(hand, wrist, new THREE.Vector3(middle.x * 0.05, 0, 0), new THREE.Quaternion().setFromUnitVectors(Y_UP, new THREE.Vector3(0, 0, 1)));
  }

  /** Legs are not part of the kinematic model; they are drawn only so the figure reads as standing. */
  private buildLegs(rest: THREE.Vector3[]): void {
    const s = this.model.stature / 1.75;
    const hips = rest[0];
    const legMaterial = new THREE.MeshStandardMaterial({ color: 0x5a6b82, roughness: 0.8 });
    for (const x of [-0.09 * s, 0.09 * s]) {
      const len = hips.y - 0.11 * s;
      const leg = new THREE.Mesh(new THREE.CapsuleGeometry(0.065 * s, len - 0.13 * s, 6, 14), legMaterial);
      leg.position.set(x, hips.y / 2 + 0.03 * s, 0);
      this.root.add(leg);
      const foot = new THREE.Mesh(new RoundedBoxGeometry(0.1 * s, 0.06 * s, 0.24 * s, 2, 0.025 * s), legMaterial);
      foot.position.set(x, 0.03 * s, 0.05 * s);
      this.root.add(foot);
    }
  }
}
