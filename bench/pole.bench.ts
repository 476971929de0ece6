/**
 * Issue 7, "The pole": how far the elbow moves per millimetre of hand motion at a fixed elevation,
 * over the reachable workspace, with the paper's spherical elevation reference and with swing.
 * A well-behaved reference keeps this near 1 (the elbow follows the hand); at a reference's
 * singular direction it grows without bound (the elbow spins about the shoulder–hand axis).
 */
import { type ArmIk, type ElevationMode, type Pose, copyArmIk, copyPose, createArmIk, createPose, forwardKinematics, solveArm } from "../src/core/index.ts";
import { type Cell, type HeatmapPlot, report, seededRandom } from "./harness.ts";
import { type ArmFixture, armFixture, poseSampler } from "./fixtures.ts";
import { distribution } from "./stats.ts";

const CELL_DEG = 5;
const LON = 360 / CELL_DEG, LAT = 180 / CELL_DEG;
const HAND_STEP = 1e-3; // metres
const SAMPLES_PER_CELL = 6;

/**
 * The hand's test moves: ±HAND_STEP along two directions perpendicular to shoulder → hand. A
 * move along that line changes the elbow's flexion (the same for every reference, and unbounded
 * as the arm straightens); moves across it show what the reference does.
 */
function tangents(dx: number, dy: number, dz: number, out: Float64Array): void {
  const r = Math.hypot(dx, dy, dz);
  const ux = dx / r, uy = dy / r, uz = dz / r;
  // First tangent: u × (the world axis least aligned with u), normalised; second: u × first.
  const ax = Math.abs(ux) < 0.5 ? 1 : 0, ay = ax ? 0 : 1;
  let tx = uy * 0 - uz * ay, ty = uz * ax - ux * 0, tz = ux * ay - uy * ax;
  const tl = Math.hypot(tx, ty, tz);
  tx /= tl;
  ty /= tl;
  tz /= tl;
  out.set([tx, ty, tz, -tx, -ty, -tz]);
  const sx = uy * tz - uz * ty, sy = uz * tx - ux * tz, sz = ux * ty - uy * tx;
  out.set([sx, sy, sz, -sx, -sy, -sz], 6);
}

/** Direction from the shoulder as (longitude, latitude) in degrees: 0° ahead (+Z), +90° outwards (the right arm's −X side), +90° latitude up. */
function direction(dx: number, dy: number, dz: number): [number, number] {
  const r = Math.hypot(dx, dy, dz);
  return [(Math.atan2(-dx, dz) * 180) / Math.PI, (Math.asin(dy / r) * 180) / Math.PI];
}

function cellOf(lon: number, lat: number): number {
  const c = Math.min(LON - 1, Math.floor((lon + 180) / CELL_DEG));
  const r = Math.min(LAT - 1, Math.floor((lat + 90) / CELL_DEG));
  return r * LON + c;
}

const steps = new Float64Array(12);

/**
 * Largest elbow displacement per hand displacement over the four moves in `moves` (unit vectors),
 * each solved from the base solution `base`/`basePose` at the same elevation; null if a move is
 * unreachable.
 */
function elbowPerHand(g: ArmFixture, base: ArmIk, basePose: Pose, e0: ArrayLike<number>, moves: Float64Array): number | null {
  let ratio = 0;
  for (let m = 0; m < moves.length; m += 3) {
    copyPose(g.pose, basePose);
    copyArmIk(g.ik, base);
    g.ik.target[0] += HAND_STEP * moves[m];
    g.ik.target[1] += HAND_STEP * moves[m + 1];
    g.ik.target[2] += HAND_STEP * moves[m + 2];
    solveArm(g.model, g.chain, g.pose, g.data, g.ik);
    if (g.ik.status !== "ok") return null;
    forwardKinematics(g.model, g.pose, g.data);
    const e1 = g.data.worldPosition[g.chain.elbow];
    ratio = Math.max(ratio, Math.hypot(e1[0] - e0[0], e1[1] - e0[1], e1[2] - e0[2]) / HAND_STEP);
  }
  return ratio;
}

/** One base solve of target (x, y, z) at `elevation` from the start elbow; false if unreachable. */
function baseSolve(g: ArmFixture, x: number, y: number, z: number, elevation: number, startElbow: number): boolean {
  g.pose.angles.fill(0);
  g.ik.target[0] = x;
  g.ik.target[1] = y;
  g.ik.target[2] = z;
  g.ik.elevation = elevation;
  g.ik.wrist.fill(0);
  g.pose.angles[g.model.joints[g.chain.elbow].dofOffset] = startElbow; // solve picks the root nearest it
  solveArm(g.model, g.chain, g.pose, g.data, g.ik);
  return g.ik.status === "ok";
}

