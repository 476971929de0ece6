/**
 * The adapter example: elbowroom's hybrid FK/IK posing on a three.js character that is not the
 * model (an A-pose, other bone axes, another size). The right hand is placed by IK — a numeric
 * target and the elbow elevation, solved analytically — and FK sliders move other joints; after
 * every FK change the arm's IK parameters are recovered from the pose, so the next IK edit
 * starts where the arm is. `HumanoidPoseAdapter.setPose` puts each pose on the character.
 */
import {
  AmbientLight,
  Color,
  DirectionalLight,
  GridHelper,
  Mesh,
  MeshBasicMaterial,
  PerspectiveCamera,
  Scene,
  SphereGeometry,
  Vector3,
  WebGLRenderer,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import {
  type BoneName,
  createArmChain,
  createArmIk,
  createArticulator,
  createBodyModel,
  createFkData,
  createPose,
  dofIndex,
  forwardKinematics,
  recoverArm,
  solveArm,
} from "../../src/core/index.ts";
import { HumanoidPoseAdapter } from "../../src/adapters/three/humanoidPoseAdapter.ts";
import { createAPoseCharacter } from "./aPoseCharacter.ts";

const model = createBodyModel();
const pose = createPose(model);
const fk = createFkData(model);
const chain = createArmChain(model, "right");
const ik = createArmIk("right", createArticulator(model, "right", "rightMiddleTip"));

const character = createAPoseCharacter(model, { scale: 1.15 });
const adapter = new HumanoidPoseAdapter(model, character.bones);

// A starting pose: arms down and bent, then the right arm's IK parameters recovered from it.
const start: [BoneName, string, number][] = [
  ["rightUpperArm", "swingUp", -70],
  ["rightLowerArm", "flexion", 80],
  ["leftUpperArm", "swingUp", -75],
  ["leftLowerArm", "flexion", 20],
];
for (const [joint, dof, deg] of start) pose.angles[dofIndex(model, joint, dof)] = (deg * Math.PI) / 180;
forwardKinematics(model, pose, fk);
recoverArm(model, chain, pose, fk, ik);

const scene = new Scene();
scene.background = new Color(0x1d2126);
scene.add(new AmbientLight(0xffffff, 0.6));
const sun = new DirectionalLight(0xffffff, 1.6);
sun.position.set(2, 4, 3);
scene.add(sun, new GridHelper(4, 20, 0x556070, 0x333a44), character.root);
const marker = new Mesh(new SphereGeometry(0.015), new MeshBasicMaterial({ color: 0xff5a5a }));
scene.add(marker);

const view = document.getElementById("view")!;
const renderer = new WebGLRenderer({ antialias: true });
renderer.setPixelRatio(window.devicePixelRatio);
view.appendChild(renderer.domElement);
const camera = new PerspectiveCamera(35, 1, 0.05, 50);
camera.position.set(0.4, 1.6, 2.8);
const orbit = new OrbitControls(camera, renderer.domElement);
orbit.target.set(0, 1.3, 0);
orbit.update();

function resize(): void {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
window.addEventListener("resize", resize);
resize();

function row(parent: HTMLElement, label: string, input: HTMLInputElement, output?: HTMLOutputElement): void {
  const l = document.createElement("label");
  l.append(label, input, output ?? document.createElement("span"));
  parent.appendChild(l);
}

function numberInput(step: number): HTMLInputElement {
  const input = document.createElement("input");
  input.type = "number";
  input.step = String(step);
  return input;
}

function slider(min: number, max: number): [HTMLInputElement, HTMLOutputElement] {
  const input = document.createElement("input");
  input.type = "range";
  input.min = String(min);
  input.max = String(max);
  input.step = "0.5";
  return [input, document.createElement("output")];
}

// IK: target x, y, z (metres, the model's world) and the elevation (degrees).
const ikPanel = document.getElementById("ik")!;
const targetInputs = ["x", "y", "z"].map((axis) => {
  const input = numberInput(0.01);
  row(ikPanel, `target ${axis} (m)`, input);
  return input;
});
const [elevation, elevationOut] = slider(-60, 180);
row(ikPanel, "elevation (°)", elevation, elevationOut);
const status = document.getElementById("status")!;

// FK sliders: each sets one DOF, then the arm's IK is recovered from the new pose.
const fkControls: [BoneName, string][] = [
  ["spine", "flexion"],
  ["chest", "twist"],
  ["head", "twist"],
  ["rightShoulder", "elevation"],
  ["rightHand", "flexion"],
  ["rightIndexProximal", "flexion"],
  ["leftUpperArm", "swingForward"],
  ["leftLowerArm", "flexion"],
];
const fkPanel = document.getElementById("fk")!;
const fkInputs = fkControls.map(([joint, dof]) => {
  const d = model.joints[model.jointIndex[joint]].dofs.find((x) => x.name === dof)!;
  const [input, out] = slider((d.min * 180) / Math.PI, (d.max * 180) / Math.PI);
  row(fkPanel, `${joint} ${dof}`, input, out);
  const index = dofIndex(model, joint, dof);
  input.addEventListener("input", () => {
    pose.angles[index] = (Number(input.value) * Math.PI) / 180;
    forwardKinematics(model, pose, fk);
    recoverArm(model, chain, pose, fk, ik);
    status.textContent = "";
    refresh();
  });
  return { input, out, index };
});

/**
 * The text each target field was last given by `refresh`: a field still showing it was not
 * edited, so its axis keeps the IK state's exact value, not the 3-decimal text (reading the
 * rounded text back would move the hand by up to half a millimetre on every edit).
 */
const shownTarget = ["", "", ""];

/** Solves after an edit: only what was edited is read from the controls, the rest from `ik`. */
function solve(changed: "target" | "elevation"): void {
  if (changed === "target") {
    targetInputs.forEach((input, c) => {
      const v = Number(input.value);
      if (input.value !== shownTarget[c] && input.value !== "" && Number.isFinite(v)) ik.target[c] = v;
    });
  } else {
    // The slider's own value, snapped to its 0.5° step, is read only when it is moved.
    ik.elevation = (Number(elevation.value) * Math.PI) / 180;
  }
  solveArm(model, chain, pose, fk, ik);
  status.textContent = ik.status === "ok" ? "" : `unreachable: ${(ik.distance * 100).toFixed(1)} cm short — the arm points at the target`;
  refresh(false);
}
for (const input of targetInputs) input.addEventListener("change", () => solve("target"));
elevation.addEventListener("input", () => solve("elevation"));

/** Shows the pose on the character and the current values in the controls. */
function refresh(writeTarget = true): void {
  adapter.setPose(pose);
  adapter.modelToCharacter(ik.target, marker.position);
  targetInputs.forEach((input, c) => {
    if (writeTarget) input.value = ik.target[c].toFixed(3);
    shownTarget[c] = input.value;
  });
  elevation.value = String((ik.elevation * 180) / Math.PI);
  elevationOut.value = `${((ik.elevation * 180) / Math.PI).toFixed(0)}°`;
  for (const f of fkInputs) {
    const deg = (pose.angles[f.index] * 180) / Math.PI;
    f.input.value = String(deg);
    f.out.value = `${deg.toFixed(0)}°`;
  }
}
refresh();

renderer.setAnimationLoop(() => renderer.render(scene, camera));

// For the e2e test: how far the character's bones are from where the model's FK puts them, and
// the IK articulator from its target (metres, in the character's world).
const probe = new Vector3(), expected = new Vector3();
(window as unknown as { __adapterExample: unknown }).__adapterExample = {
  boneError: () => {
    forwardKinematics(model, pose, fk);
    let worst = 0;
    for (const joint of model.joints) {
      character.bones[joint.name].getWorldPosition(probe);
      worst = Math.max(worst, probe.distanceTo(adapter.modelToCharacter(fk.worldPosition[joint.index], expected)));
    }
    return worst;
  },
  targetError: () => {
    forwardKinematics(model, pose, fk);
    const tip = fk.landmarkPosition[model.landmarkIndex.get("rightMiddleTip")!];
    return adapter.modelToCharacter(tip, probe).distanceTo(marker.position);
  },
  status: () => ik.status,
  /** The IK state itself, unrounded. */
  ik: () => ({ target: Array.from(ik.target), elevation: ik.elevation }),
};
