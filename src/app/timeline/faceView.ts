/**
 * Shows the face at the timeline's time on the figure: evaluates the project's face tracks (the
 * body is already posed by Playback, so gaze targets on the body are where they are drawn) and
 * drives the figure's meshes by morph-target name (the default figure's head mesh `face`, see
 * scene/figure/faceMorphs.ts) and its `eyeLeft` / `eyeRight` objects.
 */
import { MorphFaceDriver } from "../../adapters/three/faceDriver.ts";
import { type FaceEvaluator, type FaceFrame, createFaceEvaluator, createFaceFrame, evaluateFace, missingExpressions, missingExpressionsNotice } from "../../animation/index.ts";
import type { App } from "../app.ts";
import { playableProject } from "./playableProject.ts";
import type { TimelineState } from "./timelineState.ts";

export class FaceView {
  readonly driver: MorphFaceDriver;
  private evaluator: FaceEvaluator;
  private slotVersion = 0;
  readonly frame: FaceFrame = createFaceFrame();
  private readonly viewer = new Float64Array(3);
  /** The notice for expressions the figure lacks (null when it has them all). */
  notice: string | null = null;
  private readonly listeners: (() => void)[] = [];

  constructor(
    private readonly app: App,
    private readonly state: TimelineState,
  ) {
    this.driver = new MorphFaceDriver(app.figureSlot.root);
    this.evaluator = createFaceEvaluator(app.store.model);
    state.subscribe((changed) => {
      if (changed.has("time")) this.show();
    });
    app.store.subscribe((change) => {
      if (!change.temporary) this.show();
    });
    this.show();
  }

  /** The expressions the current figure can show. */
  get available(): string[] {
    return [...this.driver.expressions];
  }

  onShow(listener: () => void): void {
    this.listeners.push(listener);
  }

  show(): void {
    const slot = this.app.figureSlot;
    if (slot.version !== this.slotVersion) {
      // Another body is shown (an avatar opened, or undone): its meshes, eyes and landmarks.
      this.slotVersion = slot.version;
      this.driver.rescan();
      this.evaluator = createFaceEvaluator(this.app.store.model);
    }
    const { project } = playableProject(this.app.store.doc.project);
    const cam = this.app.viewport.camera.position;
    this.viewer[0] = cam.x;
    this.viewer[1] = cam.y;
    this.viewer[2] = cam.z;
    evaluateFace(project.face, this.state.value.time, this.app.store.rig.fk, this.viewer, this.evaluator, this.frame);
    const g = this.frame.gaze;
    this.driver.apply(this.frame.weights, g.active ? g : null);
    // A VRM avatar's face goes through three-vrm (its expressions, its look-at).
    slot.showFace(this.frame.weights, g.active ? g : null);
    const available = slot.avatar?.expressionNames() ?? this.driver.expressions;
    this.notice = missingExpressionsNotice(missingExpressions(project.face, available), slot.avatar ? "The avatar" : "The figure");
    this.app.viewport.requestRender();
    for (const l of this.listeners) l();
  }
}
