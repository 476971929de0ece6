/**
 * The animator's views of the animation around the playhead: onion skins (ghosts at frame
 * offsets) and motion trails (each contact point's path with key markers), with their controls
 * in the header: two toggles and the offsets field. View settings only: not saved, not undone.
 */
import type { Side } from "../../core/boneNames.ts";
import type { App } from "../app.ts";
import { MotionTrails } from "../scene/motionTrails.ts";
import { parseOnionOffsets } from "../scene/onionOffsets.ts";
import { OnionSkins } from "../scene/onionSkins.ts";
import { button, el } from "../ui/dom.ts";
import { guarded } from "../ui/statusBar.ts";
import { playableProject } from "./playableProject.ts";
import type { TimelineState } from "./timelineState.ts";

export interface AnimatorViews {
  readonly onion: OnionSkins;
  readonly trails: MotionTrails;
  readonly element: HTMLElement;
}

/** What the dev hook reports of the animator views (docs/app.md). */
export function animatorViewsSnapshot(v: AnimatorViews) {
  const sides: Side[] = ["left", "right"];
  return {
    onion: { enabled: v.onion.enabled, offsets: [...v.onion.offsets], times: [...v.onion.shownTimes], reposes: v.onion.reposes },
    trails: { enabled: v.trails.enabled, resamples: v.trails.resamples, ...Object.fromEntries(sides.map((s) => [s, v.trails.trail(s)])) } as {
      enabled: boolean;
      resamples: number;
    } & Record<Side, ReturnType<MotionTrails["trail"]>>,
  };
}

export function mountAnimatorViews(app: App, state: TimelineState): AnimatorViews {
  const onion = new OnionSkins(app.model, app.store, app.viewport, {
    time: () => state.value.time,
    fps: () => playableProject(app.store.doc.project).project.fps,
  });
  const trails = new MotionTrails(app.model, app.store, app.viewport, () => state.value.range);
  state.subscribe((changed) => {
    if (changed.has("time")) onion.playheadMoved();
    if (changed.has("range") && trails.enabled) app.viewport.requestRender(); // the trails follow the play range
  });

  const onionButton = button("Onion skins", () => onion.setEnabled(!onion.enabled), {
    "aria-pressed": "false",
    title: "Show translucent ghosts of the animation at the frame offsets beside it (past blue, future green)",
  });
  const offsets = el("input", { type: "text", value: onion.offsets.join(" "), "aria-label": "onion skin offsets (frames)", class: "onion-offsets", title: "Frames from the playhead, e.g. -2 -1 1 2" });
  offsets.addEventListener("change", () =>
    guarded(() => {
      try {
        onion.setOffsets(parseOnionOffsets(offsets.value));
      } finally {
        offsets.value = onion.offsets.join(" ");
      }
    }),
  );
  const trailsButton = button("Motion trails", () => trails.setEnabled(!trails.enabled), {
    "aria-pressed": "false",
    title: "Show the path of each contact point (articulator) over the play range, with a dot at each key",
  });
  const sync = () => {
    onionButton.setAttribute("aria-pressed", String(onion.enabled));
    trailsButton.setAttribute("aria-pressed", String(trails.enabled));
  };
  onionButton.addEventListener("click", sync);
  trailsButton.addEventListener("click", sync);
  const element = el("div", { class: "animator-views", role: "group", "aria-label": "Animator views" }, [onionButton, offsets, trailsButton]);
  app.layout.header.append(element);
  return { onion, trails, element };
}
