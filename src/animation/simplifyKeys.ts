/**
 * Key reduction: the fewest keys that reproduce an animation within a tolerance, at every frame.
 *
 * The animation is sampled at its frame rate first (the reference). Then track by track (torso,
 * hands, arms: an arm in path mode depends on the torso it is solved against), greedily from the
 * first key: from the last kept key, the segment is stretched over as many keys as some
 * interpolation of the kept key allows while every frame of the span — and of the neighbouring
 * segments a spline would change — matches the reference within the tolerance (found by
 * galloping then bisecting over the next keys, so a long capture costs O(n log n) checks):
 *
 * - every joint's local rotation (and the root's) within `jointRadians` (default 0.2°), and
 * - every fingertip's world position within `fingertipMetres` (default 0.5 mm).
 *
 * The interpolations tried are the key's own first, then joint mode (linear, then eased); on arm
 * tracks also path mode along a straight line and along a spline, so a captured hand path
 * becomes path segments where a line or spline of hand positions fits. Joint keys stay joint
 * keys otherwise. First and last keys always stay. The reached error (worst over every frame) is
 * returned with the key counts before and after.
 *
 * Bounded: at most `SIMPLIFY_MAX_FRAMES` frames (checked before any work).
 */
import type { BodyModel } from "../core/bodyModel.ts";
import { createFkData, forwardKinematics } from "../core/forwardKinematics.ts";
import { jointRotation } from "../core/jointRotation.ts";
import { angleBetweenQuat, quat } from "../core/math/quat.ts";
import { type Pose, createPose } from "../core/pose.ts";
import type { Animation } from "./animation.ts";
import { createEvaluator, evaluate } from "./evaluator.ts";
import { type Interpolation, copyInterpolation } from "./interpolation.ts";
import type { Key } from "./key.ts";
import { frameCount } from "./sampleAnimation.ts";
import { type TrackName, isArmTrack } from "./track.ts";
import { FieldError } from "../core/fieldError.ts";

export interface SimplifyTolerance {
  /** Largest fingertip displacement from the reference, metres (default 0.0005). */
  readonly fingertipMetres: number;
  /** Largest rotation of any joint from the reference, radians (default 0.2°). */
  readonly jointRadians: number;
}

export const defaultSimplifyTolerance: SimplifyTolerance = { fingertipMetres: 0.0005, jointRadians: (0.2 * Math.PI) / 180 };

/** Frames (duration × fps + 1) a simplification may check. */
export const SIMPLIFY_MAX_FRAMES = 36_000;

export interface SimplifyResult {
  readonly before: number;
  readonly after: number;
  readonly tracks: Readonly<Record<TrackName, { readonly before: number; readonly after: number }>>;
  /** Kept arm keys whose outgoing segment is a path segment (line or spline). */
  readonly pathSegments: number;
  /** Worst over every frame of the simplified animation against the reference. */
  readonly error: { readonly fingertipMetres: number; readonly jointRadians: number };
  readonly frames: number;
}

const ORDER: readonly TrackName[] = ["torso", "leftHand", "rightHand", "leftArm", "rightArm"];
const TIPS = ["Thumb", "Index", "Middle", "Ring", "Little"].flatMap((f) => [`left${f}Tip`, `right${f}Tip`]);

function candidates(key: Key): Interpolation[] {
  const own = copyInterpolation({ mode: "joint", curve: "line", ease: "linear" }, key.interpolation);
  const list: Interpolation[] = [own, { mode: "joint", curve: "line", ease: "linear" }, { mode: "joint", curve: "line", ease: "inOut" }];
  if (isArmTrack(key.track) && key.arm) list.push({ mode: "path", curve: "line", ease: "linear" }, { mode: "path", curve: "spline", ease: "linear" });
  return list.filter((c, i) => list.findIndex((d) => d.mode === c.mode && d.curve === c.curve && d.ease === c.ease) === i);
}

