/**
 * Key selection as plain functions: which key markers a box drawn over the lanes takes (body
 * and face lanes alike), and how a new set of hits combines with the selection.
 */
export interface MarkerBox {
  readonly id: string;
  /** The marker's centre, page pixels. */
  readonly x: number;
  readonly y: number;
}

export interface Rect {
  readonly left: number;
  readonly top: number;
  readonly right: number;
  readonly bottom: number;
}

/** The rectangle spanned by two corners, in any order. */
export function rectFrom(x0: number, y0: number, x1: number, y1: number): Rect {
  return { left: Math.min(x0, x1), top: Math.min(y0, y1), right: Math.max(x0, x1), bottom: Math.max(y0, y1) };
}

/** Ids of the markers whose centre is inside `rect` (edges included). */
export function markersInRect(markers: readonly MarkerBox[], rect: Rect): string[] {
  return markers.filter((m) => m.x >= rect.left && m.x <= rect.right && m.y >= rect.top && m.y <= rect.bottom).map((m) => m.id);
}

/** "replace": the hits; "add" (Shift): the selection and the hits; "toggle" (Ctrl): each hit flips. */
export function combineSelection(current: readonly string[], hits: readonly string[], mode: "replace" | "add" | "toggle"): string[] {
  if (mode === "replace") return [...new Set(hits)];
  if (mode === "add") return [...new Set([...current, ...hits])];
  const out = new Set(current);
  for (const h of new Set(hits)) {
    if (out.has(h)) out.delete(h);
    else out.add(h);
  }
  return [...out];
}
