/**
 * Everything derived from the document that the app reads: world placement of every joint and
 * landmark, and each arm's IK parameters recovered from the pose. `settle` is what runs after
 * every edit: it re-solves arms whose targets are bound to the body, then recovers both arms, so
 * the next IK edit starts exactly from what is on screen. Allocation-free once articulators are
 * resolved (they are cached per `ArticulatorRef` object).
 */
import { type ArmChain, createArmChain } from "../../core/armChain.ts";
import { type ArmIk, type ArmStatus, createArmIk } from "../../core/armIk.ts";
import { recoverArm } from "../../core/armRecovery.ts";
import { type CollisionMode, type LimitMode, solveArmWithLimits } from "../../core/limits/limitedSolve.ts";
import { type Articulator, createArticulator } from "../../core/articulator.ts";
import { type BodyModel, isInHand } from "../../core/bodyModel.ts";
import type { Side } from "../../core/boneNames.ts";
import { type FkData, createFkData, forwardKinematics } from "../../core/forwardKinematics.ts";
import { rotateVec3 } from "../../core/math/quat.ts";
import { type Vec3, add3, vec3 } from "../../core/math/vec3.ts";
import type { AppDocument, ArticulatorRef, TargetBinding } from "./appDocument.ts";
import { FieldError } from "../../core/fieldError.ts";
import { collisionModelOf } from "../../core/collision/bodyCollisionModel.ts";
import { skinContactTarget } from "../../core/collision/skinContact.ts";
import { settleOnSkin } from "../../animation/skinContact.ts";

export class Rig {
  /** The FK data, arm chains and IK state of `model`: replaced together when the model is (`useModel`). */
  fk: FkData;
  chains: Readonly<Record<Side, ArmChain>>;
  ik: Readonly<Record<Side, ArmIk>>;
  /** World position of each arm's articulator, from the last settle. */
  readonly articulatorPosition: Readonly<Record<Side, Vec3>>;
  /**
   * Where each arm's target handle is drawn and whether it is reached: the last solve's request
   * during the edit that made it (so an unreachable drag shows where the user asked), otherwise
   * the articulator itself.
   */
  readonly shownTarget: Readonly<Record<Side, Vec3>>;
  readonly reach: Record<Side, { status: ArmStatus; distance: number }>;
  /** Joint limits for IK solves and FK shoulder sliders: "clamp" keeps the arms within them (UI setting, not undone). */
  limits: LimitMode = "off";
  /** "avoid": IK solves keep the upper arms and forearms outside the torso, neck and head (UI setting, not undone). */
  collisions: CollisionMode = "ignore";
  private readonly held: Record<Side, boolean> = { left: false, right: false };
  private cache = new WeakMap<ArticulatorRef, Articulator>();
  private readonly scratch = vec3();
  /** The solve's options, refreshed per solve: a literal there was an object per pointer move of a drag. */
  private readonly solveOptions: { limits: LimitMode; collisions: CollisionMode } = { limits: "off", collisions: "ignore" };
  /**
   * Where the body model comes from (the avatar session: the document's project decides which
   * body is shown). Asked at every evaluate; must return the same object while nothing changed.
   */
  modelOf: ((doc: AppDocument) => BodyModel) | null = null;
  /** Set by an edit that writes a whole pose made on the body it opens (an autosave): the next settle keeps its hips. */
  poseOnNewBody = false;

  constructor(public model: BodyModel) {
    this.fk = createFkData(model);
    this.chains = { left: createArmChain(model, "left"), right: createArmChain(model, "right") };
    this.ik = {
      left: createArmIk("left", createArticulator(model, "left", "leftIndexTip")),
      right: createArmIk("right", createArticulator(model, "right", "rightIndexTip")),
    };
    this.articulatorPosition = { left: vec3(), right: vec3() };
    this.shownTarget = { left: vec3(), right: vec3() };
    this.reach = { left: { status: "ok", distance: 0 }, right: { status: "ok", distance: 0 } };
  }

  /** Solves `side` onto `ik.target` as it stands and keeps the request for display until the next settle ends. */
  solve(doc: AppDocument, side: Side): void {
    const ik = this.ik[side];
    const options = this.solveOptions;
    options.limits = this.limits;
    options.collisions = this.collisions;
    solveArmWithLimits(this.model, this.chains[side], doc.pose, this.fk, ik, options);
    this.shownTarget[side].set(ik.target);
    this.reach[side].status = ik.status;
    this.reach[side].distance = ik.distance;
    this.held[side] = true;
  }

  articulator(side: Side, ref: ArticulatorRef): Articulator {
    let a = this.cache.get(ref);
    if (!a) {
      a = createArticulator(this.model, side, ref.kind === "landmark" ? ref.name : { joint: ref.joint, offset: ref.offset });
      this.cache.set(ref, a);
    }
    return a;
  }

