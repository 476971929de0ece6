/**
 * The document store: the only way the document changes. Every change is a named edit inside a
 * transaction (Theatre.js style). A one-shot `apply` is a transaction of one edit; a drag opens
 * a temporary transaction with `begin`, applies edits to the live document on every move,
 * and is one undo step on `commit` or rolled back on `discard` (Escape). Undo and redo restore
 * whole snapshots, so the poses they give back are bit-exact.
 */
import type { BodyModel } from "../../core/bodyModel.ts";
import { type AppDocument, cloneDocument } from "./appDocument.ts";
import type { EditContext, EditDef } from "./editRegistry.ts";
import type { Rig } from "./rig.ts";

export type ChangeKind = "edit" | "commit" | "discard" | "undo" | "redo" | "load";

/** A change notice. The object is reused between notices: read it, don't keep it. */
export interface StoreChange {
  kind: ChangeKind;
  label: string;
  /** True while a transaction is open (the document shows uncommitted work). */
  temporary: boolean;
}

export type StoreListener = (change: Readonly<StoreChange>) => void;

interface Step {
  readonly label: string;
  readonly before: AppDocument;
  readonly after: AppDocument;
}

export interface Transaction {
  readonly label: string;
  apply<P>(edit: EditDef<P>, payload: P): void;
  commit(): void;
  discard(): void;
  readonly open: boolean;
}

export class DocumentStore {
  private current: AppDocument;
  private readonly undoStack: Step[] = [];
  private readonly redoStack: Step[] = [];
  private readonly listeners: StoreListener[] = [];
  private readonly change: StoreChange = { kind: "edit", label: "", temporary: false };
  private tx: TransactionImpl | null = null;
  private ctx: EditContext;

  constructor(
    model: BodyModel,
    readonly rig: Rig,
    doc: AppDocument,
  ) {
    this.current = doc;
    if (rig.model !== model) throw new Error("store: the rig is made for another model");
    this.ctx = contextOf(doc, rig);
    rig.settle(doc);
  }

  /** The body model on screen: the rig's (it follows the document's project, see Rig.modelOf). */
  get model(): BodyModel {
    return this.rig.model;
  }

  get doc(): AppDocument {
    return this.current;
  }

  get inTransaction(): boolean {
    return this.tx !== null;
  }

  /** One edit as one undo step. */
  apply<P>(edit: EditDef<P>, payload: P): void {
    const tx = this.begin(edit.label);
    try {
      tx.apply(edit, payload);
    } catch (e) {
      tx.discard();
      throw e;
    }
    tx.commit();
  }

  /** Opens a transaction; edits show at once and become one undo step on commit. */
  begin(label: string): Transaction {
    if (this.tx) throw new Error(`transaction: "${this.tx.label}" is still open; commit or discard it before "${label}"`);
    this.tx = new TransactionImpl(this, label, cloneDocument(this.current));
    return this.tx;
  }

  /** The open transaction, if any (for Escape). */
  get openTransaction(): Transaction | null {
    return this.tx;
  }

  get canUndo(): boolean {
    return this.undoStack.length > 0 && !this.tx;
  }

  get canRedo(): boolean {
    return this.redoStack.length > 0 && !this.tx;
  }

  get undoLabel(): string | undefined {
    return this.undoStack[this.undoStack.length - 1]?.label;
  }

  get redoLabel(): string | undefined {
    return this.redoStack[this.redoStack.length - 1]?.label;
  }

  undo(): boolean {
    if (!this.canUndo) return false;
    const step = this.undoStack.pop()!;
    this.redoStack.push(step);
    this.restore(step.before, "undo", step.label);
    return true;
  }

  redo(): boolean {
    if (!this.canRedo) return false;
    const step = this.redoStack.pop()!;
    this.undoStack.push(step);
    this.restore(step.after, "redo", step.label);
    return true;
  }

  /** Replaces the document (e.g. a file opened) and clears the history. */
  load(doc: AppDocument, label = "Open"): void {
    this.tx?.discard();
    this.undoStack.length = 0;
    this.redoStack.length = 0;
    this.current = doc;
    this.ctx = contextOf(doc, this.rig);
    this.rig.settle(doc);
    this.notify("load", label, false);
  }

  subscribe(listener: StoreListener): () => void {
    this.listeners.push(listener);
    return () => {
      const i = this.listeners.indexOf(listener);
      if (i >= 0) this.listeners.splice(i, 1);
    };
  }

  /** @internal used by transactions */
  runEdit<P>(edit: EditDef<P>, payload: P, label: string): void {
    edit.apply(this.ctx, payload);
    this.rig.settle(this.current);
    this.notify("edit", label, true);
  }

  /** @internal */
  finish(tx: TransactionImpl, keep: boolean): void {
    this.tx = null;
    if (keep) {
      if (!tx.edited) return;
      this.undoStack.push({ label: tx.label, before: tx.before, after: cloneDocument(this.current) });
      this.redoStack.length = 0;
      this.notify("commit", tx.label, false);
    } else {
      if (tx.edited) this.restoreInPlace(tx.before);
      this.notify("discard", tx.label, false);
    }
  }

  private restore(snapshot: AppDocument, kind: ChangeKind, label: string): void {
    this.restoreInPlace(snapshot);
    this.notify(kind, label, false);
  }

  /** Snapshots stay immutable: the live document is always a copy. No re-solve: the pose is exact. */
  private restoreInPlace(snapshot: AppDocument): void {
    this.current = cloneDocument(snapshot);
    this.ctx = contextOf(this.current, this.rig);
    this.rig.evaluate(this.current);
  }

  private notify(kind: ChangeKind, label: string, temporary: boolean): void {
    const c = this.change;
    c.kind = kind;
    c.label = label;
    c.temporary = temporary;
    for (let i = 0; i < this.listeners.length; i++) this.listeners[i](c);
  }
}

/** An edit's context; its model is the rig's at the time the edit runs. */
function contextOf(doc: AppDocument, rig: Rig): EditContext {
  return {
    get model() {
      return rig.model;
    },
    doc,
    rig,
  };
}

class TransactionImpl implements Transaction {
  edited = false;
  open = true;

  constructor(
    private readonly store: DocumentStore,
    readonly label: string,
    readonly before: AppDocument,
  ) {}

  apply<P>(edit: EditDef<P>, payload: P): void {
    if (!this.open) throw new Error(`transaction: "${this.label}" is already closed`);
    this.edited = true;
    this.store.runEdit(edit, payload, this.label);
  }

  commit(): void {
    if (!this.open) return;
    this.open = false;
    this.store.finish(this, true);
  }

  discard(): void {
    if (!this.open) return;
    this.open = false;
    this.store.finish(this, false);
  }
}
