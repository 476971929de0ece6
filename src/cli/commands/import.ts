/**
 * `import --format bvh [--stature m] [--scale m-per-unit]`: a BVH file on stdin → a project on
 * stdout, retargeted onto the model (see bvhImport.ts) and keyed every frame with recovered arm
 * IK. A malformed file exits 2 with `line N: …` on stderr and writes nothing. As a JSON request:
 * `{ "bvh": "<file text>", "stature"?, "scale"? }` → `{ "project", "mapping", "missing", "ignored", "scale" }`.
 */
import { z } from "zod";
import { importBvhProject } from "../../formats/bvh/projectClip.ts";
import { DocumentError } from "../../formats/documentError.ts";
import { importAnimationProject } from "../../formats/vrma/animationProject.ts";
import { projectToJson, serializeProject } from "../../formats/projectDocument.ts";
import { RequestError } from "../requestError.ts";
import { parseRequest, requirePresent } from "../requestFields.ts";
import type { Command } from "./command.ts";

function positive(text: string | undefined, field: string, what: string): number | undefined {
  if (text === undefined) return undefined;
  const v = Number(text);
  if (!(v > 0) || !Number.isFinite(v)) throw new RequestError(field, `expected ${what}, got "${text}"`);
  return v;
}

/**
 * The project and report of `importBvhProject`, with a malformed file's line (under `field` in
 * a JSON request) or a bad stature or scale as a RequestError.
 */
function convert(text: string, stature: number | undefined, scale: number | undefined, field: string) {
  try {
    return importBvhProject(text, { stature, scale });
  } catch (e) {
    if (e instanceof DocumentError) throw field === "" ? new RequestError(e.path, e.message.slice(e.path.length + 2)) : new RequestError(field, e.message);
    if (e instanceof RangeError && /^(stature|scale): /.test(e.message)) {
      const colon = e.message.indexOf(": ");
      throw new RequestError(e.message.slice(0, colon), e.message.slice(colon + 2));
    }
    throw e;
  }
}

/** A .vrma or .glb file → a project; a bad file or stature is a RequestError. */
async function importAnimationFile(format: "vrma" | "glb", bytes: Uint8Array, stature: number | undefined) {
  try {
    return await importAnimationProject(format, bytes, { stature });
  } catch (e) {
    if (e instanceof DocumentError) throw new RequestError(e.path, e.message.slice(e.path.length + 2));
    if (e instanceof RangeError && /^stature: /.test(e.message)) throw new RequestError("stature", e.message.slice("stature: ".length));
    throw e;
  }
}

export const importCommand: Command = {
  summary: '--format bvh|vrma|glb [--stature m] [--scale m]: BVH / .vrma / glTF humanoid on stdin → project on stdout ({ "bvh" } → { "project", "mapping", … } as JSON)',
  options: ["format", "stature", "scale"],
  run(request) {
    const req = parseRequest(
      { bvh: z.string().optional(), stature: z.number().optional(), scale: z.number().optional() },
      'an import request { "bvh", "stature"?, "scale"? }',
      request,
    );
    const text = requirePresent(req.bvh, "bvh", "the text of a BVH file");
    const { project, report } = convert(text, req.stature, req.scale, "bvh");
    return { project: projectToJson(project), mapping: report.mapping, missing: report.missing, ignored: report.ignored, scale: report.scale };
  },
  async stream(input, options, bytes) {
    if (options.avatar !== undefined) throw new RequestError("--avatar", "import makes a project on the default figure; sample or export it with --avatar");
    if (options.format === "vrma" || options.format === "glb") {
      if (options.scale !== undefined) throw new RequestError("--scale", `is for BVH files; a ${options.format} file is in metres`);
      const stature = positive(options.stature, "--stature", "a standing height in metres");
      return serializeProject((await importAnimationFile(options.format, bytes ?? new TextEncoder().encode(input), stature)).project);
    }
    if (options.format !== "bvh") throw new RequestError("--format", `expected bvh, vrma or glb, got "${options.format ?? ""}"`);
    const stature = positive(options.stature, "--stature", "a standing height in metres");
    const scale = positive(options.scale, "--scale", "metres per unit of the file");
    return serializeProject(convert(input, stature, scale, "").project);
  },
};