  /** World point a binding refers to, from the current FK (false for a free target). */
  bindingPoint(binding: TargetBinding, out: Vec3): boolean {
    if (binding.kind === "free") return false;
    if (binding.kind === "landmark") {
      const i = this.model.landmarkIndex.get(binding.name);
      if (i === undefined) throw new FieldError(`binding.name`, `unknown landmark "${binding.name}"`);
      out.set(this.fk.landmarkPosition[i]);
      return true;
    }
    const j = this.model.jointIndex[binding.joint];
    rotateVec3(out, this.fk.worldRotation[j], binding.offset);
    add3(out, out, this.fk.worldPosition[j]);
    return true;
  }

  /** The joint a binding hangs on, or −1. */
  bindingJoint(binding: TargetBinding): number {
    if (binding.kind === "free") return -1;
    if (binding.kind === "bodyPoint") return this.model.jointIndex[binding.joint];
    const i = this.model.landmarkIndex.get(binding.name);
    return i === undefined ? -1 : this.model.landmarks[i].joint;
  }

  /** Makes `model` the body everything is derived from (an avatar opened, or closed by undo). */
  useModel(model: BodyModel): void {
    if (model === this.model) return;
    this.model = model;
    this.fk = createFkData(model);
    this.chains = { left: createArmChain(model, "left"), right: createArmChain(model, "right") };
    this.ik = {
      left: createArmIk("left", createArticulator(model, "left", "leftIndexTip")),
      right: createArmIk("right", createArticulator(model, "right", "rightIndexTip")),
    };
    this.cache = new WeakMap();
  }

  /** FK, then both arms recovered from the pose. Leaves the pose untouched. */
  evaluate(doc: AppDocument): void {
    if (this.modelOf) this.useModel(this.modelOf(doc));
    forwardKinematics(this.model, doc.pose, this.fk);
    this.recoverBoth(doc);
  }

  /**
   * After an edit: arms bound to a body point are solved onto it (an arm bound to the other
   * hand goes after that hand's arm), then everything is evaluated.
   */
  settle(doc: AppDocument): void {
    if (this.modelOf) {
      // An edit that changes the body (an avatar opened, a project on another body) keeps the
      // pose's angles — they mean the same on every body — and moves the hips from the old
      // body's rest to the new one's. (Undo and redo restore snapshots made on their own body.)
      const next = this.modelOf(doc);
      if (next !== this.model) {
        const a = this.model.joints[0].offset, b = next.joints[0].offset, r = doc.pose.rootPosition;
        if (!this.poseOnNewBody) for (let i = 0; i < 3; i++) r[i] = b[i] + (r[i] - a[i]);
        this.useModel(next);
      }
    }
    this.poseOnNewBody = false;
    this.evaluate(doc);
    const leftFirst = this.boundToHand(doc, "right", "left");
    this.followBinding(doc, leftFirst ? "left" : "right");
    this.followBinding(doc, leftFirst ? "right" : "left");
    this.held.left = false;
    this.held.right = false;
  }

  /** Whether `side`'s target is bound to a point of `other`'s hand. */
  boundToHand(doc: AppDocument, side: Side, other: Side): boolean {
    const j = this.bindingJoint(doc.arms[side].binding);
    return j >= 0 && isInHand(this.model, other, j);
  }

  private followBinding(doc: AppDocument, side: Side): void {
    if (!this.bindingPoint(doc.arms[side].binding, this.scratch)) return;
    const ik = this.ik[side];
    // The articulator's skin on the point (the body's or the other hand's), as keying and playback put it.
    const joint = this.bindingJoint(doc.arms[side].binding);
    const other: Side = side === "left" ? "right" : "left";
    const on = this.model.joints[joint].side === "center" ? "body" : isInHand(this.model, other, joint) ? other : null;
    if (!on) {
      ik.target.set(this.scratch);
      this.solve(doc, side);
    } else {
      // The skin target turns with the hand (a fingertip end-on needs no stand-off): solved again
      // from the pose reached until it settles, as keying does.
      const collision = collisionModelOf(this.model);
      skinContactTarget(this.model, doc.pose, this.fk, collision, this.scratch, side, ik.articulator, ik.target, on);
      this.solve(doc, side);
      settleOnSkin(
        ik,
        (out) => skinContactTarget(this.model, doc.pose, this.fk, collision, this.scratch, side, ik.articulator, out, on),
        () => this.solve(doc, side),
      );
    }
    this.evaluate(doc);
  }

  private recoverBoth(doc: AppDocument): void {
    for (let s = 0; s < 2; s++) {
      const side: Side = s === 0 ? "left" : "right";
      const settings = doc.arms[side];
      const ik = this.ik[side];
      ik.articulator = this.articulator(side, settings.articulator);
      ik.mode = settings.mode;
      recoverArm(this.model, this.chains[side], doc.pose, this.fk, ik);
      // The recovered target is the articulator's world position.
      this.articulatorPosition[side].set(ik.target);
      if (!this.held[side]) {
        this.shownTarget[side].set(ik.target);
        this.reach[side].status = "ok";
        this.reach[side].distance = 0;
      }
    }
  }
}
