/**
 * Onion skins: translucent ghost figures of the animation at chosen frame offsets from the
 * playhead (past ones blue, future ones green, fainter further away). A ghost is the default
 * figure with one flat translucent material, drawn behind the live figure where they coincide
 * (polygon offset), so only what moved shows. Ghosts are re-posed only when the animation, the
 * playhead or the offsets change — never for an orbit, a hover or a drag in between — and built
 * only when first shown.
 */
import * as THREE from "three";
import type { BodyModel } from "../../core/bodyModel.ts";
import type { ProjectJson } from "../../formats/projectDocument.ts";
import type { DocumentStore } from "../state/documentStore.ts";
import { Figure } from "./figure.ts";
import { PoseSampler } from "./poseSampler.ts";
import type { Viewport } from "./viewport.ts";

const PAST = 0x5b8cff;
const FUTURE = 0x4fdc8a;

function nearerCounts(offsets: readonly number[]): number[] {
  return offsets.map((offset) => offsets.filter((o) => Math.sign(o) === Math.sign(offset) && Math.abs(o) < Math.abs(offset)).length);
}

interface Ghost {
  readonly figure: Figure;
  readonly material: THREE.MeshStandardMaterial;
}

export class OnionSkins {
  readonly group = new THREE.Group();
  /** Times (s) the ghosts show, in offset order; NaN for one outside the play range. */
  readonly shownTimes: number[] = [];
  /** How many times the ghosts were re-posed (tests: stays put while only the view changes). */
  reposes = 0;
  private readonly ghosts: Ghost[] = [];
  private readonly sampler: PoseSampler;
  private offsetList: number[] = [-2, -1, 1, 2];
  /** Per offset: how many offsets on its side are nearer the playhead (it is drawn fainter). */
  private nearer: number[] = nearerCounts(this.offsetList);
  private on = false;
  private posedProject: ProjectJson | null = null;
  private posedTime = Number.NaN;
  private posedOffsets: number[] | null = null;

  constructor(
    private model: BodyModel,
    private readonly store: DocumentStore,
    private readonly viewport: Viewport,
    /** The playhead (s) and the frame rate. */
    private readonly clock: { time(): number; fps(): number },
  ) {
    this.sampler = new PoseSampler(model);
    this.group.name = "onion-skins";
    this.group.visible = false;
    viewport.scene.add(this.group);
    viewport.onBeforeRender(() => this.follow());
  }

  get enabled(): boolean {
    return this.on;
  }

  get offsets(): readonly number[] {
    return this.offsetList;
  }

  setEnabled(on: boolean): void {
    this.on = on;
    this.group.visible = on;
    this.viewport.requestRender();
  }

  setOffsets(frames: readonly number[]): void {
    this.offsetList = [...frames];
    this.nearer = nearerCounts(this.offsetList);
    this.viewport.requestRender();
  }

  /** Call when the playhead moved (the viewport may have no other reason to draw). */
  playheadMoved(): void {
    if (this.on) this.viewport.requestRender();
  }

  /** Before each frame: re-poses the ghosts if the animation, the playhead or the offsets changed. */
  private follow(): void {
    if (!this.on) return;
    const doc = this.store.doc;
    const time = this.clock.time();
    if (this.store.model !== this.model) this.rebuildFor(this.store.model);
    if (doc.project === this.posedProject && time === this.posedTime && this.offsetList === this.posedOffsets) return;
    this.posedProject = doc.project;
    this.posedTime = time;
    this.posedOffsets = this.offsetList;
    this.reposes++;
    const keyed = this.sampler.hasKeys(doc);
    const end = keyed ? this.sampler.duration(doc) : 0;
    const fps = this.clock.fps();
    this.shownTimes.length = 0;
    // Runs on every frame of playback: no allocation past the first build of each ghost.
    for (let i = 0; i < this.offsetList.length; i++) {
      const offset = this.offsetList[i];
      const ghost = this.ghost(i, offset, this.nearer[i]);
      const t = Math.round(time * fps) / fps + offset / fps;
      const inside = keyed && t >= -1e-9 && t <= end + 1e-9;
      ghost.figure.root.visible = inside;
      this.shownTimes.push(inside ? t : Number.NaN);
      if (inside) ghost.figure.update(this.sampler.sample(doc, Math.max(0, t)));
    }
    for (let i = this.offsetList.length; i < this.ghosts.length; i++) this.ghosts[i].figure.root.visible = false;
  }

  /** The body changed (an avatar was opened or closed): ghosts are built again on its proportions. */
  private rebuildFor(model: BodyModel): void {
    this.model = model;
    for (const g of this.ghosts) {
      this.group.remove(g.figure.root);
      g.figure.root.traverse((o) => {
        if (o instanceof THREE.Mesh) o.geometry.dispose();
      });
      g.material.dispose();
    }
    this.ghosts.length = 0;
    this.posedProject = null;
  }

  /** The i-th ghost, built on first use, tinted for its offset and fainter behind `nearer` others on its side. */
  private ghost(i: number, offset: number, nearer: number): Ghost {
    let g = this.ghosts[i];
    if (!g) {
      const throwaway = () => new THREE.MeshStandardMaterial();
      const figure = new Figure(this.model, { skin: throwaway(), selected: throwaway() });
      const material = new THREE.MeshStandardMaterial({ transparent: true, depthWrite: false, roughness: 0.8, polygonOffset: true, polygonOffsetFactor: 2, polygonOffsetUnits: 8 });
      figure.root.traverse((o) => {
        if (o instanceof THREE.Mesh) {
          o.material = material;
          o.castShadow = false;
          o.raycast = () => {}; // ghosts never take a click
        }
      });
      figure.root.name = `onion-skin-${i}`;
      g = { figure, material };
      this.ghosts[i] = g;
      this.group.add(figure.root);
    }
    g.material.color.set(offset < 0 ? PAST : FUTURE);
    g.material.opacity = Math.max(0.12, 0.42 - 0.1 * nearer);
    g.figure.root.renderOrder = -nearer;
    return g;
  }
}
