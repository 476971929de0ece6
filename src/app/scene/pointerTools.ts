/**
 * Pointer interaction in the viewport: dragging an IK target (on the plane through it facing the
 * camera) or an elbow handle (around the shoulder–target axis), and clicks on the body that select
 * a joint, set the articulator or snap a target. A drag is one temporary transaction: committed on
 * release, discarded on Escape. The move path allocates nothing.
 *
 * The move gizmo's handles (`moveGizmo.ts`) start a target drag held to a world axis (an arrow)
 * or to a world plane (a square: the third coordinate is kept exactly). `grab` starts the same
 * drag from the keyboard (G): it follows the pointer without a button held, a click or Enter
 * confirms, Esc or a right-click cancels.
 */
import * as THREE from "three";
import { isInHand } from "../../core/bodyModel.ts";
import type { Side } from "../../core/boneNames.ts";
import { vec3 } from "../../core/math/vec3.ts";
import type { DocumentStore, Transaction } from "../state/documentStore.ts";
import { bindTarget, setArticulator, setElevation, setTarget } from "../state/ikEdits.ts";
import type { UiState } from "../state/uiState.ts";
import type { Figure } from "./figure.ts";
import type { HandleTag, IkHandles } from "./ikHandles.ts";
import type { MoveGizmo, MoveHandle } from "./moveGizmo.ts";
import type { Viewport } from "./viewport.ts";

const _hit = new THREE.Vector3();
const _w = new THREE.Vector3();

/** A target handle takes a press within this many pixels of its centre, however far the camera is. */
export const HANDLE_PICK_PX = 12;
const SIDES: readonly Side[] = ["right", "left"];
const RIGHT_TARGET: HandleTag = Object.freeze({ handle: "target", side: "right" });
const LEFT_TARGET: HandleTag = Object.freeze({ handle: "target", side: "left" });
const _u = new THREE.Vector3();
const _r = new THREE.Vector3();
const _c = new THREE.Vector3();
const _cross = new THREE.Vector3();
const _inv = new THREE.Quaternion();

/** The plane and grab offset of the current (or last) target drag — the dev hook reports it. */
export interface DragInfo {
  side: Side;
  kind: "target" | "elbow";
  planePoint: THREE.Vector3;
  planeNormal: THREE.Vector3;
  /** target − (cursor ray ∩ plane) at press time, so the handle does not jump to the cursor. */
  grabOffset: THREE.Vector3;
}

export class PointerTools {
  /** Set once a drag has started; kept after release for inspection. */
  readonly lastDrag: DragInfo = {
    side: "right",
    kind: "target",
    planePoint: new THREE.Vector3(),
    planeNormal: new THREE.Vector3(),
    grabOffset: new THREE.Vector3(),
  };
  private readonly plane = new THREE.Plane();
  private tx: Transaction | null = null;
  private pointerId = -1;
  private readonly targetPayload = { side: "right" as Side, target: vec3() };
  private readonly elevationPayload = { side: "right" as Side, elevation: 0 };
  private elbowStart = 0;
  /** The axis a target drag is held to (0 x, 1 y, 2 z) or −1 (the view plane). */
  private axis = -1;
  private readonly dragStart = new THREE.Vector3();
  private readonly pressRay = new THREE.Ray();
  private axisStart = 0;
  private lastX = 0;
  private lastY = 0;
  private readonly elbowRadial0 = new THREE.Vector3();
  /** While any of these says true (e.g. the pointer is over the rotate gizmo), presses are left to others. */
  readonly blockers: (() => boolean)[] = [];
  /** The move gizmo whose handles this drags (set by the app). */
  moveGizmo: MoveGizmo | null = null;
  /** The gizmo handle the last `handleAt` found (null: the target itself, an elbow, nothing). */
  picked: MoveHandle | null = null;
  /** The world axis normal to the plane a gizmo square drag keeps (−1: none). */
  private planeAxis = -1;
  /** A keyboard move (G): follows the pointer with no button held. */
  private modal = false;
  private hoverX = Number.NaN;
  private hoverY = Number.NaN;

  constructor(
    private readonly viewport: Viewport,
    private readonly figure: Pick<Figure, "pickables">,
    private readonly handles: IkHandles,
    private readonly store: DocumentStore,
    private readonly ui: UiState,
  ) {
    const el = viewport.renderer.domElement;
    // Registered before OrbitControls sees the event, so a handle press does not orbit.
    el.addEventListener("pointerdown", this.onDown, { capture: true });
    el.addEventListener("pointermove", this.onMove);
    el.addEventListener("pointerup", this.onUp);
    el.addEventListener("pointercancel", this.onCancel);
    // A right-click cancels a keyboard move; the canvas has no context menu of its own to offer.
    el.addEventListener("contextmenu", (e) => e.preventDefault());
  }

