/**
 * The toolbar: camera views, undo/redo, reset, mirror, copy an arm, the rotate gizmo, help. One
 * row at a 1440 px window: buttons show short labels ("Persp.", "Limits") while their accessible
 * names stay the full ones (`aria-label`: "Perspective", "Joint limits") and their tooltips say
 * what they do and their key.
 */
import type { DocumentStore } from "../state/documentStore.ts";
import { copyArm, mirrorPose, resetDocument } from "../state/poseEdits.ts";
import type { CameraPreset, UiState } from "../state/uiState.ts";
import { button, compactButton as compact, el, setAttr } from "./dom.ts";
import { viewKeysText } from "./shortcuts.ts";
import { guarded } from "./statusBar.ts";

/** Preset, accessible name, shown label (the keys are the shortcuts', `VIEW_KEYS`). */
const VIEWS: [CameraPreset, string, string][] = [
  ["front", "Front", "Front"],
  ["side", "Side", "Side"],
  ["top", "Top", "Top"],
  ["perspective", "Perspective", "Persp."],
  ["face", "Face", "Face"],
  ["rightHand", "Right hand", "R hand"],
  ["leftHand", "Left hand", "L hand"],
];

export class Toolbar {
  readonly element: HTMLElement;
  private readonly viewButtons = new Map<string, HTMLButtonElement>();
  private readonly undoButton: HTMLButtonElement;
  private readonly redoButton: HTMLButtonElement;
  private readonly gizmoButton: HTMLButtonElement;
  private readonly moveButton: HTMLButtonElement;
  private readonly limitsButton: HTMLButtonElement;
  private readonly avoidButton: HTMLButtonElement;

  constructor(
    private readonly store: DocumentStore,
    private readonly ui: UiState,
    actions: { undo(): void; redo(): void; help(): void; preset?(camera: CameraPreset): void },
  ) {
    const views = el("div", { class: "group", role: "group", "aria-label": "Views" });
    for (const [preset, label, short] of VIEWS) {
      const b = compact(short, label, () => (actions.preset ? actions.preset(preset) : ui.update({ camera: preset, layout: "single" })), { "aria-pressed": "false", title: `${label} view (${viewKeysText(preset)}); F frames the selection` });
      this.viewButtons.set(preset, b);
      views.append(b);
    }
    const split = compact("F + S", "Front + Side", () => ui.update({ layout: ui.value.layout === "split" ? "single" : "split" }), { "aria-pressed": "false", title: "Split Front + Side view (V)" });
    this.viewButtons.set("split", split);
    views.append(split);

    this.undoButton = button("Undo", actions.undo, { title: "Ctrl+Z" });
    this.redoButton = button("Redo", actions.redo, { title: "Ctrl+Shift+Z" });
    const edits = el("div", { class: "group", role: "group", "aria-label": "Edit" }, [
      this.undoButton,
      this.redoButton,
      button("Reset", () => guarded(() => store.apply(resetDocument, {})), { title: "Shift+R" }),
      compact("Mirror", "Mirror L↔R", () => guarded(() => store.apply(mirrorPose, {})), { title: "Mirror the pose left ↔ right (M)" }),
      compact("L→R", "Copy L→R", () => guarded(() => store.apply(copyArm, { from: "left" })), { title: "Copy the left arm's pose to the right arm" }),
      compact("R→L", "Copy R→L", () => guarded(() => store.apply(copyArm, { from: "right" })), { title: "Copy the right arm's pose to the left arm" }),
    ]);
    this.gizmoButton = compact("Rotate", "Rotate gizmo", () => ui.update({ gizmo: !ui.value.gizmo }), { "aria-pressed": "false", title: "Rotate the selected joint in the view (R)" });
    this.moveButton = compact("Move", "Move gizmo", () => ui.update({ moveGizmo: !ui.value.moveGizmo }), {
      "aria-pressed": "false",
      title: "Axis arrows and plane squares on the active arm's target: drag one to move only along it (G moves from the keyboard; X / Y / Z hold an axis)",
    });
    this.limitsButton = compact(
      "Limits",
      "Joint limits",
      () => {
        store.rig.limits = store.rig.limits === "clamp" ? "off" : "clamp";
        this.sync();
      },
      { "aria-pressed": "false", title: "Keep IK solves and FK shoulder sliders within the anatomical joint limits" },
    );
    this.avoidButton = compact(
      "Avoid",
      "Avoid the body",
      () => {
        store.rig.collisions = store.rig.collisions === "avoid" ? "ignore" : "avoid";
        this.sync();
      },
      { "aria-pressed": "false", title: "Keep the upper arms and forearms outside the torso, neck and head in IK solves" },
    );
    this.element = el("div", { class: "toolbar", role: "toolbar", "aria-label": "Tools" }, [
      views,
      edits,
      el("div", { class: "group" }, [this.limitsButton, this.avoidButton, this.moveButton, this.gizmoButton, button("?", actions.help, { "aria-label": "Help", title: "Keyboard shortcuts (?)" })]),
    ]);
    ui.subscribe(() => this.sync());
    this.sync();
  }

  sync(): void {
    const v = this.ui.value;
    for (const [k, b] of this.viewButtons) {
      const on = k === "split" ? v.layout === "split" : v.layout === "single" && v.camera === k;
      setAttr(b, "aria-pressed", String(on));
    }
    // Runs every frame of a drag: write only what changed (docs/app.md, "Panels").
    setAttr(this.gizmoButton, "aria-pressed", String(v.gizmo));
    setAttr(this.moveButton, "aria-pressed", String(v.moveGizmo));
    setAttr(this.limitsButton, "aria-pressed", String(this.store.rig.limits === "clamp"));
    setAttr(this.avoidButton, "aria-pressed", String(this.store.rig.collisions === "avoid"));
    if (this.undoButton.disabled !== !this.store.canUndo) this.undoButton.disabled = !this.store.canUndo;
    if (this.redoButton.disabled !== !this.store.canRedo) this.redoButton.disabled = !this.store.canRedo;
    setAttr(this.undoButton, "title", this.store.undoLabel ? `Undo ${this.store.undoLabel} (Ctrl+Z)` : "Nothing to undo");
    setAttr(this.redoButton, "title", this.store.redoLabel ? `Redo ${this.store.redoLabel} (Ctrl+Shift+Z)` : "Nothing to redo");
  }
}
