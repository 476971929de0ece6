/** The timeline's "Simplify keys" button: applies the undoable edit and shows what it did as the button's tooltip. */
import type { DocumentStore } from "../state/documentStore.ts";
import { button } from "../ui/dom.ts";
import { guarded } from "../ui/statusBar.ts";
import { lastSimplify, simplifyKeysEdit, simplifySummary } from "./simplifyKeysEdit.ts";

export function simplifyButton(store: DocumentStore): HTMLButtonElement {
  const b: HTMLButtonElement = button(
    "Simplify keys",
    () =>
      guarded(() => {
        store.apply(simplifyKeysEdit, {});
        const r = lastSimplify();
        if (r) b.title = simplifySummary(r);
      }),
    { "aria-label": "simplify keys", title: "Fewest keys within 0.5 mm at the fingertips and 0.2° at every joint" },
  );
  return b;
}
