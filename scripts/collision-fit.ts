/**
 * The fit of the collision model to the default figure's drawn mesh (src/app/scene/figure.ts,
 * built in Node): for the vertices each body capsule group owns (by the mesh's owner joint), the
 * signed distance of the outer skin from the union of the torso, neck and head capsules, in mm — positive: the skin
 * lies outside the capsules there (a gap, the model too thin), negative: inside (the capsules stand
 * out of the skin). `npx tsx scripts/collision-fit.ts [stature]`. What docs/collision.md states.
 *
 * `npx tsx scripts/collision-fit.ts --write-docs`: the per-capsule fit table (share inside, gap,
 * overshoot; `measureCollisionFit`) for the default figure and the VRM 1.0, VRM 0.x and Mixamo
 * test avatars — landmark-built, radius-only fit (session 3) and the fit `readAvatar` applies —
 * written into docs/collision.md between its `collision-fit-table` markers.
 */
import { readFileSync, writeFileSync } from "node:fs";
import * as THREE from "three";
import { Figure } from "../src/app/scene/figure.ts";
import { skinnedPositions } from "../src/app/scene/figure/surfaceDistance.ts";
import { createBodyModel } from "../src/core/bodyModel.ts";
import { createFkData, forwardKinematics } from "../src/core/forwardKinematics.ts";
import { createPose } from "../src/core/pose.ts";
import { type CapsuleFit, type CapsuleMeasure, type CollisionModel, applyOverrides, collisionModelOf, createCapsulePlacement, createCollisionModel, fitCapsules, measureCollisionFit, placeCapsules, segmentDistanceSquared, segmentResult } from "../src/core/collision/index.ts";
import { AVATAR_FIT_PARTS, RADIUS_ONLY_FIT, avatarCollisionFit, readAvatar } from "../src/formats/avatar/index.ts";
import { AVATAR_FIXTURES, writeAvatarFile } from "../test/fixtures/avatars.ts";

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
export function fittedFigureCollision(stature = 1.75, options: { parts?: readonly string[]; shapes?: boolean } = { parts: AVATAR_FIT_PARTS }): { collision: CollisionModel; fit: readonly CapsuleFit[]; vertices: number[][] } {
  const { model, fk, figure } = figureAtRest(stature);
  const vertices = figureVertices(model, figure);
  const { overrides, fit } = fitCapsules(createCollisionModel(model, null), fk, vertices, options as never);
  return { collision: createCollisionModel(model, overrides), fit, vertices };
}

/** The figure's skinned vertices at rest, by the joint that owns each mesh. */
function figureVertices(model: ReturnType<typeof createBodyModel>, figure: Figure): number[][] {
  const vertices: number[][] = model.joints.map(() => []);
  for (const mesh of figure.pickables) {
    if (!(mesh instanceof THREE.SkinnedMesh) || !mesh.geometry.index) continue;
    const w = skinnedPositions(mesh);
    const j = mesh.userData.joint as number;
    for (const v of new Set<number>(Array.from(mesh.geometry.index.array))) vertices[j].push(w[3 * v], w[3 * v + 1], w[3 * v + 2]);
  }
  return vertices;
}

interface FitTable {
  readonly title: string;
  /** Per capsule: landmark-built, radius-only fit, fitted now. */
  readonly rows: readonly (readonly [CapsuleMeasure | undefined, CapsuleMeasure | undefined, CapsuleMeasure])[];
}

/** The default figure's fit (not applied to it) and each test avatar's (what `readAvatar` applies). */
export async function fitTables(): Promise<FitTable[]> {
  const tables: FitTable[] = [];
  const compare = (title: string, landmark: CollisionModel, frames: Parameters<typeof measureCollisionFit>[2], vertices: readonly (ArrayLike<number> | undefined)[], previous: CollisionModel["capsules"] | ReturnType<typeof applyOverrides>, now: ReturnType<typeof applyOverrides>) => {
    const m0 = measureCollisionFit(landmark, landmark.capsules, frames, vertices);
    const m1 = measureCollisionFit(landmark, previous, frames, vertices);
    const m2 = measureCollisionFit(landmark, now, frames, vertices);
    tables.push({ title, rows: m2.map((r) => [m0.find((x) => x.name === r.name), m1.find((x) => x.name === r.name), r] as const) });
  };
  {
    const { model, fk, figure } = figureAtRest(1.75);
    const landmark = createCollisionModel(model, null);
    const vertices = figureVertices(model, figure);
    const prev = fitCapsules(landmark, fk, vertices, RADIUS_ONLY_FIT as never);
    const now = fitCapsules(landmark, fk, vertices);
    compare("default figure, 1.75 m (fitted, not applied: it keeps the landmark-built capsules)", landmark, fk, vertices, applyOverrides(landmark.capsules, prev.overrides), applyOverrides(landmark.capsules, now.overrides));
  }
  for (const [key, title] of [["vrm1", "VRM 1.0 test avatar (`vrm1`, T-pose, 1.75 m)"], ["vrm0", "VRM 0.x test avatar (`vrm0`, facing −Z, 1.6 m, no upperChest)"], ["mixamo", "Mixamo test avatar (`mixamo`, centimetres, A-pose, 1.75 m)"]] as const) {
    const f = AVATAR_FIXTURES[key];
    const file = await readAvatar(await writeAvatarFile(f), `${f.name}.${f.format === "glb" ? "glb" : "vrm"}`);
    const model = file.avatar.model;
    const fk = forwardKinematics(model, file.avatar.restPose, createFkData(model));
    const landmark = createCollisionModel(model, null);
    const vertices = model.joints.map((j) => file.skeleton.mesh?.[j.name]);
    const prev = avatarCollisionFit(file.avatar, file.skeleton, RADIUS_ONLY_FIT as never);
    compare(title, landmark, fk, vertices, applyOverrides(landmark.capsules, prev.overrides), applyOverrides(landmark.capsules, file.collisionFit.overrides));
  }
  return tables;
}

