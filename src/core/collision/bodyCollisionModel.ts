/**
 * The collision model of the body: capsules (a segment and a radius — every point within the
 * radius of the segment) for the torso, neck, head, upper arms, forearms, palms and finger bones,
 * each fixed to one joint. It is derived from the body model's joints and landmarks only (rest
 * positions, segment lengths, the sternum, navel, mouth, chin, temples and top of the head when
 * the model has them), so it follows the proportions of any model built with `createBodyModel`
 * and of any other model that carries the same joints.
 *
 * Torso: four horizontal capsules across the body (chest at the sternum, waist, abdomen at the
 * navel, pelvis), their fronts through the sternum / navel. Neck: neck joint → head joint. Head:
 * a vertical capsule whose front passes through the mouth and whose top is the top of the head.
 * Arms: shoulder → elbow, elbow → wrist, wrist → middle knuckle (palm), and one capsule per
 * finger bone (metacarpal, proximal, middle, distal), the last one's cap ending on the fingertip
 * landmark (its segment stops a radius short of it, as the drawn figure's fingertip does), so a
 * fingertip landmark is the skin at the end of the finger.
 *
 * An avatar's capsules are fitted to its mesh (`fitCapsules`, applied through
 * `setCollisionOverrides`): the torso, head and palms reshaped, a `face` capsule added beside the
 * head and two beside each palm, after every built capsule.
 *
 * Fit (the default 1.75 m figure, see docs/collision.md): a capsule is round in section, so the
 * head is 2 cm too deep at the sides and the torso's horizontal capsules leave shallow grooves
 * between them; the lateral ends of the torso are set so that the hanging arm just clears it.
 */
import type { BodyModel } from "../bodyModel.ts";
import type { JointSide } from "../bodyModel.ts";
import type { BoneName, Side } from "../boneNames.ts";
import { type ReadonlyVec3, type Vec3, distance3, vec3 } from "../math/vec3.ts";

export type CollisionPart = "torso" | "neck" | "head" | "upperArm" | "forearm" | "hand" | "finger";

export interface CollisionCapsule {
  readonly index: number;
  /** E.g. `chest`, `head`, `rightForearm`, `rightIndexDistal`. */
  readonly name: string;
  readonly part: CollisionPart;
  readonly side: JointSide;
  /** The joint the capsule is fixed to; its ends are points of that joint's frame. */
  readonly joint: number;
  readonly a: Vec3;
  readonly b: Vec3;
  /** Metres. */
  readonly radius: number;
}

export interface ArmCapsules {
  readonly upperArm: number;
  readonly forearm: number;
  readonly palm: number;
  /** Every capsule of the hand (palm and fingers). */
  readonly hand: Int32Array;
  /** The joints this arm's capsules hang on and their parents, parent-first (what FK places for them). */
  readonly joints: Int32Array;
}

export interface CollisionModel {
  readonly capsules: readonly CollisionCapsule[];
  /** Torso, neck and head capsules: what the arms must stay outside. */
  readonly body: Int32Array;
  readonly arms: Readonly<Record<Side, ArmCapsules>>;
  /** Pairs the penetration report checks: [i0, j0, i1, j1, …]. */
  readonly pairs: Int32Array;
  /** Every joint a capsule hangs on, parent-first (what has to be placed by FK). */
  readonly joints: Int32Array;
  /** The joints the torso, neck and head capsules hang on and their parents, parent-first. */
  readonly bodyJoints: Int32Array;
}

function restPositions(model: BodyModel): Vec3[] {
  const rest: Vec3[] = [];
  for (const j of model.joints) {
    const p = j.parent < 0 ? vec3() : rest[j.parent];
    rest.push(vec3(p[0] + j.offset[0], p[1] + j.offset[1], p[2] + j.offset[2]));
  }
  return rest;
}

/**
 * A capsule's fitted shape, replacing what the landmarks give (`fitCapsules` makes these from a
 * mesh): radius in metres, ends in the capsule's joint frame. Same capsules, same joints, same
 * pairs, so every consumer works unchanged; an added capsule (`like`) joins the body or its arm
 * and every pair its part has.
 */
export interface CapsuleOverride {
  readonly radius?: number;
  readonly a?: ReadonlyVec3;
  readonly b?: ReadonlyVec3;
  /**
   * For a name the model does not have: a capsule added beside the named one (same joint, part
   * and side; `a`, `b` and `radius` required), after every built capsule — so the built
   * capsules keep their indices (e.g. `face` beside `head` for an avatar's fitted head).
   */
  readonly like?: string;
}

/** Overrides by capsule name (`chest`, `head`, `rightForearm`, …). */
export type CollisionOverrides = Readonly<Record<string, CapsuleOverride>>;

const cache = new WeakMap<BodyModel, CollisionModel>();
const fitted = new WeakMap<BodyModel, CollisionOverrides>();

/**
 * Makes `collisionModelOf(model)` use these overrides from now on (an avatar's capsules fitted to
 * its mesh); `null` returns to the landmark-built capsules.
 */
