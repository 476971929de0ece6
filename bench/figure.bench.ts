/**
 * The default figure (src/app/scene/figure.ts), in Node with three.js: building it (body pool,
 * head and its 29 face morph targets, eyes) and one pose update per frame — bones from FK, the
 * forearm twist bones, bounding spheres, then the scene-graph matrices and the skeleton's bone
 * matrices as the renderer computes them before drawing (GPU skinning itself is not timed here;
 * bench/app-drag.ts times a whole frame in Chromium).
 */
import * as THREE from "three";
import { Figure } from "../src/app/scene/figure.ts";
import { createBodyModel, createFkData, createPose, forwardKinematics, setAngle } from "../src/core/index.ts";
import { bench } from "./harness.ts";

const model = createBodyModel();
const materials = () => ({ skin: new THREE.MeshStandardMaterial(), selected: new THREE.MeshStandardMaterial() });

bench("build the figure", () => void new Figure(model, materials()), { group: "figure", note: "new Figure(model): body, head + 29 morph targets, eyes", timeMs: 3000, allocationCalls: 3 });

const N = 64;
const figure = new Figure(model, materials());
const fks = Array.from({ length: N }, (_, i) => {
  const pose = createPose(model);
  const t = i / N;
  setAngle(model, pose, "rightUpperArm", "swingForward", 1.2 * Math.sin(2 * Math.PI * t));
  setAngle(model, pose, "rightLowerArm", "flexion", 0.3 + 1.8 * t);
  setAngle(model, pose, "rightHand", "twist", 1.2 * Math.cos(2 * Math.PI * t));
  setAngle(model, pose, "neck", "twist", 0.4 * Math.sin(4 * Math.PI * t));
  return forwardKinematics(model, pose, createFkData(model));
});
bench(
  "skinned pose update",
  (i) => {
    figure.update(fks[i & (N - 1)]);
    figure.root.updateMatrixWorld();
    figure.skeleton.update();
  },
  { group: "figure", note: "figure.update(fk) + matrixWorld + skeleton bone matrices (one frame's CPU part)" },
);
