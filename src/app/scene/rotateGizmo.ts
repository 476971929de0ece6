/**
 * The optional rotate gizmo (three's TransformControls) on the selected joint. A gizmo drag is
 * one transaction; each change fits the joint's own angles to the gizmo's rotation (see
 * `jointAngleFit.ts`) and applies them as an FK edit, so recovery runs as for any FK edit.
 * Single view only: its handles belong to one camera.
 */
import * as THREE from "three";
import { TransformControls } from "three/examples/jsm/controls/TransformControls.js";
import { multiplyConjQuat, quat } from "../../core/math/quat.ts";
import type { DocumentStore, Transaction } from "../state/documentStore.ts";
import { setJointAngles } from "../state/poseEdits.ts";
import type { UiState } from "../state/uiState.ts";
import { fitJointAngles } from "./jointAngleFit.ts";
import type { Viewport } from "./viewport.ts";

const _world = quat();
const _local = quat();

export class RotateGizmo {
  private readonly controls: TransformControls;
  private readonly proxy = new THREE.Object3D();
  private tx: Transaction | null = null;
  private readonly values = new Float64Array(3);
  private following = false;

  constructor(
    private readonly viewport: Viewport,
    private readonly store: DocumentStore,
    private readonly ui: UiState,
  ) {
    this.controls = new TransformControls(viewport.camera, viewport.renderer.domElement);
    this.controls.setMode("rotate");
    this.controls.setSpace("local");
    this.controls.size = 0.7;
    this.proxy.name = "gizmo-proxy";
    viewport.scene.add(this.proxy);
    const helper = this.controls.getHelper();
    viewport.scene.add(helper);
    this.controls.addEventListener("change", () => viewport.requestRender());
    this.controls.addEventListener("dragging-changed", (e) => {
      const dragging = (e as unknown as { value: boolean }).value;
      viewport.controls.enabled = !dragging && viewport.currentLayout === "single";
      if (dragging && !this.tx && !store.inTransaction) this.tx = store.begin(setJointAngles.label);
      if (!dragging) {
        this.tx?.commit();
        this.tx = null;
        this.follow();
      }
    });
    this.controls.addEventListener("objectChange", () => this.onRotate());
    this.follow();
  }

  /** Whether the pointer is over a gizmo ring (then the viewport's own picking stays out). */
  get hovered(): boolean {
    return this.controls.enabled && this.controls.object !== undefined && this.controls.axis !== null;
  }

  cancel(): boolean {
    if (!this.tx) return false;
    this.tx.discard();
    this.tx = null;
    this.follow();
    return true;
  }

  /** Puts the gizmo on the selected joint (or hides it). */
  follow(): void {
    if (this.following) return;
    const v = this.ui.value;
    const j = v.selectedJoint;
    const show = v.gizmo && v.layout === "single" && j >= 0 && this.store.model.joints[j].dofs.length > 0;
    this.controls.enabled = show;
    if (!show) {
      if (this.controls.object) this.controls.detach();
      this.viewport.requestRender();
      return;
    }
    if (this.tx) return; // mid-drag the gizmo leads and the joint follows
    this.showRings(this.store.model.joints[j].dofs);
    const fk = this.store.rig.fk;
    const p = fk.worldPosition[j], q = fk.worldRotation[j];
    this.proxy.position.set(p[0], p[1], p[2]);
    this.proxy.quaternion.set(q[0], q[1], q[2], q[3]);
    this.proxy.updateMatrixWorld();
    if (this.controls.object !== this.proxy) this.controls.attach(this.proxy);
    this.viewport.requestRender();
  }

  /**
   * Rings only about the joint's own axes: a 1-DOF elbow shows one ring, not three. An axis of
   * the joint's frame gets a ring when a DOF turns about it (within 1°); a joint whose axes
   * are all oblique keeps the three rings (its angles are fitted to any rotation).
   */
  private showRings(dofs: readonly { readonly axis: ArrayLike<number> }[]): void {
    const show = [false, false, false];
    for (const d of dofs) for (let k = 0; k < 3; k++) if (Math.abs(d.axis[k]) > Math.cos(Math.PI / 180)) show[k] = true;
    const any = show[0] || show[1] || show[2];
    this.controls.showX = !any || show[0];
    this.controls.showY = !any || show[1];
    this.controls.showZ = !any || show[2];
  }

  /** The names of the rings drawn at the last frame ("X", "Y", "Z", "E" the view ring, "XYZE" the free ball). */
  get drawnRings(): string[] {
    const out = new Set<string>();
    if (!this.controls.object) return [];
    this.controls.getHelper().traverseVisible((o) => {
      if ((o as THREE.Mesh).isMesh && ["X", "Y", "Z", "E", "XYZE"].includes(o.name)) out.add(o.name);
    });
    return [...out].sort();
  }

  private onRotate(): void {
    if (!this.tx) return;
    const model = this.store.model;
    const j = this.ui.value.selectedJoint;
    const joint = model.joints[j];
    const fk = this.store.rig.fk;
    const q = this.proxy.quaternion;
    _world[0] = q.x;
    _world[1] = q.y;
    _world[2] = q.z;
    _world[3] = q.w;
    if (joint.parent >= 0) multiplyConjQuat(_local, fk.worldRotation[joint.parent], _world);
    else multiplyConjQuat(_local, this.store.doc.pose.rootRotation, _world);
    const values = joint.dofs.length === 3 ? this.values : this.values.subarray(0, joint.dofs.length);
    for (let k = 0; k < joint.dofs.length; k++) values[k] = this.store.doc.pose.angles[joint.dofOffset + k];
    fitJointAngles(joint, _local, values);
    this.following = true;
    try {
      this.tx.apply(setJointAngles, { joint: j, values });
    } finally {
      this.following = false;
    }
  }
}
