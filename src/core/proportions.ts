/**
 * Body models of other proportions than `createBodyModel`'s: a model of the same joints, DOFs,
 * axes and limits (so angles mean the same on it) whose segments are scaled one by one — a child
 * with a big head and short arms, a tall figure with long arms. Used to retarget onto figures
 * whose proportions differ, not only whose size does; an avatar's measured model (issue 10) is
 * another such model.
 *
 * A factor scales every rest offset that lies in its segment and every landmark on it:
 * - `torso`: the hips' height and the offsets spine → upperChest and of the neck and collars
 *   from the upper chest (the spine's length);
 * - `shoulders`: the collars' and shoulders' sideways offsets (shoulder width);
 * - `neck`: the head's offset from the neck;
 * - `head`: the landmarks on the head;
 * - `upperArm`, `forearm`: the elbow's and the wrist's offsets;
 * - `hand`: every offset and landmark inside the hands.
 * Chest, navel and sternum landmarks scale with `torso` along Y and `shoulders` across.
 */
import type { BodyModel, JointDef, LandmarkDef } from "./bodyModel.ts";
import { isInHand } from "./bodyModel.ts";
import { vec3 } from "./math/vec3.ts";
import { FieldError } from "./fieldError.ts";

export interface Proportions {
  readonly torso?: number;
  readonly shoulders?: number;
  readonly neck?: number;
  readonly head?: number;
  readonly upperArm?: number;
  readonly forearm?: number;
  readonly hand?: number;
}

export const proportionNames = ["torso", "shoulders", "neck", "head", "upperArm", "forearm", "hand"] as const;

/** Factors allowed: a segment from a fifth to five times its default length. */
export const PROPORTION_RANGE = [0.2, 5] as const;

function factor(p: Proportions, name: (typeof proportionNames)[number]): number {
  const v = p[name];
  if (v === undefined) return 1;
  if (typeof v !== "number" || !Number.isFinite(v) || v < PROPORTION_RANGE[0] || v > PROPORTION_RANGE[1]) {
    throw new FieldError(`proportions.${name}`, `expected a factor from ${PROPORTION_RANGE[0]} to ${PROPORTION_RANGE[1]}, got ${String(v)}`);
  }
  return v;
}

/** Per-axis scale [x, y, z] of joint j's rest offset from its parent. */
function offsetScale(model: BodyModel, j: JointDef, p: Proportions): [number, number, number] {
  const name = j.name;
  const torso = factor(p, "torso"), shoulders = factor(p, "shoulders");
  if (j.parent < 0 || name === "spine" || name === "chest" || name === "upperChest" || name === "neck") return [1, torso, 1];
  if (name === "head") return [1, factor(p, "neck"), factor(p, "neck")];
  if (name.endsWith("Shoulder")) return [shoulders, torso, torso];
  if (name.endsWith("UpperArm")) return [shoulders, shoulders, shoulders];
  if (name.endsWith("LowerArm")) return [factor(p, "upperArm"), factor(p, "upperArm"), factor(p, "upperArm")];
  if (name === "leftHand" || name === "rightHand") return [factor(p, "forearm"), factor(p, "forearm"), factor(p, "forearm")];
  const side = j.side === "center" ? null : j.side;
  if (side && isInHand(model, side, j.index)) {
    const h = factor(p, "hand");
    return [h, h, h];
  }
  return [1, 1, 1];
}

function landmarkScale(model: BodyModel, l: LandmarkDef, p: Proportions): [number, number, number] {
  const joint = model.joints[l.joint];
  if (joint.name === "head") {
    const h = factor(p, "head");
    return [h, h, h];
  }
  if (l.side !== "center" && isInHand(model, l.side, l.joint)) {
    const h = factor(p, "hand");
    return [h, h, h];
  }
  const torso = factor(p, "torso"), shoulders = factor(p, "shoulders");
  return [shoulders, torso, Math.sqrt(torso * shoulders)];
}

/**
 * A new model: `model` with its segments scaled by `proportions` (factors, 1 = as in `model`).
 * Joints, DOFs, limits and names are shared with `model`; offsets and landmarks are new.
 */
export function proportionedModel(model: BodyModel, proportions: Proportions): BodyModel {
  if (proportions === null || typeof proportions !== "object") throw new FieldError("proportions", "expected an object of segment factors");
  for (const key of Object.keys(proportions)) {
    if (!(proportionNames as readonly string[]).includes(key)) throw new FieldError(`proportions`, `unknown segment "${key}" (known: ${proportionNames.join(", ")})`);
  }
  for (const name of proportionNames) factor(proportions, name);
  const joints: JointDef[] = model.joints.map((j) => {
    const s = offsetScale(model, j, proportions);
    return { ...j, offset: vec3(j.offset[0] * s[0], j.offset[1] * s[1], j.offset[2] * s[2]) };
  });
  const landmarks: LandmarkDef[] = model.landmarks.map((l) => {
    const s = landmarkScale(model, l, proportions);
    return { ...l, offset: vec3(l.offset[0] * s[0], l.offset[1] * s[1], l.offset[2] * s[2]) };
  });
  const up = factor(proportions, "upperArm"), fore = factor(proportions, "forearm"), hand = factor(proportions, "hand");
  return {
    ...model,
    joints,
    landmarks,
    lengths: { upperArm: model.lengths.upperArm * up, forearm: model.lengths.forearm * fore, hand: model.lengths.hand * hand },
  };
}
