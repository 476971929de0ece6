/**
 * Named edits: every change to the document is one of these, applied through `DocumentStore`
 * (never by writing the document directly), so undo, redo and any future recording or scripting
 * see every change by name. New features add their edits with `defineEdit`.
 */
import type { BodyModel } from "../../core/bodyModel.ts";
import type { AppDocument } from "./appDocument.ts";
import type { Rig } from "./rig.ts";

export interface EditContext {
  readonly model: BodyModel;
  readonly doc: AppDocument;
  /** Recovered from the document before the edit runs; `settle` runs after it. */
  readonly rig: Rig;
}

export interface EditDef<P> {
  /** Unique id, e.g. "ik.setTarget". */
  readonly name: string;
  /** What undo/redo show, e.g. "Move target". */
  readonly label: string;
  /** Changes `ctx.doc` in place. Should allocate nothing when used in a drag. Throws naming the field on bad input. */
  apply(ctx: EditContext, payload: P): void;
}

const registry = new Map<string, EditDef<never>>();

export function defineEdit<P>(def: EditDef<P>): EditDef<P> {
  if (registry.has(def.name)) throw new Error(`edit: "${def.name}" is defined twice`);
  registry.set(def.name, def as EditDef<never>);
  return def;
}

export function findEdit(name: string): EditDef<unknown> | undefined {
  return registry.get(name) as EditDef<unknown> | undefined;
}

export function editNames(): string[] {
  return [...registry.keys()];
}
