/**
 * Named non-manual markers (the grammar of the face and head; see the background note
 * /work/shared/docs/nonmanual.md): each maps onto expression weights and head motion that an avatar
 * has. The mapping is data — `MarkerMapping` — with defaults for the default figure (its own face
 * shapes) and for a VRM avatar (its presets), and can be edited per avatar and saved with the
 * project. Applying a marker over a span writes expression keys (a short onset ramp before the span,
 * the weight held flat across it, the offset ramp after) and torso keys on the neck and head
 * (an offset held across the span, or a nod / shake). An expression the avatar lacks is still keyed,
 * with a notice, so another avatar can play it.
 */
import { type Pose, clonePose, createPose, getAngle, setAngle } from "../core/pose.ts";
import type { Animation } from "./animation.ts";
import { createEvaluator, evaluate } from "./evaluator.ts";
import { type FaceAnimation, keyExpression } from "./face.ts";
import { checkExpressionName, figureFaceShapes } from "./faceExpressions.ts";
import { keyPose } from "./keyPose.ts";
import { FieldError } from "../core/fieldError.ts";

export const markerNames = ["yesNoQuestion", "whQuestion", "negation", "affirmation", "mm", "cha", "oo", "th", "puffedCheeks"] as const;
export type MarkerName = (typeof markerNames)[number];

export const markerLabels: Readonly<Record<MarkerName, string>> = {
  yesNoQuestion: "yes/no question",
  whQuestion: "wh-question",
  negation: "negation (head shake)",
  affirmation: "affirmation (nod)",
  mm: '"mm"',
  cha: '"cha"',
  oo: '"oo"',
  th: '"th"',
  puffedCheeks: "puffed cheeks",
};

/** Neck and head offsets, degrees: [flexion (forward), lateral bend (to the left), twist (to the left)]. */
export interface HeadOffset {
  neck: [number, number, number];
  head: [number, number, number];
}

export interface HeadMotion {
  kind: "nod" | "shake";
  /** Degrees of head flexion (nod) or twist (shake) at each swing. */
  amplitude: number;
  /** Full swings across the span. */
  cycles: number;
}

export interface MarkerMapping {
  /** Expression name → weight (0 to 1) held across the span. */
  expressions: Record<string, number>;
  /** Held across the span, or null. */
  head: HeadOffset | null;
  motion: HeadMotion | null;
}

export type MarkerMappings = Record<MarkerName, MarkerMapping>;

const still = (expressions: Record<string, number>, head: HeadOffset | null = null): MarkerMapping => ({ expressions, head, motion: null });

/** For the default figure: its own shapes (`figureFaceShapes`). */
export function figureMarkerMappings(): MarkerMappings {
  return {
    yesNoQuestion: still({ browRaise: 1, eyeWide: 0.5 }, { neck: [8, 0, 0], head: [-2, 0, 0] }),
    whQuestion: still({ browKnit: 1, browLower: 0.7, eyeSquint: 0.3 }, { neck: [0, 0, 0], head: [0, 5, 0] }),
    negation: { expressions: { browLower: 0.5 }, head: null, motion: { kind: "shake", amplitude: 15, cycles: 2 } },
    affirmation: { expressions: {}, head: null, motion: { kind: "nod", amplitude: 10, cycles: 2 } },
    mm: still({ mouthPress: 1 }),
    cha: still({ mouthTeeth: 1, mouthOpen: 0.6 }),
    oo: still({ mouthRound: 1 }),
    th: still({ tongueOut: 1, mouthOpen: 0.2 }),
    puffedCheeks: still({ cheekPuff: 1, mouthPress: 0.4 }),
  };
}

/**
 * For an avatar with only the VRM presets: the nearest presets (brows have no preset, so the
 * questions use the emotions that move them); "mm" and puffed cheeks have no preset and keep the
 * figure's shape names — a VRM with such custom expressions plays them, others get a notice.
 */
export function vrmMarkerMappings(): MarkerMappings {
  const m = figureMarkerMappings();
  m.yesNoQuestion.expressions = { surprised: 0.6 };
  m.whQuestion.expressions = { angry: 0.5 };
  m.negation.expressions = { sad: 0.3 };
  m.cha.expressions = { aa: 1 };
  m.oo.expressions = { ou: 1 };
  m.th.expressions = { ih: 0.5, tongueOut: 1 };
  return m;
}

/** The default mappings for an avatar with these expressions: the figure's when it has the figure's shapes. */
export function defaultMarkerMappings(available: Iterable<string>): MarkerMappings {
  const have = new Set(available);
  return figureFaceShapes.every((n) => have.has(n)) ? figureMarkerMappings() : vrmMarkerMappings();
}

