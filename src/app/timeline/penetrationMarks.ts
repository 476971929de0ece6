/**
 * Timeline marks where the body is entered: the played animation is sampled at the project's
 * frame rate (at most `MAX_SAMPLES` frames; a longer animation is sampled evenly at a lower rate)
 * and every sample whose deepest penetration (`penetrations` of the core, on the body shown,
 * `store.model`) is deeper than `MARK_DEPTH_MM` gets a red tick on the ruler, titled with the
 * pair and depth. Computed when the animation, the body model or the ruler's span changes — never
 * per played frame.
 */
import { type Animation, createEvaluator, evaluate } from "../../animation/index.ts";
import type { BodyModel } from "../../core/bodyModel.ts";
import { penetrations } from "../../core/collision/index.ts";
import { createFkData } from "../../core/forwardKinematics.ts";
import { type Pose, clonePose } from "../../core/pose.ts";
import { el, fixed } from "../ui/dom.ts";

/** A sample deeper than this (millimetres) is marked. */
export const MARK_DEPTH_MM = 2;
/** At most this many frames are sampled per animation. */
export const MAX_SAMPLES = 2400;

export interface PenetrationMark {
  readonly frame: number;
  readonly time: number;
  /** Millimetres, the deepest pair's. */
  readonly depth: number;
  readonly a: string;
  readonly b: string;
}

/**
 * The marks of `animation` played on `model` from 0 to `duration` seconds (`playModel`: the
 * project's, which the evaluator solves on). `shown`: the document's pose, whose root placement
 * the animation plays from (as playback does: the keys do not carry it, and the IK targets are in
 * the world).
 */
const _resting = new Int32Array(2);

export function penetrationMarks(animation: Animation, playModel: BodyModel, model: BodyModel, shown: Pose, duration: number, fps: number): PenetrationMark[] {
  if (!(duration > 0) || !(fps > 0)) return [];
  // The shown body takes the played pose as is when it has the same degrees of freedom (an avatar's model does).
  if (model.dofCount !== playModel.dofCount) model = playModel;
  const frames = Math.round(duration * fps);
  const step = Math.max(1, Math.ceil((frames + 1) / MAX_SAMPLES));
  const evaluator = createEvaluator(playModel);
  const pose = clonePose(shown);
  const fk = createFkData(model);
  const marks: PenetrationMark[] = [];
  for (let frame = 0; frame <= frames; frame += step) {
    const time = frame / fps;
    evaluate(animation, time, pose, evaluator);
    // A hand capsule resting on a contact is left out against the body (a fingertip on the lips is not a penetration).
    _resting[0] = evaluator.avoidance.excused.left;
    _resting[1] = evaluator.avoidance.excused.right;
    const worst = penetrations(model, pose, fk, undefined, _resting)[0];
    if (worst && worst.depth > MARK_DEPTH_MM) marks.push({ frame, time, depth: worst.depth, a: worst.a, b: worst.b });
  }
  return marks;
}

/** The marks' layer on the ruler: recomputed only when its inputs change. */
export class PenetrationMarksLayer {
  readonly element = el("div", { class: "penetration-marks", "aria-label": "frames where the body is entered" });
  private shown: { animation: Animation; model: BodyModel; span: number; fps: number; duration: number } | null = null;
  marks: PenetrationMark[] = [];

  update(animation: Animation, playModel: BodyModel, model: BodyModel, shown: Pose, duration: number, fps: number, span: number): void {
    const s = this.shown;
    if (s && s.animation === animation && s.model === model && s.span === span && s.fps === fps && s.duration === duration) return;
    this.shown = { animation, model, span, fps, duration };
    this.marks = penetrationMarks(animation, playModel, model, shown, duration, fps);
    this.element.replaceChildren(
      ...this.marks.map((m) =>
        el("span", {
          class: "penetration-mark",
          "data-frame": String(m.frame),
          "data-depth": m.depth.toFixed(1),
          style: `left: ${(100 * m.time) / span}%`,
          title: `frame ${m.frame} (${fixed(m.time, 2)} s): ${m.a} enters ${m.b} by ${m.depth.toFixed(1)} mm`,
        }),
      ),
    );
    this.element.dataset.count = String(this.marks.length);
  }
}
