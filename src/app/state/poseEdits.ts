/** FK edits: joint angles, handshapes, fingers, mirroring, copying an arm, reset. */
import type { BodyModel } from "../../core/bodyModel.ts";
import type { BoneName, Side } from "../../core/boneNames.ts";
import { mirrorQuat } from "../../core/math/quat.ts";
import { dofIndex } from "../../core/pose.ts";
import { findHandshape, writeHandshape } from "../../animation/handshapes.ts";
import { type AppDocument, type ArmSettings, type ArticulatorRef, FREE_TARGET, type TargetBinding, createArmSettings, sides } from "./appDocument.ts";
import { movedByArm, solvedByArm } from "./armMembership.ts";
import { defaultPose } from "./defaultPose.ts";
import { defineEdit } from "./editRegistry.ts";
import { FieldError } from "../../core/fieldError.ts";

/** Which joint owns angle `dof`. */
export function jointOfDof(model: BodyModel, dof: number): number {
  const joints = model.joints;
  for (let j = joints.length - 1; j >= 0; j--) if (joints[j].dofOffset <= dof && joints[j].dofs.length > 0) return j;
  return 0;
}

/**
 * An FK angle kept to its range. A swing–twist joint (the shoulder) is limited by a cone, not by a
 * box in its angles (`core/limits`; the FK slider stops at it when joint limits are on), so its
 * angles are only kept within ±180°, everything the IK can produce: an FK edit can reach any
 * pose an IK solve can.
 */
function clampDof(model: BodyModel, dof: number, value: number): number {
  const j = model.joints[jointOfDof(model, dof)];
  if (j.rotation === "swingTwist") return Math.min(Math.PI, Math.max(-Math.PI, value));
  const d = j.dofs[dof - j.dofOffset];
  return Math.min(d.max, Math.max(d.min, value));
}

/** A direct FK change of an arm's solved joints takes that arm's target off the body. */
function releaseIfSolved(model: BodyModel, doc: AppDocument, joint: number): void {
  for (let s = 0; s < 2; s++) {
    const side = sides[s];
    if (doc.arms[side].binding.kind !== "free" && solvedByArm(model, side, joint)) doc.arms[side].binding = FREE_TARGET;
  }
}

export interface SetAnglePayload {
  /** Index in `Pose.angles`. */
  dof: number;
  /** Radians; clamped to the DOF's range. */
  value: number;
}

export const setAngle = defineEdit<SetAnglePayload>({
  name: "fk.setAngle",
  label: "Set joint angle",
  apply({ model, doc }, p) {
    if (!Number.isInteger(p.dof) || p.dof < 0 || p.dof >= model.dofCount) throw new FieldError(`dof`, `expected an index below ${model.dofCount}, got ${p.dof}`);
    if (!Number.isFinite(p.value)) throw new FieldError("value", "expected a finite angle in radians");
    doc.pose.angles[p.dof] = clampDof(model, p.dof, p.value);
    releaseIfSolved(model, doc, jointOfDof(model, p.dof));
  },
});

export const applyHandshape = defineEdit<{ side: Side; name: string }>({
  name: "fk.handshape",
  label: "Handshape",
  apply({ model, doc }, p) {
    writeHandshape(model, p.side, findHandshape(p.name), doc.pose.angles);
  },
});

/** Finger curl in [0, 1]: extended (0) to fully flexed (1), over the finger's flexion joints. */
export const FULL_CURL_DEG = { mcp: 80, pip: 90, dip: 75, thumbMcp: 55, thumbIp: 80 } as const;

export const setFingerCurl = defineEdit<{ side: Side; finger: "Thumb" | "Index" | "Middle" | "Ring" | "Little"; curl: number }>({
  name: "fk.fingerCurl",
  label: "Curl finger",
  apply({ model, doc }, p) {
    if (!Number.isFinite(p.curl)) throw new FieldError("curl", "expected a number from 0 to 1");
    const c = Math.min(1, Math.max(0, p.curl));
    const a = doc.pose.angles;
    const deg = Math.PI / 180;
    if (p.finger === "Thumb") {
      a[dofIndex(model, `${p.side}ThumbProximal`, "flexion")] = c * FULL_CURL_DEG.thumbMcp * deg;
      a[dofIndex(model, `${p.side}ThumbDistal`, "flexion")] = c * FULL_CURL_DEG.thumbIp * deg;
      return;
    }
    a[dofIndex(model, `${p.side}${p.finger}Proximal` as BoneName, "flexion")] = c * FULL_CURL_DEG.mcp * deg;
    a[dofIndex(model, `${p.side}${p.finger}Intermediate` as BoneName, "flexion")] = c * FULL_CURL_DEG.pip * deg;
    a[dofIndex(model, `${p.side}${p.finger}Distal` as BoneName, "flexion")] = c * FULL_CURL_DEG.dip * deg;
  },
});