  get dragging(): boolean {
    return this.tx !== null;
  }

  /** Escape: drop the drag and restore the pose it started from. */
  cancelDrag(): boolean {
    if (!this.tx) return false;
    this.tx.discard();
    this.end();
    return true;
  }

  private readonly onDown = (e: PointerEvent): void => {
    if (this.modal) {
      // A keyboard move: a click confirms it, a right-click cancels it; neither orbits or picks.
      e.stopPropagation();
      e.preventDefault();
      if (e.button === 0) this.confirmDrag();
      else if (e.button === 2) this.cancelDrag();
      return;
    }
    if (e.button !== 0 || this.tx) return;
    for (const b of this.blockers) if (b()) return;
    const tag = this.handleAt(e.clientX, e.clientY);
    const cam = this.viewport.rayAt(e.clientX, e.clientY);
    if (tag) {
      e.stopPropagation();
      this.startDrag(e.clientX, e.clientY, e.pointerId, tag, cam);
      return;
    }
    const ray = this.viewport.raycaster;
    const hits = ray.intersectObjects(this.figure.pickables, false);
    if (hits.length === 0) return;
    const joint = hits[0].object.userData.joint as number;
    this.click(joint, hits[0].point);
  };

  /**
   * The handle a press at a page point grabs: the nearest target within `HANDLE_PICK_PX` on
   * screen, else an elbow ring under the ray. Sets the viewport's ray.
   */
  handleAt(clientX: number, clientY: number): HandleTag | null {
    this.viewport.refreshRect();
    const view = this.viewport.viewAt(clientX);
    let best: HandleTag | null = null;
    let bestDist = HANDLE_PICK_PX;
    this.picked = null;
    for (const side of SIDES) {
      const t = this.store.rig.shownTarget[side];
      const p = this.viewport.project(_w.set(t[0], t[1], t[2]), view);
      const d = Math.hypot(p.x - clientX, p.y - clientY);
      if (d <= bestDist) {
        bestDist = d;
        best = side === "left" ? LEFT_TARGET : RIGHT_TARGET;
      }
    }
    // The gizmo's own target first, then its handles (drawn over everything), then the other target.
    const gizmo = this.moveGizmo && this.moveGizmo.visible && view === 0 ? this.moveGizmo : null;
    if (best && (!gizmo || best.side === gizmo.side)) return best;
    this.viewport.rayAt(clientX, clientY);
    const move = gizmo ? gizmo.pick() : null;
    if (move) {
      this.picked = move;
      return gizmo!.side === "left" ? LEFT_TARGET : RIGHT_TARGET;
    }
    if (best) return best;
    const hit = this.viewport.raycaster.intersectObjects(this.handles.pickables, false)[0];
    return hit ? (hit.object.userData as HandleTag) : null;
  }

  private click(joint: number, point: THREE.Vector3): void {
    const { model, rig } = this.store;
    const mode = this.ui.value.pickMode;
    // A click in a pick mode picks a point; it does not also select the joint under it.
    if (mode === "select") {
      this.ui.update({ selectedJoint: joint });
      return;
    }
    const q = rig.fk.worldRotation[joint], p = rig.fk.worldPosition[joint];
    _inv.set(q[0], q[1], q[2], q[3]).invert();
    const local = _r.set(point.x - p[0], point.y - p[1], point.z - p[2]).applyQuaternion(_inv);
    const offset: [number, number, number] = [local.x, local.y, local.z];
    const name = model.joints[joint].name;
    try {
      if (mode === "articulator") {
        const side: Side | null = isInHand(model, "left", joint) ? "left" : isInHand(model, "right", joint) ? "right" : null;
        if (!side) return;
        this.store.apply(setArticulator, { side, articulator: { kind: "point", joint: name, offset } });
        this.ui.update({ activeArm: side, pickMode: "select" });
      } else {
        const side = this.ui.value.activeArm;
        this.store.apply(bindTarget, { side, binding: { kind: "bodyPoint", joint: name, offset } });
        this.ui.update({ pickMode: "select" });
      }
    } catch (err) {
      this.viewport.container.dispatchEvent(new CustomEvent("app-error", { detail: (err as Error).message, bubbles: true }));
    }
  }

