import fc from "fast-check";
import { Bone, Euler, Quaternion } from "three";
import { BVHLoader } from "three/examples/jsm/loaders/BVHLoader.js";
import { describe, expect, it } from "vitest";
import {
  type BoneName,
  angleBetweenQuat,
  axisAngleQuat,
  createBodyModel,
  createFkData,
  createPose,
  distance3,
  forwardKinematics,
  maxAngleDifference,
  multiplyConjQuat,
  multiplyQuatConj,
  quat,
  rotateVec3,
  rotateVec3Inverse,
  vec3,
} from "../src/core/index.ts";
import { exportBvh, formatFixed } from "../src/formats/bvh/bvhExport.ts";
import { bvhExportName } from "../src/formats/bvh/bvhNames.ts";
import { importBvh } from "../src/formats/bvh/bvhImport.ts";
import { parseBvh } from "../src/formats/bvh/bvhParse.ts";
import type { MotionClip } from "../src/formats/bvh/motionClip.ts";
import { fkFrames, player, randomClip } from "./support/interchange.ts";

const model = createBodyModel();
const clip = randomClip(model, 21, 24);
const fk = fkFrames(model, clip);
const tips = ["Thumb", "Index", "Middle", "Ring", "Little"].flatMap((f) => [`left${f}Tip`, `right${f}Tip`]);

describe("BVH export", () => {
  const text = exportBvh(model, clip);

  it("reads in three.js's BVHLoader and plays in its AnimationMixer with every joint and End Site where FK puts it, every frame (1e-5 m)", () => {
    const loaded = new BVHLoader().parse(text);
    const bones = new Map(loaded.skeleton.bones.map((b) => [b.name, b]));
    const root = loaded.skeleton.bones[0];
    const play = player(root, loaded.clip);
    let worst = 0;
    for (let f = 0; f < clip.frames.length; f++) {
      play.at(f / clip.fps);
      for (const joint of model.joints) {
        const bone = bones.get(bvhExportName[joint.name]);
        expect(bone, joint.name).toBeDefined();
        const p = bone!.getWorldPosition(bone!.position.clone()).multiplyScalar(0.01);
        worst = Math.max(worst, distance3(p.toArray(), fk[f].joints[joint.index]));
      }
      for (const tip of [...tips, "topOfHead"]) {
        const l = model.landmarks[model.landmarkIndex.get(tip)!];
        const parent = bones.get(bvhExportName[model.joints[l.joint].name])!;
        const end = parent.children.find((c): c is Bone => (c as Bone).isBone && c.name === "ENDSITE");
        expect(end, tip).toBeDefined();
        const p = end!.getWorldPosition(end!.position.clone()).multiplyScalar(0.01);
        worst = Math.max(worst, distance3(p.toArray(), fk[f].landmarks[l.index]));
      }
    }
    expect(worst).toBeLessThan(1e-5);
  });

  it("has Frame Time from the frame rate and one line per frame", () => {
    const doc = parseBvh(text);
    expect(doc.frameCount).toBe(clip.frames.length);
    expect(doc.frameTime).toBeCloseTo(1 / 30, 12);
    expect(doc.joints.length).toBe(model.joints.length);
    expect(doc.joints.every((j) => j.channels.slice(-3).join(" ") === "Zrotation Xrotation Yrotation")).toBe(true);
  });

  it("imports back to the same poses (1e-6 rad, 1e-7 m)", () => {
    const result = importBvh(model, parseBvh(text));
    expect(result.missing).toEqual([]);
    expect(result.ignored).toEqual([]);
    expect(result.scale).toBeCloseTo(0.01, 9);
    expect(result.clip.fps).toBe(30);
    result.clip.frames.forEach((pose, f) => {
      const original = clip.frames[f];
      expect(maxAngleDifference(pose, original)).toBeLessThan(1e-6);
      expect(distance3(pose.rootPosition, original.rootPosition)).toBeLessThan(1e-7);
      expect(angleBetweenQuat(pose.rootRotation, original.rootRotation)).toBeLessThan(1e-6);
    });
  });

  it("refuses a clip it cannot write, naming the field", () => {
    const bad = createPose(model);
    bad.angles[3] = NaN;
    expect(() => exportBvh(model, { fps: 30, frames: [bad] })).toThrow("clip.frames[0].angles[3]: expected a finite number, got NaN");
    expect(() => exportBvh(model, { fps: 0, frames: [bad] })).toThrow(/^clip.fps: /);
    expect(() => exportBvh(model, { fps: 30, frames: [] })).toThrow(/^clip.frames: /);
  });

  it("formats numbers as toFixed does, to within the last digit (seed 23)", () => {
    fc.assert(
      fc.property(fc.double({ min: -1e5, max: 1e5, noNaN: true }), fc.integer({ min: 1, max: 12 }), (v, digits) => {
        const text = formatFixed(v, digits);
        expect(text).toMatch(new RegExp(`^-?\\d+\\.\\d{${digits}}$`));
        expect(Math.abs(Number(text) - Number(v.toFixed(digits)))).toBeLessThanOrEqual(1.0001 * 10 ** -digits + Math.abs(v) * 4e-16); // one unit of the last digit, and the doubles’ own spacing
        if (Math.abs(v) * 10 ** digits < 9e15 && Math.abs((Math.abs(v) * 10 ** digits) % 1 - 0.5) > 1e-3) expect(Number(text) === Number(v.toFixed(digits))).toBe(true); // (0 and −0 alike)
      }),
      { seed: 23, numRuns: 2000 },
    );
    expect(formatFixed(-1e-9, 6)).toBe("0.000000");
    expect(formatFixed(-12.0000005, 6)).toBe("-12.000001");
  });

  it("writes metres when asked", () => {
    const doc = parseBvh(exportBvh(model, clip, { unit: "m" }));
    const spine = doc.joints.find((j) => j.name === "Spine")!;
    expect(spine.offset[1]).toBeCloseTo(model.joints[model.jointIndex.spine].offset[1], 6);
  });
});

