/**
 * Per-arm IK controls: target position, articulator, target snapping, elbow elevation, the IK
 * wrist (the hand turns about the pinned articulator — the paper's Fig. 6) and the FK wrist (the
 * articulator moves with the hand — Fig. 7), and a readout of the recovered IK parameters.
 */
import { handLandmarkNames } from "../../core/bodyModel.ts";
import type { Side } from "../../core/boneNames.ts";
import { createElevationIntervals, feasibleElevation } from "../../core/limits/feasibleElevation.ts";
import { feasibleElevationOutside } from "../../core/collision/collisionFreeElevation.ts";
import type { DocumentStore } from "../state/documentStore.ts";
import { bindTarget, setArticulator, setElevation, setElevationMode, setIkWrist, setTarget } from "../state/ikEdits.ts";
import type { UiState } from "../state/uiState.ts";
import { AngleControl } from "./angleControl.ts";
import { button, el, fixed, setAttr, setText } from "./dom.ts";
import { fkControl } from "./fkPanel.ts";
import { guarded } from "./statusBar.ts";

const DEG = 180 / Math.PI;
const WRIST_DOFS = ["twist", "flexion", "deviation"] as const;
const CLICKED = "__clicked";
/** The readout's rows: name and tooltip (the paper's terms). */
const READOUT_ROWS: readonly (readonly [string, string])[] = [
  ["elbow swing", "elevation: the elbow's swing about the shoulder–target axis"],
  ["elbow bend", "elbow flexion γ"],
  ["wrist", "forearm twist, wrist flexion, wrist deviation"],
  ["hand aim", "φs, θs: the angles that turn the bent arm's contact point onto its reference axis"],
  ["target aim", "φa, θa: the direction from the shoulder to the target, as spherical angles"],
  ["target", "the target in metres (x, y, z)"],
];

function option(value: string, text: string): HTMLOptionElement {
  return el("option", { value, text });
}

export class ArmIkPanel {
  readonly element: HTMLElement;
  private readonly fields: HTMLInputElement[] = [];
  private readonly status: HTMLOutputElement;
  private readonly articulatorSelect: HTMLSelectElement;
  private readonly snapSelect: HTMLSelectElement;
  private readonly modeSelect: HTMLSelectElement;
  private readonly pickButton: HTMLButtonElement;
  private readonly snapButton: HTMLButtonElement;
  private readonly controls: { sync(): void }[] = [];
  private readonly readout: HTMLElement;
  /** Under the elevation slider: its feasible stretches (joint limits) bright, the rest grey. */
  private readonly feasibleBar: HTMLElement;
  private readonly feasible = createElevationIntervals();
  /** Under it: the stretches where the upper arm or forearm would enter the body, red. */
  private readonly outsideBar: HTMLElement;
  private readonly outside = createElevationIntervals();
  /** The readout's value cells, written in place (never rebuilt). */
  private readonly readoutValues: HTMLElement[] = [];
  /** What the bars were computed from: the pose DOFs that move this arm or the body, and the IK state. */
  private readonly armDofs: number[] = [];
  private readonly barInputs: Float64Array;
  private barsShown = false;
  private barsSettings: unknown = null;
  private readonly barBackground = ["", ""];

