/**
 * Dragging selected keys in time, body and face lanes together: a drag moves the whole selection
 * (snapped to frames, never before 0); Alt+drag scales it about its far end (the end away from the
 * grabbed key), so the grabbed key follows the pointer. The markers preview the result; release
 * applies one undoable edit (refused, with a message, when two keys of a track would meet);
 * Escape cancels.
 */
import { selectionSpan } from "../../animation/index.ts";
import type { App } from "../app.ts";
import { guarded } from "../ui/statusBar.ts";
import { playableProject } from "./playableProject.ts";
import { type Retime, retimeSelectionEdit } from "./selectionEdits.ts";
import type { TimelineState } from "./timelineState.ts";

const SELECTED = ".key-marker[aria-pressed='true'], .face-key-marker[aria-pressed='true']";

/** The retime a drag of `grabbed` (seconds) by `delta` seconds makes of a selection spanning [start, end]. */
export function dragRetime(grabbed: number, delta: number, start: number, end: number, scale: boolean): Retime | null {
  if (!scale) return { delta: Math.max(delta, -start) };
  const pivot = grabbed - start >= end - grabbed ? start : end;
  if (grabbed === pivot) return null;
  return { pivot, factor: Math.max(1e-3, (grabbed + delta - pivot) / (grabbed - pivot)) };
}

export function mapOf(r: Retime): (t: number) => number {
  return "delta" in r ? (t) => t + r.delta : (t) => r.pivot + (t - r.pivot) * r.factor;
}

export class KeyRetimeDrag {
  private drag: { x0: number; grabbed: number; start: number; end: number; scale: boolean; pxPerSecond: number; moved: boolean } | null = null;

  constructor(
    private readonly app: App,
    private readonly state: TimelineState,
    private readonly host: HTMLElement,
  ) {}

  get active(): boolean {
    return this.drag !== null;
  }

  begin(e: PointerEvent, grabbedTime: number, pxPerSecond: number): void {
    const { project } = playableProject(this.app.store.doc.project);
    const span = selectionSpan(project.animation, project.face, this.state.value.selection);
    if (!span) return;
    this.drag = { x0: e.clientX, grabbed: grabbedTime, ...span, scale: e.altKey, pxPerSecond, moved: false };
  }

  private retime(d: NonNullable<KeyRetimeDrag["drag"]>, clientX: number): Retime | null {
    return dragRetime(d.grabbed, (clientX - d.x0) / d.pxPerSecond, d.start, d.end, d.scale);
  }

  move(e: PointerEvent): void {
    const d = this.drag;
    if (!d) return;
    if (Math.abs(e.clientX - d.x0) > 2) d.moved = true;
    if (!d.moved) return;
    const r = this.retime(d, e.clientX);
    const map = r ? mapOf(r) : (t: number) => t;
    for (const m of this.host.querySelectorAll<HTMLElement>(SELECTED)) {
      const t = Number(m.dataset.time);
      m.style.transform = `translateX(${(map(t) - t) * d.pxPerSecond}px)`;
    }
  }

  /** Applies the drag; returns whether it moved (a press without a move is a click). */
  end(e: PointerEvent): boolean {
    const d = this.drag;
    this.drag = null;
    if (!d) return false;
    for (const m of this.host.querySelectorAll<HTMLElement>(SELECTED)) m.style.transform = "";
    if (!d.moved) return false;
    const retime = this.retime(d, e.clientX);
    if (retime) guarded(() => this.app.store.apply(retimeSelectionEdit, { ids: this.state.value.selection, retime }));
    return true;
  }

  cancel(): boolean {
    if (!this.drag) return false;
    this.drag = null;
    for (const m of this.host.querySelectorAll<HTMLElement>(SELECTED)) m.style.transform = "";
    return true;
  }
}
