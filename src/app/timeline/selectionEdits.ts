/**
 * Edits of a key selection that spans body and face tracks: retime (move or scale, refused as a
 * whole when two keys of a track would meet — the one edit that changes key times, for the UI
 * and for scripts alike), paste body and face keys together, mirror a time
 * range left ↔ right, and key several parts at once (auto-key, the unkeyed-changes question).
 * Each is one undo step.
 */
import { type FaceKeyCopy, type TrackName, cloneKey, insertKey, mirrorAnimationRange, newKeyId, pasteFaceKeys, retimeKeys, scaleAbout } from "../../animation/index.ts";
import { projectFromJson } from "../../formats/projectDocument.ts";
import { defineEdit } from "../state/editRegistry.ts";
import { addKeyEdit, deleteKeysEdit, editProject, snapToFrame } from "./timelineEdits.ts";
import { deleteFaceKeysEdit } from "./faceEdits.ts";

export type Retime = { readonly delta: number } | { readonly pivot: number; readonly factor: number };

export const retimeSelectionEdit = defineEdit<{ ids: readonly string[]; retime: Retime }>({
  name: "timeline.retimeSelection",
  label: "Retime keys",
  apply(ctx, { ids, retime }) {
    editProject(ctx, (p) => {
      const map = "delta" in retime ? (t: number) => t + retime.delta : scaleAbout(retime.pivot, retime.factor);
      retimeKeys(p.animation, p.face, ids, map, (t) => snapToFrame(t, p.fps), p.fps);
    });
  },
});

/** Pastes body keys (key JSON) and face keys with the earliest of them all at `time`. */
export const pasteSelectionEdit = defineEdit<{ keys: readonly unknown[]; face: readonly FaceKeyCopy[]; time: number }>({
  name: "timeline.paste",
  label: "Paste keys",
  apply(ctx, { keys, face, time }) {
    editProject(ctx, (p) => {
      const source = projectFromJson({ version: 1, model: { stature: p.model.stature }, keys });
      const copies = Object.values(source.animation.tracks).flatMap((t) => t.keys);
      const start = Math.min(...copies.map((k) => k.time), ...face.map((k) => k.time));
      if (!Number.isFinite(start)) return;
      for (const key of copies) insertKey(p.animation, cloneKey(key, newKeyId(p.animation), snapToFrame(time + key.time - start, p.fps)));
      if (face.length > 0) pasteFaceKeys(p.model, p.face, face, time, (t) => snapToFrame(t, p.fps), start);
    });
  },
});

export const mirrorRangeEdit = defineEdit<{ start: number; end: number }>({
  name: "timeline.mirrorRange",
  label: "Mirror animation left ↔ right",
  apply(ctx, { start, end }) {
    editProject(ctx, (p) => void mirrorAnimationRange(p.animation, p.face, start, end));
  },
});

/** Keys each of `tracks` from the current pose at `time` (one undo step). */
export const keyTracksEdit = defineEdit<{ tracks: readonly TrackName[]; time: number }>({
  name: "timeline.keyTracks",
  label: "Key changed parts",
  apply(ctx, { tracks, time }) {
    for (const part of tracks) addKeyEdit.apply(ctx, { part, time });
  },
});

/** Deletes body and face keys by id (unknown ids are ignored). */
export const deleteSelectionEdit = defineEdit<{ ids: readonly string[] }>({
  name: "timeline.deleteSelection",
  label: "Delete keys",
  apply(ctx, { ids }) {
    deleteKeysEdit.apply(ctx, { ids });
    deleteFaceKeysEdit.apply(ctx, { ids });
  },
});
