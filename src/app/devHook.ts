/**
 * The read-only state hook for development and test builds: `window.__elbowroom`. Every getter
 * returns a fresh copy (plain arrays and objects), so a test can read but never change the app.
 * Documented in docs/app.md; not installed in production builds.
 */
import * as THREE from "three";
import type { Side } from "../core/boneNames.ts";
import type { App } from "./app.ts";
import { createFigureDevHook } from "./figureDevHook.ts";
import { createAvatarDevHook } from "./avatarDevHook.ts";
import { poseToJson } from "./state/poseJson.ts";
import { penetrations } from "../core/collision/penetrations.ts";
import { type AnimatorViews, animatorViewsSnapshot } from "./timeline/animatorViews.ts";

type V3 = [number, number, number];
const v3 = (a: ArrayLike<number>): V3 => [a[0], a[1], a[2]];

export function createDevHook(app: App, extra: { views?: AnimatorViews } = {}) {
  const { store, viewport, pointer, ui } = app;
  const rig = store.rig;
  // Marks the end of the before-render work (panel sync) inside a frame, for `timeFrameParts`.
  let beforeRenderEnd = 0;
  viewport.onBeforeRender(() => void (beforeRenderEnd = performance.now()));
  const perSide = <T>(f: (s: Side) => T): Record<Side, T> => ({ left: f("left"), right: f("right") });
  return {
    version: 1,
    /** DOF list: accessible slider names are `${joint} ${dof}`; ranges in degrees. */
    dofs: () => store.model.joints.flatMap((j) => j.dofs.map((d) => ({ joint: j.name, dof: d.name, min: (d.min * 180) / Math.PI, max: (d.max * 180) / Math.PI }))),
    pose: () => poseToJson(store.model, store.doc.pose),
    /** Angles in radians in `Pose.angles` order (exact, for comparisons). */
    angles: () => Array.from(store.doc.pose.angles),
    joints: () => Object.fromEntries(store.model.joints.map((j) => [j.name, v3(rig.fk.worldPosition[j.index])])),
    landmarks: () => Object.fromEntries(store.model.landmarks.map((l) => [l.name, v3(rig.fk.landmarkPosition[l.index])])),
    articulators: () => perSide((s) => v3(rig.articulatorPosition[s])),
    /** The penetration report of the pose as shown (`penetrations`, depth in mm). */
    penetrations: () => penetrations(store.model, store.doc.pose, rig.fk),
    /** The collision body drawn (toolbar "Collision body"): shown, and the capsules in the scene. */
    collisionView: () => ({ shown: app.collisionView.shown, capsules: app.collisionView.capsuleNames, inScene: app.collisionView.group.parent === viewport.scene }),
    settings: () => structuredClone(store.doc.arms),
    /** The articulator each arm uses: joint name and offset in that joint's frame. */
    articulatorRefs: () => perSide((s) => ({ joint: store.model.joints[rig.ik[s].articulator.joint].name, offset: v3(rig.ik[s].articulator.offset), landmark: rig.ik[s].articulator.landmark ?? null })),
    ik: () =>
      perSide((s) => {
        const ik = rig.ik[s];
        return {
          target: v3(ik.target),
          shownTarget: v3(rig.shownTarget[s]),
          status: rig.reach[s].status,
          distance: rig.reach[s].distance,
          elevation: ik.elevation,
          elbow: ik.elbow,
          wrist: v3(ik.wrist),
          phiS: ik.phiS,
          thetaS: ik.thetaS,
          phiA: ik.phiA,
          thetaA: ik.thetaA,
          mode: ik.mode,
        };
      }),
    /** Page pixel of a world point in view 0 (main, or split Front) or 1 (split Side). */
    project: (world: V3, view = 0) => viewport.project(new THREE.Vector3(...world), view),
    /** The picking ray through a page pixel. */
    ray: (x: number, y: number) => {
      viewport.refreshRect();
      viewport.rayAt(x, y);
      const r = viewport.raycaster.ray;
      return { origin: [r.origin.x, r.origin.y, r.origin.z] as V3, direction: [r.direction.x, r.direction.y, r.direction.z] as V3 };
    },
    /**
     * What a press at a page pixel would hit: a handle ("right target", "left elbow" …) if one is
     * there — handles take the press first — and the figure's joint and surface point, or nulls.
     */
    /** The rotate gizmo's rings drawn at the last frame ([] when hidden). */
    gizmoRings: () => app.gizmo.drawnRings,
    hitAt: (x: number, y: number) => {
      viewport.refreshRect();
      const tag = app.pointer.handleAt(x, y);
      viewport.rayAt(x, y);
      const hit = viewport.raycaster.intersectObjects(app.figureSlot.pickables, false)[0];
      return {
        handle: tag ? (app.pointer.picked ? `${tag.side} move ${app.pointer.picked.name}` : `${tag.side} ${tag.handle}`) : null,
        joint: hit ? store.model.joints[hit.object.userData.joint as number].name : null,
        point: hit ? (hit.point.toArray() as V3) : null,
      };
    },
    /** The move gizmo: shown or not, its arm, each handle's world centre (and an arrow's tip), the highlighted handle. */
    moveGizmo: () => ({ ...app.pointer.moveGizmo!.describe(), highlighted: app.pointer.moveGizmo!.highlightedName }),
    /** The main camera: position, orbit target, view direction. */
    camera: () => {
      const c = viewport.camera;
      return { position: c.position.toArray() as V3, target: viewport.controls.target.toArray() as V3, direction: c.getWorldDirection(new THREE.Vector3()).toArray() as V3 };
    },
    /** The plane of the last target/elbow drag and its grab offset. */
    lastDrag: () => ({
      side: pointer.lastDrag.side,
      kind: pointer.lastDrag.kind,
      planePoint: pointer.lastDrag.planePoint.toArray() as V3,
      planeNormal: pointer.lastDrag.planeNormal.toArray() as V3,
      grabOffset: pointer.lastDrag.grabOffset.toArray() as V3,
    }),
    ui: () => ({ ...ui.value }),
    history: () => ({ canUndo: store.canUndo, canRedo: store.canRedo, undoLabel: store.undoLabel ?? null, redoLabel: store.redoLabel ?? null }),
    /** Frames drawn so far: stays put while the app is idle (render on demand). */
    frames: () => viewport.frames,
    /** A timed synchronous draw, ms (benchmark and pixel tests). */
    timeRender: () => {
      const t0 = performance.now();
      viewport.renderNow();
      return performance.now() - t0;
    },
    /** Times one whole frame as the next animation frame would run it (panel sync + draw), ms. */
    timeFrame: () => {
      const t0 = performance.now();
      viewport.drawFrame();
      return performance.now() - t0;
    },
    /**
     * One whole frame in parts, ms: the before-render work (panel sync), the draw calls, then the
     * style recalculation and layout the panels' DOM writes cost (forced at once by a layout read).
     */
    timeFrameParts: () => {
      const t0 = performance.now();
      viewport.drawFrame();
      const t1 = performance.now();
      void document.body.getBoundingClientRect();
      const t2 = performance.now();
      return { panels: beforeRenderEnd - t0, draw: t1 - beforeRenderEnd, styleLayout: t2 - t1 };
    },
    /** The default figure: face morphs, gaze, camera, landmark-to-surface distances (figureDevHook.ts). */
    figure: createFigureDevHook(app),
    /** The avatar shown (avatarDevHook.ts): which file, and where its own bones are. */
    avatar: createAvatarDevHook(app),
    /** Onion skins (offsets, times shown, re-pose count) and motion trails (samples, key markers), or null. */
    animatorViews: () => (extra.views ? animatorViewsSnapshot(extra.views) : null),
  };
}

export type DevHook = ReturnType<typeof createDevHook>;

declare global {
  interface Window {
    __elbowroom?: DevHook;
  }
}
