/**
 * Samples the document's animation at any time into scratch state of its own — a pose and its FK
 * — without touching the live pose, the rig or playback's evaluator (onion skins and motion
 * trails look at other moments than the playhead). Tracks without keys keep the live pose, as
 * playback does. One evaluator per parsed project, so arm continuity is never shared with playback.
 */
import { type AnimationEvaluator, animationDuration, createEvaluator, evaluate } from "../../animation/index.ts";
import type { Articulator } from "../../core/articulator.ts";
import type { BodyModel } from "../../core/bodyModel.ts";
import type { Side } from "../../core/boneNames.ts";
import { type FkData, createFkData, forwardKinematics } from "../../core/forwardKinematics.ts";
import { rotateVec3 } from "../../core/math/quat.ts";
import { type Vec3, add3 } from "../../core/math/vec3.ts";
import { type Pose, copyPose, createPose } from "../../core/pose.ts";
import type { ProjectJson } from "../../formats/projectDocument.ts";
import type { AppDocument } from "../state/appDocument.ts";
import type { Rig } from "../state/rig.ts";
import { playableProject } from "../timeline/playableProject.ts";

export class PoseSampler {
  pose: Pose;
  fk: FkData;
  private readonly evaluators = new WeakMap<ProjectJson, AnimationEvaluator>();

  constructor(private model: BodyModel) {
    this.pose = createPose(model);
    this.fk = createFkData(model);
  }

  /** Samples on `model` from now on (the project's body: it changes when an avatar is opened). */
  private use(model: BodyModel): void {
    if (model === this.model) return;
    this.model = model;
    this.pose = createPose(model);
    this.fk = createFkData(model);
  }

  /** Whether the document has any key (nothing to sample otherwise). */
  hasKeys(doc: AppDocument): boolean {
    return playableProject(doc.project).keyCount > 0;
  }

  /** Seconds from 0 to the last key (the play range when none is set on the timeline). */
  duration(doc: AppDocument): number {
    return animationDuration(playableProject(doc.project).project.animation);
  }

  /** Poses `this.pose` and `this.fk` at `time` (seconds; clamped to ≥ 0 by the caller's choice). */
  sample(doc: AppDocument, time: number): FkData {
    const playable = playableProject(doc.project);
    let evaluator = this.evaluators.get(doc.project);
    if (!evaluator) {
      evaluator = createEvaluator(playable.project.model);
      this.evaluators.set(doc.project, evaluator);
    }
    this.use(playable.project.model);
    copyPose(this.pose, doc.pose);
    evaluate(playable.project.animation, time, this.pose, evaluator);
    return forwardKinematics(this.model, this.pose, this.fk);
  }

  /**
   * The articulator `side`'s arm track uses at `time`: that of its last key at or before it (else
   * its first key's), or the document's setting when the track has no keys.
   */
  articulatorAt(doc: AppDocument, rig: Rig, side: Side, time: number): Articulator {
    const keys = playableProject(doc.project).project.animation.tracks[side === "left" ? "leftArm" : "rightArm"].keys;
    let found: Articulator | null = null;
    for (const k of keys) {
      if (k.arm && (found === null || k.time <= time)) found = k.arm.articulator;
      if (k.time > time && found !== null) break;
    }
    return found ?? rig.articulator(side, doc.arms[side].articulator);
  }

  /** World position of an articulator in the last sample. */
  articulator(a: Articulator, out: Vec3): Vec3 {
    rotateVec3(out, this.fk.worldRotation[a.joint], a.offset);
    return add3(out, out, this.fk.worldPosition[a.joint]);
  }
}