  private startDrag(clientX: number, clientY: number, pointerId: number, tag: HandleTag, cam: THREE.Camera): void {
    this.viewport.controls.enabled = false;
    if (pointerId >= 0) this.viewport.renderer.domElement.setPointerCapture(pointerId);
    this.pointerId = pointerId;
    const move = tag.handle === "target" ? this.picked : null;
    const rig = this.store.rig;
    const info = this.lastDrag;
    info.side = tag.side;
    info.kind = tag.handle;
    cam.getWorldDirection(info.planeNormal);
    const t = rig.shownTarget[tag.side];
    if (tag.handle === "target") info.planePoint.set(t[0], t[1], t[2]);
    else {
      const el = rig.fk.worldPosition[rig.chains[tag.side].elbow];
      info.planePoint.set(el[0], el[1], el[2]);
    }
    // A gizmo square: the drag plane is that world plane through the target.
    if (move && move.normal >= 0) info.planeNormal.set(0, 0, 0).setComponent(move.normal, 1);
    this.plane.setFromNormalAndCoplanarPoint(info.planeNormal, info.planePoint);
    if (!this.viewport.raycaster.ray.intersectPlane(this.plane, _hit)) _hit.copy(info.planePoint);
    info.grabOffset.subVectors(info.planePoint, _hit);
    if (tag.handle === "elbow") {
      this.elbowStart = rig.ik[tag.side].elevation;
      this.radial(tag.side, info.planePoint, this.elbowRadial0);
    }
    this.dragStart.set(t[0], t[1], t[2]);
    this.pressRay.copy(this.viewport.raycaster.ray);
    this.axis = -1;
    this.planeAxis = move ? move.normal : -1;
    if (move && move.axis >= 0) {
      this.axis = move.axis;
      this.axisStart = this.alongAxis(this.pressRay) ?? 0;
    }
    this.moveGizmo?.highlight(move);
    this.lastX = clientX;
    this.lastY = clientY;
    this.ui.update({ activeArm: tag.side });
    this.tx = this.store.begin(tag.handle === "target" ? setTarget.label : setElevation.label);
  }

  /** The axis the current target drag is held to (−1: none). */
  get constraint(): number {
    return this.axis;
  }

  /**
   * X / Y / Z during a target drag: hold the target to that world axis through where it was
   * picked up (again: free in the view plane), so depth is placed in any one view. Only that
   * coordinate changes. Returns false when no target drag is in progress.
   */
  constrain(axis: 0 | 1 | 2): boolean {
    if (!this.tx || this.lastDrag.kind !== "target") return false;
    this.axis = this.axis === axis ? -1 : axis;
    if (this.axis >= 0) this.axisStart = this.alongAxis(this.pressRay) ?? 0;
    this.moveGizmo?.highlightAxis(this.axis);
    this.dragTo(this.lastX, this.lastY);
    return true;
  }

  /** The parameter along the constraint axis (through the drag start) of the point nearest `ray`; null if they are parallel. */
  private alongAxis(ray: THREE.Ray): number | null {
    _u.set(0, 0, 0).setComponent(this.axis, 1);
    const b = _u.dot(ray.direction);
    const denom = 1 - b * b;
    if (denom < 1e-6) return null;
    _c.subVectors(this.dragStart, ray.origin);
    return (b * ray.direction.dot(_c) - _u.dot(_c)) / denom;
  }

  /** The component of `point − axis` perpendicular to the shoulder–target axis (into `out`). */
  private radial(side: Side, point: THREE.Vector3, out: THREE.Vector3): THREE.Vector3 {
    const rig = this.store.rig;
    const s = rig.fk.worldPosition[rig.chains[side].shoulder];
    const t = rig.shownTarget[side];
    _u.set(t[0] - s[0], t[1] - s[1], t[2] - s[2]).normalize();
    _c.set(point.x - s[0], point.y - s[1], point.z - s[2]);
    return out.copy(_c).addScaledVector(_u, -_c.dot(_u));
  }

  /**
   * G: move the active arm's target with the pointer, no button held, from where the pointer is
   * (or the target's own place on screen when the pointer has not been over the view). X / Y / Z
   * hold it to an axis; a click or Enter confirms, Esc or a right-click cancels.
   */
  grab(side: Side): boolean {
    if (this.tx || this.store.inTransaction || this.viewport.currentLayout !== "single") return false;
    this.viewport.refreshRect();
    const t = this.store.rig.shownTarget[side];
    let x = this.hoverX, y = this.hoverY;
    if (!Number.isFinite(x) || !Number.isFinite(y)) ({ x, y } = this.viewport.project(_w.set(t[0], t[1], t[2])));
    this.picked = null;
    const cam = this.viewport.rayAt(x, y);
    this.startDrag(x, y, -1, side === "left" ? LEFT_TARGET : RIGHT_TARGET, cam);
    this.modal = true;
    this.viewport.renderer.domElement.ownerDocument.addEventListener("pointermove", this.onModalMove);
    return true;
  }

