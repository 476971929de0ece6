/**
 * A stand-in face for the default figure while it has none of its own: brows, lids, mouth, teeth,
 * tongue and cheeks as small meshes on the head, with morph targets named as the figure's
 * expressions (`figureExpressions`), and eyes (`eyeLeft` / `eyeRight`) with pupils that turn. It is
 * added only when the figure has no mesh with a `browRaise` morph target, so a figure that brings
 * its real face (morph targets of those names) is driven by the same names instead.
 */
import * as THREE from "three";
import { mergeGeometries } from "three/examples/jsm/utils/BufferGeometryUtils.js";
import type { BodyModel } from "../../core/bodyModel.ts";

type Delta = (x: number, y: number, z: number, side: number) => [number, number, number];

/** A part's geometry: boxes/spheres per side (side −1 right, +1 left, 0 centre) with their centres. */
interface Part {
  readonly geometry: THREE.BufferGeometry;
  readonly centre: THREE.Vector3;
  readonly side: number;
}

function morphMesh(parts: Part[], targets: Record<string, Delta>, material: THREE.Material, name: string): THREE.Mesh {
  const geometries = parts.map((p) => p.geometry.clone().translate(p.centre.x, p.centre.y, p.centre.z));
  const merged = mergeGeometries(geometries.map((g) => (g.index ? g.toNonIndexed() : g)))!;
  const pos = merged.getAttribute("position");
  // Which part each vertex came from, to move it about its own centre.
  const owner: Part[] = [];
  parts.forEach((p, i) => {
    const n = (geometries[i].index ? geometries[i].index!.count : geometries[i].getAttribute("position").count);
    for (let k = 0; k < n; k++) owner.push(p);
  });
  const names = Object.keys(targets);
  merged.morphAttributes.position = names.map((n) => {
    const d = new Float32Array(pos.count * 3);
    for (let v = 0; v < pos.count; v++) {
      const p = owner[v];
      const r = targets[n](pos.getX(v) - p.centre.x, pos.getY(v) - p.centre.y, pos.getZ(v) - p.centre.z, p.side);
      d.set(r, v * 3);
    }
    return new THREE.Float32BufferAttribute(d, 3);
  });
  merged.morphTargetsRelative = true;
  merged.computeVertexNormals();
  const mesh = new THREE.Mesh(merged, material);
  mesh.name = name;
  mesh.updateMorphTargets();
  mesh.morphTargetDictionary = Object.fromEntries(names.map((n, i) => [n, i]));
  mesh.morphTargetInfluences = names.map(() => 0);
  return mesh;
}

function hasRealFace(root: THREE.Object3D): boolean {
  let found = false;
  root.traverse((o) => {
    const m = o as THREE.Mesh;
    if (m.isMesh && m.morphTargetDictionary && "browRaise" in m.morphTargetDictionary && m.name !== "standInBrows") found = true;
  });
  return found;
}