/**
 * A BVH written independently of the exporter: Mixamo names with the `mixamorig:` prefix,
 * centimetres, X Y Z channel order, the root offset at the hips with relative position channels,
 * the arms in an A-pose (40° down), and no Spine2 (so the model's upperChest is missing).
 */
function aPoseBvh(source: MotionClip): string {
  const cm = 100;
  const A: Record<string, Float64Array> = { left: axisAngleQuat(quat(), [0, 0, 1], (-40 * Math.PI) / 180), right: axisAngleQuat(quat(), [0, 0, 1], (40 * Math.PI) / 180) };
  const armSide = (j: number): "left" | "right" | null => {
    for (let k = model.joints[j].parent; k >= 0; k = model.joints[k].parent) {
      const n = model.joints[k].name;
      if (n === "leftUpperArm" || n === "rightUpperArm") return n.startsWith("left") ? "left" : "right";
    }
    return null;
  };
  const upperChest = model.jointIndex.upperChest;
  const joints = model.joints.filter((j) => j.index !== upperChest);
  const parentOf = (j: number) => (model.joints[j].parent === upperChest ? model.jointIndex.chest : model.joints[j].parent);
  const srcOffset = (j: number) => {
    const o = vec3(...model.joints[j].offset);
    if (model.joints[j].parent === upperChest) for (let i = 0; i < 3; i++) o[i] += model.joints[upperChest].offset[i];
    const side = armSide(j);
    return side ? rotateVec3(o, A[side], o) : o;
  };
  const name = (j: number) => `mixamorig:${bvhExportName[model.joints[j].name]}`;
  const lines = ["HIERARCHY"];
  const write = (j: number) => {
    const root = j === 0;
    const o = root ? model.joints[0].offset : srcOffset(j);
    lines.push(`${root ? "ROOT" : "JOINT"} ${name(j)}`, "{", `OFFSET ${[...o].map((v) => (v * cm).toFixed(8)).join(" ")}`);
    lines.push(`CHANNELS ${root ? "6 Xposition Yposition Zposition" : "3"} Xrotation Yrotation Zrotation`);
    for (const c of joints) if (c.index !== 0 && parentOf(c.index) === j) write(c.index);
    const tip = model.landmarks.find((l) => l.joint === j && (tips.includes(l.name) || l.name === "topOfHead"));
    if (tip) {
      const e = vec3(...tip.offset);
      const side = armSide(j);
      if (side) rotateVec3(e, A[side], e);
      lines.push("End Site", "{", `OFFSET ${[...e].map((v) => (v * cm).toFixed(8)).join(" ")}`, "}");
    }
    lines.push("}");
  };
  write(0);
  lines.push("MOTION", `Frames: ${source.frames.length}`, "Frame Time: 0.0333333");
  const fkData = createFkData(model);
  const world = model.joints.map(() => quat());
  const local = quat();
  const euler = new Euler();
  for (const pose of source.frames) {
    forwardKinematics(model, pose, fkData);
    for (const j of joints) {
      const side = j.name.endsWith("UpperArm") ? (j.side as "left" | "right") : armSide(j.index);
      // The source bone's world rotation: the model's, less the A-pose turn of its rest.
      world[j.index].set(fkData.worldRotation[j.index]);
      if (side) multiplyQuatConj(world[j.index], world[j.index], A[side]);
    }
    const row: number[] = [...[0, 1, 2].map((i) => (pose.rootPosition[i] - model.joints[0].offset[i]) * cm)];
    const visit = (j: number) => {
      if (j === 0) local.set(world[0]);
      else multiplyConjQuat(local, world[parentOf(j)], world[j]);
      euler.setFromQuaternion(new Quaternion(local[0], local[1], local[2], local[3]), "XYZ");
      row.push(...[euler.x, euler.y, euler.z].map((v) => (v * 180) / Math.PI));
      for (const c of joints) if (c.index !== 0 && parentOf(c.index) === j) visit(c.index);
    };
    visit(0);
    lines.push(row.map((v) => v.toFixed(8)).join(" "));
  }
  return lines.join("\n");
}

