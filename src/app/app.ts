/**
 * The posing app, wired together: document store and rig (state), viewport, figure and handles
 * (scene), panels (ui). `createApp` returns the pieces so extensions (timeline, file menu,
 * footage) can mount into `layout` and add edits to `store` — see docs/app.md.
 */
import { type BodyModel, createBodyModel } from "../core/bodyModel.ts";
import * as THREE from "three";
import { createAppDocument } from "./state/appDocument.ts";
import { DocumentStore } from "./state/documentStore.ts";
import { mirrorPose, resetDocument } from "./state/poseEdits.ts";
import { Rig } from "./state/rig.ts";
import { type CameraPreset, UiState } from "./state/uiState.ts";
import { closeUpPlacement, isCloseUp } from "./scene/closeUps.ts";
import { CollisionView } from "./scene/collisionView.ts";
import { Figure } from "./scene/figure.ts";
import { FigureSlot } from "./scene/figureSlot.ts";
import { AvatarSession } from "./state/avatarSession.ts";
import { IkHandles } from "./scene/ikHandles.ts";
import { frameSelection } from "./scene/frameSelection.ts";
import { MoveGizmo } from "./scene/moveGizmo.ts";
import { PointerTools } from "./scene/pointerTools.ts";
import { RotateGizmo } from "./scene/rotateGizmo.ts";
import { SplitViewLabels } from "./scene/splitViewLabels.ts";
import { Viewport } from "./scene/viewport.ts";
import { FkPanel } from "./ui/fkPanel.ts";
import { HandPanel } from "./ui/handPanel.ts";
import { createHelpOverlay } from "./ui/helpOverlay.ts";
import { ArmIkPanel } from "./ui/ikPanel.ts";
import { type AppLayout, createLayout } from "./ui/layout.ts";
import { MenuBar } from "./ui/menuBar.ts";
import { type Shortcut, createShortcuts, isTyping } from "./ui/shortcuts.ts";
import { createStatusBar, guarded, showHint } from "./ui/statusBar.ts";
import { Toolbar } from "./ui/toolbar.ts";
import { el } from "./ui/dom.ts";
import { poseToJson } from "./state/poseJson.ts";

export interface App {
  /** The default figure's model (the body shown is `store.model`: it follows the project's avatar). */
  readonly model: BodyModel;
  readonly store: DocumentStore;
  readonly ui: UiState;
  readonly layout: AppLayout;
  readonly menuBar: MenuBar;
  readonly viewport: Viewport;
  /** The default figure built at start (the body shown is `figureSlot.shown`). */
  readonly figure: Figure;
  /** The body in the viewport: the default figure or the user's avatar (scene/figureSlot.ts). */
  readonly figureSlot: FigureSlot;
  /** Which body the document is shown on, and the avatar files opened (state/avatarSession.ts). */
  readonly avatars: AvatarSession;
  readonly handles: IkHandles;
  readonly pointer: PointerTools;
  readonly gizmo: RotateGizmo;
  /** The collision body drawn on request (toolbar "Collision body"). */
  readonly collisionView: CollisionView;
  /** The keyboard shortcuts (the key handler and the help overlay read this list): push to add. */
  readonly shortcuts: Shortcut[];
  /** Call after changing anything the panels show outside a store edit. */
  requestSync(): void;
}

