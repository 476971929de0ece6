/**
 * Box select over the timeline's lanes, body and face alike: press on empty lane space and drag
 * a box; the keys whose markers are inside become the selection (Shift adds, Ctrl toggles).
 * A press that does not move is a click (the lane scrubs there).
 */
import { el } from "../ui/dom.ts";
import { combineSelection, markersInRect, rectFrom } from "./keySelection.ts";
import type { TimelineState } from "./timelineState.ts";

const MARKERS = ".key-marker, .face-key-marker";

export class KeyBoxSelect {
  private readonly box = el("div", { class: "key-box", hidden: "" });

  constructor(
    /** Holds every lane (the bottom panel). */
    private readonly host: HTMLElement,
    private readonly state: TimelineState,
  ) {
    document.body.append(this.box);
  }

  /** Starts at a press on empty lane space; `click` runs if the pointer is released unmoved. */
  start(down: PointerEvent, click: () => void): void {
    const x0 = down.clientX, y0 = down.clientY;
    const mode = down.shiftKey ? "add" : down.ctrlKey || down.metaKey ? "toggle" : "replace";
    let moved = false;
    const move = (e: PointerEvent) => {
      if (!moved && Math.hypot(e.clientX - x0, e.clientY - y0) <= 3) return;
      moved = true;
      const r = rectFrom(x0, y0, e.clientX, e.clientY);
      Object.assign(this.box.style, { left: `${r.left}px`, top: `${r.top}px`, width: `${r.right - r.left}px`, height: `${r.bottom - r.top}px` });
      this.box.hidden = false;
    };
    const up = (e: PointerEvent) => {
      window.removeEventListener("pointermove", move, true);
      window.removeEventListener("pointerup", up, true);
      this.box.hidden = true;
      if (!moved) return click();
      const markers = [...this.host.querySelectorAll<HTMLElement>(MARKERS)].map((m) => {
        const b = m.getBoundingClientRect();
        return { id: m.dataset.keyId!, x: b.left + b.width / 2, y: b.top + b.height / 2 };
      });
      const hits = markersInRect(markers, rectFrom(x0, y0, e.clientX, e.clientY));
      this.state.update({ selection: combineSelection(this.state.value.selection, hits, mode) });
    };
    window.addEventListener("pointermove", move, true);
    window.addEventListener("pointerup", up, true);
  }
}
