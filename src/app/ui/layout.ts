/**
 * The page's regions. Features mount into these: the menu bar (File, Examples), the toolbar, the
 * IK sidebar (left), the FK/hands sidebar (right), the viewport, and a bottom panel (hidden until
 * something mounts there — the timeline's place).
 */
import { el } from "./dom.ts";

export interface AppLayout {
  readonly root: HTMLElement;
  readonly header: HTMLElement;
  readonly leftPanel: HTMLElement;
  readonly rightPanel: HTMLElement;
  readonly viewportHost: HTMLElement;
  /** Bottom panel for the timeline; call `showBottomPanel` after mounting into it. */
  readonly bottomPanel: HTMLElement;
  readonly overlays: HTMLElement;
  readonly footer: HTMLElement;
}

export function createLayout(host: HTMLElement): AppLayout {
  const header = el("header", { class: "app-header" }, [el("span", { class: "brand", text: "elbowroom" })]);
  const leftPanel = el("aside", { class: "side-panel left", "aria-label": "IK" });
  const rightPanel = el("aside", { class: "side-panel right", "aria-label": "FK and hands" });
  const viewportHost = el("section", { class: "viewport", "aria-label": "Viewport" });
  const bottomPanel = el("section", { class: "bottom-panel", id: "timeline-mount", "aria-label": "Timeline", hidden: "" });
  const overlays = el("div", { class: "overlays" });
  const footer = el("footer", { class: "app-footer" });
  const root = el("div", { class: "app" }, [header, el("main", { class: "workspace" }, [leftPanel, viewportHost, rightPanel]), bottomPanel, footer, overlays]);
  host.append(root);
  return { root, header, leftPanel, rightPanel, viewportHost, bottomPanel, overlays, footer };
}

export function showBottomPanel(layout: AppLayout, show = true): void {
  layout.bottomPanel.hidden = !show;
}
