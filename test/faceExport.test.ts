import type { Mesh } from "three";
import { type GLTF, GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { describe, expect, it } from "vitest";
import { createGazeTarget, expressionWeightAt, findExpressionTrack, keyExpression, keyGaze } from "../src/animation/index.ts";
import { commands } from "../src/cli/commands/index.ts";
import { faceClipFromSamples } from "../src/formats/gltf/faceMorphs.ts";
import { exportGlb } from "../src/formats/gltf/glbExport.ts";
import { clipFromProject } from "../src/formats/bvh/projectClip.ts";
import { createProject, projectToJson } from "../src/formats/projectDocument.ts";
import { sampleFace, sampleFaceFrames } from "../src/formats/sampleFace.ts";
import { player } from "./support/interchange.ts";

function faceProject() {
  const p = createProject();
  p.fps = 10;
  keyExpression(p.face, { expression: "browRaise", time: 0, weight: 0 });
  keyExpression(p.face, { expression: "browRaise", time: 0.4, weight: 1, interpolation: { mode: "hold" } });
  keyExpression(p.face, { expression: "browRaise", time: 1, weight: 0.2 });
  keyExpression(p.face, { expression: "mouthOpen", time: 0.5, weight: 0, interpolation: { ease: "out" } });
  keyExpression(p.face, { expression: "mouthOpen", time: 0.9, weight: 0.7 });
  keyGaze(p.face, { time: 0, target: createGazeTarget(p.model, { kind: "viewer" }) });
  keyGaze(p.face, { time: 1.2, target: createGazeTarget(p.model, { kind: "articulator", side: "right" }) });
  return p;
}

function load(buffer: ArrayBuffer): Promise<GLTF> {
  return new Promise((resolve, reject) => new GLTFLoader().parse(buffer, "", resolve, reject));
}

describe("face export", () => {
  it("sampleFace gives the weights and the gaze in degrees", () => {
    const p = faceProject();
    const s = sampleFace(p, 0.2);
    expect(s.expressions.browRaise).toBe(expressionWeightAt(findExpressionTrack(p.face, "browRaise")!.keys, 0.2));
    expect(s.expressions.browRaise).toBeCloseTo(0.5, 12);
    expect(s.expressions.mouthOpen).toBe(0);
    expect(s.gaze.active).toBe(true);
    const g = sampleFace(p, 0).gaze;
    // The viewer (camera at [0, 1.45, 2.4]) is straight ahead and a little below the eyes: pitch down, tiny yaw inwards.
    expect(g.lookAt.pitch).toBeLessThan(0);
    expect(Math.abs(g.lookAt.yaw)).toBeLessThan(0.01);
    expect(g.left.yaw).toBeLessThan(0);
    expect(g.right.yaw).toBeGreaterThan(0);
    expect(g.target).toEqual(p.camera.position);
    // Half way to the right hand (hanging at the figure's right side, low): looking right and down.
    const h = sampleFace(p, 0.6).gaze;
    expect(h.lookAt.yaw).toBeLessThan(-5);
    expect(h.lookAt.pitch).toBeLessThan(g.lookAt.pitch);
    expect(sampleFaceFrames(p).length).toBe(13);
  });

  it("the CLI's sample reports expression weights and gaze per frame, and a project without a face as before", () => {
    const p = faceProject();
    const r = commands.sample.run(JSON.parse(JSON.stringify({ project: projectToJson(p) }))) as { frames: { time: number; expressions: Record<string, number>; gaze: { left: { yaw: number } } }[] };
    expect(r.frames).toHaveLength(13);
    expect(r.frames[4].expressions).toEqual({ browRaise: 1, mouthOpen: 0 });
    expect(r.frames[9].expressions.mouthOpen).toBeCloseTo(0.7, 12);
    expect(r.frames[12].gaze.left.yaw).toBeCloseTo(sampleFace(p, 1.2).gaze.left.yaw, 12);
    const plain = commands.sample.run({ project: { version: 1 } }) as { frames: object[] };
    expect(Object.keys(plain.frames[0])).toEqual(["time", "positions", "landmarks", "penetrations"]);
  });

  it("glb: three's GLTFLoader reads back the face's morph targets by name and plays their weights (float32, 1e-6)", async () => {
    const p = faceProject();
    const clip = clipFromProject(p);
    const samples = sampleFaceFrames(p, clip.fps);
    expect(clip.frames.length).toBe(samples.length);
    const gltf = await load(await exportGlb(p.model, clip, faceClipFromSamples(samples, clip.fps)));
    let face: Mesh | undefined;
    gltf.scene.traverse((o) => {
      if (o.name === "face" && (o as Mesh).isMesh) face = o as Mesh;
    });
    expect(face).toBeDefined();
    expect(face!.parent?.name).toBe("head");
    expect(face!.morphTargetDictionary).toEqual({ browRaise: 0, mouthOpen: 1 });
    const animation = gltf.animations[0];
    expect(animation.tracks.some((t) => t.name.endsWith(".morphTargetInfluences"))).toBe(true);
    const play = player(gltf.scene, animation);
    let worst = 0;
    samples.forEach((s, f) => {
      play.at(f / clip.fps);
      for (const [name, w] of Object.entries(s.expressions)) worst = Math.max(worst, Math.abs(face!.morphTargetInfluences![face!.morphTargetDictionary![name]] - w));
    });
    expect(worst).toBeLessThan(1e-6);
    expect(samples[4].expressions.browRaise).toBe(1);
  });
});
