/**
 * Motion trails: the path of each arm's contact point (articulator: the one its keys use) over the
 * play range (the one set on the timeline, else 0 … the last key), one sample a frame, with a
 * marker at every key time inside it of the tracks that move it (torso, that arm, that hand).
 * Drawn on top of the body. Re-sampled only when the animation, the play range or an articulator
 * setting changes — not when the playhead moves, nor during a drag.
 */
import * as THREE from "three";
import type { BodyModel } from "../../core/bodyModel.ts";
import type { Side } from "../../core/boneNames.ts";
import { vec3 } from "../../core/math/vec3.ts";
import type { ProjectJson } from "../../formats/projectDocument.ts";
import type { ArmSettings } from "../state/appDocument.ts";
import type { DocumentStore } from "../state/documentStore.ts";
import { type PlayRange, effectiveRange } from "../timeline/playRange.ts";
import { playableProject } from "../timeline/playableProject.ts";
import { PoseSampler } from "./poseSampler.ts";
import type { Viewport } from "./viewport.ts";

/** Samples per trail at most (a longer range is sampled more sparsely). */
export const MAX_TRAIL_SAMPLES = 2048;
const COLORS: Record<Side, number> = { right: 0xffa040, left: 0x40c8ff };
const SIDES: readonly Side[] = ["right", "left"];

/**
 * The sample times of a trail: every frame (at `fps`) of the play range — `range` when one is set,
 * else 0 … `duration` — evenly thinned to at most `MAX_TRAIL_SAMPLES`, its last frame always in.
 * None without keys.
 */
export function trailTimes(range: PlayRange | null, duration: number, fps: number, keyCount: number): number[] {
  if (keyCount === 0) return [];
  const r = effectiveRange(range, duration);
  const first = Math.round(r.start * fps);
  const last = Math.round(r.end * fps);
  // At most MAX_TRAIL_SAMPLES - 1 steps, so the last frame added after them still fits.
  const step = Math.max(1, Math.ceil((last - first) / (MAX_TRAIL_SAMPLES - 1)));
  const times: number[] = [];
  for (let f = first; f <= last; f += step) times.push(f / fps);
  if (last >= first && times[times.length - 1] !== last / fps) times.push(last / fps);
  return times;
}

interface Trail {
  readonly line: THREE.Line;
  readonly markers: THREE.Points;
  readonly linePositions: Float32Array;
  readonly markerPositions: Float32Array;
  /** Exact samples (world metres) and their times, and the key times, for the dev hook. */
  points: [number, number, number][];
  times: number[];
  keyTimes: number[];
  keyPoints: [number, number, number][];
}

export class MotionTrails {
  readonly group = new THREE.Group();
  /** How many times the trails were re-sampled (tests: not per frame). */
  resamples = 0;
  private readonly trails: Record<Side, Trail>;
  private readonly sampler: PoseSampler;
  private readonly p = vec3();
  private on = false;
  private sampledProject: ProjectJson | null = null;
  private sampledArms: readonly ArmSettings["articulator"][] = [];
  private sampledRange: PlayRange | null = null;