/** The tables as markdown: the left and right capsules of a kind merged (the worse of the two). */
export function fitMarkdown(tables: readonly FitTable[]): string {
  const out: string[] = [];
  const f = (v: number | undefined, d = 1) => (v === undefined ? "—" : v.toFixed(d));
  // Summary: per mesh, the worst over the torso, the head (head + face), the palms and the finger bones.
  const groups: [string, (n: string) => boolean][] = [
    ["torso", (n) => ["chest", "waist", "abdomen", "pelvis"].includes(n)],
    ["head", (n) => n === "head" || n === "face"],
    ["palm", (n) => n.includes("Palm")],
    ["fingers", (n) => /(Thumb|Index|Middle|Ring|Little)/.test(n)],
  ];
  out.push("| mesh | part | least inside, % | worst gap, mm | worst overshoot, mm |", "| --- | --- | --- | --- | --- |");
  for (const t of tables) {
    for (const [part, pick] of groups) {
      const rows = t.rows.filter((r) => pick(r[2].name));
      const agg = (k: number, key: "gap" | "overshoot" | "inside") => {
        const v = rows.map((r) => r[k]?.[key]).filter((x): x is number => x !== undefined);
        return v.length === 0 ? undefined : key === "inside" ? 100 * Math.min(...v) : Math.max(...v);
      };
      const three = (key: "gap" | "overshoot" | "inside") => `${f(agg(0, key))} / ${f(agg(1, key))} / **${f(agg(2, key))}**`;
      out.push(`| ${t.title.replace(/ \(.*$/, "")} | ${part} | ${three("inside")} | ${three("gap")} | ${three("overshoot")} |`);
    }
  }
  out.push("", "(The torso's *inside* per capsule; the criterion is on the union of the four, 95 %.)", "");
  for (const t of tables) {
    out.push(`**${t.title}**`, "", "| capsule | vertices | inside, % | gap, mm | overshoot, mm |", "| --- | --- | --- | --- | --- |");
    const merged = new Map<string, (typeof t.rows)[number][]>();
    for (const row of t.rows) {
      const name = row[2].name.replace(/^(left|right)/, "");
      merged.set(name, [...(merged.get(name) ?? []), row]);
    }
    for (const [name, rows] of merged) {
      const worst = (k: number, key: "gap" | "overshoot" | "inside") => {
        const v = rows.map((r) => r[k]?.[key]).filter((x): x is number => x !== undefined);
        return v.length === 0 ? undefined : key === "inside" ? 100 * Math.min(...v) : Math.max(...v);
      };
      const three = (key: "gap" | "overshoot" | "inside") => `${f(worst(0, key))} / ${f(worst(1, key))} / **${f(worst(2, key))}**`;
      out.push(`| ${rows.length > 1 ? `${name} (worse side)` : name} | ${rows[0][2].vertices} | ${three("inside")} | ${three("gap")} | ${three("overshoot")} |`);
    }
    out.push("");
  }
  return out.join("\n");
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

if (process.argv[1]?.endsWith("collision-fit.ts") && process.argv.includes("--write-docs")) {
  const md = fitMarkdown(await fitTables());
  const path = new URL("../docs/collision.md", import.meta.url);
  const doc = readFileSync(path, "utf8");
  const begin = "<!-- collision-fit-table: generated by `npx tsx scripts/collision-fit.ts --write-docs` -->", end = "<!-- /collision-fit-table -->";
  const i = doc.indexOf(begin), j = doc.indexOf(end);
  if (i < 0 || j < i) throw new Error("docs/collision.md: collision-fit-table markers not found");
  writeFileSync(path, doc.slice(0, i + begin.length) + "\n" + md + "\n" + doc.slice(j));
  console.log(md);
} else if (process.argv[1]?.endsWith("collision-fit.ts")) {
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
