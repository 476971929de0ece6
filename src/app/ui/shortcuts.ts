/** Keyboard shortcuts: one table that both the key handler and the help overlay read. */
import type { CameraPreset } from "../state/uiState.ts";

export interface Shortcut {
  /** As shown in the help, e.g. "Ctrl+Shift+Z". */
  readonly keys: string;
  readonly description: string;
  /** Whether a KeyboardEvent triggers it. */
  readonly match: (e: KeyboardEvent) => boolean;
  readonly run: () => void;
}

export interface ShortcutActions {
  undo(): void;
  redo(): void;
  escape(): void;
  preset(name: CameraPreset): void;
  /** F: frame the selection. */
  frame(): void;
  /** G: move the active arm's target with the pointer. */
  move(): void;
  /** Enter during a move: keep it. */
  confirm(): void;
  /** Whether a target move (a drag or G) is in progress. */
  moving(): boolean;
  /** R: the rotate gizmo on the selected joint, on / off. */
  rotate(): void;
  split(): void;
  mirror(): void;
  reset(): void;
  pickArticulator(): void;
  snapToBody(): void;
  switchArm(): void;
  help(): void;
}

const ctrl = (e: KeyboardEvent) => e.ctrlKey || e.metaKey;

/** The number keys of the views (1…7), with the older letter keys kept where they had one. */
export const VIEW_KEYS: readonly (readonly [string, string, CameraPreset, string])[] = [
  ["1", "", "front", "Front"],
  ["2", "s", "side", "Side"],
  ["3", "t", "top", "Top"],
  ["4", "p", "perspective", "Perspective"],
  ["5", "", "face", "Face close-up"],
  ["6", "", "rightHand", "Right hand close-up"],
  ["7", "", "leftHand", "Left hand close-up"],
];
/** How the keys of view `preset` are written ("1", "2 or S"): in the help and the toolbar's tooltips. */
export function viewKeysText(preset: CameraPreset): string {
  const [digit, letter] = VIEW_KEYS.find((k) => k[2] === preset)!;
  return letter ? `${digit} or ${letter.toUpperCase()}` : digit;
}
const plain = (e: KeyboardEvent, key: string) => !ctrl(e) && !e.altKey && e.key.toLowerCase() === key;

export function createShortcuts(a: ShortcutActions): Shortcut[] {
  return [
    { keys: "Ctrl+Z", description: "Undo", match: (e) => ctrl(e) && !e.shiftKey && e.key.toLowerCase() === "z", run: a.undo },
    { keys: "Ctrl+Shift+Z / Ctrl+Y", description: "Redo", match: (e) => ctrl(e) && ((e.shiftKey && e.key.toLowerCase() === "z") || e.key.toLowerCase() === "y"), run: a.redo },
    { keys: "Esc", description: "Cancel the drag (restores the pose), leave pick mode, close help", match: (e) => e.key === "Escape", run: a.escape },
    ...VIEW_KEYS.map(([digit, letter, preset, label]) => ({
      keys: viewKeysText(preset),
      description: `${label} view`,
      match: (e: KeyboardEvent) => plain(e, digit) || (letter !== "" && plain(e, letter)),
      run: () => a.preset(preset),
    })),
    { keys: "F", description: "Frame the selection: the selected joint, or the active arm's target", match: (e) => plain(e, "f"), run: a.frame },
    {
      keys: "G",
      description: "Move the active arm's target with the pointer (X / Y / Z: hold to an axis; click or Enter: keep; Esc or right-click: cancel)",
      match: (e) => plain(e, "g") && !a.moving(),
      run: a.move,
    },
    { keys: "Enter (moving)", description: "Keep the move", match: (e) => e.key === "Enter" && !ctrl(e) && a.moving(), run: a.confirm },
    { keys: "R", description: "Rotate the selected joint: the rotate gizmo on / off", match: (e) => plain(e, "r") && !e.shiftKey, run: a.rotate },
    { keys: "V", description: "Split Front + Side view", match: (e) => plain(e, "v"), run: a.split },
    { keys: "M", description: "Mirror the pose left ↔ right", match: (e) => plain(e, "m"), run: a.mirror },
    { keys: "Shift+R", description: "Reset the pose", match: (e) => !ctrl(e) && e.shiftKey && e.key.toLowerCase() === "r", run: a.reset },
    { keys: "A", description: "Pick the articulator on the active hand (click the hand)", match: (e) => plain(e, "a"), run: a.pickArticulator },
    { keys: "B", description: "Snap the active arm's target to a clicked body point", match: (e) => plain(e, "b"), run: a.snapToBody },
    { keys: "L", description: "Switch the active arm (left / right)", match: (e) => plain(e, "l"), run: a.switchArm },
    { keys: "?", description: "Show or hide this help", match: (e) => e.key === "?" || plain(e, "h"), run: a.help },
  ];
}

/** Typing in a field keeps its keys (except Escape). */
export function isTyping(e: KeyboardEvent): boolean {
  const t = e.target as HTMLElement | null;
  if (!t) return false;
  if (t instanceof HTMLInputElement) return t.type !== "range" && t.type !== "button";
  return t instanceof HTMLTextAreaElement || t instanceof HTMLSelectElement || t.isContentEditable;
}
