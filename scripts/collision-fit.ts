/**
 * The fit of the collision model to the default figure's drawn mesh (src/app/scene/figure.ts,
 * built in Node): for the vertices each body capsule group owns (by the mesh's owner joint), the
 * signed distance of the outer skin from the union of the torso, neck and head capsules, in mm — positive: the skin
 * lies outside the capsules there (a gap, the model too thin), negative: inside (the capsules stand
 * out of the skin). `npx tsx scripts/collision-fit.ts [stature]`. What docs/collision.md states.
 */
import * as THREE from "three";
import { Figure } from "../src/app/scene/figure.ts";
import { skinnedPositions } from "../src/app/scene/figure/surfaceDistance.ts";
import { createBodyModel } from "../src/core/bodyModel.ts";
import { createFkData, forwardKinematics } from "../src/core/forwardKinematics.ts";
import { createPose } from "../src/core/pose.ts";
import { type CapsuleFit, type CollisionModel, collisionModelOf, createCapsulePlacement, createCollisionModel, fitCapsules, placeCapsules, segmentDistanceSquared, segmentResult } from "../src/core/collision/index.ts";
import { AVATAR_FIT_PARTS } from "../src/formats/avatar/avatarCollisionFit.ts";

export interface FitRow {
  readonly group: string;
  readonly vertices: number;
  /** mm: the largest distance of a vertex outside the capsules, and the deepest inside. */
  readonly gap: number;
  readonly overshoot: number;
  readonly p95: number;
}

/**
 * The capsules fitted to the figure's mesh the way an avatar's are (`fitCapsules`, the parts
 * `avatarCollisionFit` fits; each mesh's vertices to the joint that owns it), and the fit per
 * capsule. Not applied to the default figure: its collision model stays landmark-built.
 */
export function fittedFigureCollision(stature = 1.75): { collision: CollisionModel; fit: readonly CapsuleFit[] } {
  const { model, fk, figure } = figureAtRest(stature);
  const vertices: number[][] = model.joints.map(() => []);
  for (const mesh of figure.pickables) {
    if (!(mesh instanceof THREE.SkinnedMesh) || !mesh.geometry.index) continue;
    const w = skinnedPositions(mesh);
    const j = mesh.userData.joint as number;
    for (const v of new Set<number>(Array.from(mesh.geometry.index.array))) vertices[j].push(w[3 * v], w[3 * v + 1], w[3 * v + 2]);
  }
  const { overrides, fit } = fitCapsules(createCollisionModel(model, null), fk, vertices, { parts: AVATAR_FIT_PARTS });
  return { collision: createCollisionModel(model, overrides), fit };
}

function figureAtRest(stature: number) {
  const model = createBodyModel({ stature });
  const pose = createPose(model);
  const fk = forwardKinematics(model, pose, createFkData(model));
  const figure = new Figure(model, { skin: new THREE.MeshStandardMaterial(), selected: new THREE.MeshStandardMaterial() });
  figure.update(fk);
  figure.root.updateMatrixWorld(true);
  return { model, fk, figure };
}

