/**
 * UI state: what is selected and how the view is set up. Not part of the document, not undone.
 * A tiny observable: set a field through `update`, listeners hear which keys changed.
 */
import type { Side } from "../../core/boneNames.ts";

/** The fixed views, then the close-ups that follow the figure (`scene/closeUps.ts`). */
export type CameraPreset = "front" | "side" | "top" | "perspective" | "face" | "rightHand" | "leftHand";
export type ViewLayout = "single" | "split";
/** What a click on the figure does besides selecting: nothing, set the articulator, or snap a target. */
export type PickMode = "select" | "articulator" | "snap";

export interface UiFields {
  /** Selected joint index, or −1. */
  selectedJoint: number;
  /** The arm the IK tools act on by default. */
  activeArm: Side;
  camera: CameraPreset;
  layout: ViewLayout;
  pickMode: PickMode;
  helpOpen: boolean;
  gizmo: boolean;
  /** The move gizmo (axis arrows and plane squares) on the active arm's target. */
  moveGizmo: boolean;
}

export type UiListener = (changed: ReadonlySet<keyof UiFields>) => void;

export class UiState {
  private fields: UiFields = {
    selectedJoint: -1,
    activeArm: "right",
    camera: "perspective",
    layout: "single",
    pickMode: "select",
    helpOpen: false,
    gizmo: false,
    moveGizmo: true,
  };
  private readonly listeners: UiListener[] = [];

  get value(): Readonly<UiFields> {
    return this.fields;
  }

  update(patch: Partial<UiFields>): void {
    const changed = new Set<keyof UiFields>();
    for (const k of Object.keys(patch) as (keyof UiFields)[]) {
      if (patch[k] !== undefined && patch[k] !== this.fields[k]) changed.add(k);
    }
    if (changed.size === 0) return;
    this.fields = { ...this.fields, ...patch };
    for (const l of this.listeners) l(changed);
  }

  subscribe(listener: UiListener): () => void {
    this.listeners.push(listener);
    return () => {
      const i = this.listeners.indexOf(listener);
      if (i >= 0) this.listeners.splice(i, 1);
    };
  }
}
