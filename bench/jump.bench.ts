/**
 * Issue 7, "The jump": over random sequences of FK edits, how far the first IK operation after
 * each edit moves the arm, for
 *  (a) the paper's predecessor (GI 2002) without recovery: it keeps its own stored target and
 *      elevation through FK edits, so the next solve starts from stale parameters;
 *  (b) recovery through the paper's printed inversion formula (bench/baselines/printedInversion.ts);
 *  (c) elbowroom's recovery (`recoverArm`), in the paper's spherical reference and in swing.
 * The IK operation is a solve with the parameters as they stand — what a UI does when the user
 * takes the IK handle (or moves it by nothing). Ideally it moves nothing.
 */
import {
  type ArmIk,
  type ElevationMode,
  type Pose,
  angleBetweenQuat,
  clonePose,
  copyPose,
  createPose,
  forwardKinematics,
  jointRotation,
  quat,
  recoverArm,
  solveArm,
} from "../src/core/index.ts";
import { type Cell, report, seededRandom } from "./harness.ts";
import { type ArmFixture, armFixture, poseSampler } from "./fixtures.ts";
import { recoverArmPrinted } from "./baselines/printedInversion.ts";
import { distribution } from "./stats.ts";

type Method = "none" | "printed" | "elbowroom";

interface Variant {
  readonly label: string;
  readonly method: Method;
  readonly mode: ElevationMode;
}

const VARIANTS: readonly Variant[] = [
  { label: "(a) no recovery (GI 2002: stale target and elevation)", method: "none", mode: "spherical" },
  { label: "(b) recovery by the printed inversion formula", method: "printed", mode: "spherical" },
  { label: "(c) elbowroom recoverArm, spherical reference", method: "elbowroom", mode: "spherical" },
  { label: "(c) elbowroom recoverArm, swing reference", method: "elbowroom", mode: "swing" },
];

/** Joints an FK edit may touch: the arm, the articulator's finger, the torso and the collar. */
const EDITABLE = [
  "rightUpperArm",
  "rightLowerArm",
  "rightHand",
  "rightIndexProximal",
  "rightIndexIntermediate",
  "rightIndexDistal",
  "spine",
  "chest",
  "upperChest",
  "rightShoulder",
] as const;

interface Edit {
  readonly dof: number;
  readonly delta: number;
  readonly joint: (typeof EDITABLE)[number];
}

/** Points whose displacement is measured: elbow, wrist and the articulator (fingertip). */
function armPoints(f: ArmFixture, pose: Pose, out: Float64Array): void {
  forwardKinematics(f.model, pose, f.data);
  out.set(f.data.worldPosition[f.chain.elbow], 0);
  out.set(f.data.worldPosition[f.chain.wrist], 3);
  out.set(f.data.landmarkPosition[f.tipLandmark], 6);
}

function maxPointDistance(a: Float64Array, b: Float64Array): number {
  let m = 0;
  for (let k = 0; k < a.length; k += 3) m = Math.max(m, Math.hypot(a[k] - b[k], a[k + 1] - b[k + 1], a[k + 2] - b[k + 2]));
  return m;
}

const _qa = quat(), _qb = quat();

/** The largest rotation (radians) between a's and b's local rotation of the shoulder, elbow or wrist. */
function maxArmRotation(f: ArmFixture, a: Pose, b: Pose): number {
  let m = 0;
  for (const j of [f.chain.shoulder, f.chain.elbow, f.chain.wrist]) {
    jointRotation(_qa, f.model.joints[j], a.angles);
    jointRotation(_qb, f.model.joints[j], b.angles);
    m = Math.max(m, angleBetweenQuat(_qa, _qb));
  }
  return m;
}