report({
  id: "pole",
  title: "The pole: elbow motion per millimetre of hand motion at fixed elevation",
  order: 30,
  run(ctx) {
    const poses = ctx.quick ? 30_000 : 300_000;
    const f = armFixture("right");
    const { model } = f;
    // The reachable workspace: fingertip positions of random in-range shoulder and elbow poses
    // (wrist straight, fingers and torso at rest), binned by direction from the shoulder.
    const sample = poseSampler(model, 1750, "right");
    const wristOffset = model.joints[f.chain.wrist].dofOffset;
    const cellTargets: number[][] = Array.from({ length: LON * LAT }, () => []);
    const pose = createPose(model);
    forwardKinematics(model, pose, f.data);
    const shoulder = f.data.worldPosition[f.chain.shoulder].slice();
    for (let i = 0; i < poses; i++) {
      sample(pose, "arm");
      pose.angles.fill(0, wristOffset, wristOffset + 3);
      forwardKinematics(model, pose, f.data);
      const p = f.data.landmarkPosition[f.tipLandmark];
      const [lon, lat] = direction(p[0] - shoulder[0], p[1] - shoulder[1], p[2] - shoulder[2]);
      const list = cellTargets[cellOf(lon, lat)];
      if (list.length < 3 * SAMPLES_PER_CELL) list.push(p[0], p[1], p[2]);
    }
    const reachableCells = cellTargets.filter((l) => l.length > 0).length;
    const behindReached = cellTargets[cellOf(179, 0)].length > 0 || cellTargets[cellOf(-179, 0)].length > 0;

    const random = seededRandom(1);
    const elevation = 0.4; // radians, the same for both references
    const rows: Cell[][] = [];
    const plots: HeatmapPlot[] = [];
    const headline: Record<string, number> = {};
    const maps: Record<string, (number | null)[][]> = {};
    const allValues: Record<string, number[]> = {};
    const nearPoleMax: Record<string, number> = {};
    for (const mode of ["spherical", "swing"] as const satisfies readonly ElevationMode[]) {
      const g = armFixture("right", mode, model);
      const base: ArmIk = createArmIk("right", g.ik.articulator, mode);
      const basePose = createPose(model);
      const values: number[] = [];
      const map: (number | null)[][] = Array.from({ length: LAT }, () => new Array<number | null>(LON).fill(null));
      let poleMax = 0;
      for (let cell = 0; cell < LON * LAT; cell++) {
        const list = cellTargets[cell];
        let cellMax: number | null = null;
        for (let k = 0; k < list.length; k += 3) {
          if (!baseSolve(g, list[k], list[k + 1], list[k + 2], elevation, 0.5 + random())) continue;
          forwardKinematics(model, g.pose, g.data);
          const e0 = g.data.worldPosition[g.chain.elbow].slice();
          copyArmIk(base, g.ik);
          copyPose(basePose, g.pose);
          tangents(list[k] - shoulder[0], list[k + 1] - shoulder[1], list[k + 2] - shoulder[2], steps);
          const ratio = elbowPerHand(g, base, basePose, e0, steps);
          if (ratio === null) continue;
          values.push(ratio);
          cellMax = Math.max(cellMax ?? 0, ratio);
          const [, lat] = direction(list[k] - shoulder[0], list[k + 1] - shoulder[1], list[k + 2] - shoulder[2]);
          if (Math.abs(lat) > 80) poleMax = Math.max(poleMax, ratio);
        }
        map[Math.floor(cell / LON)][cell % LON] = cellMax;
      }
      maps[mode] = map;
      allValues[mode] = values;
      nearPoleMax[mode] = poleMax;
    }
    // Approaching each reference's singular direction: the hand at 0.55 m from the shoulder, at an
    // angle α from straight down (world −Y) or straight behind (−Z), at 8 azimuths about that axis.
    const approach: Cell[][] = [];
    const axes = { down: [0, -1, 0], behind: [0, 0, -1] } as const;
    for (const alphaDeg of [10, 3, 1, 0.3, 0.1]) {
      const row: Cell[] = [`${alphaDeg}°`];
      for (const axisName of ["down", "behind"] as const) {
        for (const mode of ["spherical", "swing"] as const) {
          const g = armFixture("right", mode, model);
          const base: ArmIk = createArmIk("right", g.ik.articulator, mode);
          const basePose = createPose(model);
          let worst: number | null = null;
          const a = axes[axisName];
          // Two unit vectors perpendicular to the axis.
          const p1 = axisName === "down" ? [1, 0, 0] : [1, 0, 0], p2 = axisName === "down" ? [0, 0, 1] : [0, 1, 0];
          const alpha = (alphaDeg * Math.PI) / 180;
          for (let az = 0; az < 8; az++) {
            const phi = (az * Math.PI) / 4;
            const c = Math.cos(alpha), sn = Math.sin(alpha);
            const dx = 0.55 * (c * a[0] + sn * (Math.cos(phi) * p1[0] + Math.sin(phi) * p2[0]));
            const dy = 0.55 * (c * a[1] + sn * (Math.cos(phi) * p1[1] + Math.sin(phi) * p2[1]));
            const dz = 0.55 * (c * a[2] + sn * (Math.cos(phi) * p1[2] + Math.sin(phi) * p2[2]));
            if (!baseSolve(g, shoulder[0] + dx, shoulder[1] + dy, shoulder[2] + dz, elevation, 1)) continue;
            forwardKinematics(model, g.pose, g.data);
            const e0 = g.data.worldPosition[g.chain.elbow].slice();
            copyArmIk(base, g.ik);
            copyPose(basePose, g.pose);
            tangents(dx, dy, dz, steps);
            const ratio = elbowPerHand(g, base, basePose, e0, steps);
            if (ratio !== null) worst = Math.max(worst ?? 0, ratio);
          }
          row.push(worst);
        }
      }
      approach.push(row);
    }
    const nearest = approach[approach.length - 1];
    headline["elbow mm per hand mm, 0.1° from straight down: spherical"] = nearest[1] as number;
    headline["elbow mm per hand mm, 0.1° from straight down: swing"] = nearest[2] as number;

    const everything = [...allValues.spherical, ...allValues.swing].filter((v) => v > 0);
    const range: [number, number] = [Math.max(0.1, Math.min(...everything)), Math.max(...everything)];
    for (const mode of ["spherical", "swing"] as const) {
      const d = distribution(allValues[mode]);
      const over = (x: number) => `${((100 * allValues[mode].filter((v) => v > x).length) / allValues[mode].length).toFixed(2)} %`;
      rows.push([mode, d.median, d.p99, d.max, over(2), over(10), nearPoleMax[mode]]);
      headline[`elbow mm per hand mm, max, ${mode}`] = d.max;
      plots.push({
        kind: "heatmap",
        id: `pole-${mode}`,
        title: `Elbow mm per hand mm at fixed elevation, ${mode} reference (max per 5° cell; grey: not reachable)`,
        unit: "mm / mm",
        lon: Array.from({ length: LON }, (_, i) => -180 + CELL_DEG * (i + 0.5)),
        lat: Array.from({ length: LAT }, (_, i) => -90 + CELL_DEG * (i + 0.5)),
        values: maps[mode],
        logScale: true,
        range,
        lonLabel: "direction from the right shoulder: 0° ahead, +90° out to the side, ±180° behind",
        latLabel: "latitude: −90° straight down, +90° up",
      });
    }
    headline["elbow mm per hand mm, max: spherical / swing"] = headline["elbow mm per hand mm, max, spherical"] / headline["elbow mm per hand mm, max, swing"];
    return {
      notes: [
        `Workspace: the index fingertip of ${poses.toLocaleString("en-US")} random in-range shoulder and elbow poses (wrist straight, torso at rest, ` +
          `seed 1750), binned by direction from the shoulder in ${CELL_DEG}° cells (${reachableCells} of ${LON * LAT} cells reached). In each cell up to ` +
          `${SAMPLES_PER_CELL} of those reachable targets are solved at elevation ${elevation} rad; then the hand is moved ${HAND_STEP * 1000} mm each way along two directions ` +
          "across the shoulder–hand line (a move along it changes the elbow's flexion, alike for every reference) and solved again at the same " +
          "elevation from the first solution. Value: the elbow's displacement divided by the hand's, the largest of the four moves.",
        "The spherical reference (the paper's φa, θa) is singular for the hand straight below or above the shoulder — the hanging arm is one " +
          "of them; swing is singular only for the hand straight behind the shoulder (the canonical frame's −y, fixed to the collar). " +
          (behindReached
            ? "With this model's joint ranges (the shoulder swings back to −90°) the hand does reach straight behind the shoulder, so the swing " +
              "singularity lies inside the sampled workspace: the hot spot at ±180° in the swing map, reached only with the arm pulled straight back."
            : "No sample reached the cells straight behind the shoulder."),
      ],
      tables: [
        {
          title: "Over the reachable workspace (elbow mm per hand mm)",
          columns: ["reference", "median", "p99", "max", "> 2 mm/mm", "> 10 mm/mm", "max within 10° of vertical"],
          rows,
        },
        {
          title: "Approaching the singular directions (hand 0.55 m from the shoulder; worst of 8 azimuths × 4 moves; elbow mm per hand mm)",
          columns: ["angle from the axis", "straight down: spherical", "straight down: swing", "straight behind: spherical", "straight behind: swing"],
          rows: approach,
        },
      ],
      plots,
      headline,
    };
  },
});