  /** `range`: the timeline's play range (null: none set). */
  constructor(
    model: BodyModel,
    private readonly store: DocumentStore,
    private readonly viewport: Viewport,
    private readonly range: () => PlayRange | null = () => null,
  ) {
    this.sampler = new PoseSampler(model);
    this.group.name = "motion-trails";
    this.group.visible = false;
    const make = (side: Side): Trail => {
      const linePositions = new Float32Array(MAX_TRAIL_SAMPLES * 3);
      const lg = new THREE.BufferGeometry();
      lg.setAttribute("position", new THREE.BufferAttribute(linePositions, 3));
      lg.setDrawRange(0, 0);
      const line = new THREE.Line(lg, new THREE.LineBasicMaterial({ color: COLORS[side], depthTest: false, transparent: true, opacity: 0.95 }));
      const markerPositions = new Float32Array(MAX_TRAIL_SAMPLES * 3);
      const mg = new THREE.BufferGeometry();
      mg.setAttribute("position", new THREE.BufferAttribute(markerPositions, 3));
      mg.setDrawRange(0, 0);
      const markers = new THREE.Points(mg, new THREE.PointsMaterial({ color: 0xffffff, size: 7, sizeAttenuation: false, depthTest: false, transparent: true }));
      for (const o of [line, markers]) {
        o.renderOrder = 11;
        o.frustumCulled = false;
        o.raycast = () => {};
        this.group.add(o);
      }
      return { line, markers, linePositions, markerPositions, points: [], times: [], keyTimes: [], keyPoints: [] };
    };
    this.trails = { right: make("right"), left: make("left") };
    viewport.scene.add(this.group);
    viewport.onBeforeRender(() => this.follow());
  }

  get enabled(): boolean {
    return this.on;
  }

  setEnabled(on: boolean): void {
    this.on = on;
    this.group.visible = on;
    this.viewport.requestRender();
  }

  /** The sampled trail of `side`: points a frame apart, their times, and the key markers. */
  trail(side: Side): { points: [number, number, number][]; times: number[]; keyTimes: number[]; keyPoints: [number, number, number][] } {
    const t = this.trails[side];
    return structuredClone({ points: t.points, times: t.times, keyTimes: t.keyTimes, keyPoints: t.keyPoints });
  }

  private follow(): void {
    if (!this.on) return;
    const doc = this.store.doc;
    const arms = [doc.arms.left.articulator, doc.arms.right.articulator];
    const range = this.range();
    if (doc.project === this.sampledProject && arms[0] === this.sampledArms[0] && arms[1] === this.sampledArms[1] && range === this.sampledRange) return;
    this.sampledProject = doc.project;
    this.sampledArms = arms;
    this.sampledRange = range;
    this.resamples++;
    const { project, keyCount } = playableProject(doc.project);
    const times = trailTimes(range, keyCount > 0 ? this.sampler.duration(doc) : 0, project.fps, keyCount);
    const from = times.length > 0 ? times[0] : 0, to = times.length > 0 ? times[times.length - 1] : -1;
    const keyTimes = new Map<Side, number[]>();
    for (const side of SIDES) {
      const set = new Set<number>();
      for (const track of ["torso", `${side}Arm`, `${side}Hand`] as const) for (const k of project.animation.tracks[track].keys) if (k.time >= from && k.time <= to) set.add(k.time);
      keyTimes.set(side, [...set].sort((a, b) => a - b));
      const t = this.trails[side];
      t.points = [];
      t.times = times;
      t.keyTimes = keyTimes.get(side)!.slice(0, MAX_TRAIL_SAMPLES);
      t.keyPoints = [];
    }
    const record = (time: number, into: (side: Side, p: [number, number, number]) => void) => {
      this.sampler.sample(doc, time);
      for (const side of SIDES) {
        const p = this.sampler.articulator(this.sampler.articulatorAt(doc, this.store.rig, side, time), this.p);
        into(side, [p[0], p[1], p[2]]);
      }
    };
    for (const time of this.trails.right.times) record(time, (side, p) => this.trails[side].points.push(p));
    for (const side of SIDES) {
      for (const time of this.trails[side].keyTimes) record(time, (s, p) => s === side && this.trails[side].keyPoints.push(p));
    }
    for (const side of SIDES) {
      const t = this.trails[side];
      t.points.forEach((p, i) => t.linePositions.set(p, 3 * i));
      t.keyPoints.forEach((p, i) => t.markerPositions.set(p, 3 * i));
      for (const [o, n] of [[t.line, t.points.length], [t.markers, t.keyPoints.length]] as const) {
        o.geometry.setDrawRange(0, n);
        (o.geometry.getAttribute("position") as THREE.BufferAttribute).needsUpdate = true;
      }
    }
  }
}
