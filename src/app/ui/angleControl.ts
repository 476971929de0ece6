/**
 * One labelled value control: a range slider (role slider, named by `label`) and a numeric field
 * (named `label` + " value"), both in display units. A slider drag is one transaction — opened on
 * the first input, committed on change — so it is one undo step; typed values are one step each.
 */
import type { DocumentStore, Transaction } from "../state/documentStore.ts";
import type { EditDef } from "../state/editRegistry.ts";
import { el, fixed } from "./dom.ts";

export interface AngleControlOptions<P> {
  readonly label: string;
  /** Short text shown next to the slider (the label stays the accessible name). */
  readonly caption?: string;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly digits: number;
  /** Display units → the edit's payload (reuse one object: drags call it on every input). */
  readonly payload: (displayValue: number) => P;
  readonly edit: EditDef<P>;
  /** The value to show, in display units, read from the current document or rig. */
  readonly read: () => number;
}

export class AngleControl<P> {
  readonly row: HTMLElement;
  readonly slider: HTMLInputElement;
  readonly field: HTMLInputElement;
  private tx: Transaction | null = null;
  private shown = Number.NaN;

  constructor(
    private readonly store: DocumentStore,
    private readonly o: AngleControlOptions<P>,
  ) {
    const range = { min: String(o.min), max: String(o.max), step: String(o.step) };
    this.slider = el("input", { type: "range", ...range, "aria-label": o.label, class: "slider" });
    this.field = el("input", { type: "number", ...range, "aria-label": `${o.label} value`, class: "number" });
    this.row = el("div", { class: "control-row" }, [el("span", { class: "caption", text: o.caption ?? o.label, title: o.label }), this.slider, this.field]);
    this.slider.addEventListener("input", () => this.onSliderInput());
    this.slider.addEventListener("change", () => this.commit());
    this.slider.addEventListener("pointerup", () => this.commit());
    this.field.addEventListener("change", () => this.onFieldChange());
    this.sync();
  }

  private onSliderInput(): void {
    const v = Number(this.slider.value);
    if (!this.tx) {
      if (this.store.inTransaction) return;
      this.tx = this.store.begin(this.o.edit.label);
    }
    this.tx.apply(this.o.edit, this.o.payload(v));
  }

  private commit(): void {
    this.tx?.commit();
    this.tx = null;
  }

  private onFieldChange(): void {
    const v = Number(this.field.value);
    if (!Number.isFinite(v) || this.field.value.trim() === "") {
      this.sync(true);
      return;
    }
    this.store.apply(this.o.edit, this.o.payload(Math.min(this.o.max, Math.max(this.o.min, v))));
  }

  /** Shows the current value; untouched DOM when it has not changed. */
  sync(force = false): void {
    const v = this.o.read();
    if (!force && v === this.shown) return;
    this.shown = v;
    const s = fixed(v, this.o.digits);
    if (this.slider.value !== s) this.slider.value = s;
    if (document.activeElement !== this.field && this.field.value !== s) this.field.value = s;
  }
}
