/**
 * Distances from points to the figure's drawn surface as posed (skinning and face morphs applied):
 * what the landmark tests measure, in the browser and in Node.
 */
import * as THREE from "three";

const _t = new THREE.Triangle();
const _c = new THREE.Vector3();

/** World positions of every vertex of a skinned mesh's geometry, as drawn now. */
export function skinnedPositions(mesh: THREE.Mesh): Float32Array {
  const pos = mesh.geometry.getAttribute("position");
  const out = new Float32Array(pos.count * 3);
  const v = new THREE.Vector3();
  for (let i = 0; i < pos.count; i++) {
    mesh.getVertexPosition(i, v);
    v.applyMatrix4(mesh.matrixWorld);
    out[3 * i] = v.x;
    out[3 * i + 1] = v.y;
    out[3 * i + 2] = v.z;
  }
  return out;
}

/** Smallest distance from `p` to the triangles of `meshes` (metres). */
export function distanceToSurface(meshes: readonly THREE.Mesh[], p: THREE.Vector3, cache = new Map<unknown, Float32Array>()): number {
  let best = Infinity;
  for (const mesh of meshes) {
    if (!mesh.geometry.index) continue;
    // Skinned meshes of one pool share their vertices (one key); a rigid mesh has its own transform.
    const key = mesh instanceof THREE.SkinnedMesh ? mesh.geometry.getAttribute("position") : mesh;
    let w = cache.get(key);
    if (!w) {
      w = skinnedPositions(mesh);
      cache.set(key, w);
    }
    const idx = mesh.geometry.index.array;
    for (let t = 0; t < idx.length; t += 3) {
      const a = idx[t] * 3, b = idx[t + 1] * 3, c = idx[t + 2] * 3;
      const dx = w[a] - p.x, dy = w[a + 1] - p.y, dz = w[a + 2] - p.z;
      if (dx * dx + dy * dy + dz * dz > Math.max(best * best, 1e-6) + 0.0009 + 2 * Math.sqrt(0.0009) * best) continue; // a triangle edge is < 3 cm
      _t.a.set(w[a], w[a + 1], w[a + 2]);
      _t.b.set(w[b], w[b + 1], w[b + 2]);
      _t.c.set(w[c], w[c + 1], w[c + 2]);
      _t.closestPointToPoint(p, _c);
      best = Math.min(best, _c.distanceTo(p));
    }
  }
  return best;
}