export function createApp(host: HTMLElement): App {
  const model = createBodyModel();
  const avatars = new AvatarSession(model);
  const rig = new Rig(model);
  rig.modelOf = avatars.modelOf;
  const store = new DocumentStore(model, rig, createAppDocument(model));
  const ui = new UiState();
  const layout = createLayout(host);
  const status = createStatusBar();
  layout.footer.append(status);

  const viewport = new Viewport(layout.viewportHost);
  const splitLabels = new SplitViewLabels(layout.viewportHost);
  const materials = {
    skin: new THREE.MeshStandardMaterial({ color: 0xd9a784, roughness: 0.65 }),
    selected: new THREE.MeshStandardMaterial({ color: 0xf0c27a, roughness: 0.5, emissive: 0x4a2a00 }),
  };
  const figure = new Figure(model, materials);
  const figureSlot = new FigureSlot(figure, model, materials);
  viewport.scene.add(figureSlot.root);
  viewport.placementFor = (preset) => (isCloseUp(preset) ? closeUpPlacement(preset, store.model, rig.fk) : null);
  const handles = new IkHandles();
  viewport.scene.add(handles.group);
  const pointer = new PointerTools(viewport, figureSlot, handles, store, ui);
  const gizmo = new RotateGizmo(viewport, store, ui);
  pointer.blockers.push(() => gizmo.hovered);
  pointer.moveGizmo = new MoveGizmo(viewport, store, ui);

  const menuBar = new MenuBar(["File", "Examples"]);
  menuBar.menu("File").add("Copy pose as JSON", () => guarded(() => void navigator.clipboard.writeText(JSON.stringify(poseToJson(store.model, store.doc.pose), null, 2))));
  for (const page of __EXAMPLE_PAGES__) menuBar.menu("Examples").addLink(page.title, page.path);
  layout.header.append(menuBar.element);

  const undo = () => {
    if (!pointer.dragging) store.undo();
  };
  const redo = () => {
    if (!pointer.dragging) store.redo();
  };
  const toggleHelp = () => ui.update({ helpOpen: !ui.value.helpOpen });
  /** Choosing the view already shown re-frames it (the camera may have been orbited away). */
  const preset = (camera: CameraPreset) => {
    const same = ui.value.camera === camera && ui.value.layout === "single";
    ui.update({ camera, layout: "single" });
    if (same) viewport.setPreset(camera);
  };
  const toolbar = new Toolbar(store, ui, { undo, redo, help: toggleHelp, preset });
  layout.header.append(toolbar.element);
  const collisionView = new CollisionView(store, () => viewport.requestRender());
  viewport.scene.add(collisionView.group);
  toolbar.element.append(el("div", { class: "group" }, [collisionView.button]));

  const ikPanels = [new ArmIkPanel(store, ui, "right"), new ArmIkPanel(store, ui, "left")];
  for (const p of ikPanels) layout.leftPanel.append(p.element);
  const handPanel = new HandPanel(store);
  const fkPanel = new FkPanel(store, ui);
  layout.rightPanel.append(handPanel.element, fkPanel.element);

  const shortcuts = createShortcuts({
    undo,
    redo,
    escape: () => {
      if (pointer.cancelDrag() || gizmo.cancel()) return;
      ui.update({ pickMode: "select", helpOpen: false });
    },
    preset,
    frame: () => frameSelection(viewport, store, ui),
    move: () => void pointer.grab(ui.value.activeArm),
    confirm: () => void pointer.confirmDrag(),
    moving: () => pointer.dragging,
    rotate: () => {
      if (ui.value.selectedJoint < 0) showHint(status, "Select a joint first (click the body); then R rotates it.");
      else ui.update({ gizmo: !ui.value.gizmo });
    },
    split: () => ui.update({ layout: ui.value.layout === "split" ? "single" : "split" }),
    mirror: () => guarded(() => store.apply(mirrorPose, {})),
    reset: () => guarded(() => store.apply(resetDocument, {})),
    pickArticulator: () => ui.update({ pickMode: ui.value.pickMode === "articulator" ? "select" : "articulator" }),
    snapToBody: () => ui.update({ pickMode: ui.value.pickMode === "snap" ? "select" : "snap" }),
    switchArm: () => ui.update({ activeArm: ui.value.activeArm === "left" ? "right" : "left" }),
    help: toggleHelp,
  });
  for (const [axis, name] of ["X", "Y", "Z"].entries()) {
    shortcuts.push({
      keys: `${name} (dragging a target)`,
      description: `Hold the target to the world ${name} axis (again: free); only ${name.toLowerCase()} changes`,
      match: (e) => pointer.dragging && !e.ctrlKey && !e.metaKey && !e.altKey && e.key.toLowerCase() === name.toLowerCase(),
      run: () => void pointer.constrain(axis as 0 | 1 | 2),
    });
  }
  const closeHelp = () => ui.update({ helpOpen: false });
  const helpOverlay = createHelpOverlay(shortcuts, closeHelp);
  layout.overlays.append(helpOverlay);
  window.addEventListener("keydown", (e) => {
    if (e.key !== "Escape" && isTyping(e)) return;
    const s = shortcuts.find((k) => k.match(e));
    if (!s) return;
    e.preventDefault();
    s.run();
  });

  // Scene objects follow the document at once (cheap); panels follow at the next frame.
  let panelsDirty = true;
  const syncScene = () => {
    figureSlot.follow(avatars.bodyOf(store.doc.project));
    figureSlot.update(rig.fk, store.doc.pose);
    handles.update(rig);
    gizmo.follow();
    collisionView.update();
    panelsDirty = true;
    viewport.requestRender();
  };
  store.subscribe(syncScene);
  viewport.onBeforeRender(() => {
    if (!panelsDirty) return;
    panelsDirty = false;
    for (const p of ikPanels) p.sync();
    handPanel.sync();
    fkPanel.sync();
    toolbar.sync();
  });

  const hints: Record<string, string> = {
    select: "Drag a target sphere for IK, an elbow ring for elevation; click the body to select a joint.",
    articulator: "Click a point on the hand or a finger: it becomes the articulator.",
    snap: "Click the body: the active arm's target snaps there and follows it.",
  };
  ui.subscribe((changed) => {
    const v = ui.value;
    if (changed.has("camera") || changed.has("layout")) {
      viewport.setLayout(v.layout);
      splitLabels.show(v.layout === "split");
      if (changed.has("camera")) viewport.setPreset(v.camera);
      viewport.requestRender();
    }
    if (changed.has("selectedJoint")) {
      figureSlot.setSelected(v.selectedJoint);
      gizmo.follow();
      viewport.requestRender();
    }
    if (changed.has("gizmo")) gizmo.follow();
    if (changed.has("helpOpen")) {
      // Rebuilt on opening: features mounted later add their shortcuts to the list.
      if (v.helpOpen) helpOverlay.replaceChildren(...createHelpOverlay(shortcuts, closeHelp).childNodes);
      helpOverlay.hidden = !v.helpOpen;
    }
    if (changed.has("pickMode")) {
      showHint(status, hints[v.pickMode]);
      layout.viewportHost.dataset.pick = v.pickMode;
    }
  });
  showHint(status, hints.select);
  syncScene();

  return { model, store, ui, layout, menuBar, viewport, figure, figureSlot, avatars, handles, pointer, gizmo, collisionView, shortcuts, requestSync: syncScene };
}
