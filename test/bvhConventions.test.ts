import { type Bone, type QuaternionKeyframeTrack, type VectorKeyframeTrack, Vector3 } from "three";
import { BVHLoader } from "three/examples/jsm/loaders/BVHLoader.js";
import { afterAll, describe, expect, it } from "vitest";
import { type Side, createBodyModel, createFkData, forwardKinematics } from "../src/core/index.ts";
import { importBvh } from "../src/formats/bvh/bvhImport.ts";
import { parseBvh } from "../src/formats/bvh/bvhParse.ts";
import { conventionBvh, conventions } from "./support/conventionBvh.ts";
import { randomClip } from "./support/interchange.ts";

const model = createBodyModel();
const clip = randomClip(model, 41, 30);
const figures: string[] = [];

/**
 * Independent FK of a BVH text: three.js's BVHLoader reads it, and each frame's position and
 * quaternion keys are set on its bones (by their order: the loader keeps only the first word of a
 * name, so "Bip01 L Hand" would collide in an AnimationMixer). Returns a function giving the
 * world position of joint `i` of `parseBvh`'s order (or its End Site) at a frame.
 */
function threeFk(text: string) {
  const loaded = new BVHLoader().parse(text);
  const joints = loaded.skeleton.bones.filter((b) => b.name !== "ENDSITE");
  const tracks = loaded.clip.tracks;
  expect(tracks.length).toBe(2 * joints.length);
  const root = loaded.skeleton.bones[0];
  return {
    joints,
    at(f: number) {
      joints.forEach((bone, i) => {
        bone.position.fromArray((tracks[2 * i] as VectorKeyframeTrack).values, 3 * f);
        bone.quaternion.fromArray((tracks[2 * i + 1] as QuaternionKeyframeTrack).values, 4 * f);
      });
      root.updateMatrixWorld(true);
    },
    position(i: number, end: boolean): Vector3 {
      const bone = end ? (joints[i].children.find((c) => c.name === "ENDSITE") as Bone) : joints[i];
      return bone.getWorldPosition(new Vector3());
    },
  };
}

const angle = (a: Vector3, b: ArrayLike<number>) => a.clone().normalize().angleTo(new Vector3(b[0], b[1], b[2]).normalize());