  constructor(
    private readonly store: DocumentStore,
    private readonly ui: UiState,
    readonly side: Side,
  ) {
    const model = store.model;
    const title = side === "left" ? "Left arm (IK)" : "Right arm (IK)";

    const targetRow = el("div", { class: "xyz" });
    for (const [i, axis] of (["x", "y", "z"] as const).entries()) {
      const f = el("input", { type: "number", step: "0.001", "aria-label": `${side} target ${axis}`, class: "number" });
      f.addEventListener("change", () => this.typedTarget(i, Number(f.value)));
      this.fields.push(f);
      targetRow.append(el("label", {}, [`${axis} `, f]));
    }
    this.status = el("output", { class: "reach", "aria-label": `${side} target status` });

    this.articulatorSelect = el("select", { "aria-label": `${side} articulator` });
    for (const name of handLandmarkNames(model, side)) this.articulatorSelect.append(option(name, name.replace(side, "")));
    this.articulatorSelect.append(option(CLICKED, "clicked point"));
    this.articulatorSelect.addEventListener("change", () => {
      const v = this.articulatorSelect.value;
      if (v !== CLICKED) guarded(() => store.apply(setArticulator, { side, articulator: { kind: "landmark", name: v } }));
    });
    this.pickButton = button("Pick on hand", () => this.togglePick("articulator"), { "aria-pressed": "false", "aria-label": `${side} pick articulator on hand`, title: "Click a point of the hand to make it the articulator (A)" });

    this.snapSelect = el("select", { "aria-label": `${side} snap target` });
    this.snapSelect.append(option("", "free (no snap)"));
    const other: Side = side === "left" ? "right" : "left";
    for (const l of model.landmarks) {
      if (l.side === "center" || (l.side === other && handLandmarkNames(model, other).includes(l.name)) || (l.side === side && !handLandmarkNames(model, side).includes(l.name))) {
        this.snapSelect.append(option(l.name, l.name));
      }
    }
    this.snapSelect.append(option(CLICKED, "clicked body point"));
    this.snapSelect.addEventListener("change", () => {
      const v = this.snapSelect.value;
      if (v === CLICKED) return;
      guarded(() => store.apply(bindTarget, { side, binding: v === "" ? { kind: "free" } : { kind: "landmark", name: v } }));
    });
    this.snapButton = button("Snap to clicked point", () => this.togglePick("snap"), { "aria-pressed": "false", "aria-label": `${side} snap target to clicked point`, title: "Click the body to snap this target there (B)" });

    const elevationPayload = { side, elevation: 0 };
    const elevation = new AngleControl(store, {
      label: `${side} elbow elevation`,
      caption: "elbow swing",
      min: -180,
      max: 180,
      step: 0.1,
      digits: 1,
      edit: setElevation,
      payload: (v) => ((elevationPayload.elevation = v / DEG), elevationPayload),
      read: () => store.rig.ik[side].elevation * DEG,
    });
    this.modeSelect = el("select", { "aria-label": `${side} elevation reference` }, [option("swing", "swing (default)"), option("spherical", "spherical (paper)")]);
    this.modeSelect.addEventListener("change", () => guarded(() => store.apply(setElevationMode, { side, mode: this.modeSelect.value as "swing" | "spherical" })));

    const hand = model.joints[model.jointIndex[side === "left" ? "leftHand" : "rightHand"]];
    const ikWrist = el("fieldset", { class: "wrist ik-wrist" }, [el("legend", { text: "IK wrist — hand turns about the contact point", title: "The wrist angle changes and the arm re-solves so the articulator stays on the target (paper Fig. 6)" })]);
    const fkWrist = el("fieldset", { class: "wrist fk-wrist" }, [el("legend", { text: "FK wrist — contact point moves with the hand", title: "Plain joint angles: the articulator moves with the hand (paper Fig. 7)" })]);
    WRIST_DOFS.forEach((name, i) => {
      const d = hand.dofs[i];
      const payload = { side, index: i as 0 | 1 | 2, value: 0 };
      const c = new AngleControl(store, {
        label: `${side} IK wrist ${name}`,
        caption: name,
        min: Math.round(d.min * DEG),
        max: Math.round(d.max * DEG),
        step: 0.1,
        digits: 1,
        edit: setIkWrist,
        payload: (v) => ((payload.value = v / DEG), payload),
        read: () => store.rig.ik[side].wrist[i] * DEG,
      });
      ikWrist.append(c.row);
      const f = fkControl(store, hand.dofOffset + i, `${side} FK wrist ${name}`, name);
      fkWrist.append(f.row);
      this.controls.push(c, f);
    });
    this.controls.push(elevation);
    this.feasibleBar = el("div", { class: "feasible-bar", role: "img", "aria-label": `${side} feasible elevations` });
    elevation.row.append(this.feasibleBar);
    this.outsideBar = el("div", { class: "feasible-bar outside-bar", role: "img", "aria-label": `${side} elevations outside the body` });
    elevation.row.append(this.outsideBar);

    this.readout = el("dl", { class: "readout", "aria-label": `${side} IK parameters` });
    for (const [k, t] of READOUT_ROWS) {
      const dd = el("dd");
      this.readoutValues.push(dd);
      this.readout.append(el("dt", { title: t, text: k }), dd);
    }
    // The other arm's joints move neither this arm's feasible elevations nor the body it avoids.
    const otherPrefix = side === "left" ? "right" : "left";
    for (const j of model.joints) if (!j.name.startsWith(otherPrefix)) for (let k = 0; k < j.dofs.length; k++) this.armDofs.push(j.dofOffset + k);
    this.barInputs = new Float64Array(this.armDofs.length + 18);

    this.element = el("section", { class: `panel-section ik-panel ${side}`, "aria-label": title }, [
      el("h2", { text: title }),
      el("div", { class: "field-label", text: "Target (m)" }),
      targetRow,
      this.status,
      el("div", { class: "row" }, [el("span", { class: "field-label", text: "Contact point", title: "The point of the hand that IK puts on the target (the paper's articulator)" }), this.articulatorSelect, this.pickButton]),
      el("div", { class: "row" }, [el("span", { class: "field-label", text: "Snap target", title: "Put the target on a body point: it follows that point when the body moves" }), this.snapSelect, this.snapButton]),
      elevation.row,
      el("div", { class: "row" }, [el("span", { class: "field-label", text: "Swing from", title: "Where an elbow swing of 0° is (the elevation reference): swing = from the hanging arm, no jump anywhere; spherical = the paper's φa, θa" }), this.modeSelect]),
      ikWrist,
      fkWrist,
      el("h3", { text: "IK parameters (recovered)" }),
      this.readout,
    ]);
    ui.subscribe((changed) => {
      if (changed.has("pickMode") || changed.has("activeArm")) this.syncPick();
    });
    this.syncPick();
    this.sync();
  }