function checkTriple(v: unknown, field: string, limit: number): [number, number, number] {
  if (!Array.isArray(v) || v.length !== 3 || !v.every((x) => typeof x === "number" && Number.isFinite(x) && Math.abs(x) <= limit)) {
    throw new FieldError(`${field}`, `expected [flexion, lateralBend, twist], three finite degrees within ±${limit}`);
  }
  return [v[0], v[1], v[2]];
}

/** Checks a mapping given by a user (bounded: at most 16 expressions). Throws a RangeError naming the field. */
export function checkMarkerMapping(m: MarkerMapping, field: string): MarkerMapping {
  if (m === null || typeof m !== "object") throw new FieldError(`${field}`, `expected { "expressions", "head", "motion" }`);
  const names = Object.keys(m.expressions ?? {});
  if (names.length > 16) throw new FieldError(`${field}.expressions`, `at most 16 expressions, got ${names.length}`);
  for (const n of names) {
    checkExpressionName(n, `${field}.expressions`);
    const w = m.expressions[n];
    if (typeof w !== "number" || !Number.isFinite(w) || w < 0 || w > 1) throw new FieldError(`${field}.expressions.${n}`, `expected a weight from 0 to 1, got ${String(w)}`);
  }
  if (m.head) {
    checkTriple(m.head.neck, `${field}.head.neck`, 45);
    checkTriple(m.head.head, `${field}.head.head`, 45);
  }
  if (m.motion) {
    if (m.motion.kind !== "nod" && m.motion.kind !== "shake") throw new FieldError(`${field}.motion.kind`, `expected "nod" or "shake"`);
    if (!Number.isFinite(m.motion.amplitude) || m.motion.amplitude <= 0 || m.motion.amplitude > 40) throw new FieldError(`${field}.motion.amplitude`, `expected more than 0 and at most 40 degrees`);
    if (!Number.isInteger(m.motion.cycles) || m.motion.cycles < 1 || m.motion.cycles > 10) throw new FieldError(`${field}.motion.cycles`, `expected 1 to 10 swings`);
  }
  return m;
}

export interface ApplyMarkerOptions {
  readonly marker: MarkerName;
  /** The span the marker covers, seconds (start < end). */
  readonly start: number;
  readonly end: number;
  readonly mapping: MarkerMapping;
  /** The current avatar's expressions; keys for others are kept and named in `notices`. */
  readonly available?: Iterable<string>;
  /** Onset and offset ramp, seconds (default 0.15: the 100–200 ms of natural signing). */
  readonly ramp?: number;
}

export interface AppliedMarker {
  /** Ids of the face keys and torso keys written. */
  readonly faceKeys: string[];
  /** Torso keys written or (keys already in the span) offset. */
  readonly torsoKeys: string[];
  readonly notices: string[];
}

const DEG = Math.PI / 180;

/**
 * Writes the marker's keys over [start, end] (ramps outside it, clipped at 0). Torso keys take the
 * body as it is animated at each of their times, with the neck and head offsets added, so the
 * spine keeps its motion. Returns the keys written and the notices.
 */
