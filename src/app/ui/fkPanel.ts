/**
 * FK controls: a slider with numeric entry for every DOF of every joint, in degrees, limited to
 * the DOF's range and grouped by joint. Accessible names are "<joint> <dof>", e.g.
 * "leftLowerArm flexion". The selected joint's group is highlighted and scrolled into view.
 */
import type { BodyModel, JointDef } from "../../core/bodyModel.ts";
import { stopAtLimit } from "../../core/limits/angleStop.ts";
import { limitModelOf } from "../../core/limits/limitModel.ts";
import { shoulderExcessOfPose } from "../../core/limits/shoulderLimit.ts";
import { LIMIT_TOLERANCE } from "../../core/limits/violations.ts";
import type { DocumentStore } from "../state/documentStore.ts";
import { type SetAnglePayload, setAngle } from "../state/poseEdits.ts";
import type { UiState } from "../state/uiState.ts";
import { AngleControl } from "./angleControl.ts";
import { el } from "./dom.ts";

const DEG = 180 / Math.PI;

/**
 * The stretch a shoulder angle can take from the pose, the other two held: from where it is, each
 * way to where the upper arm meets its cone or the twist its range (`stopAtLimit`), in degrees.
 * Null when the shoulder is already outside its limits (no stretch from here is within them).
 * Recomputed only when one of that shoulder's three angles changed.
 */
function shoulderAllowed(store: DocumentStore, joint: JointDef, dof: number): () => [number, number] | null {
  const model = store.model;
  const limits = limitModelOf(model);
  const last = new Float64Array(3).fill(Number.NaN);
  const excess = { cone: 0, twist: 0 };
  let result: [number, number] | null = null;
  return () => {
    const a = store.doc.pose.angles;
    const o = joint.dofOffset;
    if (a[o] === last[0] && a[o + 1] === last[1] && a[o + 2] === last[2]) return result;
    last[0] = a[o];
    last[1] = a[o + 1];
    last[2] = a[o + 2];
    shoulderExcessOfPose(limits.shoulder, joint, a, excess);
    const inside = excess.cone <= LIMIT_TOLERANCE && Math.abs(excess.twist) <= LIMIT_TOLERANCE;
    result = inside ? [stopAtLimit(model, store.doc.pose, dof, -Math.PI, limits) * DEG, stopAtLimit(model, store.doc.pose, dof, Math.PI, limits) * DEG] : null;
    return result;
  };
}

/** The FK control for one DOF (also used by the IK panel's FK wrist section). */
export function fkControl(store: DocumentStore, dof: number, label: string, caption: string): AngleControl<SetAnglePayload> {
  const model = store.model;
  const joint = model.joints.find((j) => j.dofOffset <= dof && dof < j.dofOffset + j.dofs.length)!;
  const d = joint.dofs[dof - joint.dofOffset];
  const payload: SetAnglePayload = { dof, value: 0 };
  // The shoulders' limit is a cone, not a box in their angles: their sliders span every angle the
  // IK can produce (a swing–twist angle lies in ±180°), and a bar shows what the limits allow.
  const cone = limitModelOf(model).rangeOfAngle[dof] < 0;
  return new AngleControl(store, {
    label,
    caption,
    min: cone ? -180 : Math.round(d.min * DEG * 10) / 10,
    max: cone ? 180 : Math.round(d.max * DEG * 10) / 10,
    allowed: cone ? shoulderAllowed(store, joint, dof) : undefined,
    allowedLabel: "within the joint limits",
    step: 0.1,
    digits: 1,
    edit: setAngle,
    payload: (v) => {
      // With joint limits on, the slider stops where the joint meets them (the shoulder's cone too).
      payload.value = store.rig.limits === "clamp" ? stopAtLimit(store.model, store.doc.pose, dof, v / DEG) : v / DEG;
      return payload;
    },
    read: () => store.doc.pose.angles[dof] * DEG,
  });
}

export class FkPanel {
  readonly element: HTMLElement;
  private readonly controls: AngleControl<SetAnglePayload>[] = [];
  private readonly groups: HTMLElement[] = [];
  private selected = -1;

  constructor(
    store: DocumentStore,
    private readonly ui: UiState,
  ) {
    const model: BodyModel = store.model;
    this.element = el("section", { class: "panel-section fk-panel", "aria-label": "FK joints" }, [el("h2", { text: "FK — joint angles (°)" })]);
    for (const j of model.joints) {
      if (j.dofs.length === 0) continue;
      const legend = el("legend", {}, [el("button", { type: "button", class: "link", text: j.name, "aria-label": `select ${j.name}` })]);
      legend.firstElementChild!.addEventListener("click", () => ui.update({ selectedJoint: j.index }));
      const group = el("fieldset", { class: "joint-group", "data-joint": j.name }, [legend]);
      j.dofs.forEach((d, k) => {
        const c = fkControl(store, j.dofOffset + k, `${j.name} ${d.name}`, d.name);
        this.controls.push(c);
        group.append(c.row);
      });
      this.groups[j.index] = group;
      this.element.append(group);
    }
    ui.subscribe((changed) => {
      if (changed.has("selectedJoint")) this.showSelected();
    });
  }

  sync(): void {
    for (const c of this.controls) c.sync();
  }

  private showSelected(): void {
    const j = this.ui.value.selectedJoint;
    if (this.selected >= 0) this.groups[this.selected]?.classList.remove("selected");
    this.selected = j;
    const g = j >= 0 ? this.groups[j] : undefined;
    if (!g) return;
    g.classList.add("selected");
    g.scrollIntoView({ block: "nearest" });
  }
}
