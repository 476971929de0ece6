/**
 * The move gizmo on the active arm's IK target: three axis arrows (X red, Y green, Z blue) and
 * three plane squares (XY, YZ, ZX), so a target is placed in depth from a single view. Sized in
 * screen pixels — the group is rescaled before every frame and every pick so one unit is one
 * pixel at the target's depth — so its handles are the same size at any zoom (each at least
 * `GIZMO_HANDLE_PX` across). A handle under the pointer, or being dragged, is drawn highlighted.
 * An arrow nearly along the view direction, or a square seen nearly edge-on, is hidden (it
 * could not be dragged sensibly). Single view and select mode only.
 *
 * The gizmo only draws and picks; `pointerTools.ts` does the drag (an arrow: the target held to
 * that world axis; a square: the target moves in that plane, its third coordinate kept exactly).
 */
import * as THREE from "three";
import type { Side } from "../../core/boneNames.ts";
import type { DocumentStore } from "../state/documentStore.ts";
import type { UiState } from "../state/uiState.ts";
import type { Viewport } from "./viewport.ts";

/** The narrowest extent of any handle's press area on screen, px (the issue asks for ≥ 12). */
export const GIZMO_HANDLE_PX = 14;

export type MoveHandleName = "X" | "Y" | "Z" | "XY" | "YZ" | "ZX";

export interface MoveHandle {
  readonly name: MoveHandleName;
  /** The world axis an arrow holds the target to (0 x, 1 y, 2 z), −1 for a square. */
  readonly axis: -1 | 0 | 1 | 2;
  /** The world axis normal to a square's plane (the coordinate it keeps), −1 for an arrow. */
  readonly normal: -1 | 0 | 1 | 2;
}

export const MOVE_HANDLES: readonly MoveHandle[] = Object.freeze([
  { name: "X", axis: 0, normal: -1 },
  { name: "Y", axis: 1, normal: -1 },
  { name: "Z", axis: 2, normal: -1 },
  { name: "YZ", axis: -1, normal: 0 },
  { name: "ZX", axis: -1, normal: 1 },
  { name: "XY", axis: -1, normal: 2 },
] as const);

// Geometry in pixels (the group's scale turns them into metres at the target's depth).
/** Arrows start outside the target's own 12 px press circle, so the middle stays a free drag. */
const SHAFT_FROM = 16;
const SHAFT_TO = 62;
const HEAD_TO = 78;
const HEAD_RADIUS = 6;
const SHAFT_RADIUS = 1.6;
const PICK_RADIUS = GIZMO_HANDLE_PX / 2;
const SQUARE_AT = 30;
const SQUARE_SIZE = 16;
/** Hidden when the arrow's screen length would be under this fraction of its full length. */
const MIN_ARROW_SIN = 0.3;
/** Hidden when a square is seen at under this cosine to its normal (nearly edge-on). */
const MIN_SQUARE_COS = 0.3;

const AXIS_COLOURS = [0xff5a5a, 0x6ad36a, 0x5a9cff];
const HIGHLIGHT = 0xffe14d;
const UNIT = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];
const Y_AXIS = new THREE.Vector3(0, 1, 0);
const _view = new THREE.Vector3();
const _dir = new THREE.Vector3();
const _hits: THREE.Intersection[] = [];

interface Part {
  readonly handle: MoveHandle;
  readonly root: THREE.Object3D;
  readonly pick: THREE.Mesh;
  readonly materials: THREE.MeshBasicMaterial[];
  readonly colour: number;
  readonly opacity: number;
}

function onTop(colour: number, opacity: number): THREE.MeshBasicMaterial {
  return new THREE.MeshBasicMaterial({ color: colour, depthTest: false, depthWrite: false, transparent: true, opacity, side: THREE.DoubleSide });
}

export class MoveGizmo {
  readonly group = new THREE.Group();
  private readonly parts: Part[] = [];
  private highlighted: MoveHandle | null = null;
  private shown = false;
  /** The arm whose target the gizmo is on. */
  side: Side = "right";

