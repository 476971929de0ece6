/**
 * F: frame the selection. The camera keeps its direction and moves so the selected joint — or,
 * with no joint selected, the active arm's IK target — is in the middle of the view, at a
 * distance that shows it with its surroundings: a hand or finger joint from 0.45 m, another joint
 * or a target from 0.9 m (for a 1.75 m figure; scaled with stature). Orbiting then turns about it.
 */
import * as THREE from "three";
import { isInHand } from "../../core/bodyModel.ts";
import type { DocumentStore } from "../state/documentStore.ts";
import type { UiState } from "../state/uiState.ts";
import type { Viewport } from "./viewport.ts";

/** Framing distances for a 1.75 m figure, metres. */
export const FRAME_DISTANCE = { hand: 0.45, body: 0.9, target: 0.9 } as const;

const _dir = new THREE.Vector3();

/** The point framed and the camera's distance from it. */
export function selectionFocus(store: DocumentStore, ui: UiState): { point: [number, number, number]; distance: number } {
  const { model, rig } = store;
  const s = model.stature / 1.75;
  const j = ui.value.selectedJoint;
  if (j >= 0) {
    const p = rig.fk.worldPosition[j];
    const inHand = isInHand(model, "left", j) || isInHand(model, "right", j);
    return { point: [p[0], p[1], p[2]], distance: (inHand ? FRAME_DISTANCE.hand : FRAME_DISTANCE.body) * s };
  }
  const t = rig.shownTarget[ui.value.activeArm];
  return { point: [t[0], t[1], t[2]], distance: FRAME_DISTANCE.target * s };
}

/** Frames the selection in the single view (a split view becomes the single view first). */
export function frameSelection(viewport: Viewport, store: DocumentStore, ui: UiState): void {
  if (ui.value.layout !== "single") ui.update({ layout: "single" });
  const { point, distance } = selectionFocus(store, ui);
  const cam = viewport.camera, controls = viewport.controls;
  _dir.subVectors(cam.position, controls.target);
  if (_dir.lengthSq() < 1e-12) _dir.set(0, 0, 1);
  _dir.normalize();
  controls.target.set(point[0], point[1], point[2]);
  cam.position.set(point[0] + _dir.x * distance, point[1] + _dir.y * distance, point[2] + _dir.z * distance);
  cam.lookAt(controls.target);
  cam.updateMatrixWorld();
  controls.update();
  viewport.requestRender();
}
