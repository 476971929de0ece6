/**
 * The split Front + Side view's labels and the divider between its halves (DOM over the canvas,
 * so they cost no draw and never hide a handle: they take no pointer events).
 */
import { el } from "../ui/dom.ts";

export class SplitViewLabels {
  private readonly parts: HTMLElement[];

  constructor(container: HTMLElement) {
    this.parts = [
      el("div", { class: "view-label", "data-half": "left", text: "Front" }),
      el("div", { class: "view-label", "data-half": "right", text: "Side" }),
      el("div", { class: "view-divider", "aria-hidden": "true" }),
    ];
    for (const p of this.parts) {
      p.hidden = true;
      container.append(p);
    }
  }

  show(split: boolean): void {
    for (const p of this.parts) p.hidden = !split;
  }
}
