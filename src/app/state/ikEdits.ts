/**
 * IK edits. Each starts from the arm's IK parameters as recovered from the pose on screen (the
 * store settles after every edit), changes one of them and solves — so nothing jumps.
 */
import type { ElevationMode } from "../../core/armIk.ts";
import type { Side } from "../../core/boneNames.ts";
import type { ReadonlyVec3 } from "../../core/math/vec3.ts";
import { type ArticulatorRef, FREE_TARGET, type TargetBinding } from "./appDocument.ts";
import { movedByArm } from "./armMembership.ts";
import { defineEdit } from "./editRegistry.ts";
import { FieldError, assertFiniteNumber, assertFiniteVec3, quoteName } from "../../core/fieldError.ts";

function checkSide(side: Side): void {
  if (side !== "left" && side !== "right") throw new FieldError("side", `expected "left" or "right", got ${String(side)}`);
}

export interface SetTargetPayload {
  side: Side;
  /** World position, metres. */
  target: ReadonlyVec3;
}

/** Moves a target (it becomes a free point) and solves the arm onto it. */
export const setTarget = defineEdit<SetTargetPayload>({
  name: "ik.setTarget",
  label: "Move IK target",
  apply({ doc, rig }, p) {
    checkSide(p.side);
    const t = p.target;
    // Checked inline on the hot path (a drag applies this per pointer move); the message from the core's check.
    if (!(t && t.length === 3 && Number.isFinite(t[0]) && Number.isFinite(t[1]) && Number.isFinite(t[2]))) assertFiniteVec3(t, "target", "three finite numbers (metres)");
    if (doc.arms[p.side].binding.kind !== "free") doc.arms[p.side].binding = FREE_TARGET;
    rig.ik[p.side].target[0] = t[0];
    rig.ik[p.side].target[1] = t[1];
    rig.ik[p.side].target[2] = t[2];
    rig.solve(doc, p.side);
  },
});

/** Swings the elbow about the shoulder–target axis; the articulator stays where it is. */
export const setElevation = defineEdit<{ side: Side; elevation: number }>({
  name: "ik.setElevation",
  label: "Elbow elevation",
  apply({ doc, rig }, p) {
    checkSide(p.side);
    assertFiniteNumber(p.elevation, "elevation", "a finite angle in radians");
    rig.ik[p.side].elevation = p.elevation;
    rig.solve(doc, p.side);
  },
});

/** The IK wrist (paper's Fig. 6): one wrist angle changes and the hand turns about the pinned articulator. */
export const setIkWrist = defineEdit<{ side: Side; index: 0 | 1 | 2; value: number }>({
  name: "ik.setWrist",
  label: "IK wrist",
  apply({ model, doc, rig }, p) {
    checkSide(p.side);
    if (p.index !== 0 && p.index !== 1 && p.index !== 2) throw new FieldError("index", `expected 0 (twist), 1 (flexion) or 2 (deviation), got ${String(p.index)}`);
    assertFiniteNumber(p.value, "value", "a finite angle in radians");
    const d = model.joints[rig.chains[p.side].wrist].dofs[p.index];
    rig.ik[p.side].wrist[p.index] = Math.min(d.max, Math.max(d.min, p.value));
    rig.solve(doc, p.side);
  },
});

/** Chooses the point of the hand that IK places. Nothing moves: the target becomes that point. */
export const setArticulator = defineEdit<{ side: Side; articulator: ArticulatorRef }>({
  name: "ik.setArticulator",
  label: "Set articulator",
  apply({ doc, rig }, p) {
    checkSide(p.side);
    rig.articulator(p.side, p.articulator); // validates
    doc.arms[p.side].articulator = p.articulator;
  },
});

/** Snaps a target to a body landmark or body point (it then follows the body) or frees it. */
export const bindTarget = defineEdit<{ side: Side; binding: TargetBinding }>({
  name: "ik.bindTarget",
  label: "Snap target",
  apply({ model, doc, rig }, p) {
    checkSide(p.side);
    const j = rig.bindingJoint(p.binding);
    if (p.binding.kind !== "free") {
      if (j < 0) throw new FieldError("binding", `unknown landmark ${quoteName(p.binding.kind === "landmark" ? p.binding.name : "")}`);
      if (movedByArm(model, p.side, j)) throw new FieldError("binding", `a point on the ${p.side} arm itself would move with its own solve`);
      const other: Side = p.side === "left" ? "right" : "left";
      const otherJoint = rig.bindingJoint(doc.arms[other].binding);
      if (movedByArm(model, other, j) && otherJoint >= 0 && movedByArm(model, p.side, otherJoint)) {
        throw new FieldError("binding", `the ${other} target already follows the ${p.side} arm; two hands cannot follow each other`);
      }
    }
    doc.arms[p.side].binding = p.binding.kind === "free" ? FREE_TARGET : p.binding;
  },
});

export const setElevationMode = defineEdit<{ side: Side; mode: ElevationMode }>({
  name: "ik.setMode",
  label: "Elevation reference",
  apply({ doc }, p) {
    checkSide(p.side);
    if (p.mode !== "swing" && p.mode !== "spherical") throw new FieldError("mode", `expected "swing" or "spherical", got ${String(p.mode)}`);
    doc.arms[p.side].mode = p.mode;
  },
});