/** Reduces the keys of `animation` in place; see the file comment. */
export function simplifyKeys(animation: Animation, fps: number, tolerance: Partial<SimplifyTolerance> = {}): SimplifyResult {
  const tol = { ...defaultSimplifyTolerance, ...tolerance };
  if (!(tol.fingertipMetres >= 0) || !Number.isFinite(tol.fingertipMetres)) throw new FieldError(`tolerance.fingertipMetres`, `expected metres ≥ 0, got ${String(tol.fingertipMetres)}`);
  if (!(tol.jointRadians >= 0) || !Number.isFinite(tol.jointRadians)) throw new FieldError(`tolerance.jointRadians`, `expected radians ≥ 0, got ${String(tol.jointRadians)}`);
  const count = frameCount(animation, fps);
  if (count > SIMPLIFY_MAX_FRAMES) throw new FieldError(`frames`, `expected at most ${SIMPLIFY_MAX_FRAMES} frames to simplify, got ${count}`);
  const model = animation.model;
  const check = createChecker(model, animation, fps, count);
  const tracks = {} as Record<TrackName, { before: number; after: number }>;
  let before = 0, after = 0, pathSegments = 0;

  for (const name of ORDER) {
    const track = animation.tracks[name];
    const orig = track.keys.slice();
    before += orig.length;
    if (orig.length > 2) {
      const kept: Key[] = [orig[0]];
      let a = 0;
      const setKeys = (list: readonly Key[]) => track.keys.splice(0, track.keys.length, ...list);
      while (a < orig.length - 1) {
        const own = copyInterpolation({ mode: "joint", curve: "line", ease: "linear" }, orig[a].interpolation);
        const options = candidates(orig[a]);
        // The segment from orig[a] to orig[j] (the keys between removed), under the first
        // interpolation of orig[a] that keeps every affected frame within the tolerance.
        const attempt = (j: number): Interpolation | undefined => {
          const from = kept.length > 1 ? kept[kept.length - 2].time : orig[a].time;
          const to = j + 1 < orig.length ? orig[j + 1].time : orig[j].time;
          setKeys([...kept, ...orig.slice(j)]);
          const fit = options.find((c) => {
            copyInterpolation(orig[a].interpolation, c);
            return check.within(from, to, tol);
          });
          return fit && copyInterpolation({ mode: "joint", curve: "line", ease: "linear" }, fit);
        };
        // Galloping, then bisecting, for the farthest key that still fits: O(span · log span)
        // frames checked per kept key. Every accepted span was checked frame by frame.
        let good = a + 1, bad = orig.length;
        let goodFit = own;
        for (let step = 1; good + step < bad; step *= 2) {
          const j = Math.min(good + step, orig.length - 1);
          const fit = attempt(j);
          if (!fit) {
            bad = j;
            break;
          }
          good = j;
          goodFit = fit;
          if (j === orig.length - 1) break;
        }
        while (bad - good > 1 && bad < orig.length) {
          const mid = (good + bad) >> 1;
          const fit = attempt(mid);
          if (fit) {
            good = mid;
            goodFit = fit;
          } else bad = mid;
        }
        copyInterpolation(orig[a].interpolation, goodFit);
        kept.push(orig[good]);
        a = good;
      }
      setKeys(kept);
    }
    tracks[name] = { before: orig.length, after: track.keys.length };
    after += track.keys.length;
    if (isArmTrack(name)) pathSegments += track.keys.slice(0, -1).filter((k) => k.interpolation.mode === "path").length;
  }
  const error = check.worst(0, (count - 1) / fps);
  return { before, after, tracks, pathSegments, error, frames: count };
}

/** The reference (joint rotations and fingertip positions at every frame) and the comparison against it. */
function createChecker(model: BodyModel, animation: Animation, fps: number, count: number) {
  const evaluator = createEvaluator(model);
  const fk = createFkData(model);
  const pose: Pose = createPose(model);
  const joints = model.joints.filter((j) => j.dofs.length > 0);
  const tips = TIPS.map((t) => model.landmarkIndex.get(t)!).filter((l) => l !== undefined);
  const refRot = new Float64Array(count * (joints.length + 1) * 4);
  const refTip = new Float64Array(count * tips.length * 3);
  const q = quat();
  const frame = (f: number) => {
    evaluate(animation, f / fps, pose, evaluator);
    forwardKinematics(model, pose, fk);
  };
  for (let f = 0; f < count; f++) {
    frame(f);
    const base = f * (joints.length + 1) * 4;
    refRot.set(pose.rootRotation, base);
    joints.forEach((j, k) => refRot.set(jointRotation(q, j, pose.angles), base + 4 * (k + 1)));
    tips.forEach((l, k) => refTip.set(fk.landmarkPosition[l], (f * tips.length + k) * 3));
  }
  const errorAt = (f: number, out: { tip: number; joint: number }) => {
    frame(f);
    const base = f * (joints.length + 1) * 4;
    let joint = angleBetweenQuat(pose.rootRotation, refRot.subarray(base, base + 4));
    joints.forEach((j, k) => {
      joint = Math.max(joint, angleBetweenQuat(jointRotation(q, j, pose.angles), refRot.subarray(base + 4 * (k + 1), base + 4 * (k + 2))));
    });
    let tip = 0;
    tips.forEach((l, k) => {
      const p = fk.landmarkPosition[l], o = (f * tips.length + k) * 3;
      tip = Math.max(tip, Math.hypot(p[0] - refTip[o], p[1] - refTip[o + 1], p[2] - refTip[o + 2]));
    });
    out.tip = tip;
    out.joint = joint;
  };
  const e = { tip: 0, joint: 0 };
  const range = (from: number, to: number): [number, number] => [Math.max(0, Math.ceil(from * fps - 1e-9)), Math.min(count - 1, Math.floor(to * fps + 1e-9))];
  return {
    within(from: number, to: number, tol: SimplifyTolerance): boolean {
      const [f0, f1] = range(from, to);
      for (let f = f0; f <= f1; f++) {
        errorAt(f, e);
        if (!(e.tip <= tol.fingertipMetres && e.joint <= tol.jointRadians)) return false;
      }
      return true;
    },
    worst(from: number, to: number): { fingertipMetres: number; jointRadians: number } {
      const [f0, f1] = range(from, to);
      let tip = 0, joint = 0;
      for (let f = f0; f <= f1; f++) {
        errorAt(f, e);
        tip = Math.max(tip, e.tip);
        joint = Math.max(joint, e.joint);
      }
      return { fingertipMetres: tip, jointRadians: joint };
    },
  };
}
