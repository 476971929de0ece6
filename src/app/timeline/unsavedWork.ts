/**
 * Whether the document holds work that is not in a file: the committed project and pose are
 * compared with what was last saved or opened (the empty start counts as saved). Scrubbing or
 * playing writes the pose without a commit, so it never counts as unsaved work.
 */
import type { App } from "../app.ts";

function fingerprint(project: unknown, angles: Float64Array, root: ArrayLike<number>, rotation: ArrayLike<number>): string {
  return `${JSON.stringify(project)}|${Array.from(angles).join(",")}|${Array.from(root).join(",")}|${Array.from(rotation).join(",")}`;
}

export class UnsavedWork {
  private baseline: string;
  private committed: string;

  constructor(private readonly app: App) {
    this.baseline = this.current();
    this.committed = this.baseline;
    app.store.subscribe((c) => {
      if (c.kind === "commit" || c.kind === "undo" || c.kind === "redo" || c.kind === "load") this.committed = this.current();
    });
  }

  private current(): string {
    const { project, pose } = this.app.store.doc;
    return fingerprint(project, pose.angles, pose.rootPosition, pose.rootRotation);
  }

  /** True when the last committed state differs from the last saved or opened one. */
  get dirty(): boolean {
    return this.committed !== this.baseline;
  }

  /** Call after a save or an open: the committed state is now in a file. */
  markSaved(): void {
    this.committed = this.current();
    this.baseline = this.committed;
  }
}
