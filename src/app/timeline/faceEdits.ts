/**
 * The face tracks' named edits (undoable like every timeline edit: each parses the document's
 * project, changes it through the animation library and writes it back as new JSON).
 */
import {
  type GazeTargetSpec,
  type MarkerMapping,
  type MarkerName,
  applyMarker,
  checkMarkerMapping,
  createGazeTarget,
  keyExpression,
  keyGaze,
  removeFaceKey,
} from "../../animation/index.ts";
import { type Project, projectFromJson, projectToJson } from "../../formats/projectDocument.ts";
import { type EditContext, defineEdit } from "../state/editRegistry.ts";
import { snapToFrame } from "./timelineEdits.ts";

function editProject(ctx: EditContext, change: (project: Project) => void): void {
  const project = projectFromJson(ctx.doc.project);
  change(project);
  ctx.doc.project = projectToJson(project);
}

export const keyExpressionEdit = defineEdit<{ expression: string; time: number; weight: number }>({
  name: "face.keyExpression",
  label: "Key expression",
  apply(ctx, { expression, time, weight }) {
    editProject(ctx, (p) => void keyExpression(p.face, { expression, time: snapToFrame(time, p.fps), weight }));
  },
});

export const keyGazeEdit = defineEdit<{ time: number; target: GazeTargetSpec }>({
  name: "face.keyGaze",
  label: "Key gaze",
  apply(ctx, { time, target }) {
    editProject(ctx, (p) => void keyGaze(p.face, { time: snapToFrame(time, p.fps), target: createGazeTarget(p.model, target) }));
  },
});

export const deleteFaceKeysEdit = defineEdit<{ ids: readonly string[] }>({
  name: "face.deleteKeys",
  label: "Delete face keys",
  apply(ctx, { ids }) {
    editProject(ctx, (p) => {
      for (const id of ids) removeFaceKey(p.face, id);
    });
  },
});

export const setFaceInterpolationEdit = defineEdit<{ ids: readonly string[]; mode: "blend" | "hold" }>({
  name: "face.setInterpolation",
  label: "Set face segment",
  apply(ctx, { ids, mode }) {
    editProject(ctx, (p) => {
      const set = new Set(ids);
      for (const t of p.face.expressions) for (const k of t.keys) if (set.has(k.id)) k.interpolation.mode = mode;
      for (const k of p.face.gaze) if (set.has(k.id)) k.interpolation.mode = mode;
    });
  },
});

/** The notices of the last marker applied (an expression the avatar lacks), for the panel to show. */
export const markerNotices: { last: string[] } = { last: [] };

export const applyMarkerEdit = defineEdit<{ marker: MarkerName; start: number; end: number; mapping: MarkerMapping; available: readonly string[] }>({
  name: "face.applyMarker",
  label: "Apply non-manual marker",
  apply(ctx, { marker, start, end, mapping, available }) {
    editProject(ctx, (p) => {
      markerNotices.last = applyMarker(p.animation, p.face, { marker, start: snapToFrame(start, p.fps), end: snapToFrame(end, p.fps), mapping, available }).notices;
    });
  },
});

export const setMarkerMappingEdit = defineEdit<{ avatar: string; marker: MarkerName; mapping: MarkerMapping | null }>({
  name: "face.setMarkerMapping",
  label: "Edit marker mapping",
  apply(ctx, { avatar, marker, mapping }) {
    if (mapping) checkMarkerMapping(mapping, `mapping`);
    editProject(ctx, (p) => {
      const mine = { ...(p.markers[avatar] ?? {}) };
      if (mapping) mine[marker] = structuredClone(mapping);
      else delete mine[marker];
      p.markers = { ...p.markers, [avatar]: mine };
      if (Object.keys(mine).length === 0) delete p.markers[avatar];
    });
  },
});
