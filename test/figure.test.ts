// The default figure (src/app/scene/figure.ts) in Node: its drawn surface carries the body model's
// landmarks at any stature and pose, its face has the named morph targets and they move it, the
// thumb touches the fingers in O, flat O and F, and a click lands on the joint that owns the part.
import * as THREE from "three";
import { describe, expect, it } from "vitest";
import { findHandshape, writeHandshape } from "../src/animation/handshapes.ts";
import { Figure } from "../src/app/scene/figure.ts";
import { faceMorphNames } from "../src/app/scene/figure/faceMorphs.ts";
import { distanceToSurface, skinnedPositions } from "../src/app/scene/figure/surfaceDistance.ts";
import { type BodyModel, createBodyModel } from "../src/core/bodyModel.ts";
import { createFkData, forwardKinematics } from "../src/core/forwardKinematics.ts";
import { type Pose, createPose, setAngle } from "../src/core/pose.ts";

const deg = Math.PI / 180;

function posed(model: BodyModel, pose: Pose) {
  const figure = new Figure(model, { skin: new THREE.MeshStandardMaterial(), selected: new THREE.MeshStandardMaterial() });
  const fk = forwardKinematics(model, pose, createFkData(model));
  figure.update(fk);
  figure.root.updateMatrixWorld(true);
  return { figure, fk };
}

function landmarkDistances(model: BodyModel, pose: Pose): Map<string, number> {
  const { figure, fk } = posed(model, pose);
  const cache = new Map<unknown, Float32Array>();
  const out = new Map<string, number>();
  for (const l of model.landmarks) {
    const p = fk.landmarkPosition[l.index];
    out.set(l.name, distanceToSurface(figure.pickables, new THREE.Vector3(p[0], p[1], p[2]), cache));
  }
  return out;
}

const worst = (d: Map<string, number>) => [...d].reduce((a, b) => (b[1] > a[1] ? b : a));

/** A signing pose: right hand up at the face in a flat O, head turned, left arm forward. */
function signingPose(model: BodyModel): Pose {
  const pose = createPose(model);
  setAngle(model, pose, "rightUpperArm", "swingForward", 60 * deg);
  setAngle(model, pose, "rightUpperArm", "swingUp", -40 * deg);
  setAngle(model, pose, "rightLowerArm", "flexion", 120 * deg);
  setAngle(model, pose, "rightHand", "twist", 50 * deg);
  setAngle(model, pose, "rightHand", "flexion", 30 * deg);
  setAngle(model, pose, "leftUpperArm", "swingForward", 40 * deg);
  setAngle(model, pose, "leftLowerArm", "flexion", 80 * deg);
  setAngle(model, pose, "neck", "twist", 20 * deg);
  setAngle(model, pose, "head", "flexion", 10 * deg);
  setAngle(model, pose, "chest", "lateralBend", 5 * deg);
  writeHandshape(model, "right", findHandshape("flat O"), pose.angles);
  writeHandshape(model, "left", findHandshape("F"), pose.angles);
  return pose;
}

describe("the default figure's surface carries the landmarks", () => {
  // Measured: at rest the worst is the palm point, 1.30 / 1.90 / 2.12 mm at 1.2 / 1.75 / 1.95 m
  // (it lies just inside the palm's rounded edge); the bound is 2.0 mm scaled by stature.
  for (const stature of [1.2, 1.75, 1.95]) {
    it(`at rest, stature ${stature} m: every landmark within 2.0 mm × stature/1.75 m of the drawn surface`, () => {
      const model = createBodyModel({ stature });
      const d = landmarkDistances(model, createPose(model));
      expect(d.size).toBe(model.landmarks.length);
      const [name, dist] = worst(d);
      expect(dist, name).toBeLessThanOrEqual(0.002 * (stature / 1.75));
      // Face and contact landmarks sit on the skin itself (mouth at the lips, chin on the chin).
      for (const n of ["mouth", "chin", "forehead", "topOfHead", "leftCheek", "rightTemple", "leftEar", "rightEar", "sternum", "navel", "rightIndexTip", "rightMiddleTip", "rightThumbTip"]) {
        expect(d.get(n)!, n).toBeLessThanOrEqual(0.0005);
      }
    });
  }

  it("in a signing pose (arm up, wrist twisted, flat O and F, head turned): within 2.1 mm", () => {
    const model = createBodyModel();
    const d = landmarkDistances(model, signingPose(model));
    const [name, dist] = worst(d);
    // Measured 2.01 mm (the little finger's knuckle point, with the finger flexed at the MCP).
    expect(dist, name).toBeLessThanOrEqual(0.0021);
  });
});

