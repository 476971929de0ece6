/** Keyboard shortcuts: one table that both the key handler and the help overlay read. */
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
  preset(name: "front" | "side" | "top" | "perspective"): void;
  split(): void;
  mirror(): void;
  reset(): void;
  pickArticulator(): void;
  snapToBody(): void;
  switchArm(): void;
  help(): void;
}

const ctrl = (e: KeyboardEvent) => e.ctrlKey || e.metaKey;
const plain = (e: KeyboardEvent, key: string) => !ctrl(e) && !e.altKey && e.key.toLowerCase() === key;

export function createShortcuts(a: ShortcutActions): Shortcut[] {
  return [
    { keys: "Ctrl+Z", description: "Undo", match: (e) => ctrl(e) && !e.shiftKey && e.key.toLowerCase() === "z", run: a.undo },
    { keys: "Ctrl+Shift+Z / Ctrl+Y", description: "Redo", match: (e) => ctrl(e) && ((e.shiftKey && e.key.toLowerCase() === "z") || e.key.toLowerCase() === "y"), run: a.redo },
    { keys: "Esc", description: "Cancel the drag (restores the pose), leave pick mode, close help", match: (e) => e.key === "Escape", run: a.escape },
    { keys: "F", description: "Front view", match: (e) => plain(e, "f"), run: () => a.preset("front") },
    { keys: "S", description: "Side view", match: (e) => plain(e, "s"), run: () => a.preset("side") },
    { keys: "T", description: "Top view", match: (e) => plain(e, "t"), run: () => a.preset("top") },
    { keys: "P", description: "Perspective view", match: (e) => plain(e, "p"), run: () => a.preset("perspective") },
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