function mirrorName(name: string): string {
  if (name.startsWith("right")) return "left" + name.slice(5);
  if (name.startsWith("left")) return "right" + name.slice(4);
  return name;
}

function mirrorOffset(o: readonly [number, number, number]): [number, number, number] {
  return [-o[0], o[1], o[2]];
}

function mirrorArticulator(a: ArticulatorRef): ArticulatorRef {
  return a.kind === "landmark" ? { kind: "landmark", name: mirrorName(a.name) } : { kind: "point", joint: mirrorName(a.joint) as BoneName, offset: mirrorOffset(a.offset) };
}

function mirrorBinding(b: TargetBinding): TargetBinding {
  if (b.kind === "free") return FREE_TARGET;
  if (b.kind === "landmark") return { kind: "landmark", name: mirrorName(b.name) };
  return { kind: "bodyPoint", joint: mirrorName(b.joint) as BoneName, offset: mirrorOffset(b.offset) };
}

function mirrorSettings(a: ArmSettings): ArmSettings {
  return { articulator: mirrorArticulator(a.articulator), binding: mirrorBinding(a.binding), mode: a.mode };
}

export const mirrorPose = defineEdit<Record<string, never>>({
  name: "fk.mirror",
  label: "Mirror left ↔ right",
  apply({ model, doc }) {
    const src = doc.pose.angles.slice();
    for (let i = 0; i < src.length; i++) doc.pose.angles[i] = model.dofMirrorSign[i] * src[model.dofMirrorIndex[i]];
    doc.pose.rootPosition[0] = -doc.pose.rootPosition[0];
    mirrorQuat(doc.pose.rootRotation, doc.pose.rootRotation);
    const left = doc.arms.left;
    doc.arms.left = mirrorSettings(doc.arms.right);
    doc.arms.right = mirrorSettings(left);
  },
});

export const copyArm = defineEdit<{ from: Side }>({
  name: "fk.copyArm",
  label: "Copy arm to the other side",
  apply({ model, doc }, p) {
    if (p.from !== "left" && p.from !== "right") throw new FieldError(`from`, `expected "left" or "right", got ${String(p.from)}`);
    const to: Side = p.from === "left" ? "right" : "left";
    const collar = model.jointIndex[p.from === "left" ? "leftShoulder" : "rightShoulder"];
    const a = doc.pose.angles;
    for (const j of model.joints) {
      if (j.index !== collar && !movedByArm(model, p.from, j.index)) continue;
      for (let k = 0; k < j.dofs.length; k++) {
        const i = j.dofOffset + k;
        a[model.dofMirrorIndex[i]] = model.dofMirrorSign[i] * a[i];
      }
    }
    doc.arms[to] = { ...mirrorSettings(doc.arms[p.from]), binding: FREE_TARGET };
  },
});

export const resetDocument = defineEdit<Record<string, never>>({
  name: "fk.reset",
  label: "Reset pose",
  apply({ model, doc }) {
    defaultPose(model, doc.pose);
    doc.arms.left = createArmSettings("left");
    doc.arms.right = createArmSettings("right");
  },
});

export interface SetJointAnglesPayload {
  joint: number;
  /** Radians, one per DOF of the joint; each clamped to its range. */
  values: ArrayLike<number>;
}

/** All angles of one joint at once (the rotate gizmo). */
export const setJointAngles = defineEdit<SetJointAnglesPayload>({
  name: "fk.setJointAngles",
  label: "Rotate joint",
  apply({ model, doc }, p) {
    const j = model.joints[p.joint];
    if (!j) throw new FieldError(`joint`, `expected a joint index below ${model.joints.length}, got ${p.joint}`);
    if (p.values.length !== j.dofs.length) throw new FieldError(`values`, `${j.name} has ${j.dofs.length} angles, got ${p.values.length}`);
    for (let k = 0; k < j.dofs.length; k++) {
      const v = p.values[k];
      if (!Number.isFinite(v)) throw new FieldError(`values[${k}]`, `expected a finite angle in radians`);
      doc.pose.angles[j.dofOffset + k] = clampDof(model, j.dofOffset + k, v);
    }
    releaseIfSolved(model, doc, p.joint);
  },
});