describe.each(conventions.map((c, k) => [c.name, c, k] as const))("BVH import of a %s file written by the test (seed 41)", (name, convention, k) => {
  const text = conventionBvh(model, convention, clip, 100 + k);
  const doc = parseBvh(text);
  const fk = threeFk(text);
  const index = new Map(doc.joints.map((j, i) => [j.name, i]));
  const result = importBvh(model, doc);
  const fkData = createFkData(model);
  const segments = (side: Side) => [
    [`${side}UpperArm`, `${side}LowerArm`, 0, 1],
    [`${side}LowerArm`, `${side}Hand`, 1, 2],
    [`${side}Hand`, `${side}MiddleProximal`, 3, 4],
  ] as const;
  const sourcePoint = (p: string) => {
    const [joint, end] = p.split("/");
    const i = index.get(joint);
    expect(i, p).toBeDefined();
    return fk.position(i!, end === "end");
  };

  it("is read by three.js's BVHLoader as the known motion (every arm segment within 0.01°)", () => {
    doc.joints.forEach((j, i) => expect(fk.joints[i].name).toBe(j.name.split(" ")[0]));
    let worst = 0;
    clip.frames.forEach((pose, f) => {
      fk.at(f);
      forwardKinematics(model, pose, fkData);
      for (const side of ["left", "right"] as const) {
        const pts = convention.measure[side].map(sourcePoint);
        for (const [a, b, i, j] of segments(side)) {
          const d = [0, 1, 2].map((c) => fkData.worldPosition[model.jointIndex[b]][c] - fkData.worldPosition[model.jointIndex[a]][c]);
          worst = Math.max(worst, angle(pts[j].clone().sub(pts[i]), d));
        }
      }
    });
    expect((worst * 180) / Math.PI).toBeLessThan(0.01);
  });

  it("imports with every arm segment's world direction within 1° of the file's, every frame", () => {
    let worst = 0, where = "";
    result.clip.frames.forEach((pose, f) => {
      fk.at(f);
      forwardKinematics(model, pose, fkData);
      for (const side of ["left", "right"] as const) {
        const pts = convention.measure[side].map(sourcePoint);
        for (const [a, b, i, j] of segments(side)) {
          const d = [0, 1, 2].map((c) => fkData.worldPosition[model.jointIndex[b]][c] - fkData.worldPosition[model.jointIndex[a]][c]);
          const e = angle(pts[j].clone().sub(pts[i]), d);
          if (e > worst) [worst, where] = [e, `${a} frame ${f}`];
        }
      }
    });
    const degrees = (worst * 180) / Math.PI;
    figures.push(`${name}: worst arm segment ${degrees.toExponential(2)}° (${where}); hinge turns ${result.hinges.map((h) => `${h.bone} ${h.turnDegrees.toFixed(2)}°`).join(", ")}; worst projection ${result.projections[0] ? `${result.projections[0].bone} ${result.projections[0].degrees.toFixed(2)}°` : "none above 0.1°"}`);
    expect(degrees).toBeLessThan(1);
  });

  it("maps the arm chain and the hands of both sides, each with its rule", () => {
    for (const side of ["left", "right"] as const) {
      const [upper, fore] = convention.measure[side];
      expect(result.mapping[`${side}UpperArm`]).toBe(upper);
      expect(result.mapping[`${side}LowerArm`]).toBe(fore);
      expect(result.rules[`${side}Hand`]!.rotation).toBe(convention.measure[side][3]);
      for (const bone of [`${side}UpperArm`, `${side}LowerArm`, `${side}Hand`] as const) expect(["name", "structure"]).toContain(result.rules[bone]!.rule);
    }
  });
});

