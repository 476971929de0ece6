/**
 * The viewport: renderer, scene, cameras and render-on-demand. Nothing draws unless something
 * asked for a frame (`requestRender`), so an idle app uses no CPU. One orbit camera, or the
 * split Front + Side view (two fixed cameras side by side, for matching reference footage).
 */
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import type { CameraPreset, ViewLayout } from "../state/uiState.ts";
import { type CameraPlacement, cameraPresets } from "./cameraPresets.ts";
import { createStage } from "./stage.ts";

const FOV = 32;
const _ndc = new THREE.Vector2();
const _v = new THREE.Vector3();

export class Viewport {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(FOV, 1, 0.05, 50);
  readonly splitCameras: readonly [THREE.PerspectiveCamera, THREE.PerspectiveCamera];
  readonly controls: OrbitControls;
  readonly raycaster = new THREE.Raycaster();
  private layout: ViewLayout = "single";
  private frameRequested = false;
  private readonly beforeRender: (() => void)[] = [];
  /**
   * The canvas's page rectangle [left, top, width, height], refreshed on resize and on every press;
   * a drag reads it per move, and plain numbers keep that read allocation-free.
   */
  private readonly rect = new Float64Array(4);
  /** Frames drawn so far (the dev hook reads it to show rendering is on demand). */
  frames = 0;

  constructor(readonly container: HTMLElement) {
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    this.renderer.domElement.className = "viewport-canvas";
    container.appendChild(this.renderer.domElement);
    createStage(this.scene);
    const front = new THREE.PerspectiveCamera(FOV, 1, 0.05, 50);
    const side = new THREE.PerspectiveCamera(FOV, 1, 0.05, 50);
    this.place(front, "front");
    this.place(side, "side");
    this.splitCameras = [front, side];
    this.place(this.camera, "perspective");
    this.refreshRect();
    this.renderer.domElement.addEventListener("pointerdown", () => this.refreshRect(), { capture: true });
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.zoomToCursor = true; // zoom into the hand under the cursor, not the torso
    this.controls.target.set(...cameraPresets.perspective.target);
    this.controls.update();
    this.controls.addEventListener("change", () => this.requestRender());
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  /** Runs before every frame (panels sync there, off the pointer-move path). */
  onBeforeRender(fn: () => void): void {
    this.beforeRender.push(fn);
  }

  requestRender(): void {
    if (this.frameRequested) return;
    this.frameRequested = true;
    requestAnimationFrame(this.frame);
  }

  /** Where a preset puts the camera now, if not its fixed placement (close-ups follow the figure). */
  placementFor: (preset: CameraPreset) => CameraPlacement | null = () => null;

  setPreset(preset: CameraPreset): void {
    this.place(this.camera, preset);
    const t = (this.placementFor(preset) ?? cameraPresets[preset]).target;
    this.controls.target.set(t[0], t[1], t[2]);
    this.controls.update();
    this.requestRender();
  }

  setLayout(layout: ViewLayout): void {
    this.layout = layout;
    this.controls.enabled = layout === "single";
    this.resize();
  }

  /** The canvas's height in page pixels, as of the last refresh (no layout read). */
  get viewHeight(): number {
    return this.rect[3];
  }

  get currentLayout(): ViewLayout {
    return this.layout;
  }

  refreshRect(): void {
    const r = this.renderer.domElement.getBoundingClientRect();
    this.rect[0] = r.left;
    this.rect[1] = r.top;
    this.rect[2] = r.width;
    this.rect[3] = r.height;
  }

  /** The camera under a page point and its normalised device coordinates (into `ndc`). */
  cameraAt(clientX: number, clientY: number, ndc: THREE.Vector2): THREE.PerspectiveCamera {
    const left = this.rect[0], top = this.rect[1], width = this.rect[2], height = this.rect[3];
    if (this.layout === "single") {
      ndc.set(((clientX - left) / width) * 2 - 1, -((clientY - top) / height) * 2 + 1);
      return this.camera;
    }
    const half = width / 2;
    const right = clientX - left >= half;
    const x0 = right ? left + half : left;
    ndc.set(((clientX - x0) / half) * 2 - 1, -((clientY - top) / height) * 2 + 1);
    return right ? this.splitCameras[1] : this.splitCameras[0];
  }

  /** The view under a page x: 0 (the main view, or the split view's Front half) or 1 (its Side half). */
  viewAt(clientX: number): number {
    return this.layout === "split" && clientX - this.rect[0] >= this.rect[2] / 2 ? 1 : 0;
  }

  /** Sets `this.raycaster` from a page point; returns the camera used. */
  rayAt(clientX: number, clientY: number): THREE.PerspectiveCamera {
    const cam = this.cameraAt(clientX, clientY, _ndc);
    this.raycaster.setFromCamera(_ndc, cam);
    return cam;
  }

  /** Page coordinates of a world point in view `view` (0: main or split front, 1: split side). */
  project(world: THREE.Vector3, view = 0): { x: number; y: number } {
    this.refreshRect();
    const left = this.rect[0], top = this.rect[1], width = this.rect[2], height = this.rect[3];
    const cam = this.layout === "single" ? this.camera : this.splitCameras[view];
    _v.copy(world).project(cam);
    if (this.layout === "single") return { x: left + ((_v.x + 1) / 2) * width, y: top + ((1 - _v.y) / 2) * height };
    const half = width / 2;
    return { x: left + view * half + ((_v.x + 1) / 2) * half, y: top + ((1 - _v.y) / 2) * height };
  }

  private place(cam: THREE.PerspectiveCamera, preset: CameraPreset): void {
    const p = this.placementFor(preset) ?? cameraPresets[preset];
    cam.position.set(p.position[0], p.position[1], p.position[2]);
    cam.up.set(0, 1, 0);
    if (preset === "top") cam.up.set(0, 0, -1);
    cam.lookAt(p.target[0], p.target[1], p.target[2]);
    cam.updateMatrixWorld();
  }

  private resize(): void {
    const w = Math.max(1, this.container.clientWidth), h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = `${w}px`;
    this.renderer.domElement.style.height = `${h}px`;
    this.refreshRect();
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    for (const c of this.splitCameras) {
      c.aspect = w / 2 / h;
      c.updateProjectionMatrix();
    }
    this.requestRender();
  }

  private readonly frame = (): void => {
    this.frameRequested = false;
    this.drawFrame();
  };

  /** One whole frame: the before-render work (panel sync) and the draw. */
  drawFrame(): void {
    for (const fn of this.beforeRender) fn();
    this.renderNow();
  }

  /** Draws at once (the benchmark times this apart from the pointer-move work). */
  renderNow(): void {
    this.frames++;
    const r = this.renderer;
    const size = r.getSize(_ndc);
    if (this.layout === "single") {
      r.setScissorTest(false);
      r.setViewport(0, 0, size.x, size.y);
      r.render(this.scene, this.camera);
      return;
    }
    r.setScissorTest(true);
    const half = Math.floor(size.x / 2);
    for (let i = 0; i < 2; i++) {
      r.setViewport(i * half, 0, half, size.y);
      r.setScissor(i * half, 0, half, size.y);
      r.render(this.scene, this.splitCameras[i]);
    }
    r.setScissorTest(false);
  }
}
