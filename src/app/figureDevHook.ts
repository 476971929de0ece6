/**
 * The default figure's part of the dev/test hook (`window.__elbowroom.figure`): face morph
 * targets, gaze, the camera, and how far each landmark lies from the drawn surface. Changes only
 * the view (nothing in the document, nothing undone); for tests and tooling.
 */
import * as THREE from "three";
import type { App } from "./app.ts";
import { distanceToSurface } from "./scene/figure/surfaceDistance.ts";

type V3 = [number, number, number];

export function createFigureDevHook(app: App) {
  const { figure, viewport, model } = app;
  return {
    /** Names of the face mesh's morph targets, in index order. */
    morphs: () => Object.entries(figure.face.morphTargetDictionary ?? {}).sort((a, b) => a[1] - b[1]).map(([n]) => n),
    setMorph: (name: string, weight: number) => {
      const ok = figure.setMorph(name, weight);
      viewport.requestRender();
      return ok;
    },
    clearMorphs: () => {
      figure.face.morphTargetInfluences?.fill(0);
      viewport.requestRender();
    },
    setGaze: (yaw: number, pitch: number) => {
      figure.setGaze(yaw, pitch);
      viewport.requestRender();
    },
    /** Puts the single-view camera at `position` looking at `target` (orbiting continues from there). */
    setCamera: (position: V3, target: V3) => {
      viewport.camera.position.set(...position);
      viewport.controls.target.set(...target);
      viewport.camera.lookAt(...target);
      viewport.controls.update();
      viewport.requestRender();
    },
    /** Each landmark's distance (metres) to the nearest point of the drawn, posed surface. */
    landmarkSurfaceDistances: () => {
      figure.root.updateMatrixWorld(true);
      const cache = new Map();
      const fk = app.store.rig.fk;
      return Object.fromEntries(
        model.landmarks.map((l) => {
          const p = fk.landmarkPosition[l.index];
          return [l.name, distanceToSurface(figure.pickables, new THREE.Vector3(p[0], p[1], p[2]), cache)];
        }),
      );
    },
  };
}