export function setCollisionOverrides(model: BodyModel, overrides: CollisionOverrides | null): void {
  if (overrides) fitted.set(model, overrides);
  else fitted.delete(model);
  cache.delete(model);
}

/** The overrides `collisionModelOf(model)` uses, if any. */
export function collisionOverridesOf(model: BodyModel): CollisionOverrides | undefined {
  return fitted.get(model);
}

/** The collision model of `model`, built once and cached (with its overrides, if set). */
export function collisionModelOf(model: BodyModel): CollisionModel {
  let c = cache.get(model);
  if (!c) {
    c = createCollisionModel(model);
    cache.set(model, c);
  }
  return c;
}

/** The collision model of `model`: with `overrides` (default: those set for it), `null` for the landmark-built capsules. */
export function createCollisionModel(model: BodyModel, overrides: CollisionOverrides | null = fitted.get(model) ?? null): CollisionModel {
  const rest = restPositions(model);
  const J = (name: BoneName) => model.jointIndex[name];
  const R = (name: BoneName) => rest[J(name)];
  const landmarkRest = (name: string): Vec3 | null => {
    const i = model.landmarkIndex.get(name);
    if (i === undefined) return null;
    const l = model.landmarks[i];
    const p = rest[l.joint];
    return vec3(p[0] + l.offset[0], p[1] + l.offset[1], p[2] + l.offset[2]);
  };
  const capsules: CollisionCapsule[] = [];
  const add = (name: string, part: CollisionPart, side: JointSide, joint: number, aWorld: ReadonlyVec3, bWorld: ReadonlyVec3, radius: number) => {
    // Ends given at rest in the world; all rest rotations are identity, so the joint frame is a translation.
    const o = rest[joint];
    const f = overrides?.[name];
    const local = (p: ReadonlyVec3 | undefined, w: ReadonlyVec3) => (p ? vec3(p[0], p[1], p[2]) : vec3(w[0] - o[0], w[1] - o[1], w[2] - o[2]));
    capsules.push({
      index: capsules.length,
      name,
      part,
      side,
      joint,
      a: local(f?.a, aWorld),
      b: local(f?.b, bWorld),
      radius: f?.radius !== undefined && Number.isFinite(f.radius) && f.radius > 0 ? f.radius : radius,
    });
  };
  /** A finger's last bone: its cap ends on the fingertip landmark (the segment stops a radius short), as the drawn fingertip does. */
  const drawIn = (i: number, overridden: boolean) => {
    const c = capsules[i];
    if (overridden) return;
    const dx = c.b[0] - c.a[0], dy = c.b[1] - c.a[1], dz = c.b[2] - c.a[2];
    const length = Math.sqrt(dx * dx + dy * dy + dz * dz);
    if (!(length > 0)) return;
    const k = Math.min(c.radius, length) / length;
    c.b[0] -= k * dx;
    c.b[1] -= k * dy;
    c.b[2] -= k * dz;
  };

  const shoulderWidth = distance3(R("leftUpperArm"), R("rightUpperArm"));
  const upperArmLength = distance3(R("rightUpperArm"), R("rightLowerArm"));
  const forearmLength = distance3(R("rightLowerArm"), R("rightHand"));
  const upperArmRadius = 0.15 * upperArmLength;
  const forearmRadius = 0.13 * forearmLength;

  // Torso: horizontal capsules, lateral ends so that the hanging arm clears them.
  const half = 0.5 * shoulderWidth - upperArmRadius - 0.02 * shoulderWidth;
  const sternum = landmarkRest("sternum");
  const navel = landmarkRest("navel");
  const chestRadius = 0.28 * shoulderWidth;
  const bellyRadius = 0.26 * shoulderWidth;
  const chestFront = sternum ? sternum[2] : R("upperChest")[2] + chestRadius;
  const bellyFront = navel ? navel[2] : R("spine")[2] + bellyRadius;
  const torso = (name: string, joint: BoneName, y: number, front: number, radius: number, width: number) => {
    const z = front - radius;
    const e = width - radius;
    add(name, "torso", "center", J(joint), [-e, y, z], [e, y, z], radius);
  };
  const chestY = sternum ? sternum[1] : R("upperChest")[1] - 0.2 * shoulderWidth;
  const navelY = navel ? navel[1] : R("spine")[1];
  torso("chest", "upperChest", chestY, chestFront, chestRadius, half);
  torso("waist", "chest", 0.5 * (chestY + navelY), 0.5 * (chestFront + bellyFront), 0.5 * (chestRadius + bellyRadius), 0.92 * half);
  torso("abdomen", "spine", navelY, bellyFront, bellyRadius, 0.9 * half);
  torso("pelvis", "hips", R("hips")[1], bellyFront, bellyRadius, 0.95 * half);

  // Neck and head.
  const neckRadius = 0.14 * shoulderWidth;
  add("neck", "neck", "center", J("neck"), R("neck"), R("head"), neckRadius);
  const top = landmarkRest("topOfHead");
  const mouth = landmarkRest("mouth");
  const temple = landmarkRest("rightTemple");
  const headRadius = temple ? Math.abs(temple[0] - R("head")[0]) + 0.035 * shoulderWidth : 0.21 * shoulderWidth;
  const headTop = top ? top[1] : R("head")[1] + 0.5 * shoulderWidth;
  const headZ = mouth ? mouth[2] - headRadius : R("head")[2];
  const headLow = mouth ? mouth[1] : R("head")[1] + 0.06 * shoulderWidth;
  const hx = R("head")[0];
  add("head", "head", "center", J("head"), [hx, headLow, headZ], [hx, headTop - headRadius, headZ], headRadius);

  // Arms.
  const arms = {} as Record<Side, ArmCapsules>;
  for (const side of ["right", "left"] as const) {
    const n = (s: string) => `${side}${s}` as BoneName;
    const upperArm = capsules.length;
    add(`${side}UpperArm`, "upperArm", side, J(n("UpperArm")), R(n("UpperArm")), R(n("LowerArm")), upperArmRadius);
    const forearm = capsules.length;
    add(`${side}Forearm`, "forearm", side, J(n("LowerArm")), R(n("LowerArm")), R(n("Hand")), forearmRadius);
    const handLength = distance3(R(n("Hand")), R(n("MiddleProximal")));
    const palm = capsules.length;
    add(`${side}Palm`, "hand", side, J(n("Hand")), R(n("Hand")), R(n("MiddleProximal")), 0.28 * handLength);
    const hand = [palm];
    const fingerRadius = 0.085 * handLength;
    for (const finger of ["Thumb", "Index", "Middle", "Ring", "Little"] as const) {
      const bones = finger === "Thumb" ? ["Metacarpal", "Proximal", "Distal"] : ["Proximal", "Intermediate", "Distal"];
      const radius = fingerRadius * (finger === "Thumb" ? 1.15 : finger === "Little" ? 0.85 : finger === "Ring" ? 0.95 : 1);
      for (let k = 0; k < bones.length; k++) {
        const bone = n(finger + bones[k]);
        const next = k + 1 < bones.length ? R(n(finger + bones[k + 1])) : landmarkRest(`${side}${finger}Tip`);
        if (!next) continue;
        hand.push(capsules.length);
        add(`${side}${finger}${bones[k]}`, "finger", side, J(bone), R(bone), next, radius);
        if (k === bones.length - 1) drawIn(capsules.length - 1, overrides?.[`${side}${finger}${bones[k]}`]?.b !== undefined);
      }
    }
    arms[side] = { upperArm, forearm, palm, hand: Int32Array.from(hand), joints: new Int32Array(0) };
  }

  // Capsules added by the overrides (a fitted avatar's face), after the built ones.
  if (overrides) {
    for (const [name, f] of Object.entries(overrides)) {
      if (!f.like || capsules.some((c) => c.name === name)) continue;
      const base = capsules.find((c) => c.name === f.like);
      if (!base || !f.a || !f.b || !(f.radius !== undefined && Number.isFinite(f.radius) && f.radius > 0)) continue;
      const o = rest[base.joint];
      add(name, base.part, base.side, base.joint, [f.a[0] + o[0], f.a[1] + o[1], f.a[2] + o[2]], [f.b[0] + o[0], f.b[1] + o[1], f.b[2] + o[2]], f.radius);
      if (base.side !== "center") {
        const arm = arms[base.side];
        if (base.part === "hand" || base.part === "finger") arms[base.side] = { ...arm, hand: Int32Array.from([...arm.hand, capsules.length - 1]) };
      }
    }
  }

  // Pairs: every arm capsule against the torso, neck and head, and the two arms against each other.
  const body: number[] = [];
  for (const c of capsules) if (c.side === "center") body.push(c.index);
  const armOf = (side: Side) => capsules.filter((c) => c.side === side).map((c) => c.index);
  const pairs: number[] = [];
  for (const side of ["right", "left"] as const) for (const i of armOf(side)) for (const j of body) pairs.push(i, j);
  for (const i of armOf("right")) for (const j of armOf("left")) pairs.push(i, j);

  const pathOf = (list: readonly CollisionCapsule[]) => {
    const used = new Set<number>();
    for (const c of list) for (let j = c.joint; j >= 0; j = model.joints[j].parent) used.add(j);
    return Int32Array.from([...used].sort((x, y) => x - y));
  };
  for (const side of ["right", "left"] as const) arms[side] = { ...arms[side], joints: pathOf(capsules.filter((c) => c.side === side)) };
  return {
    capsules,
    body: Int32Array.from(body),
    arms,
    pairs: Int32Array.from(pairs),
    joints: pathOf(capsules),
    bodyJoints: pathOf(capsules.filter((c) => c.side === "center")),
  };
}
