/**
 * The animator's views of the animation around the playhead: onion skins (ghosts at frame
 * offsets) and motion trails (each contact point's path with key markers), with their controls
 * in the header: two toggles with short labels ("Onion", "Trails") and the offsets in a popover
 * (▾), so the header keeps one row. View settings only: not saved, not undone.
 */
import type { Side } from "../../core/boneNames.ts";
import type { App } from "../app.ts";
import { MotionTrails } from "../scene/motionTrails.ts";
import { parseOnionOffsets } from "../scene/onionOffsets.ts";
import { OnionSkins } from "../scene/onionSkins.ts";
import { compactButton, el } from "../ui/dom.ts";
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

  // Short labels with their full names as accessible names, and the offsets in a popover, so the
  // header stays one row at a 1440 px window (e2e/app-load.e2e.ts).
  const onionButton = compactButton("Onion", "Onion skins", () => onion.setEnabled(!onion.enabled), {
    "aria-pressed": "false",
    class: "onion-toggle",
    title: "Onion skins: translucent ghosts of the animation at the frame offsets beside it (past blue, future green); ▾ sets the offsets",
  });
  const offsets = el("input", { type: "text", value: onion.offsets.join(" "), "aria-label": "onion skin offsets (frames)", class: "onion-offsets", title: "Frames from the playhead, e.g. -2 -1 1 2" });
  const popover = el("div", { id: "onion-offsets-popover", popover: "auto", class: "onion-popover", role: "group", "aria-label": "Onion skin offsets" }, [
    el("label", { class: "field-label", text: "Offsets (frames)" }, [offsets]),
    el("div", { class: "hint", text: "Whole frames from the playhead, −120…120, at most 8; Enter applies" }),
  ]);
  const offsetsButton = compactButton("▾", "Onion skin offsets", () => undefined, { popovertarget: popover.id, class: "onion-more", title: "" });
  const showOffsets = () => offsetsButton.setAttribute("title", `Onion skin offsets: ${onion.offsets.join(" ")} frames`);
  showOffsets();
  offsets.addEventListener("change", () =>
    guarded(() => {
      try {
        onion.setOffsets(parseOnionOffsets(offsets.value));
        if (popover.matches(":popover-open")) popover.hidePopover(); // applied: done (a refusal keeps it open)
      } finally {
        offsets.value = onion.offsets.join(" ");
        showOffsets();
      }
    }),
  );
  // The popover opens under its button (top layer: not clipped by the header), the field focused.
  popover.addEventListener("toggle", (e) => {
    if ((e as ToggleEvent).newState !== "open") return;
    const r = offsetsButton.getBoundingClientRect();
    popover.style.top = `${Math.round(r.bottom + 4)}px`;
    popover.style.left = `${Math.round(Math.max(4, Math.min(r.left, window.innerWidth - popover.offsetWidth - 4)))}px`;
    offsets.focus();
    offsets.select();
  });
  // Escape cancels: the typed text goes back to the offsets in use, the popover closes and the
  // focus returns to ▾ (the app's own Escape handling would otherwise cancel the close request).
  popover.addEventListener("keydown", (e) => {
    if (e.key !== "Escape") return;
    offsets.value = onion.offsets.join(" ");
    popover.hidePopover();
    offsetsButton.focus();
  });
  const trailsButton = compactButton("Trails", "Motion trails", () => trails.setEnabled(!trails.enabled), {
    "aria-pressed": "false",
    title: "Motion trails: the path of each contact point (articulator) over the play range, with a dot at each key",
  });
  const sync = () => {
    onionButton.setAttribute("aria-pressed", String(onion.enabled));
    trailsButton.setAttribute("aria-pressed", String(trails.enabled));
  };
  onionButton.addEventListener("click", sync);
  trailsButton.addEventListener("click", sync);
  const element = el("div", { class: "animator-views", role: "group", "aria-label": "Animator views" }, [onionButton, offsetsButton, trailsButton, popover]);
  app.layout.header.append(element);
  return { onion, trails, element };
}