describe("face morph targets", () => {
  const model = createBodyModel();
  const { figure } = posed(model, createPose(model));
  const geom = figure.face.geometry;

  it("has exactly the VRM presets and the non-manual shapes, by name", () => {
    expect(Object.keys(figure.face.morphTargetDictionary!).sort()).toEqual([...faceMorphNames].sort());
    expect(faceMorphNames.length).toBe(29);
    expect(figure.face.morphTargetInfluences!.length).toBe(29);
  });

  it("every target but neutral moves the face by at least 2 mm somewhere; neutral moves nothing", () => {
    for (const name of faceMorphNames) {
      const a = geom.morphAttributes.position![figure.face.morphTargetDictionary![name]]!;
      let max = 0;
      for (let i = 0; i < a.count; i++) max = Math.max(max, Math.hypot(a.getX(i), a.getY(i), a.getZ(i)));
      if (name === "neutral") expect(max, name).toBe(0);
      else expect(max, name).toBeGreaterThan(0.002);
    }
  });

  it("blink closes the lids over the eyes: the eyeball fronts end up behind the lid surface", () => {
    const front = (e: THREE.Mesh) => e.localToWorld(new THREE.Vector3(0, 0, figure.headShape.eyeRadius));
    const lidDistance = () => {
      figure.root.updateMatrixWorld(true);
      const lids = skinnedPositions(figure.face);
      let best = Infinity;
      const p = front(figure.eyes.left);
      for (let i = 0; i < lids.length; i += 3) best = Math.min(best, Math.hypot(lids[i] - p.x, lids[i + 1] - p.y, lids[i + 2] - p.z));
      return best;
    };
    const open = lidDistance();
    figure.setMorph("blinkLeft", 1);
    const closed = lidDistance();
    figure.setMorph("blinkLeft", 0);
    expect(open).toBeGreaterThan(0.004); // the pupil is in the open fissure
    expect(closed).toBeLessThan(0.0025); // a lid vertex lies just in front of it
  });

  it("setMorph reports a name the face lacks", () => {
    expect(figure.setMorph("mouthOpen", 0.5)).toBe(true);
    expect(figure.setMorph("noSuchShape", 1)).toBe(false);
    figure.setMorph("mouthOpen", 0);
  });
});

describe("hands: the thumb meets the fingers", () => {
  // The gap between the thumb's distal phalanx surface and a finger's: measured 0.0–0.9 mm.
  const model = createBodyModel();
  const cases: [string, string[]][] = [
    ["O", ["Index", "Middle"]],
    ["flat O", ["Index", "Middle"]],
    ["F", ["Index"]],
  ];
  for (const [shape, fingers] of cases) {
    it(`${shape}: the thumb touches the ${fingers.join(" and ")} (surface gap ≤ 1.5 mm), and the other hand too`, () => {
      const pose = createPose(model);
      for (const side of ["left", "right"] as const) writeHandshape(model, side, findHandshape(shape), pose.angles);
      const { figure } = posed(model, pose);
      for (const side of ["left", "right"]) {
        const mesh = (joint: string) => figure.pickables.find((m) => m instanceof THREE.SkinnedMesh && m.userData.joint === model.jointIndex[joint as "rightThumbDistal"])!;
        const thumb = mesh(`${side}ThumbDistal`);
        const tv = skinnedPositions(thumb);
        const used = new Set(thumb.geometry.index!.array);
        for (const f of fingers) {
          const finger = mesh(`${side}${f}Distal`);
          let gap = Infinity;
          const cache = new Map<unknown, Float32Array>();
          for (const i of used) gap = Math.min(gap, distanceToSurface([finger], new THREE.Vector3(tv[3 * i], tv[3 * i + 1], tv[3 * i + 2]), cache));
          expect(gap, `${side} ${f}`).toBeLessThanOrEqual(0.0015);
        }
      }
    });
  }
});

describe("picking the drawn figure", () => {
  const model = createBodyModel();
  const { figure, fk } = posed(model, createPose(model));
  const ray = new THREE.Raycaster();
  const hit = (landmark: string, from: THREE.Vector3) => {
    const p = fk.landmarkPosition[model.landmarkIndex.get(landmark)!];
    const target = new THREE.Vector3(p[0], p[1], p[2]);
    ray.set(from, target.clone().sub(from).normalize());
    const h = ray.intersectObjects(figure.pickables, false)[0];
    return { joint: model.joints[h.object.userData.joint as number].name, miss: h.point.distanceTo(target) };
  };
  it("a ray at a landmark from in front hits that landmark's joint (or the segment below it), on the landmark (within 3 mm)", () => {
    // The sternum and the navel lie just below their joints (upperChest, spine): that skin is the segment below's.
    for (const [name, joints] of [
      ["chin", ["head"]],
      ["nose", ["head"]],
      ["mouth", ["head"]],
      ["sternum", ["upperChest", "chest"]],
      ["navel", ["spine", "hips"]],
    ] as const) {
      const p = fk.landmarkPosition[model.landmarkIndex.get(name)!];
      const h = hit(name, new THREE.Vector3(p[0], p[1], 2));
      expect(joints, name).toContain(h.joint);
      expect(h.miss, name).toBeLessThan(0.003);
    }
    const tip = fk.landmarkPosition[model.landmarkIndex.get("rightIndexTip")!];
    expect(hit("rightIndexTip", new THREE.Vector3(tip[0] - 1, tip[1], tip[2])).joint).toBe("rightIndexDistal");
  });
});
