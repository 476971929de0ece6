/**
 * The default figure: smooth skinned surfaces built by code from the body model (torso and neck,
 * arms into the palms, finger and thumb phalanges, a head with a face) on one `THREE.Skeleton`
 * whose bones are placed straight from the FK world transforms — one matrix compose per joint, no
 * scene-graph parenting, no allocation per update. Two helper bones (one per forearm, carrying
 * half the wrist's twist) spread pronation along the forearm.
 *
 * One `SkinnedMesh` per joint shares the vertex buffers of its neighbours, so a click hits the
 * joint that owns that part of the surface (`userData.joint`) and the surfaces join without a
 * seam. The head mesh (`face`) carries the face morph targets (`faceMorphs.ts`); the eyeballs are
 * the objects `eyeLeft` and `eyeRight`, children of the head bone, turned by `setGaze`.
 */
import * as THREE from "three";
import type { BodyModel } from "../../core/bodyModel.ts";
import type { FkData } from "../../core/forwardKinematics.ts";
import { buildBody } from "./figure/bodyGeometry.ts";
import { faceMorphNames, faceMorphs } from "./figure/faceMorphs.ts";
import { HeadShape, buildHead } from "./figure/headGeometry.ts";
import { RestFrame } from "./figure/restFrame.ts";
import { type SkinBuilder, rgb } from "./figure/skinBuilder.ts";

const _pos = new THREE.Vector3();
const _quat = new THREE.Quaternion();
const _q2 = new THREE.Quaternion();
const _one = new THREE.Vector3(1, 1, 1);

export interface FigureMaterials {
  readonly skin: THREE.MeshStandardMaterial;
  readonly selected: THREE.MeshStandardMaterial;
}

interface Bounded {
  readonly mesh: THREE.SkinnedMesh;
  readonly joint: number;
  readonly radius: number;
}

function normalsOf(positions: ArrayLike<number>, index: number[]): Float32Array {
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.Float32BufferAttribute(positions, 3));
  g.setIndex(index);
  g.computeVertexNormals();
  return (g.getAttribute("normal") as THREE.BufferAttribute).array as Float32Array;
}

export class Figure {
  readonly root = new THREE.Group();
  /** One bone per model joint (same index), then the forearm twist bones. */
  readonly bones: THREE.Bone[] = [];
  readonly skeleton: THREE.Skeleton;
  /** Meshes that picking tests, each with `userData.joint`. */
  readonly pickables: THREE.Mesh[] = [];
  /** The head mesh with the face morph targets (`morphTargetDictionary`). */
  readonly face: THREE.SkinnedMesh;
  readonly eyes: { readonly left: THREE.Mesh; readonly right: THREE.Mesh };
  /** The head shape the face was fitted to (rest pose). */
  readonly headShape: HeadShape;
  private readonly meshesByJoint: THREE.Mesh[][] = [];
  private readonly bounded: Bounded[] = [];
  private readonly twist: { readonly left: number; readonly right: number };
  private readonly twistParts: { bone: number; lowerArm: number; hand: number }[];
  private selected = -1;