  private typedTarget(axis: number, value: number): void {
    const t = this.store.rig.shownTarget[this.side];
    const target: [number, number, number] = [t[0], t[1], t[2]];
    if (!Number.isFinite(value)) return;
    target[axis] = value;
    guarded(() => this.store.apply(setTarget, { side: this.side, target }));
  }

  private togglePick(mode: "articulator" | "snap"): void {
    const v = this.ui.value;
    const on = v.pickMode === mode && v.activeArm === this.side;
    this.ui.update({ pickMode: on ? "select" : mode, activeArm: this.side });
  }

  private syncPick(): void {
    const v = this.ui.value;
    this.pickButton.setAttribute("aria-pressed", String(v.pickMode === "articulator" && v.activeArm === this.side));
    this.snapButton.setAttribute("aria-pressed", String(v.pickMode === "snap" && v.activeArm === this.side));
  }

  sync(): void {
    const rig = this.store.rig;
    const settings = this.store.doc.arms[this.side];
    const t = rig.shownTarget[this.side];
    for (let i = 0; i < 3; i++) {
      const s = fixed(t[i], 3);
      if (document.activeElement !== this.fields[i] && this.fields[i].value !== s) this.fields[i].value = s;
    }
    const reach = rig.reach[this.side];
    const text = reach.status === "ok" ? "reached" : `unreachable — ${fixed(reach.distance * 1000, 0)} mm short`;
    if (this.status.textContent !== text) {
      this.status.textContent = text;
      this.status.classList.toggle("unreachable", reach.status !== "ok");
    }
    const a = settings.articulator;
    const av = a.kind === "landmark" ? a.name : CLICKED;
    if (this.articulatorSelect.value !== av) this.articulatorSelect.value = av;
    const b = settings.binding;
    const bv = b.kind === "free" ? "" : b.kind === "landmark" ? b.name : CLICKED;
    if (this.snapSelect.value !== bv) this.snapSelect.value = bv;
    if (this.modeSelect.value !== settings.mode) this.modeSelect.value = settings.mode;
    for (const c of this.controls) c.sync();
    if (this.barsChanged()) {
      this.syncFeasible();
      this.syncOutside();
    }
    this.syncReadout();
  }

  /** Whether anything the elevation bars depend on changed since they were computed (then records it). */
  private barsChanged(): boolean {
    const { doc, rig } = this.store;
    const pose = doc.pose, ik = rig.ik[this.side], b = this.barInputs;
    let changed = !this.barsShown || this.barsSettings !== doc.arms[this.side] || rig.limits !== this.barsLimits;
    let n = 0;
    const put = (v: number) => {
      if (b[n] !== v) {
        b[n] = v;
        changed = true;
      }
      n++;
    };
    for (const d of this.armDofs) put(pose.angles[d]);
    for (let i = 0; i < 3; i++) put(pose.rootPosition[i]);
    for (let i = 0; i < 4; i++) put(pose.rootRotation[i]);
    for (let i = 0; i < 3; i++) put(ik.target[i]);
    for (let i = 0; i < 3; i++) put(ik.wrist[i]);
    put(ik.elevation);
    put(ik.articulator.joint);
    for (let i = 0; i < 3; i++) put(ik.articulator.offset[i]);
    this.barsShown = true;
    this.barsSettings = doc.arms[this.side];
    this.barsLimits = rig.limits;
    return changed;
  }
  private barsLimits: unknown = null;

