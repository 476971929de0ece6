/**
 * glTF export: the figure (skinned mesh + skeleton, `createFigureScene`) and a clip as one
 * animation, written as binary glTF (.glb) by three.js's GLTFExporter. Metres, Y up, facing +Z
 * (glTF's own conventions, which are the model's), so any glTF reader shows it the right way up.
 */
import { GLTFExporter } from "three/examples/jsm/exporters/GLTFExporter.js";
import type { BodyModel } from "../../core/index.ts";
import type { MotionClip } from "../bvh/motionClip.ts";
import { animationClip, createFigureScene } from "./figureScene.ts";
import { installFileReaderShim } from "./nodeShims.ts";
import { type FaceClip, addFaceMesh, faceWeightTrack } from "./faceMorphs.ts";

/**
 * The figure and the clip as a .glb file; with `face` (expression weights per frame, same frame
 * rate) also a face mesh with those morph targets and their weight animation.
 */
export async function exportGlb(model: BodyModel, clip: MotionClip, face?: FaceClip): Promise<ArrayBuffer> {
  installFileReaderShim();
  const animation = animationClip(model, clip);
  const figure = createFigureScene(model);
  if (face && face.names.length > 0) {
    addFaceMesh(model, figure.bones, face.names);
    animation.tracks.push(faceWeightTrack(face));
    animation.resetDuration();
  }
  const result = await new GLTFExporter().parseAsync(figure.root, { binary: true, animations: [animation], onlyVisible: false });
  if (!(result instanceof ArrayBuffer)) throw new Error("GLTFExporter: expected binary output");
  return result;
}