  constructor(
    private readonly model: BodyModel,
    readonly materials: FigureMaterials,
  ) {
    this.root.name = "figure";
    for (const m of [materials.skin, materials.selected]) {
      m.vertexColors = true;
      m.color.set(m === materials.skin ? 0xffffff : 0xfff0d0);
    }
    const rest = new RestFrame(model);
    const n = model.joints.length;
    this.twist = { left: n, right: n + 1 };
    const restPositions = [...rest.joints];
    for (const side of ["left", "right"] as const) restPositions.push(rest.joint(`${side}LowerArm`).lerp(rest.joint(`${side}Hand`), 0.5));
    this.twistParts = (["left", "right"] as const).map((side) => ({ bone: this.twist[side], lowerArm: rest.index(`${side}LowerArm`), hand: rest.index(`${side}Hand`) }));
    const inverses: THREE.Matrix4[] = [];
    restPositions.forEach((p, i) => {
      const bone = new THREE.Bone();
      bone.name = i < n ? model.joints[i].name : i === n ? "leftForearmTwist" : "rightForearmTwist";
      bone.matrixAutoUpdate = false;
      bone.matrix.makeTranslation(p.x, p.y, p.z);
      this.bones.push(bone);
      this.root.add(bone);
      inverses.push(new THREE.Matrix4().makeTranslation(-p.x, -p.y, -p.z));
    });
    this.skeleton = new THREE.Skeleton(this.bones, inverses);
    for (let j = 0; j < n; j++) this.meshesByJoint.push([]);

    // Body: one mesh per owner joint over shared buffers; a twist bone's triangles belong to the forearm.
    const body = buildBody(rest, { twist: this.twist });
    const built = body.build();
    const geometries = new Map<number, number[]>();
    for (const [owner, index] of built.indexByOwner) {
      const joint = owner === this.twist.left ? rest.index("leftLowerArm") : owner === this.twist.right ? rest.index("rightLowerArm") : owner;
      const list = geometries.get(joint) ?? [];
      list.push(...index);
      geometries.set(joint, list);
    }
    for (const [joint, index] of geometries) {
      const g = new THREE.BufferGeometry();
      for (const [name, attr] of Object.entries(built.attributes)) g.setAttribute(name, attr);
      g.setIndex(index);
      this.addMesh(g, joint, body, index, restPositions);
    }

    // Head with face morph targets.
    const head = rest.index("head");
    this.headShape = new HeadShape(rest);
    const neutral = buildHead(this.headShape, head, {});
    const headBuilt = neutral.build();
    const hg = new THREE.BufferGeometry();
    for (const [name, attr] of Object.entries(headBuilt.attributes)) hg.setAttribute(name, attr);
    hg.setIndex(neutral.indices);
    const base = neutral.positions, baseN = headBuilt.attributes.normal.array;
    const morphPos: THREE.BufferAttribute[] = [], morphNrm: THREE.BufferAttribute[] = [];
    for (const name of faceMorphNames) {
      const t = buildHead(this.headShape, head, faceMorphs[name], true).positions;
      const dn = normalsOf(t, neutral.indices);
      const dp = new Float32Array(t.length);
      for (let i = 0; i < t.length; i++) {
        dp[i] = t[i] - base[i];
        dn[i] -= baseN[i];
      }
      const a = new THREE.Float32BufferAttribute(dp, 3);
      a.name = name;
      const b = new THREE.Float32BufferAttribute(dn, 3);
      b.name = name;
      morphPos.push(a);
      morphNrm.push(b);
    }
    hg.morphAttributes.position = morphPos;
    hg.morphAttributes.normal = morphNrm;
    hg.morphTargetsRelative = true;
    this.face = this.addMesh(hg, head, neutral, neutral.indices, restPositions, 0.03 * rest.s);
    this.face.name = "face";

    // Eyeballs: sclera, iris and pupil by vertex colour, looking along +Z at rest.
    const r = this.headShape.eyeRadius;
    const eyeGeom = new THREE.SphereGeometry(r, 32, 24);
    eyeGeom.rotateX(Math.PI / 2); // pole to +Z: rings of the sphere become rings about the gaze
    const eyeColors: number[] = [];
    const pos = eyeGeom.getAttribute("position");
    const sclera = rgb(0xf1eee8), iris = rgb(0x5a4632), pupil = rgb(0x121212);
    for (let i = 0; i < pos.count; i++) {
      const a = Math.acos(Math.min(1, pos.getZ(i) / r));
      const c = a < 0.2 ? pupil : a < 0.5 ? iris : sclera;
      eyeColors.push(c[0], c[1], c[2]);
    }
    eyeGeom.setAttribute("color", new THREE.Float32BufferAttribute(eyeColors, 3));
    const eyeMaterial = new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.25 });
    const headRest = rest.joints[head];
    const makeEye = (name: string, centre: THREE.Vector3) => {
      const m = new THREE.Mesh(eyeGeom, eyeMaterial);
      m.name = name;
      m.position.copy(centre).sub(headRest);
      m.userData.joint = head;
      this.bones[head].add(m);
      this.pickables.push(m);
      return m;
    };
    this.eyes = { left: makeEye("eyeLeft", this.headShape.eyes.left), right: makeEye("eyeRight", this.headShape.eyes.right) };
    this.buildLegs(rest);
  }

  private addMesh(g: THREE.BufferGeometry, joint: number, pool: SkinBuilder, index: number[], restPositions: THREE.Vector3[], margin = 0): THREE.SkinnedMesh {
    const mesh = new THREE.SkinnedMesh(g, this.materials.skin);
    mesh.name = mesh.name || `${this.model.joints[joint].name}-skin`;
    mesh.bind(this.skeleton, new THREE.Matrix4());
    mesh.userData.joint = joint;
    mesh.castShadow = true;
    const c = restPositions[joint];
    let radius = 0;
    for (const i of index) {
      const dx = pool.positions[3 * i] - c.x, dy = pool.positions[3 * i + 1] - c.y, dz = pool.positions[3 * i + 2] - c.z;
      radius = Math.max(radius, Math.sqrt(dx * dx + dy * dy + dz * dz));
    }
    // Vertices weighted partly to a neighbour stay near the joint they share; 25 % covers them.
    radius = radius * 1.25 + margin + 0.01;
    mesh.boundingSphere = new THREE.Sphere(c.clone(), radius);
    this.bounded.push({ mesh, joint, radius });
    this.root.add(mesh);
    this.meshesByJoint[joint].push(mesh);
    this.pickables.push(mesh);
    return mesh;
  }

  /** Places every bone from FK world transforms. */
  update(fk: FkData): void {
    const n = this.model.joints.length;
    for (let j = 0; j < n; j++) {
      const p = fk.worldPosition[j], q = fk.worldRotation[j];
      _pos.set(p[0], p[1], p[2]);
      _quat.set(q[0], q[1], q[2], q[3]);
      const bone = this.bones[j];
      bone.matrix.compose(_pos, _quat, _one);
      bone.matrixWorldNeedsUpdate = true;
    }
    for (const t of this.twistParts) {
      // Half the wrist's twist about the forearm's long axis (the hand's local X).
      const l = fk.localRotation[t.hand];
      const half = 0.5 * Math.atan2(l[0], l[3]);
      _q2.set(Math.sin(half), 0, 0, Math.cos(half));
      const q = fk.worldRotation[t.lowerArm];
      _quat.set(q[0], q[1], q[2], q[3]).multiply(_q2);
      const a = fk.worldPosition[t.lowerArm], b = fk.worldPosition[t.hand];
      _pos.set((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2);
      const bone = this.bones[t.bone];
      bone.matrix.compose(_pos, _quat, _one);
      bone.matrixWorldNeedsUpdate = true;
    }
    for (const b of this.bounded) {
      const p = fk.worldPosition[b.joint];
      b.mesh.boundingSphere!.center.set(p[0], p[1], p[2]);
    }
  }

  /** Turns both eyeballs: `yaw` to the figure's left, `pitch` up, radians, in the head's frame. */
  setGaze(yaw: number, pitch: number): void {
    for (const e of [this.eyes.left, this.eyes.right]) e.rotation.set(-pitch, yaw, 0, "YXZ");
  }

  /** Sets a face morph target's weight by name; returns false if the face has no such target. */
  setMorph(name: string, weight: number): boolean {
    const i = this.face.morphTargetDictionary?.[name];
    if (i === undefined) return false;
    this.face.morphTargetInfluences![i] = weight;
    return true;
  }

  setSelected(joint: number): void {
    if (joint === this.selected) return;
    if (this.selected >= 0) for (const m of this.meshesByJoint[this.selected]) m.material = this.materials.skin;
    this.selected = joint;
    if (joint >= 0) for (const m of this.meshesByJoint[joint]) m.material = this.materials.selected;
  }

  dispose(): void {
    const seen = new Set<THREE.BufferGeometry>();
    this.root.traverse((o) => {
      if (o instanceof THREE.Mesh && !seen.has(o.geometry)) {
        seen.add(o.geometry);
        o.geometry.dispose();
      }
    });
    this.skeleton.dispose();
  }

  /** Legs are not part of the kinematic model; they are drawn only so the figure reads as standing. */
  private buildLegs(rest: RestFrame): void {
    const s = rest.s;
    const hips = rest.joints[0];
    const legMaterial = new THREE.MeshStandardMaterial({ color: 0x4a5568, roughness: 0.85 });
    for (const x of [-0.085 * s, 0.085 * s]) {
      const top = hips.y - 0.04 * s, ankle = 0.08 * s;
      const pts = [
        new THREE.Vector2(0.001, ankle - 0.01 * s),
        new THREE.Vector2(0.042 * s, ankle),
        new THREE.Vector2(0.05 * s, ankle + 0.12 * s),
        new THREE.Vector2(0.058 * s, ankle + 0.3 * s),
        new THREE.Vector2(0.056 * s, (ankle + top) / 2),
        new THREE.Vector2(0.075 * s, top - 0.12 * s),
        new THREE.Vector2(0.085 * s, top),
        new THREE.Vector2(0.001, top + 0.02 * s),
      ];
      const leg = new THREE.Mesh(new THREE.LatheGeometry(pts, 24), legMaterial);
      leg.position.set(x, 0, 0);
      this.root.add(leg);
      const foot = new THREE.Mesh(new THREE.CapsuleGeometry(0.042 * s, 0.16 * s, 6, 14), new THREE.MeshStandardMaterial({ color: 0x2b2f36, roughness: 0.7 }));
      foot.rotation.x = Math.PI / 2;
      foot.scale.set(1, 1, 0.7);
      foot.position.set(x, 0.035 * s, 0.05 * s);
      this.root.add(foot);
    }
  }
}