  /** The exact feasible elevations of the arm as it stands (its target, articulator and wrist). */
  private syncFeasible(): void {
    const rig = this.store.rig;
    const set = feasibleElevation(this.store.model, rig.chains[this.side], this.store.doc.pose, rig.fk, rig.ik[this.side], this.feasible);
    const pct = (r: number) => fixed(((r * DEG + 180) / 360) * 100, 2);
    const stops: string[] = [];
    const text: string[] = [];
    for (let i = 0; i < set.count; i++) {
      const a = pct(set.from[i]), b = pct(set.to[i]);
      stops.push(`var(--limit-off) ${a}%`, `var(--ok) ${a}%`, `var(--ok) ${b}%`, `var(--limit-off) ${b}%`);
      text.push(`${fixed(set.from[i] * DEG, 1)}…${fixed(set.to[i] * DEG, 1)}°`);
    }
    const background = stops.length ? `linear-gradient(to right, var(--limit-off) 0%, ${stops.join(", ")}, var(--limit-off) 100%)` : "var(--limit-off)";
    // Compared with what was written, not with the style read back (the browser normalises it).
    if (this.barBackground[0] !== background) this.feasibleBar.style.background = this.barBackground[0] = background;
    const title = text.length ? `within joint limits: ${text.join(", ")}` : "no elevation is within the joint limits";
    setAttr(this.feasibleBar, "title", title);
    setAttr(this.feasibleBar, "data-intervals", JSON.stringify(Array.from({ length: set.count }, (_, i) => [set.from[i] * DEG, set.to[i] * DEG])));
  }

  /** The exact elevations at which the arm stays outside the body (`feasibleElevationOutside`); the excluded stretches red. */
  private syncOutside(): void {
    const rig = this.store.rig;
    const set = feasibleElevationOutside(this.store.model, rig.chains[this.side], this.store.doc.pose, rig.fk, rig.ik[this.side], this.outside, { limits: false });
    const pct = (r: number) => fixed(((r * DEG + 180) / 360) * 100, 2);
    const stops: string[] = [];
    const text: string[] = [];
    for (let i = 0; i < set.count; i++) {
      const a = pct(set.from[i]), b = pct(set.to[i]);
      stops.push(`var(--inside) ${a}%`, `var(--ok) ${a}%`, `var(--ok) ${b}%`, `var(--inside) ${b}%`);
      text.push(`${fixed(set.from[i] * DEG, 1)}…${fixed(set.to[i] * DEG, 1)}°`);
    }
    const background = stops.length ? `linear-gradient(to right, var(--inside) 0%, ${stops.join(", ")}, var(--inside) 100%)` : "var(--inside)";
    if (this.barBackground[1] !== background) this.outsideBar.style.background = this.barBackground[1] = background;
    const title = text.length ? `outside the body: ${text.join(", ")}` : "every elevation puts the arm into the body";
    setAttr(this.outsideBar, "title", title);
    setAttr(this.outsideBar, "data-intervals", JSON.stringify(Array.from({ length: set.count }, (_, i) => [set.from[i] * DEG, set.to[i] * DEG])));
  }

  /** The readout's values, each cell written only when its text changes. */
  private syncReadout(): void {
    const ik = this.store.rig.ik[this.side];
    const d = (r: number) => `${fixed(r * DEG, 2)}°`;
    const v = this.readoutValues;
    setText(v[0], d(ik.elevation));
    setText(v[1], d(ik.elbow));
    setText(v[2], `${d(ik.wrist[0])} ${d(ik.wrist[1])} ${d(ik.wrist[2])}`);
    setText(v[3], `${d(ik.phiS)} ${d(ik.thetaS)}`);
    setText(v[4], `${d(ik.phiA)} ${d(ik.thetaA)}`);
    setText(v[5], `${fixed(ik.target[0], 3)} ${fixed(ik.target[1], 3)} ${fixed(ik.target[2], 3)}`);
  }
}