describe("BVH mapping: where the structure decides", () => {
  const imported = (name: string) => {
    const convention = conventions.find((c) => c.name === name)!;
    return importBvh(model, parseBvh(conventionBvh(model, convention, clip, 7)));
  };

  it("takes Biovision's LeftShoulder below LeftCollar as the upper arm, and says so", () => {
    const r = imported("Biovision/MotionBuilder");
    expect(r.mapping.leftShoulder).toBe("LeftCollar");
    expect(r.rules.leftUpperArm).toMatchObject({ joint: "LeftShoulder", rule: "structure" });
    expect(r.rules.leftUpperArm!.why).toContain("its name says leftShoulder");
    expect(r.rules.leftLowerArm).toMatchObject({ joint: "LeftElbow", rule: "name" });
    expect(r.rules.leftHand).toMatchObject({ joint: "LeftWrist", rule: "name" });
    expect(r.ignored).not.toContain("LeftShoulder");
    expect(r.missing).toContain("leftIndexProximal");
  });

  it("passes CMU's lwrist through to lhand, and upperneck to the head", () => {
    const r = imported("CMU (ASF-derived)");
    expect(r.rules.leftHand).toMatchObject({ joint: "lwrist", rotation: "lhand" });
    expect(r.mapping.leftLowerArm).toBe("lradius");
    expect(r.mapping.leftMiddleProximal).toBe("lfingers");
    expect(r.mapping.leftThumbMetacarpal).toBe("lthumb");
    expect(r.rules.hips).toMatchObject({ joint: "root", rule: "root" });
    expect([r.mapping.spine, r.mapping.chest, r.mapping.upperChest, r.mapping.neck]).toEqual(["lowerback", "upperback", "thorax", "lowerneck"]);
    expect(r.ignoredWhy.upperneck).toContain("trunk joint");
  });

  it("numbers Biped fingers from 0 and Rokoko's from 1, by whether Finger0 is in the file", () => {
    const biped = imported("3ds Max Biped");
    expect(biped.mapping.leftThumbMetacarpal).toBe("Bip01 L Finger0");
    expect(biped.mapping.leftIndexIntermediate).toBe("Bip01 L Finger11");
    expect(biped.mapping.neck).toBe("Bip01 Neck");
    const rokoko = imported("Rokoko");
    expect(rokoko.mapping.leftThumbMetacarpal).toBe("LeftFinger1Metacarpal");
    expect(rokoko.mapping.leftIndexProximal).toBe("LeftFinger2Proximal");
    expect(rokoko.mapping.leftLittleDistal).toBe("LeftFinger5Distal");
    expect(rokoko.ignoredWhy.LeftFinger2Metacarpal).toContain("metacarpal");
  });

  it("spreads more spine joints than the model has by position (Xsens L5…T8, Rokoko Spine1…4)", () => {
    const xsens = imported("Xsens MVN");
    expect([xsens.mapping.spine, xsens.mapping.chest, xsens.mapping.upperChest]).toEqual(["L5", "T12", "T8"]);
    expect(xsens.rules.hips).toMatchObject({ joint: "Pelvis", rule: "name" });
    const rokoko = imported("Rokoko");
    expect([rokoko.mapping.spine, rokoko.mapping.chest, rokoko.mapping.upperChest]).toEqual(["Spine1", "Spine3", "Spine4"]);
    expect(rokoko.rules.spine!.why).toContain("its name says chest");
  });

  it("drives the upper arm by DAZ's twist joint and leaves Unreal's twist leaves out", () => {
    const daz = imported("DAZ Genesis");
    expect(daz.rules.leftUpperArm).toMatchObject({ joint: "lShldrBend", rotation: "lShldrTwist" });
    expect(daz.rules.leftLowerArm).toMatchObject({ joint: "lForearmBend", rotation: "lForearmBend" });
    expect(daz.mapping.leftIndexProximal).toBe("lIndex1");
    expect(daz.ignored).toEqual(expect.arrayContaining(["lCarpal1", "lForearmTwist", "pelvis", "abdomenUpper", "neckUpper"]));
    const unreal = imported("Unreal");
    expect(unreal.ignored).toEqual(expect.arrayContaining(["root", "upperarm_twist_01_l", "lowerarm_twist_01_l"]));
    expect(unreal.mapping.hips).toBe("pelvis");
  });

  it("fits the elbow hinge from the motion: CMU's 5.4° rest lean and Unreal's 25° rest twist are turned back out", () => {
    const cmu = imported("CMU (ASF-derived)");
    for (const h of cmu.hinges) {
      expect(h.fromMotion).toBe(true);
      expect(Math.abs(Math.abs(h.turnDegrees) - 5.4)).toBeLessThan(1e-3);
      expect(h.spread).toBeLessThan(1e-9);
    }
    const unreal = imported("Unreal");
    for (const h of unreal.hinges) expect(Math.abs(Math.abs(h.turnDegrees) - 25)).toBeLessThan(1e-3);
  });

  it("reports the joints it could not match, worst first, in degrees: an elbow that also twists 30°", () => {
    const convention = conventions.find((c) => c.name === "Mixamo (no prefix)")!;
    const doc = parseBvh(conventionBvh(model, convention, clip, 7));
    const fore = doc.joints.find((j) => j.name === "LeftForeArm")!;
    const channels = fore.channels.map((c) => c[0]);
    const x = fore.channelOffset + channels.indexOf("X");
    // A twist about the forearm (along X in this T-pose) on every other frame: no hinge makes it.
    for (let f = 0; f < doc.frameCount; f += 2) doc.values[f * doc.channelCount + x] += 30;
    const r = importBvh(model, doc);
    expect(r.projections[0].bone).toBe("leftLowerArm");
    expect(r.projections[0].joint).toBe("LeftForeArm");
    expect(r.projections[0].degrees).toBeGreaterThan(10);
    expect(r.projections.map((p) => p.bone)).not.toContain("rightLowerArm");
  });
});

afterAll(() => {
  // The figures for the issue notes (npx vitest run test/bvhConventions.test.ts).
  console.log(figures.join("\n"));
});
