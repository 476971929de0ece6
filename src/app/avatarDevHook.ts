/**
 * The avatar's part of the dev/test hook (`window.__elbowroom.avatar`): which body is shown, and
 * where the avatar file's own bones are in the world — so a test sees that the skinned mesh, not
 * only the model's FK, follows an edit.
 */
import * as THREE from "three";
import type { App } from "./app.ts";

type V3 = [number, number, number];

export function createAvatarDevHook(app: App) {
  const { figureSlot, avatars, store, viewport } = app;
  const _v = new THREE.Vector3();
  return {
    /** The avatar file shown, or null (the default figure, possibly with recorded proportions). */
    shown: () => {
      const a = figureSlot.avatar;
      return a ? { name: a.file.name, format: a.file.format, sha256: a.file.sha256, stature: a.file.avatar.model.stature, missing: [...a.file.avatar.missing], pickMeshes: a.pickables.length } : null;
    },
    /** The project's avatar record (file, sha256, stature) or null, and the status line. */
    record: () => {
      const body = avatars.bodyOf(store.doc.project);
      return body.record ? { file: body.record.file, sha256: body.record.sha256, stature: body.record.stature, status: body.status } : null;
    },
    /** Stature of the body model everything works on. */
    stature: () => store.model.stature,
    /** World positions of the avatar file's own bones, by model joint name (empty for the default figure). */
    bones: (): Record<string, V3> => {
      const a = figureSlot.avatar;
      if (!a) return {};
      a.root.updateMatrixWorld(true);
      const out: Record<string, V3> = {};
      for (const [name, node] of Object.entries(a.file.bones)) {
        if (!node) continue;
        node.getWorldPosition(_v);
        out[name] = [_v.x, _v.y, _v.z];
      }
      return out;
    },
    /** The name of the pick mesh a press at a page pixel hits (avatar pick meshes end in `-pick-<joint>`), or null. */
    hitMesh: (x: number, y: number): string | null => {
      viewport.rayAt(x, y);
      return viewport.raycaster.intersectObjects(figureSlot.pickables, false)[0]?.object.name ?? null;
    },
    /** three-vrm's expression weights and look-at yaw/pitch (degrees, three-vrm's signs), or null. */
    vrmFace: () => {
      const vrm = figureSlot.avatar?.file.vrm;
      if (!vrm) return null;
      const weights = Object.fromEntries((vrm.expressionManager?.expressions ?? []).map((e) => [e.expressionName, e.weight]));
      return { weights, lookAt: vrm.lookAt ? { yaw: vrm.lookAt.yaw, pitch: vrm.lookAt.pitch } : null };
    },
  };
}
