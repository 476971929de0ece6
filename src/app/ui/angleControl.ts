/**
 * One labelled value control: a range slider (role slider, named by `label`) and a numeric field
 * (named `label` + " value"), both in display units. A slider drag is one transaction — opened on
 * the first input, committed on change — so it is one undo step; typed values are one step each.
 *
 * Fine control: a slider dragged with Shift held moves at a tenth of the speed (relative to where
 * it was: no jump to the pointer), and Shift pressed or released mid-drag changes the speed from
 * there. The number field scrubs: a horizontal drag on it changes the value by `scrubPerPx` per
 * pixel (a tenth with Shift), one undo step; a click without a drag focuses it for typing.
 * The slider never misrepresents the value: one outside its range widens the range to show it.
 * `allowed` draws the stretch the value may take (e.g. within the joint limits) under the slider.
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
  /** The stretch of the slider the value may take now, display units (null: none within it); drawn as a bar. */
  readonly allowed?: () => readonly [number, number] | null;
  /** Tooltip words for the allowed bar, e.g. "within the joint limits". */
  readonly allowedLabel?: string;
}

/** Shift slows a slider or field drag to this fraction. */
export const FINE = 0.1;
/** A press on the number field becomes a scrub after this many pixels sideways. */
const SCRUB_START_PX = 3;

export class AngleControl<P> {
  readonly row: HTMLElement;
  readonly slider: HTMLInputElement;
  readonly field: HTMLInputElement;
  private tx: Transaction | null = null;
  private shown = Number.NaN;
  /** The bar under the slider showing `allowed` (absent without it). */
  readonly allowedBar: HTMLElement | null = null;
  private shownAllowed = "";
  /** A pointer drag run by this control (fine slider drag or field scrub): its id, last x, value. */
  private dragId = -1;
  private dragX = 0;
  private dragValue = 0;
  private scrubbing = false;
  private readonly scrubPerPx: number;
  private min: number;
  private max: number;

  constructor(
    private readonly store: DocumentStore,
    private readonly o: AngleControlOptions<P>,
  ) {
    const range = { min: String(o.min), max: String(o.max), step: String(o.step) };
    this.slider = el("input", { type: "range", ...range, "aria-label": o.label, class: "slider" });
    this.field = el("input", { type: "number", ...range, "aria-label": `${o.label} value`, class: "number" });
    this.row = el("div", { class: "control-row" }, [el("span", { class: "caption", text: o.caption ?? o.label, title: o.label }), this.slider, this.field]);
    this.min = o.min;
    this.max = o.max;
    this.scrubPerPx = o.step * 5;
    this.field.title = "Type a value, or drag sideways to change it (Shift: fine)";
    this.slider.title = "Shift-drag: fine (a tenth of the speed)";
    if (o.allowed) {
      this.allowedBar = el("div", { class: "feasible-bar allowed-bar", role: "img", "aria-label": `${o.label} allowed range` });
      this.row.append(this.allowedBar);
    }
    this.slider.addEventListener("input", () => this.onSliderInput());
    this.slider.addEventListener("change", () => this.commit());
    this.slider.addEventListener("pointerup", () => this.commit());
    this.field.addEventListener("change", () => this.onFieldChange());
    this.slider.addEventListener("pointerdown", (e) => this.onSliderDown(e));
    this.field.addEventListener("pointerdown", (e) => this.onFieldDown(e));
    for (const t of [this.slider, this.field]) {
      t.addEventListener("pointermove", (e) => this.onDragMove(e));
      t.addEventListener("pointerup", (e) => this.onDragUp(e, t));
      t.addEventListener("pointercancel", () => this.endDrag());
    }
    this.sync();
  }

  /** Shift held at the press: the drag is ours, fine and relative (no jump to the pointer). */
  private onSliderDown(e: PointerEvent): void {
    if (e.button !== 0 || !e.shiftKey || this.dragId >= 0) return;
    e.preventDefault(); // no native thumb jump or drag
    this.beginDrag(e, this.slider);
    this.slider.focus();
  }

  /** A press on the number field: a sideways drag scrubs, a click focuses it for typing. */
  private onFieldDown(e: PointerEvent): void {
    if (e.button !== 0 || this.dragId >= 0 || document.activeElement === this.field) return; // typing: leave the caret alone
    e.preventDefault(); // no text selection while scrubbing; focused on release if it was a click
    this.beginDrag(e, this.field);
    this.scrubbing = false;
  }

