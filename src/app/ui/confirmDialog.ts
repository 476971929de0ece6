/**
 * A small in-page question (not `window.confirm`, which blocks the page and cannot be styled):
 * a message and buttons; resolves with the chosen answer's id. Escape or Cancel answers "cancel".
 */
import { button, el } from "./dom.ts";

export interface Choice {
  readonly id: string;
  readonly label: string;
}

export function askUser(host: HTMLElement, title: string, message: string, choices: readonly Choice[]): Promise<string> {
  return new Promise((resolve) => {
    const dialog = el("div", { class: "confirm-dialog", role: "alertdialog", "aria-label": title, "aria-modal": "true" });
    const finish = (id: string) => {
      window.removeEventListener("keydown", onKey, true);
      dialog.remove();
      resolve(id);
    };
    const onKey = (e: KeyboardEvent) => {
      if (e.key !== "Escape") return;
      e.preventDefault();
      e.stopPropagation();
      finish("cancel");
    };
    window.addEventListener("keydown", onKey, true);
    const buttons = [...choices.map((c) => button(c.label, () => finish(c.id))), button("Cancel", () => finish("cancel"))];
    dialog.append(el("div", { class: "confirm-card" }, [el("h2", { text: title }), el("p", { text: message }), el("div", { class: "confirm-buttons" }, buttons)]));
    host.append(dialog);
    buttons[0].focus();
  });
}