/** Groups of owner joints → the rows of the fit (of `collision`, default the figure's own model). */
export function collisionFit(stature = 1.75, fitted = false): FitRow[] {
  const { model, fk, figure } = figureAtRest(stature);
  const collision = fitted ? fittedFigureCollision(stature).collision : collisionModelOf(model);
  const placement = placeCapsules(collision, fk, createCapsulePlacement(collision));
  const point = new Float64Array(6);
  const signed = (x: number, y: number, z: number) => {
    point[0] = point[3] = x;
    point[1] = point[4] = y;
    point[2] = point[5] = z;
    let best = Infinity;
    for (const i of collision.body) {
      segmentDistanceSquared(placement.ends, 6 * i, point, 0);
      best = Math.min(best, Math.sqrt(segmentResult[0]) - collision.capsules[i].radius);
    }
    return best;
  };
  const J = (n: string) => model.jointIndex[n as keyof typeof model.jointIndex];
  const groups: [string, number[]][] = [
    ["torso", [J("hips"), J("spine"), J("chest"), J("upperChest")]],
    ["neck", [J("neck")]],
    ["head", [J("head")]],
  ];
  // The torso loft reaches out into the shoulders, which belong to the arms: only vertices between the
  // arm pits count (|x| less than the shoulder joint's less the upper arm's radius), and above the hips joint.
  const shoulderX = Math.abs(fk.worldPosition[J("rightUpperArm")][0]) - collision.capsules[collision.arms.right.upperArm].radius;
  const hipsY = fk.worldPosition[J("hips")][1];
  // Only the outer skin counts (not the mouth's inside, teeth, tongue or eye sockets): per direction
  // bin the vertex farthest out — about the head's centre for the head (4° bins), about the body's
  // vertical axis per 1 cm height for the torso and neck (4° bins).
  const headCentre = fk.worldPosition[J("head")].slice();
  headCentre[1] = 0.5 * (headCentre[1] + fk.landmarkPosition[model.landmarkIndex.get("topOfHead")!][1]);
  const rows: FitRow[] = [];
  for (const [group, joints] of groups) {
    const outer = new Map<string, [number, number, number, number]>();
    for (const mesh of figure.pickables) {
      if (!joints.includes(mesh.userData.joint as number) || !(mesh instanceof THREE.SkinnedMesh) || !mesh.geometry.index) continue;
      const w = skinnedPositions(mesh);
      const used = new Set<number>(Array.from(mesh.geometry.index.array));
      for (const v of used) {
        const x = w[3 * v], y = w[3 * v + 1], z = w[3 * v + 2];
        if (group === "torso" && (Math.abs(x) > shoulderX || y < hipsY)) continue;
        let key: string, r: number;
        const bin = (a: number) => Math.round(a / ((4 * Math.PI) / 180));
        if (group === "head") {
          const dx = x - headCentre[0], dy = y - headCentre[1], dz = z - headCentre[2];
          r = Math.hypot(dx, dy, dz);
          key = `${bin(Math.atan2(dx, dz))},${bin(Math.asin(dy / r))}`;
        } else {
          r = Math.hypot(x, z);
          key = `${bin(Math.atan2(x, z))},${Math.round(y / 0.01)}`;
        }
        const o = outer.get(key);
        if (!o || r > o[3]) outer.set(key, [x, y, z, r]);
      }
    }
    const points = [...outer.values()];
    const values = points.map(([x, y, z]) => signed(x, y, z) * 1000);
    if (process.env.FIT_WHERE) {
      const order = values.map((v, i) => [v, i]).sort((a, b) => a[0] - b[0]);
      for (const [v, i] of [...order.slice(0, 4), ...order.slice(-4)]) console.log(group, v.toFixed(1), points[i].slice(0, 3).map((c) => c.toFixed(3)).join(" "));
    }
    // The front, where the hands go: the face (in front of the temples) and the chest and belly (in front of the spine).
    const front = group === "head" ? fk.landmarkPosition[model.landmarkIndex.get("rightTemple")!][2] : group === "torso" ? 0.5 * fk.landmarkPosition[model.landmarkIndex.get("sternum")!][2] : Infinity;
    const frontValues = points.map((p, i) => (p[2] > front ? values[i] : Number.NaN)).filter((v) => !Number.isNaN(v)).sort((a, b) => a - b);
    if (process.env.FIT_WHERE) {
      const idx = points.map((p, i) => i).filter((i) => points[i][2] > front).sort((a, b) => values[a] - values[b]);
      for (const i of [...idx.slice(0, 3), ...idx.slice(-3)]) console.log("front", group, values[i].toFixed(1), points[i].slice(0, 3).map((c) => c.toFixed(3)).join(" "));
    }
    if (frontValues.length > 0) {
      rows.push({ group: group === "head" ? "face (front of the head)" : "chest and belly front", vertices: frontValues.length, gap: frontValues[frontValues.length - 1], overshoot: -frontValues[0], p95: frontValues[Math.floor(0.95 * (frontValues.length - 1))] });
    }
    const all = [...values].sort((a, b) => a - b);
    rows.push({ group, vertices: all.length, gap: all[all.length - 1], overshoot: -all[0], p95: all[Math.floor(0.95 * (all.length - 1))] });
  }
  return rows;
}

if (process.argv[1]?.endsWith("collision-fit.ts")) {
  const stature = Number(process.argv.find((a, i) => i >= 2 && !a.startsWith("--")) ?? 1.75);
  const fitted = process.argv.includes("--fitted");
  if (fitted) {
    for (const r of fittedFigureCollision(stature).fit) {
      console.log(`${r.name}: ${r.vertices} vertices, radius ${(1000 * r.radius).toFixed(1)} → ${(1000 * r.fittedRadius).toFixed(1)} mm, gap ${r.gap.toFixed(1)} → ${r.fittedGap.toFixed(1)} mm, overshoot ${r.overshoot.toFixed(1)} → ${r.fittedOvershoot.toFixed(1)} mm`);
    }
    console.log("union of the torso, neck and head with the fitted capsules:");
  }
  for (const r of collisionFit(stature, fitted)) console.log(`${r.group}: ${r.vertices} vertices, gap ${r.gap.toFixed(1)} mm, overshoot ${r.overshoot.toFixed(1)} mm, 95% within ${r.p95.toFixed(1)} mm outside`);
}
