/**
 * The body in the viewport, swappable: the default figure (built for the model shown — the
 * default proportions, or an avatar's recorded proportions when its file is not open) or an
 * avatar's own skinned mesh. Picking, the selection tint, the face and the pose all go through
 * here, so they follow whichever body is shown. Figures are kept once built (undo and redo of an
 * avatar open swap back without rebuilding).
 */
import * as THREE from "three";
import type { BodyModel } from "../../core/bodyModel.ts";
import type { FkData } from "../../core/forwardKinematics.ts";
import type { Pose } from "../../core/pose.ts";
import type { GazeFrame } from "../../animation/index.ts";
import type { ShownBody } from "../state/avatarSession.ts";
import { AvatarFigure, type ShownFigure } from "./avatarFigure.ts";
import { Figure, type FigureMaterials } from "./figure.ts";

export class FigureSlot {
  /** Stable parent of whatever body is shown (the scene holds this; face drivers scan it). */
  readonly root = new THREE.Group();
  private shownFigure: ShownFigure;
  private readonly figures = new Map<BodyModel, Figure>();
  private readonly avatars = new Map<string, AvatarFigure>();
  private selected = -1;
  /** Bumped at every swap (listeners compare it). */
  version = 0;

  constructor(
    initial: Figure,
    initialModel: BodyModel,
    private readonly materials: FigureMaterials,
  ) {
    this.root.name = "figure-slot";
    this.figures.set(initialModel, initial);
    this.shownFigure = initial;
    this.root.add(initial.root);
  }

  get shown(): ShownFigure {
    return this.shownFigure;
  }

  /** The avatar shown, or null when it is a default figure. */
  get avatar(): AvatarFigure | null {
    return this.shownFigure instanceof AvatarFigure ? this.shownFigure : null;
  }

  /** The meshes picking tests (the shown body's). */
  get pickables(): THREE.Mesh[] {
    return this.shownFigure.pickables;
  }

  /** Shows `body` (no-op when it is shown already); true if the body changed. */
  follow(body: ShownBody): boolean {
    const next = body.file ? this.avatarFigure(body) : this.defaultFigure(body.model);
    if (next === this.shownFigure) return false;
    this.shownFigure.setSelected(-1);
    this.root.remove(this.shownFigure.root);
    this.shownFigure = next;
    this.root.add(next.root);
    next.setSelected(this.selected);
    this.version++;
    return true;
  }

  update(fk: FkData, pose: Pose): void {
    this.shownFigure.update(fk, pose);
  }

  setSelected(joint: number): void {
    this.selected = joint;
    this.shownFigure.setSelected(joint);
  }

  /** A face sample on a VRM avatar; the names it lacks, or null when the morph driver does the face. */
  showFace(weights: Readonly<Record<string, number>>, gaze: GazeFrame | null): string[] | null {
    return this.avatar?.showFace(weights, gaze) ?? null;
  }

  private defaultFigure(model: BodyModel): Figure {
    let f = this.figures.get(model);
    if (!f) {
      f = new Figure(model, this.materials);
      this.figures.set(model, f);
    }
    return f;
  }

  private avatarFigure(body: ShownBody): AvatarFigure {
    const file = body.file!;
    let a = this.avatars.get(file.sha256);
    if (!a) {
      a = new AvatarFigure(file);
      this.avatars.set(file.sha256, a);
    }
    return a;
  }
}