/** Adds the stand-in face under `head` (the head joint's object, head frame at the joint); returns whether it did. */
export function addStandInFace(model: BodyModel, figureRoot: THREE.Object3D, head: THREE.Object3D): boolean {
  if (hasRealFace(figureRoot) || head.getObjectByName("standInBrows")) return false;
  const s = model.stature / 1.75;
  const lm = (name: string) => {
    const l = model.landmarks[model.landmarkIndex.get(name)!];
    return new THREE.Vector3(l.offset[0], l.offset[1], l.offset[2]);
  };
  const eyes = { left: lm("leftEye"), right: lm("rightEye") };
  const side = (x: number) => Math.sign(x);
  const brow = new THREE.MeshStandardMaterial({ color: 0x4a3424, roughness: 0.9 });
  const lip = new THREE.MeshStandardMaterial({ color: 0x7a2c2c, roughness: 0.6 });
  const white = new THREE.MeshStandardMaterial({ color: 0xf4f1ea, roughness: 0.4 });
  const tongue = new THREE.MeshStandardMaterial({ color: 0xc24b5a, roughness: 0.6 });
  const skin = new THREE.MeshStandardMaterial({ color: 0xd39c78, roughness: 0.65 });
  const dark = new THREE.MeshStandardMaterial({ color: 0x141418, roughness: 0.3 });

  // Brows: up, down, drawn together (inner ends down), and the emotions that move them.
  const browParts = [eyes.left, eyes.right].map((e) => ({ geometry: new THREE.BoxGeometry(0.03 * s, 0.006 * s, 0.008 * s), centre: e.clone().add(new THREE.Vector3(0, 0.021 * s, 0.007 * s)), side: side(e.x) }));
  const inner = (x: number, sd: number) => Math.max(0, -x * sd) / (0.015 * s); // 1 at the inner end
  const brows = morphMesh(browParts, {
    browRaise: () => [0, 0.013 * s, 0.001 * s],
    browLower: () => [0, -0.007 * s, 0.001 * s],
    browKnit: (x, _y, _z, sd) => [-sd * 0.005 * s, -0.004 * s * inner(x, sd), 0.002 * s],
    surprised: () => [0, 0.011 * s, 0],
    angry: (x, _y, _z, sd) => [-sd * 0.004 * s, -0.006 * s * inner(x, sd), 0],
    sad: (x, _y, _z, sd) => [0, 0.006 * s * inner(x, sd), 0],
  }, brow, "standInBrows");

  // Lids over the eyes: closed (blink), wide (raised), squint (half down).
  const lidParts = [eyes.left, eyes.right].map((e) => ({ geometry: new THREE.BoxGeometry(0.026 * s, 0.006 * s, 0.004 * s), centre: e.clone().add(new THREE.Vector3(0, 0.011 * s, 0.008 * s)), side: side(e.x) }));
  const close = (amount: number): Delta => (_x, y) => [0, -0.012 * s * amount + y * 1.2 * amount, 0];
  const lids = morphMesh(lidParts, {
    blink: close(1),
    blinkLeft: (x, y, z, sd) => (sd > 0 ? close(1)(x, y, z, sd) : [0, 0, 0]),
    blinkRight: (x, y, z, sd) => (sd < 0 ? close(1)(x, y, z, sd) : [0, 0, 0]),
    eyeSquint: close(0.5),
    eyeWide: () => [0, 0.004 * s, 0],
    happy: close(0.4),
    relaxed: close(0.3),
  }, skin, "standInLids");

  // The mouth: open, rounded, pressed, spread, teeth shown.
  const mouthAt = lm("mouth").add(new THREE.Vector3(0, 0, 0.002 * s));
  const mouthPart = [{ geometry: new THREE.BoxGeometry(0.042 * s, 0.008 * s, 0.008 * s), centre: mouthAt, side: 0 }];
  const scale = (sx: number, sy: number, dz = 0, dy = 0): Delta => (x, y) => [x * (sx - 1), y * (sy - 1) + dy * s, dz * s];
  const mouth = morphMesh(mouthPart, {
    mouthOpen: scale(1, 4, 0, -0.01),
    aa: scale(1.05, 4, 0, -0.01),
    oh: scale(0.7, 3, 0.002, -0.006),
    ou: scale(0.45, 2, 0.006, -0.002),
    mouthRound: scale(0.45, 2.2, 0.007, -0.002),
    ee: scale(1.3, 1.5),
    ih: scale(1.15, 1.8, 0, -0.002),
    mouthPress: scale(1.05, 0.3, 0.004),
    mouthTeeth: scale(1.2, 2.6, 0, -0.004),
    happy: scale(1.3, 1.2, 0, 0.002),
    angry: scale(0.9, 0.8),
    sad: scale(0.9, 1, 0, -0.003),
    surprised: scale(0.8, 3, 0, -0.006),
    tongueOut: scale(1, 2, 0, -0.003),
    cheekPuff: scale(0.8, 0.6, 0.004),
  }, lip, "standInMouth");

  const teethPart = [{ geometry: new THREE.BoxGeometry(0.032 * s, 0.007 * s, 0.004 * s), centre: mouthAt.clone().add(new THREE.Vector3(0, 0.002 * s, -0.01 * s)), side: 0 }];
  const teeth = morphMesh(teethPart, { mouthTeeth: () => [0, 0, 0.012 * s] }, white, "standInTeeth");
  const tonguePart = [{ geometry: new THREE.BoxGeometry(0.02 * s, 0.005 * s, 0.02 * s), centre: mouthAt.clone().add(new THREE.Vector3(0, -0.004 * s, -0.02 * s)), side: 0 }];
  const tongueMesh = morphMesh(tonguePart, { tongueOut: () => [0, 0, 0.03 * s] }, tongue, "standInTongue");

  const cheekParts = ["leftCheek", "rightCheek"].map((n) => {
    const c = lm(n);
    return { geometry: new THREE.SphereGeometry(0.02 * s, 14, 10), centre: c.clone().add(new THREE.Vector3(-Math.sign(c.x) * 0.006 * s, -0.008 * s, -0.012 * s)), side: side(c.x) };
  });
  const cheeks = morphMesh(cheekParts, { cheekPuff: (x, y, z, sd) => [x * 0.4 + sd * 0.012 * s, y * 0.3, z * 0.4 + 0.014 * s] }, skin, "standInCheeks");

  head.add(brows, lids, mouth, teeth, tongueMesh, cheeks);

  // Eyes that turn: a pupil 2 cm in front of each eye's centre of rotation.
  for (const [name, e] of [["eyeLeft", eyes.left], ["eyeRight", eyes.right]] as const) {
    const eye = new THREE.Group();
    eye.name = name;
    eye.position.copy(e).add(new THREE.Vector3(0, 0, -0.012 * s));
    const iris = new THREE.Mesh(new THREE.CircleGeometry(0.0055 * s, 16), white);
    iris.position.z = 0.0195 * s;
    const pupil = new THREE.Mesh(new THREE.CircleGeometry(0.003 * s, 12), dark);
    pupil.position.z = 0.0197 * s;
    eye.add(iris, pupil);
    head.add(eye);
  }
  return true;
}
