/**
 * Face weights in glTF: a face mesh on the head bone whose morph targets are named after the
 * project's expressions (glTF `mesh.extras.targetNames`, which three.js reads back into
 * `morphTargetDictionary`), and the weights over time as a morph-target-weight animation channel.
 *
 * The box figure of `figureScene.ts` has no face of its own, so the exported face is a small
 * plate in front of the head whose morph targets each move it a little (a visible stand-in; the
 * weights are the payload). A reader maps the named weights onto its own avatar's face.
 */
import { BoxGeometry, Float32BufferAttribute, Mesh, MeshStandardMaterial, NumberKeyframeTrack, type Bone } from "three";
import type { BodyModel } from "../../core/index.ts";
import type { FaceSample } from "../sampleFace.ts";
import { FieldError } from "../../core/fieldError.ts";

/** Expression weights per frame: `weights[f * names.length + e]`. */
export interface FaceClip {
  readonly fps: number;
  readonly names: readonly string[];
  readonly weights: Float32Array;
}

export function faceClipFromSamples(samples: readonly FaceSample[], fps: number): FaceClip {
  const names = samples.length > 0 ? Object.keys(samples[0].expressions) : [];
  const weights = new Float32Array(samples.length * names.length);
  samples.forEach((s, f) => names.forEach((n, e) => (weights[f * names.length + e] = s.expressions[n])));
  return { fps, names, weights };
}

export const FACE_MESH_NAME = "face";

/** Adds the face mesh (morph targets named `names`) under the head bone; returns it. */
export function addFaceMesh(model: BodyModel, bones: readonly Bone[], names: readonly string[]): Mesh {
  const s = model.stature / 1.75;
  const head = model.jointIndex.head;
  const mouth = model.landmarks[model.landmarkIndex.get("mouth")!].offset;
  const geometry = new BoxGeometry(0.06 * s, 0.08 * s, 0.01 * s).translate(mouth[0], mouth[1] + 0.03 * s, mouth[2]);
  const base = geometry.getAttribute("position");
  geometry.morphAttributes.position = names.map((_, e) => {
    // Each target moves the plate by a distinct small offset (relative morph: glTF stores deltas).
    const d = new Float32Array(base.count * 3);
    const dx = 0.002 * s * Math.cos(e), dy = 0.002 * s * Math.sin(e), dz = 0.004 * s;
    for (let v = 0; v < base.count; v++) {
      d[v * 3] = dx;
      d[v * 3 + 1] = dy;
      d[v * 3 + 2] = dz;
    }
    return new Float32BufferAttribute(d, 3);
  });
  geometry.morphTargetsRelative = true;
  const mesh = new Mesh(geometry, new MeshStandardMaterial({ color: 0xd8b89a }));
  mesh.name = FACE_MESH_NAME;
  mesh.updateMorphTargets();
  // updateMorphTargets names targets by index when the attributes are unnamed; set the names.
  mesh.morphTargetDictionary = Object.fromEntries(names.map((n, e) => [n, e]));
  mesh.morphTargetInfluences = names.map(() => 0);
  bones[head].add(mesh);
  return mesh;
}

/** The weights as a three.js track on the face mesh (GLTFExporter writes it as a `weights` channel). */
export function faceWeightTrack(face: FaceClip): NumberKeyframeTrack {
  const n = face.names.length;
  const frames = n === 0 ? 0 : face.weights.length / n;
  if (!Number.isInteger(frames)) throw new FieldError(`face.weights`, `expected frames × ${n} values, got ${face.weights.length}`);
  const times = Float32Array.from({ length: frames }, (_, i) => i / face.fps);
  return new NumberKeyframeTrack(`${FACE_MESH_NAME}.morphTargetInfluences`, times, face.weights);
}
