/**
 * The user's avatar (issue 10): opening a 10 MB avatar to its first posed frame, and one
 * pointer-move of an IK target drag on a skinned avatar, in Node on the main thread.
 *
 * - open: `readAvatar` (GLTFLoader + three-vrm parse, bone mapping, measuring every vertex, the
 *   model) + `createAvatarPoseAdapter` + `setPose(restPose)` with the scene's matrices and the
 *   skeleton's bone matrices updated — everything before the first draw call (no GPU upload).
 *   Two files of about 10 MB, both the code-made A-pose VRM: one with a fine mesh (`detail: 2.5`),
 *   one with the default mesh and a 1448 × 1448 RGBA PNG texture (test/fixtures/textureAvatar.ts;
 *   Node does not decode it, so this measures parsing past it).
 * - drag move: the target moved along a seeded path of reachable points, `solveArm` and
 *   `recoverArm`-free update as in the app's drag (solve, then the adapter's `setPose` on the
 *   avatar's raw bones, `updateMatrixWorld`, `skeleton.update()`); raycasting the pointer and
 *   drawing are not included.
 */
import type { SkinnedMesh } from "three";
import { createArmChain, createArmIk, createArticulator, createFkData, forwardKinematics, solveArm, clonePose } from "../src/core/index.ts";
import { createAvatarPoseAdapter } from "../src/adapters/three/index.ts";
import { readAvatar } from "../src/formats/avatar/index.ts";
import { AVATAR_FIXTURES, writeAvatarFile } from "../test/fixtures/avatars.ts";
import { withTexture } from "../test/fixtures/textureAvatar.ts";
import { type Cell, bench, report } from "./harness.ts";
import { poseSampler } from "./fixtures.ts";

const bytes = new Uint8Array(await writeAvatarFile({ ...AVATAR_FIXTURES.aPoseRolled, detail: 2.5 }));
// The same avatar at the default mesh, padded to about 10 MB with a 1448 × 1448 RGBA texture (as a
// VRoid or Ready Player Me file mostly is): Node skips decoding it, so this is the parse of the rest.
const textured = new Uint8Array(withTexture(await writeAvatarFile(AVATAR_FIXTURES.aPoseRolled), 1448, 1448));

function skinnedMeshes(root: { traverse(f: (o: unknown) => void): void }): SkinnedMesh[] {
  const out: SkinnedMesh[] = [];
  root.traverse((o) => {
    if ((o as SkinnedMesh).isSkinnedMesh) out.push(o as SkinnedMesh);
  });
  return out;
}

report({
  id: "avatar-open",
  title: "Opening an avatar to its first posed frame",
  order: 60,
  async run(ctx) {
    const runs = ctx.quick ? 3 : 9;
    const rows: Cell[][] = [];
    let meshMedian = 0, texturedMedian = 0;
    for (const [what, data] of [["mesh", bytes], ["texture", textured]] as const) {
      const times: number[] = [];
      let vertices = 0;
      for (let r = 0; r < runs; r++) {
        globalThis.gc?.();
        const t0 = performance.now();
        const file = await readAvatar(data, "bench.vrm");
        const adapter = createAvatarPoseAdapter(file);
        adapter.setPose(file.avatar.restPose);
        file.gltf.scene.updateMatrixWorld(true);
        for (const m of skinnedMeshes(file.gltf.scene)) m.skeleton.update();
        times.push(performance.now() - t0);
        vertices = Object.values(file.skeleton.mesh ?? {}).reduce((n, g) => n + g!.length / 3, 0);
      }
      times.sort((a, b) => a - b);
      const median = times[Math.floor(times.length / 2)];
      if (what === "mesh") meshMedian = median;
      else texturedMedian = median;
      const label = what === "mesh" ? "fine mesh" : "default mesh + 1448² RGBA texture";
      rows.push([`${(data.byteLength / 2 ** 20).toFixed(1)} MiB (${label}), ${vertices} vertices`, `${median.toFixed(0)} ms`, `${times[0].toFixed(0)} ms`, `${times[times.length - 1].toFixed(0)} ms`, String(runs)]);
    }
    return {
      tables: [{ title: "readAvatar → adapter → setPose(restPose) → bone matrices", columns: ["file", "median", "fastest", "slowest", "runs"], rows }],
      headline: { avatarOpenMs: meshMedian, avatarOpenTexturedMs: texturedMedian },
    };
  },
});

const file = await readAvatar(bytes, "bench.vrm");
const model = file.avatar.model;
const adapter = createAvatarPoseAdapter(file);
const meshes = skinnedMeshes(file.gltf.scene);
const chain = createArmChain(model, "right");
const fk = createFkData(model);
const ik = createArmIk("right", createArticulator(model, "right", "rightIndexTip"));
const pose = clonePose(file.avatar.restPose);
pose.angles.fill(0); // the torso as the targets were made on
// Reachable targets: the fingertip of seeded poses of the avatar's model.
const sample = poseSampler(model, 1010, "right", 0.6);
const targets: Float64Array[] = [];
const scratch = clonePose(pose);
for (let i = 0; i < 1024; i++) {
  sample(scratch, "arm");
  forwardKinematics(model, scratch, fk);
  targets.push(fk.landmarkPosition[model.landmarkIndex.get("rightIndexTip")!].slice());
}
bench(
  "avatar target drag: solve + setPose on the skinned avatar",
  (i) => {
    ik.target.set(targets[i & 1023]);
    solveArm(model, chain, pose, fk, ik);
    adapter.setPose(pose);
    for (const m of meshes) m.skeleton.update();
  },
  { group: "avatar", note: "one pointer move of an IK drag on the 10 MB A-pose avatar (no raycast, no draw)" },
);
