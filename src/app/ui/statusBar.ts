/** The status line: edit errors and hints, announced politely to screen readers. */
import { el } from "./dom.ts";

export const APP_MESSAGE = "app-error";

export function reportError(err: unknown): void {
  document.dispatchEvent(new CustomEvent(APP_MESSAGE, { detail: err instanceof Error ? err.message : String(err) }));
}

/** Runs `fn`, showing an error it throws in the status bar instead of losing it. */
export function guarded(fn: () => void): void {
  try {
    fn();
  } catch (err) {
    reportError(err);
  }
}

export function createStatusBar(): HTMLElement {
  const bar = el("div", { class: "status-bar", role: "status", "aria-live": "polite" });
  document.addEventListener(APP_MESSAGE, (e) => {
    bar.textContent = String((e as CustomEvent).detail);
    bar.classList.add("error");
  });
  return bar;
}

export function showHint(bar: HTMLElement, text: string): void {
  bar.textContent = text;
  bar.classList.remove("error");
}
