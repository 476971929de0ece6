/**
 * The penetration marks computed off the edit path: sampling a long clip (up to `MAX_SAMPLES`
 * frames, each an evaluate + a penetration query) takes far longer than an edit may, so a change
 * of the animation only starts a job, and the job samples the frames in order in idle slices (one
 * evaluator carried from frame to frame, so the result is exactly the one-pass result). A newer
 * change cancels the job that is running; the marks shown stay until the new ones are complete.
 * DOM-free: the idle slices come from the `idle` function it is given.
 */
import { type Animation, type AnimationEvaluator, createEvaluator, evaluate } from "../../animation/index.ts";
import type { BodyModel } from "../../core/bodyModel.ts";
import { penetrations } from "../../core/collision/index.ts";
import { type FkData, createFkData } from "../../core/forwardKinematics.ts";
import { type Pose, clonePose } from "../../core/pose.ts";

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

const _resting = new Int32Array(2);

/**
 * One pass over the frames of `animation` played on `playModel` from 0 to `duration` seconds,
 * checked on `model` (the body shown; `playModel` when their degrees of freedom differ). `shown`:
 * the document's pose, whose root placement the animation plays from (as playback does).
 */
export class PenetrationMarksPass {
  readonly marks: PenetrationMark[] = [];
  private readonly frames: number;
  private readonly step: number;
  private readonly model: BodyModel;
  private readonly evaluator: AnimationEvaluator | null;
  private readonly pose: Pose;
  private readonly fk: FkData | null;
  private frame = 0;

  constructor(
    private readonly animation: Animation,
    playModel: BodyModel,
    model: BodyModel,
    shown: Pose,
    duration: number,
    private readonly fps: number,
  ) {
    const empty = !(duration > 0) || !(fps > 0);
    // The shown body takes the played pose as is when it has the same degrees of freedom (an avatar's model does).
    this.model = model.dofCount === playModel.dofCount ? model : playModel;
    this.frames = empty ? -1 : Math.round(duration * fps);
    this.step = Math.max(1, Math.ceil((this.frames + 1) / MAX_SAMPLES));
    this.pose = clonePose(shown);
    this.evaluator = empty ? null : createEvaluator(playModel);
    this.fk = empty ? null : createFkData(this.model);
  }

  get done(): boolean {
    return this.frame > this.frames;
  }

  /** Samples frames in order while `more()` says so (at least one per call); true when all are done. */
  run(more: () => boolean = () => true): boolean {
    const ev = this.evaluator, fk = this.fk;
    if (!ev || !fk) {
      this.frame = 1;
      return true;
    }
    do {
      if (this.done) return true;
      const frame = this.frame;
      const time = frame / this.fps;
      evaluate(this.animation, time, this.pose, ev);
      // A hand capsule resting on a contact is left out against the body (a fingertip on the lips is not a penetration).
      _resting[0] = ev.avoidance.excused.left;
      _resting[1] = ev.avoidance.excused.right;
      const worst = penetrations(this.model, this.pose, fk, undefined, _resting)[0];
      if (worst && worst.depth > MARK_DEPTH_MM) this.marks.push({ frame, time, depth: worst.depth, a: worst.a, b: worst.b });
      this.frame += this.step;
    } while (more());
    return this.done;
  }
}

/** The marks of one animation in one synchronous pass (the CLI-free check, and the tests' reference). */
export function penetrationMarks(animation: Animation, playModel: BodyModel, model: BodyModel, shown: Pose, duration: number, fps: number): PenetrationMark[] {
  const pass = new PenetrationMarksPass(animation, playModel, model, shown, duration, fps);
  pass.run();
  return pass.marks;
}

/** Gives `slice` a budget: `more()` is true while the slice may go on. */
export type IdleScheduler = (slice: (more: () => boolean) => void) => void;

/**
 * The browser's idle callbacks: a slice runs while the idle period lasts; when the page is never
 * idle (playing), the callback comes after 200 ms anyway and takes 4 ms, so the marks still arrive.
 */
export const browserIdle: IdleScheduler = (slice) => {
  if (typeof requestIdleCallback === "function") {
    requestIdleCallback(
      (deadline) => {
        const end = performance.now() + 4;
        slice(() => (deadline.didTimeout ? performance.now() < end : deadline.timeRemaining() > 1));
      },
      { timeout: 200 },
    );
  } else {
    setTimeout(() => {
      const end = performance.now() + 8;
      slice(() => performance.now() < end);
    }, 0);
  }
};

/** Runs one pass at a time in idle slices; `start` cancels the pass running and starts a new one. */
export class PenetrationMarksJob {
  private pass: PenetrationMarksPass | null = null;
  private waiters: (() => void)[] = [];

  constructor(
    private readonly onDone: (marks: PenetrationMark[]) => void,
    private readonly idle: IdleScheduler = browserIdle,
  ) {}

  /** True while a pass is running (its marks are not yet delivered). */
  get pending(): boolean {
    return this.pass !== null;
  }

  start(pass: PenetrationMarksPass): void {
    const first = this.pass === null;
    this.pass = pass;
    if (first) this.idle(this.slice);
  }

  /** Resolves once no pass is running (at once when none is). */
  settled(): Promise<void> {
    return this.pass === null ? Promise.resolve() : new Promise((resolve) => this.waiters.push(resolve));
  }

  private readonly slice = (more: () => boolean): void => {
    const pass = this.pass;
    if (!pass) return;
    if (!pass.run(more)) {
      this.idle(this.slice);
      return;
    }
    this.pass = null;
    this.onDone(pass.marks);
    for (const w of this.waiters.splice(0)) w();
  };
}
