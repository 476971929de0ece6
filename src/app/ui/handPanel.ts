/** Hands: handshape presets and a curl control per finger, for each hand. */
import type { Side } from "../../core/boneNames.ts";
import { fingerNames } from "../../core/boneNames.ts";
import { dofIndex } from "../../core/pose.ts";
import { handshapes } from "../../animation/handshapes.ts";
import type { DocumentStore } from "../state/documentStore.ts";
import { FULL_CURL_DEG, applyHandshape, setFingerCurl } from "../state/poseEdits.ts";
import { AngleControl } from "./angleControl.ts";
import { button, el } from "./dom.ts";
import { guarded } from "./statusBar.ts";

const DEG = 180 / Math.PI;

export class HandPanel {
  readonly element: HTMLElement;
  private readonly controls: AngleControl<unknown>[] = [];

  constructor(store: DocumentStore) {
    this.element = el("section", { class: "panel-section hand-panel", "aria-label": "Hands" }, [el("h2", { text: "Hands" })]);
    for (const side of ["left", "right"] as Side[]) {
      const presets = el("div", { class: "presets", role: "group", "aria-label": `${side} handshapes` });
      for (const h of handshapes) {
        presets.append(button(h.name, () => guarded(() => store.apply(applyHandshape, { side, name: h.name })), { "aria-label": `${side} handshape ${h.name}`, title: h.description }));
      }
      const curls = el("div", { class: "curls" });
      for (const finger of fingerNames) {
        const payload = { side, finger, curl: 0 };
        // Curl is read back from the joint it drives most: the MCP (thumb: its MCP).
        const dof = finger === "Thumb" ? dofIndex(store.model, `${side}ThumbProximal`, "flexion") : dofIndex(store.model, `${side}${finger}Proximal`, "flexion");
        const full = finger === "Thumb" ? FULL_CURL_DEG.thumbMcp : FULL_CURL_DEG.mcp;
        const c = new AngleControl(store, {
          label: `${side} ${finger} curl`,
          caption: `${finger} curl`,
          min: 0,
          max: 100,
          step: 1,
          digits: 0,
          edit: setFingerCurl,
          payload: (v) => ((payload.curl = v / 100), payload),
          read: () => Math.max(0, Math.min(100, ((store.doc.pose.angles[dof] * DEG) / full) * 100)),
        });
        this.controls.push(c as AngleControl<unknown>);
        curls.append(c.row);
      }
      this.element.append(el("h3", { text: side === "left" ? "Left hand" : "Right hand" }), presets, curls);
    }
  }

  sync(): void {
    for (const c of this.controls) c.sync();
  }
}
