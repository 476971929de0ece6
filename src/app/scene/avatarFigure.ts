/**
 * The user's avatar in the viewport: the file's own skinned meshes, posed through
 * `createAvatarPoseAdapter` so every bone is where the avatar model's FK puts its joint (the IK
 * handles, landmarks and picks all live in that model's world). The scene is turned by the file's
 * facing (VRM 0.x half a turn), so the app's world is the model's: +Z forward, Y up, metres.
 *
 * Picking: for each skinned mesh, one invisible pick mesh per model joint shares its skeleton and
 * vertex buffers and holds the triangles that joint's bones move most (a hair or skirt bone counts
 * as its nearest model ancestor), with `userData.joint` — so a click on the avatar's skin names
 * the joint and the skinned surface point, as on the default figure. The selected joint's pick
 * meshes are drawn as a translucent tint.
 *
 * Face (VRM): expression weights and the gaze go through `applyFaceToVrm` (three-vrm's
 * expression manager and look-at), then those two are updated; spring bones are not run.
 */
import * as THREE from "three";
import type { Pose } from "../../core/pose.ts";
import type { FkData } from "../../core/forwardKinematics.ts";
import type { GazeFrame } from "../../animation/index.ts";
import type { AvatarFile } from "../../formats/avatar/avatarFile.ts";
import { createAvatarPoseAdapter } from "../../adapters/three/avatarPoseAdapter.ts";
import type { HumanoidPoseAdapter } from "../../adapters/three/humanoidPoseAdapter.ts";
import { applyFaceToVrm } from "../../adapters/three/vrmFace.ts";

/** What the viewport shows as the body: the default figure or an avatar. */
export interface ShownFigure {
  readonly root: THREE.Object3D;
  /** Meshes that picking tests, each with `userData.joint` (a model joint index). */
  readonly pickables: THREE.Mesh[];
  update(fk: FkData, pose: Pose): void;
  setSelected(joint: number): void;
}

const RAD = 180 / Math.PI;

export class AvatarFigure implements ShownFigure {
  readonly root = new THREE.Group();
  readonly pickables: THREE.Mesh[] = [];
  readonly adapter: HumanoidPoseAdapter;
  private readonly byJoint = new Map<number, THREE.Mesh[]>();
  private selected = -1;
  private readonly tint = new THREE.MeshBasicMaterial({ color: 0xffb020, transparent: true, opacity: 0.35, depthWrite: false, side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: -2, polygonOffsetUnits: -2 });
  private readonly hidden = new THREE.MeshBasicMaterial({ side: THREE.DoubleSide });

  constructor(readonly file: AvatarFile) {
    this.root.name = `avatar ${file.name}`;
    const f = file.facing;
    this.root.quaternion.set(f[0], f[1], f[2], f[3]);
    this.root.add(file.gltf.scene);
    this.root.updateMatrixWorld(true);
    this.adapter = createAvatarPoseAdapter(file);
    this.buildPickMeshes();
  }

  update(_fk: FkData, pose: Pose): void {
    this.adapter.setPose(pose);
  }

  setSelected(joint: number): void {
    if (joint === this.selected) return;
    for (const m of this.byJoint.get(this.selected) ?? []) {
      m.visible = false;
      m.material = this.hidden;
    }
    this.selected = joint;
    for (const m of this.byJoint.get(joint) ?? []) {
      m.visible = true;
      m.material = this.tint;
    }
  }

  /** The VRM expressions this avatar has (null: not a VRM; its morph targets are driven by name). */
  expressionNames(): Set<string> | null {
    const manager = this.file.vrm?.expressionManager;
    return manager ? new Set(manager.expressions.map((e) => e.expressionName)) : this.file.vrm ? new Set() : null;
  }

  /**
   * Shows a face sample on a VRM avatar: weights by expression name, the gaze as both eyes' mean
   * yaw/pitch. Returns the names it lacks, or null for a plain glTF (nothing done here).
   */
  showFace(weights: Readonly<Record<string, number>>, gaze: GazeFrame | null): string[] | null {
    const vrm = this.file.vrm;
    if (!vrm) return null;
    const lookAt = gaze ? { yaw: ((gaze.left.yaw + gaze.right.yaw) / 2) * RAD, pitch: ((gaze.left.pitch + gaze.right.pitch) / 2) * RAD } : { yaw: 0, pitch: 0 };
    const manager = vrm.expressionManager;
    // Weights not in the sample go back to 0 (a key removed, or the time moved past it).
    if (manager) for (const e of manager.expressions) if (!(e.expressionName in weights)) manager.setValue(e.expressionName, 0);
    const missing = applyFaceToVrm(vrm, { expressions: weights, lookAt });
    // Look-at first: an expression-type look-at sets lookLeft/… weights, which the manager then applies.
    vrm.lookAt?.update(0);
    manager?.update();
    return missing;
  }