  private beginDrag(e: PointerEvent, target: HTMLElement): void {
    this.dragId = e.pointerId;
    this.dragX = e.clientX;
    this.dragValue = this.o.read();
    target.setPointerCapture(e.pointerId);
  }

  private onDragMove(e: PointerEvent): void {
    if (e.pointerId !== this.dragId) return;
    const dx = e.clientX - this.dragX;
    const onField = e.currentTarget === this.field;
    if (onField && !this.scrubbing) {
      if (Math.abs(dx) < SCRUB_START_PX) return;
      this.scrubbing = true;
    }
    this.dragX = e.clientX;
    const speed = e.shiftKey ? FINE : 1;
    const perPx = onField ? this.scrubPerPx : (this.max - this.min) / Math.max(1, this.slider.getBoundingClientRect().width);
    this.dragValue = Math.min(this.max, Math.max(this.min, this.dragValue + dx * perPx * speed));
    this.applyValue(this.dragValue);
  }

  private onDragUp(e: PointerEvent, target: HTMLInputElement): void {
    if (e.pointerId !== this.dragId) return;
    const click = target === this.field && !this.scrubbing;
    this.endDrag();
    if (click) {
      this.field.focus();
      this.field.select();
    }
  }

  private endDrag(): void {
    if (this.dragId < 0) return;
    this.dragId = -1;
    this.scrubbing = false;
    this.commit();
  }

  /** One step of a drag: opens the drag's transaction on the first. */
  private applyValue(v: number): void {
    if (!this.tx) {
      if (this.store.inTransaction) return;
      this.tx = this.store.begin(this.o.edit.label);
    }
    this.tx.apply(this.o.edit, this.o.payload(v));
  }

  private onSliderInput(): void {
    if (this.dragId >= 0) return; // our own drag sets the value
    this.applyValue(Number(this.slider.value));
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
    this.store.apply(this.o.edit, this.o.payload(Math.min(this.max, Math.max(this.min, v))));
  }

  /** Shows the current value; untouched DOM when it has not changed. */
  sync(force = false): void {
    const v = this.o.read();
    if (this.allowedBar) this.syncAllowed();
    if (!force && v === this.shown) return;
    this.shown = v;
    const s = fixed(v, this.o.digits);
    // A value outside the slider's range (an IK result, a file) widens it: the thumb never pins at an end.
    const lo = Math.min(this.o.min, Math.floor(v)), hi = Math.max(this.o.max, Math.ceil(v));
    if (lo !== this.min || hi !== this.max) {
      this.min = lo;
      this.max = hi;
      this.slider.min = this.field.min = String(lo);
      this.slider.max = this.field.max = String(hi);
      this.slider.classList.toggle("widened", lo !== this.o.min || hi !== this.o.max);
    }
    if (this.slider.value !== s) this.slider.value = s;
    if (document.activeElement !== this.field && this.field.value !== s) this.field.value = s;
  }

  /** The allowed stretch as a bar under the slider (bright inside, grey outside); `data-allowed` holds it. */
  private syncAllowed(): void {
    const a = this.o.allowed!();
    const key = a ? `${fixed(a[0], 2)} ${fixed(a[1], 2)} ${this.min} ${this.max}` : "";
    if (key === this.shownAllowed && this.allowedBar!.dataset.allowed !== undefined) return;
    this.shownAllowed = key;
    const bar = this.allowedBar!;
    const words = this.o.allowedLabel ?? "allowed";
    if (!a) {
      bar.style.background = "var(--limit-off)";
      bar.dataset.allowed = "";
      bar.title = `nowhere ${words} along this angle from here`;
      return;
    }
    const pct = (x: number) => fixed(((x - this.min) / (this.max - this.min)) * 100, 2);
    const from = pct(a[0]), to = pct(a[1]);
    bar.style.background = `linear-gradient(to right, var(--limit-off) ${from}%, var(--ok) ${from}%, var(--ok) ${to}%, var(--limit-off) ${to}%)`;
    bar.dataset.allowed = JSON.stringify([a[0], a[1]]);
    bar.title = `${words}: ${fixed(a[0], 1)}…${fixed(a[1], 1)}`;
  }
}
