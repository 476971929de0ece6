/**
 * Timeline marks where the body is entered: the played animation is sampled at the project's
 * frame rate (at most `MAX_SAMPLES` frames; a longer animation is sampled evenly at a lower rate)
 * and every sample whose deepest penetration (`penetrations` of the core, on the body shown,
 * `store.model`) is deeper than `MARK_DEPTH_MM` gets a red tick on the ruler, titled with the
 * pair and depth. Computed when the animation or the body model changes — never per played frame,
 * and never on the edit path: the sampling runs in idle slices (`penetrationMarksJob.ts`) and the
 * new marks replace the old ones when it is complete (`data-pending` is set on the layer until then).
 */
import type { Animation } from "../../animation/index.ts";
import type { BodyModel } from "../../core/bodyModel.ts";
import type { Pose } from "../../core/pose.ts";
import { el, fixed } from "../ui/dom.ts";
import { type IdleScheduler, type PenetrationMark, PenetrationMarksJob, PenetrationMarksPass, browserIdle } from "./penetrationMarksJob.ts";

export { MARK_DEPTH_MM, MAX_SAMPLES, type PenetrationMark, penetrationMarks } from "./penetrationMarksJob.ts";

/** The marks' layer on the ruler: recomputed (in idle slices) only when its inputs change. */
export class PenetrationMarksLayer {
  readonly element = el("div", { class: "penetration-marks", "aria-label": "frames where the body is entered" });
  private shown: { animation: Animation; model: BodyModel; fps: number; duration: number } | null = null;
  private span = 1;
  marks: PenetrationMark[] = [];
  private readonly job: PenetrationMarksJob;

  constructor(idle: IdleScheduler = browserIdle) {
    this.job = new PenetrationMarksJob((marks) => {
      this.marks = marks;
      delete this.element.dataset.pending;
      this.render();
    }, idle);
  }

  update(animation: Animation, playModel: BodyModel, model: BodyModel, shown: Pose, duration: number, fps: number, span: number): void {
    const s = this.shown;
    const same = s !== null && s.animation === animation && s.model === model && s.fps === fps && s.duration === duration;
    if (same && this.span === span) return;
    this.span = span;
    if (same) {
      if (!this.job.pending) this.render(); // the ruler's span alone: the marks move, nothing is sampled
      return;
    }
    this.shown = { animation, model, fps, duration };
    this.element.dataset.pending = "true";
    this.job.start(new PenetrationMarksPass(animation, playModel, model, shown, duration, fps));
  }

  /** Resolves when the marks of the latest change are shown. */
  settled(): Promise<void> {
    return this.job.settled();
  }

  private render(): void {
    const span = this.span;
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