  constructor(
    private readonly viewport: Viewport,
    private readonly store: DocumentStore,
    private readonly ui: UiState,
  ) {
    this.group.name = "move-gizmo";
    this.group.renderOrder = 13;
    for (const h of MOVE_HANDLES) this.parts.push(h.axis >= 0 ? this.arrow(h) : this.square(h));
    viewport.scene.add(this.group);
    viewport.onBeforeRender(() => this.fit());
    ui.subscribe((changed) => {
      if (changed.has("moveGizmo") || changed.has("activeArm") || changed.has("pickMode") || changed.has("layout")) viewport.requestRender();
    });
    this.fit();
  }

  private arrow(h: MoveHandle): Part {
    const colour = AXIS_COLOURS[h.axis];
    const root = new THREE.Group();
    const shaftMat = onTop(colour, 0.9), headMat = onTop(colour, 0.95);
    const shaft = new THREE.Mesh(new THREE.CylinderGeometry(SHAFT_RADIUS, SHAFT_RADIUS, SHAFT_TO - SHAFT_FROM, 8), shaftMat);
    shaft.position.y = (SHAFT_FROM + SHAFT_TO) / 2;
    const head = new THREE.Mesh(new THREE.ConeGeometry(HEAD_RADIUS, HEAD_TO - SHAFT_TO, 16), headMat);
    head.position.y = (SHAFT_TO + HEAD_TO) / 2;
    const pick = new THREE.Mesh(new THREE.CylinderGeometry(PICK_RADIUS, PICK_RADIUS, HEAD_TO - SHAFT_FROM + 2, 10), new THREE.MeshBasicMaterial({ visible: false }));
    pick.position.y = (SHAFT_FROM + HEAD_TO) / 2;
    for (const m of [shaft, head]) {
      m.renderOrder = 13;
      m.raycast = () => {};
    }
    root.add(shaft, head, pick);
    root.quaternion.setFromUnitVectors(Y_AXIS, UNIT[h.axis]); // the arrows are built along +Y
    root.name = `move-${h.name}`;
    this.group.add(root);
    return { handle: h, root, pick, materials: [shaftMat, headMat], colour, opacity: 0.9 };
  }

  private square(h: MoveHandle): Part {
    const colour = AXIS_COLOURS[h.normal];
    const mat = onTop(colour, 0.45);
    const root = new THREE.Group();
    const face = new THREE.Mesh(new THREE.PlaneGeometry(SQUARE_SIZE, SQUARE_SIZE), mat);
    face.renderOrder = 13;
    face.raycast = () => {};
    const pick = new THREE.Mesh(new THREE.PlaneGeometry(SQUARE_SIZE, SQUARE_SIZE), new THREE.MeshBasicMaterial({ visible: false, side: THREE.DoubleSide }));
    root.add(face, pick);
    // A plane geometry lies in its local XY; turn it so it lies in the handle's plane, offset along both in-plane axes.
    const a = (h.normal + 1) % 3, b = (h.normal + 2) % 3;
    if (h.normal === 0) root.quaternion.setFromUnitVectors(UNIT[2], UNIT[0]);
    else if (h.normal === 1) root.quaternion.setFromUnitVectors(UNIT[2], UNIT[1]);
    root.position.set(0, 0, 0).setComponent(a, SQUARE_AT).setComponent(b, SQUARE_AT);
    root.name = `move-${h.name}`;
    this.group.add(root);
    return { handle: h, root, pick, materials: [mat], colour, opacity: 0.45 };
  }

  /** Whether the gizmo is shown (toggle on, single view, select mode). */
  get visible(): boolean {
    const v = this.ui.value;
    return v.moveGizmo && v.layout === "single" && v.pickMode === "select";
  }