describe("BVH import with retargeting", () => {
  // The source has no upperChest, so its motion has none either.
  const source: MotionClip = {
    fps: 30,
    frames: clip.frames.map((p) => {
      const q = { ...p, angles: p.angles.slice() };
      const uc = model.joints[model.jointIndex.upperChest];
      q.angles.fill(0, uc.dofOffset, uc.dofOffset + uc.dofs.length);
      return q;
    }),
  };
  const sourceFk = fkFrames(model, source);
  const result = importBvh(model, parseBvh(aPoseBvh(source)));

  it("maps Mixamo names and leaves what the file lacks at rest", () => {
    expect(result.mapping.leftUpperArm).toBe("mixamorig:LeftArm");
    expect(result.mapping.rightLittleDistal).toBe("mixamorig:RightHandPinky3");
    expect(result.missing).toEqual(["upperChest" satisfies BoneName]);
    expect(result.scale).toBeCloseTo(0.01, 6);
  });

  it("keeps the fingertip paths of an A-pose, centimetre skeleton (1 mm)", () => {
    const fkData = createFkData(model);
    let worst = 0;
    result.clip.frames.forEach((pose, f) => {
      forwardKinematics(model, pose, fkData);
      for (const tip of tips) {
        const l = model.landmarkIndex.get(tip)!;
        worst = Math.max(worst, distance3(fkData.landmarkPosition[l], sourceFk[f].landmarks[l]));
      }
    });
    expect(worst).toBeLessThan(1e-3);
  });

  it("turns the A-pose's rest into the model's: the rest frame of the file imports as the T-pose", () => {
    const rest: MotionClip = { fps: 30, frames: [createPose(model)] };
    const restImport = importBvh(model, parseBvh(aPoseBvh(rest)));
    const pose = restImport.clip.frames[0];
    expect(Math.max(...pose.angles.map(Math.abs))).toBeLessThan(1e-6);
  });
});

/**
 * A CMU-like file in inches, Y X Z channel order, with joints the model lacks: a turning `Root`
 * above the hips and a `Neck1` between neck and head, both moving. Their rotations must reach the
 * mapped joints below them.
 */
function extraJointsBvh(source: MotionClip): string {
  const inch = 1 / 0.0254;
  type Src = { name: string; parent: number; offset: ArrayLike<number>; world: (f: number) => Float64Array; end?: ArrayLike<number>; root?: boolean };
  const fkData = createFkData(model);
  const worlds = source.frames.map((pose) => forwardKinematics(model, pose, fkData).worldRotation.map((q) => q.slice()));
  const rootTurn = (f: number) => axisAngleQuat(quat(), [0, 1, 0], 0.3 * f);
  const neck1Turn = (f: number) => axisAngleQuat(quat(), [1, 0, 0], 0.5 * Math.sin(f));
  const src: Src[] = [{ name: "Root", parent: -1, offset: [0, 0, 0], world: rootTurn, root: true }];
  const index = new Map<number, number>();
  for (const j of model.joints) {
    const parent = j.parent < 0 ? 0 : index.get(j.parent)!;
    if (j.name === "head") {
      src.push({ name: "Neck1", parent, offset: j.offset, world: neck1Turn });
      index.set(j.index, src.length);
      src.push({ name: "Head", parent: src.length - 1, offset: [0, 0, 0], world: (f) => worlds[f][j.index], end: model.landmarks[model.landmarkIndex.get("topOfHead")!].offset });
      continue;
    }
    const tip = model.landmarks.find((l) => l.joint === j.index && tips.includes(l.name));
    index.set(j.index, src.length);
    src.push({ name: bvhExportName[j.name], parent, offset: j.parent < 0 ? [0, 0, 0] : j.offset, world: (f) => worlds[f][j.index], end: tip?.offset, root: j.parent < 0 });
  }
  const lines = ["HIERARCHY"];
  const write = (s: number, depth: number) => {
    const j = src[s];
    const pad = "  ".repeat(depth);
    lines.push(`${pad}${s === 0 ? "ROOT" : "JOINT"} ${j.name}`, `${pad}{`, `${pad}  OFFSET ${Array.from(j.offset, (v) => v).map((v) => (v * inch).toFixed(8)).join(" ")}`);
    lines.push(`${pad}  CHANNELS ${j.root ? "6 Xposition Yposition Zposition" : "3"} Yrotation Xrotation Zrotation`);
    src.forEach((c, k) => c.parent === s && write(k, depth + 1));
    if (j.end) lines.push(`${pad}  End Site`, `${pad}  {`, `${pad}    OFFSET ${Array.from(j.end, (v) => v).map((v) => (v * inch).toFixed(8)).join(" ")}`, `${pad}  }`);
    lines.push(`${pad}}`);
  };
  write(0, 0);
  lines.push("MOTION", `Frames: ${source.frames.length}`, `Frame Time: ${1 / source.fps}`);
  const euler = new Euler();
  const local = quat(), position = vec3();
  source.frames.forEach((pose, f) => {
    const row: number[] = [];
    const visit = (s: number) => {
      const j = src[s];
      if (j.root) {
        // Root at the origin; the hips' position channels put them where the pose has them.
        if (s === 0) position.fill(0);
        else rotateVec3Inverse(position, rootTurn(f), pose.rootPosition);
        row.push(...[...position].map((v) => v * inch));
      }
      if (j.parent < 0) local.set(j.world(f));
      else multiplyConjQuat(local, src[j.parent].world(f), j.world(f));
      euler.setFromQuaternion(new Quaternion(local[0], local[1], local[2], local[3]), "YXZ");
      row.push(...[euler.y, euler.x, euler.z].map((v) => (v * 180) / Math.PI));
      src.forEach((c, k) => c.parent === s && visit(k));
    };
    visit(0);
    lines.push(row.map((v) => v.toFixed(10)).join(" "));
  });
  return lines.join("\n");
}