  /** Enter or a click during a keyboard move: keep it (one undo step). */
  confirmDrag(): boolean {
    if (!this.tx) return false;
    this.tx.commit();
    this.end();
    return true;
  }

  private readonly onModalMove = (e: PointerEvent): void => {
    if (this.modal) this.dragTo(e.clientX, e.clientY);
  };

  private readonly onMove = (e: PointerEvent): void => {
    // Read once: each read of a fractional clientX from the event is a new heap number.
    const x = e.clientX, y = e.clientY;
    this.hoverX = x;
    this.hoverY = y;
    if (this.modal) return; // the document's listener moves it
    if (!this.tx) {
      if (e.buttons === 0) this.hover(e);
      return;
    }
    if (e.pointerId !== this.pointerId) return;
    this.dragTo(x, y);
  };

  private dragTo(clientX: number, clientY: number): void {
    if (!this.tx) return;
    this.lastX = clientX;
    this.lastY = clientY;
    this.viewport.rayAt(clientX, clientY);
    const info = this.lastDrag;
    if (info.kind === "target" && this.axis >= 0) {
      const along = this.alongAxis(this.viewport.raycaster.ray);
      if (along === null) return;
      const p = this.targetPayload;
      p.side = info.side;
      p.target[0] = this.dragStart.x;
      p.target[1] = this.dragStart.y;
      p.target[2] = this.dragStart.z;
      p.target[this.axis] += along - this.axisStart;
      this.tx.apply(setTarget, p);
      return;
    }
    if (!this.viewport.raycaster.ray.intersectPlane(this.plane, _hit)) return;
    if (info.kind === "target") {
      _hit.add(info.grabOffset);
      const p = this.targetPayload;
      p.side = info.side;
      p.target[0] = _hit.x;
      p.target[1] = _hit.y;
      p.target[2] = _hit.z;
      // A gizmo square keeps its normal's coordinate exactly (the intersection is only close).
      if (this.planeAxis >= 0) p.target[this.planeAxis] = this.dragStart.getComponent(this.planeAxis);
      this.tx.apply(setTarget, p);
    } else {
      _hit.add(info.grabOffset);
      const r1 = this.radial(info.side, _hit, _r);
      const r0 = this.elbowRadial0;
      if (r1.lengthSq() < 1e-10 || r0.lengthSq() < 1e-10) return;
      const angle = Math.atan2(_cross.crossVectors(r0, r1).dot(_u), r0.dot(r1));
      // The elevation turns the right elbow clockwise about the shoulder→target axis, the left one anticlockwise.
      const p = this.elevationPayload;
      p.side = info.side;
      p.elevation = this.elbowStart + (info.side === "right" ? -angle : angle);
      this.tx.apply(setElevation, p);
    }
  }

  /** The cursor tells what a press would do: grab a handle, or pick on the body. */
  private hover(e: PointerEvent): void {
    const handle = this.handleAt(e.clientX, e.clientY) !== null;
    this.moveGizmo?.highlight(this.picked);
    this.viewport.rayAt(e.clientX, e.clientY);
    const ray = this.viewport.raycaster;
    let cursor = "";
    if (handle) cursor = "grab";
    else if (this.ui.value.pickMode !== "select") cursor = "crosshair";
    else if (ray.intersectObjects(this.figure.pickables, false).length > 0) cursor = "pointer";
    const style = this.viewport.renderer.domElement.style;
    if (style.cursor !== cursor) style.cursor = cursor;
  }

  private readonly onUp = (e: PointerEvent): void => {
    if (!this.tx || e.pointerId !== this.pointerId) return;
    this.tx.commit();
    this.end();
  };

  private readonly onCancel = (): void => {
    this.cancelDrag();
  };

  private end(): void {
    const el = this.viewport.renderer.domElement;
    if (this.pointerId >= 0 && el.hasPointerCapture(this.pointerId)) el.releasePointerCapture(this.pointerId);
    this.pointerId = -1;
    this.tx = null;
    if (this.modal) el.ownerDocument.removeEventListener("pointermove", this.onModalMove);
    this.modal = false;
    this.planeAxis = -1;
    this.moveGizmo?.highlight(null);
    this.viewport.controls.enabled = this.viewport.currentLayout === "single";
  }
}