export function applyMarker(animation: Animation, face: FaceAnimation, options: ApplyMarkerOptions): AppliedMarker {
  const { marker, start, end } = options;
  const ramp = options.ramp ?? 0.15;
  if (!(markerNames as readonly string[]).includes(marker)) throw new FieldError(`marker`, `expected one of ${markerNames.join(", ")}`);
  if (!Number.isFinite(start) || start < 0) throw new FieldError(`start`, `expected seconds ≥ 0, got ${String(start)}`);
  if (!Number.isFinite(end) || end <= start || end > 3600) throw new FieldError(`end`, `expected seconds after start (${start}) and at most 3600, got ${String(end)}`);
  if (!Number.isFinite(ramp) || ramp < 0 || ramp > 2) throw new FieldError(`ramp`, `expected 0 to 2 seconds, got ${String(ramp)}`);
  const mapping = checkMarkerMapping(options.mapping, `markers.${marker}`);
  const notices: string[] = [];
  const have = options.available ? new Set(options.available) : null;
  const names = Object.keys(mapping.expressions);
  if (names.length === 0 && !mapping.head && !mapping.motion) notices.push(`${markerLabels[marker]}: this avatar's mapping has no expressions and no head motion; nothing keyed`);
  const missing = have ? names.filter((n) => !have.has(n)) : [];
  if (missing.length > 0) {
    notices.push(`${markerLabels[marker]}: this avatar has no expression ${missing.map((n) => `"${n}"`).join(", ")}; the key${missing.length > 1 ? "s are" : " is"} kept and play${missing.length > 1 ? "" : "s"} on avatars that have ${missing.length > 1 ? "them" : "it"}`);
  }
  const before = Math.max(0, start - ramp), after = end + ramp;

  // The head offset (degrees, neck then head) at time t: the held offset with linear ramps, plus
  // the nod or shake, linear between its swing points.
  const model = animation.model;
  const swingTimes: number[] = [];
  const swings: number[] = [];
  if (mapping.motion) {
    const steps = mapping.motion.cycles * 2;
    for (let k = 0; k <= steps; k++) {
      swingTimes.push(start + ((end - start) * k) / steps);
      // Nod: down at each odd step, back up between. Shake: left and right in turn, centred at the ends.
      swings.push(k === 0 || k === steps ? 0 : mapping.motion.kind === "nod" ? (k % 2 === 1 ? 1 : 0) : k % 2 === 1 ? 1 : -1);
    }
  }
  const offsetAt = (t: number): number[] => {
    const env = t <= before || t >= after ? 0 : t < start ? (t - before) / (start - before) : t > end ? (after - t) / (after - end) : 1;
    const out = [0, 0, 0, 0, 0, 0];
    if (mapping.head) for (let i = 0; i < 3; i++) {
      out[i] += mapping.head.neck[i] * env;
      out[3 + i] += mapping.head.head[i] * env;
    }
    if (mapping.motion && t >= start && t <= end) {
      let k = 0;
      while (k + 1 < swingTimes.length - 1 && swingTimes[k + 1] <= t) k++;
      const u = Math.min(1, Math.max(0, (t - swingTimes[k]) / (swingTimes[k + 1] - swingTimes[k])));
      const swing = swings[k] + (swings[k + 1] - swings[k]) * u;
      out[mapping.motion.kind === "nod" ? 3 : 5] += mapping.motion.amplitude * swing;
    }
    return out;
  };
  const heads = ["neck", "head"] as const;
  const dofNames = ["flexion", "lateralBend", "twist"] as const;
  const addOffset = (pose: Pose, off: number[]) => {
    for (let j = 0; j < 2; j++) for (let i = 0; i < 3; i++) {
      if (off[j * 3 + i] !== 0) setAngle(model, pose, heads[j], dofNames[i], getAngle(model, pose, heads[j], dofNames[i]) + off[j * 3 + i] * DEG);
    }
  };

  const torsoKeys: string[] = [];
  if (mapping.head || mapping.motion) {
    // New torso keys at the ramps' ends, the span's ends and the swings: the body as animated
    // before the marker (evaluated first), plus the offset.
    const times = new Set<number>([before, start, end, after, ...swingTimes]);
    const ev = createEvaluator(model);
    const plans = [...times].sort((a, b) => a - b).map((time) => {
      const pose = clonePose(evaluate(animation, time, createPose(model), ev));
      addOffset(pose, offsetAt(time));
      return { time, pose };
    });
    // The torso keys already in the span carry the offset too, so they do not pull the head back.
    const track = animation.tracks.torso;
    const slot: number[] = [];
    for (let j = 0; j < 2; j++) for (let i = 0; i < 3; i++) slot.push(track.dofs.indexOf(model.joints[model.jointIndex[heads[j]]].dofOffset + i));
    for (const key of track.keys) {
      if (key.time <= before || key.time >= after || times.has(key.time)) continue;
      const off = offsetAt(key.time);
      for (let n = 0; n < 6; n++) key.angles[slot[n]] += off[n] * DEG;
      torsoKeys.push(key.id);
    }
    for (const p of plans) {
      const interpolation = { torso: { mode: "joint" as const, ease: "inOut" as const } };
      for (const k of keyPose(animation, { part: "torso", time: p.time, pose: p.pose, interpolation })) torsoKeys.push(k.id);
    }
  }

  const faceKeys: string[] = [];
  for (const name of names) {
    const w = mapping.expressions[name];
    const put = (time: number, weight: number, mode: "blend" | "hold") => faceKeys.push(keyExpression(face, { expression: name, time, weight, interpolation: { mode, ease: "inOut" } }).key.id);
    if (before < start) put(before, 0, "blend");
    put(start, w, "hold");
    put(end, w, "blend");
    put(after, 0, "blend");
  }
  return { faceKeys, torsoKeys, notices };
}

/** The mappings an avatar uses: its defaults, with the ones edited for it (saved with the project) on top. */
export function resolveMarkerMappings(edited: Partial<Record<MarkerName, MarkerMapping>> | undefined, available: Iterable<string>): MarkerMappings {
  const out = defaultMarkerMappings(available);
  if (edited) for (const name of markerNames) if (edited[name]) out[name] = structuredClone(edited[name]) as MarkerMapping;
  return out;
}
