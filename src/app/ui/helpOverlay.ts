/** The help overlay: the keyboard shortcuts and the mouse controls, from the shortcut table. */
import type { Shortcut } from "./shortcuts.ts";
import { button, el } from "./dom.ts";

const MOUSE: [string, string][] = [
  ["Drag a target (sphere)", "move the hand's articulator there (IK); green = reached, red = unreachable"],
  ["Drag a gizmo arrow / square", "move the active target along that world axis only / in that world plane only"],
  ["Shift-drag a slider", "a tenth of the speed; drag a number field sideways to change it"],
  ["Drag an elbow ring", "swing the elbow about the shoulder–target axis"],
  ["Click the body", "select that joint's FK controls"],
  ["Drag empty space / wheel", "orbit / zoom (single view)"],
];

export function createHelpOverlay(shortcuts: readonly Shortcut[], onClose: () => void): HTMLElement {
  const rows = [...shortcuts.map((s) => [s.keys, s.description] as [string, string]), ...MOUSE];
  const table = el("table", {}, rows.map(([k, d]) => el("tr", {}, [el("th", { text: k }), el("td", { text: d })])));
  return el("div", { class: "help-overlay", role: "dialog", "aria-label": "Keyboard shortcuts", hidden: "" }, [
    el("div", { class: "help-card" }, [el("h2", { text: "Keyboard shortcuts and mouse" }), table, button("Close", onClose)]),
  ]);
}