report({
  id: "jump",
  title: "The jump: the first IK operation after an FK edit",
  order: 20,
  run(ctx) {
    const sequences = ctx.quick ? 100 : 1000;
    const editsPerSequence = 10;
    const deg = Math.PI / 180;

    // The same edit sequences for every variant.
    const model = armFixture().model;
    const random = seededRandom(2005);
    const starts: Pose[] = [];
    const edits: Edit[][] = [];
    const sample = poseSampler(model, 2002, "right", 0.8);
    for (let s = 0; s < sequences; s++) {
      starts.push(sample(createPose(model)));
      const seq: Edit[] = [];
      for (let e = 0; e < editsPerSequence; e++) {
        const joint = EDITABLE[Math.floor(random() * EDITABLE.length)];
        const def = model.joints[model.jointIndex[joint]];
        const k = Math.floor(random() * def.dofs.length);
        seq.push({ joint, dof: def.dofOffset + k, delta: (random() * 2 - 1) * 30 * deg });
      }
      edits.push(seq);
    }

    const rows: Cell[][] = [];
    const byJointRows = new Map<string, Cell[]>(EDITABLE.map((j) => [j, [j]]));
    const headline: Record<string, number> = {};
    for (const v of VARIANTS) {
      const f = armFixture("right", v.mode, model);
      const ik: ArmIk = f.ik;
      const pose = createPose(model);
      const before = new Float64Array(9), after = new Float64Array(9);
      const jumps: number[] = [];
      const angleJumps: number[] = [];
      const perJoint = new Map<string, number[]>(EDITABLE.map((j) => [j, []]));
      for (let s = 0; s < sequences; s++) {
        copyPose(pose, starts[s]);
        recoverArm(model, f.chain, pose, f.data, ik); // every variant starts consistent
        for (const edit of edits[s]) {
          const d = model.joints[model.jointIndex[edit.joint]].dofs[edit.dof - model.joints[model.jointIndex[edit.joint]].dofOffset];
          pose.angles[edit.dof] = Math.min(d.max, Math.max(d.min, pose.angles[edit.dof] + edit.delta));
          if (v.method === "elbowroom") recoverArm(model, f.chain, pose, f.data, ik);
          else if (v.method === "printed") recoverArmPrinted(model, f.chain, pose, f.data, ik);
          else ik.wrist.set(pose.angles.subarray(model.joints[f.chain.wrist].dofOffset, model.joints[f.chain.wrist].dofOffset + 3));
          const edited = clonePose(pose);
          armPoints(f, pose, before);
          solveArm(model, f.chain, pose, f.data, ik);
          armPoints(f, pose, after);
          const jump = maxPointDistance(before, after);
          jumps.push(jump * 1000);
          angleJumps.push(maxArmRotation(f, edited, pose) / deg);
          perJoint.get(edit.joint)!.push(jump * 1000);
        }
      }
      const dm = distribution(jumps), da = distribution(angleJumps);
      const moved = jumps.filter((j) => j > 1).length / jumps.length;
      rows.push([v.label, dm.median, dm.p99, dm.max, `${(100 * moved).toFixed(1)} %`, da.median, da.p99, da.max]);
      for (const [j, values] of perJoint) byJointRows.get(j)!.push(values.length ? distribution(values).p99 : null);
      const short = v.method === "none" ? "no recovery" : v.method === "printed" ? "printed inversion" : `elbowroom (${v.mode})`;
      headline[`jump p99, ${short} (mm)`] = dm.p99;
      headline[`jump max, ${short} (mm)`] = dm.max;
    }
    return {
      notes: [
        `${sequences} sequences of ${editsPerSequence} FK edits (${(sequences * editsPerSequence).toLocaleString("en-US")} IK operations per variant), ` +
          "each edit one random DOF of one of: shoulder, elbow, wrist, the index finger (the articulator's), the three spine joints, the collar; " +
          "by up to ±30°, clamped to the DOF's range; start poses random within 80 % of every range (seeds 2002, 2005). After each edit the " +
          "variant's recovery runs (none for (a), which only reads the wrist from the pose), then one IK solve with the parameters as they stand.",
        "Jump: the largest displacement of the elbow, the wrist or the fingertip caused by that solve (mm), and the largest change of a " +
          "shoulder, elbow or wrist rotation (degrees: the angle between the joint's rotations before and after).",
      ],
      tables: [
        {
          columns: ["variant", "median (mm)", "p99 (mm)", "max (mm)", "ops moving > 1 mm", "median (°)", "p99 (°)", "max (°)"],
          rows,
        },
        {
          title: "99th percentile of the jump (mm) by the joint that was edited",
          columns: ["edited joint", ...VARIANTS.map((v) => v.label.replace(/ \(.*\)$/, "").replace("elbowroom recoverArm, ", "elbowroom, "))],
          rows: [...byJointRows.values()],
        },
      ],
      headline,
    };
  },
});