describe("BVH import of a file with joints the model lacks", () => {
  const result = importBvh(model, parseBvh(extraJointsBvh(clip)));

  it("passes the rotations of unmapped joints on to the mapped ones below them", () => {
    expect(result.ignored).toEqual(["Root", "Neck1"]);
    expect(result.missing).toEqual([]);
    expect(result.scale).toBeCloseTo(0.0254, 9);
    const fkData = createFkData(model);
    let worst = 0;
    result.clip.frames.forEach((pose, f) => {
      forwardKinematics(model, pose, fkData);
      for (const name of [...tips, "topOfHead"]) {
        const l = model.landmarkIndex.get(name)!;
        worst = Math.max(worst, distance3(fkData.landmarkPosition[l], fk[f].landmarks[l]));
      }
      expect(maxAngleDifference(pose, clip.frames[f])).toBeLessThan(1e-6);
    });
    expect(worst).toBeLessThan(1e-6);
  });
});

describe("BVH parse errors", () => {
  const text = exportBvh(model, { fps: 30, frames: clip.frames.slice(0, 3) });
  const lines = text.split("\n");

  it("reads joint names with spaces, as 3ds Max writes them", () => {
    const spaced = text.replace("JOINT LeftArm", "JOINT Bip01 L UpperArm").replace("JOINT RightForeArm\n", "JOINT Bip01 R Forearm {\n");
    const doc = parseBvh(spaced.replace(/(JOINT Bip01 R Forearm \{\n\s*)\{\n/, "$1"));
    expect(doc.joints.map((j) => j.name)).toContain("Bip01 L UpperArm");
    expect(doc.joints.map((j) => j.name)).toContain("Bip01 R Forearm");
    const result = importBvh(model, doc);
    expect(result.mapping.leftUpperArm).toBe("Bip01 L UpperArm");
    expect(result.mapping.rightLowerArm).toBe("Bip01 R Forearm");
  });

  it("names the line of a misspelt keyword", () => {
    const bad = lines.slice();
    const i = bad.findIndex((l) => l.includes("OFFSET") && l.includes("\t\t"));
    bad[i] = bad[i].replace("OFFSET", "OFSET");
    expect(() => parseBvh(bad.join("\n"))).toThrow(`line ${i + 1}: expected "OFFSET", got "OFSET"`);
  });

  it("names the line of a frame with a missing value", () => {
    const bad = lines.slice();
    const i = bad.length - 3;
    bad[i] = bad[i].replace(/ \S+$/, "");
    expect(() => parseBvh(bad.join("\n"))).toThrow(new RegExp(`^line ${i + 1}: frame 2 has \\d+ values, expected \\d+`));
  });

  it("names the line of a bad number and of a file that ends early", () => {
    const bad = lines.slice();
    const i = bad.findIndex((l) => l.startsWith("Frame Time"));
    bad[i + 1] = bad[i + 1].replace(/^\S+/, "1.2.3");
    expect(() => parseBvh(bad.join("\n"))).toThrow(`line ${i + 2}: value 1 of frame 1: expected a number, got "1.2.3"`);
    expect(() => parseBvh(lines.slice(0, 20).join("\n"))).toThrow(/^line 20: expected/);
  });
});