  private buildPickMeshes(): void {
    const jointOfNode = new Map<THREE.Object3D, number>();
    for (const [name, node] of Object.entries(this.file.bones)) {
      if (node) jointOfNode.set(node, this.file.avatar.model.jointIndex[name as keyof typeof this.file.bones]);
    }
    const ownerOf = (o: THREE.Object3D | null): number => {
      for (let n = o; n; n = n.parent) {
        const j = jointOfNode.get(n);
        if (j !== undefined) return j;
      }
      return 0;
    };
    const meshes: THREE.Mesh[] = [];
    this.file.gltf.scene.traverse((o) => {
      if ((o as THREE.Mesh).isMesh) meshes.push(o as THREE.Mesh);
    });
    const reach = 1.5 * this.file.avatar.model.stature;
    for (const mesh of meshes) {
      // Posed arms leave the rest bounds: draw every avatar mesh whatever its stale bounds say.
      mesh.frustumCulled = false;
      if (!(mesh as THREE.SkinnedMesh).isSkinnedMesh) {
        mesh.userData.joint = ownerOf(mesh);
        this.pickables.push(mesh);
        continue;
      }
      const skinned = mesh as THREE.SkinnedMesh;
      const g = skinned.geometry;
      const skinIndex = g.getAttribute("skinIndex"), skinWeight = g.getAttribute("skinWeight");
      const position = g.getAttribute("position");
      if (!skinIndex || !skinWeight || !position) continue;
      const boneOwner = skinned.skeleton.bones.map((b) => ownerOf(b));
      const vertexOwner = new Int32Array(position.count);
      for (let v = 0; v < position.count; v++) {
        let best = 0, bestW = -1;
        for (let k = 0; k < 4; k++) {
          const w = skinWeight.getComponent(v, k);
          if (w > bestW) {
            bestW = w;
            best = skinIndex.getComponent(v, k);
          }
        }
        vertexOwner[v] = boneOwner[best] ?? 0;
      }
      const index = g.getIndex();
      const triangles = index ? index.count / 3 : position.count / 3;
      const lists = new Map<number, number[]>();
      for (let t = 0; t < triangles; t++) {
        const a = index ? index.getX(3 * t) : 3 * t, b = index ? index.getX(3 * t + 1) : 3 * t + 1, c = index ? index.getX(3 * t + 2) : 3 * t + 2;
        const oa = vertexOwner[a], ob = vertexOwner[b], oc = vertexOwner[c];
        const owner = ob === oc ? ob : oa;
        let list = lists.get(owner);
        if (!list) lists.set(owner, (list = []));
        list.push(a, b, c);
      }
      if (!g.boundingSphere) g.computeBoundingSphere();
      const scale = skinned.getWorldScale(new THREE.Vector3()).x || 1;
      for (const [joint, list] of lists) {
        const pg = new THREE.BufferGeometry();
        pg.setAttribute("position", position);
        pg.setAttribute("skinIndex", skinIndex);
        pg.setAttribute("skinWeight", skinWeight);
        pg.setIndex(list);
        const pick = new THREE.SkinnedMesh(pg, this.hidden);
        pick.name = `${skinned.name || "avatar"}-pick-${joint}`;
        pick.visible = false;
        pick.frustumCulled = false;
        pick.renderOrder = 1;
        pick.position.copy(skinned.position);
        pick.quaternion.copy(skinned.quaternion);
        pick.scale.copy(skinned.scale);
        pick.bindMode = skinned.bindMode;
        pick.bind(skinned.skeleton, skinned.bindMatrix);
        // Conservative bounds (local units): the rest bounds grown by the arms' reach.
        pick.boundingSphere = new THREE.Sphere(g.boundingSphere!.center.clone(), g.boundingSphere!.radius + reach / scale);
        pick.userData.joint = joint;
        skinned.parent!.add(pick);
        this.pickables.push(pick);
        let forJoint = this.byJoint.get(joint);
        if (!forJoint) this.byJoint.set(joint, (forJoint = []));
        forJoint.push(pick);
      }
    }
  }
}