  /** Puts the gizmo on the active target and scales it to screen pixels for the main camera. */
  fit(): void {
    const show = this.visible;
    this.group.visible = show;
    this.shown = show;
    if (!show) return;
    this.side = this.ui.value.activeArm;
    const t = this.store.rig.shownTarget[this.side];
    const cam = this.viewport.camera;
    this.group.position.set(t[0], t[1], t[2]);
    cam.getWorldDirection(_view);
    const depth = _dir.subVectors(this.group.position, cam.position).dot(_view);
    const height = Math.max(1, this.viewport.viewHeight);
    const metresPerPx = (2 * Math.max(depth, cam.near) * Math.tan((cam.fov * Math.PI) / 360)) / (height * cam.zoom);
    this.group.scale.setScalar(metresPerPx);
    // From the camera to the target: arrows along it and squares edge-on to it cannot be dragged.
    _dir.normalize();
    for (const p of this.parts) {
      const h = p.handle;
      const c = Math.abs(_dir.dot(UNIT[h.axis >= 0 ? h.axis : h.normal]));
      p.root.visible = h.axis >= 0 ? Math.sqrt(Math.max(0, 1 - c * c)) >= MIN_ARROW_SIN : c >= MIN_SQUARE_COS;
    }
    this.group.updateMatrixWorld(true);
  }

  /** The handle under the viewport's current ray (set it with `viewport.rayAt`), or null. */
  pick(): MoveHandle | null {
    this.fit();
    if (!this.shown) return null;
    let best: MoveHandle | null = null, bestDist = Infinity;
    for (const p of this.parts) {
      if (!p.root.visible) continue;
      _hits.length = 0;
      p.pick.raycast(this.viewport.raycaster, _hits);
      for (const hit of _hits) {
        // A square wins over an arrow where they overlap on screen: it is the smaller target.
        const d = hit.distance - (p.handle.axis < 0 ? 1e3 : 0);
        if (d < bestDist) {
          bestDist = d;
          best = p.handle;
        }
      }
    }
    _hits.length = 0;
    return best;
  }

  /** Draws `handle` highlighted (null: none); asks for a frame when that changes. */
  highlight(handle: MoveHandle | null): void {
    if (handle === this.highlighted) return;
    this.highlighted = handle;
    for (const p of this.parts) {
      const on = p.handle === handle;
      for (const m of p.materials) {
        m.color.setHex(on ? HIGHLIGHT : p.colour);
        m.opacity = on ? 1 : p.opacity;
      }
    }
    this.viewport.requestRender();
  }

  /** Highlights the arrow of a world axis (X / Y / Z held from the keyboard), −1: none. */
  highlightAxis(axis: number): void {
    this.highlight(axis >= 0 ? MOVE_HANDLES[axis] : null);
  }

  get highlightedName(): MoveHandleName | null {
    return this.highlighted?.name ?? null;
  }

  /**
   * For tests: each handle's world centre and whether it is drawn, plus the world size of one
   * screen pixel at the gizmo.
   */
  describe(): { visible: boolean; side: Side; metresPerPx: number; handles: { name: MoveHandleName; visible: boolean; centre: [number, number, number]; tip: [number, number, number] }[] } {
    this.fit();
    const s = this.group.scale.x;
    const o = this.group.position;
    return {
      visible: this.shown,
      side: this.side,
      metresPerPx: s,
      handles: this.parts.map((p) => {
        const h = p.handle;
        const c: [number, number, number] = [o.x, o.y, o.z];
        const tip: [number, number, number] = [o.x, o.y, o.z];
        const axis: number = h.axis;
        if (axis >= 0) {
          c[axis] += ((SHAFT_FROM + HEAD_TO) / 2) * s;
          tip[axis] += HEAD_TO * s;
        } else {
          c[(h.normal + 1) % 3] += SQUARE_AT * s;
          c[(h.normal + 2) % 3] += SQUARE_AT * s;
          tip[0] = c[0];
          tip[1] = c[1];
          tip[2] = c[2];
        }
        return { name: h.name, visible: this.shown && p.root.visible, centre: c, tip };
      }),
    };
  }
}
