/**
 * Mounts the animation features into the app: the timeline panel (bottom), project files and
 * the Examples menu, autosave, and reference footage. Returns the pieces for tests and the page.
 */
import type { App } from "../app.ts";
import { showBottomPanel } from "../ui/layout.ts";
import { Autosave } from "./autosave.ts";
import { Playback } from "./playback.ts";
import { ProjectFiles } from "./projectFiles.ts";
import { ReferenceFootage } from "./referenceFootage.ts";
import { TimelinePanel } from "./timelinePanel.ts";
import { TimelineState } from "./timelineState.ts";
import { FacePanel } from "./facePanel.ts";
import { FaceView } from "./faceView.ts";
import { addTimelineShortcuts } from "./timelineShortcuts.ts";
import { followUndoTime } from "./undoTime.ts";
import { AutoKey } from "./autoKey.ts";
import { KeyBoxSelect } from "./keyBoxSelect.ts";
import { KeyRetimeDrag } from "./keyRetimeDrag.ts";
import { TimeControls } from "./timeControls.ts";
import "./timeline.css";

export interface Timeline {
  readonly state: TimelineState;
  readonly playback: Playback;
  readonly panel: TimelinePanel;
  readonly files: ProjectFiles;
  readonly autosave: Autosave;
  readonly footage: ReferenceFootage;
  readonly face: FacePanel;
  readonly autoKey: AutoKey;
}

export function mountTimeline(app: App): Timeline {
  const state = new TimelineState();
  const playback = new Playback(app, state);
  const footage = new ReferenceFootage(app, state);
  const autoKey = new AutoKey(app, state, playback);
  const boxSelect = new KeyBoxSelect(app.layout.bottomPanel, state);
  const retimeDrag = new KeyRetimeDrag(app, state, app.layout.bottomPanel);
  const timeControls = new TimeControls(app, state, playback);
  const panel = new TimelinePanel(app, state, playback, { autoKey, boxSelect, retimeDrag, timeControls }, [footage.controls]);
  app.layout.bottomPanel.append(panel.element);
  const face = new FacePanel(app, state, playback, new FaceView(app, state), {
    boxSelect,
    retimeDrag,
    copy: () => panel.copySelected(),
    paste: () => panel.paste(),
    delete: () => panel.deleteSelected(),
  });
  app.layout.bottomPanel.append(face.element);
  showBottomPanel(app.layout);
  const files = new ProjectFiles(app, state, playback);
  const autosave = new Autosave(app, files);
  followUndoTime(app, state, playback);
  addTimelineShortcuts(app, state, playback, panel);
  return { state, playback, panel, files, autosave, footage, face, autoKey };
}
