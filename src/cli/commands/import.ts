/**
 * `import --format bvh [--stature m] [--scale m-per-unit] [--simplify on|off]`: a BVH file on stdin
 * → a project on stdout, retargeted onto the model (see bvhImport.ts), keyed every frame with
 * recovered arm IK and then reduced to the fewest keys within 0.5 mm / 0.2° (`--simplify off`
 * keeps every frame). A malformed file exits 2 with `line N: …` on stderr and writes nothing. As a JSON request:
 * `{ "bvh": "<file text>", "stature"?, "scale"? }` → `{ "project", "mapping", "missing", "ignored", "scale",
 * "rules", "projections", "hinges", "keys" }` (`"simplify": false` keeps every frame).
 */
import { z } from "zod";
import { importBvhProject } from "../../formats/bvh/projectClip.ts";
import { FieldError, quoteName } from "../../core/fieldError.ts";
import { projectToJson, serializeProject } from "../../formats/projectDocument.ts";
import { RequestError } from "../requestError.ts";
import { parseRequest, requirePresent } from "../requestFields.ts";
import type { Command } from "./command.ts";

function positive(text: string | undefined, field: string, what: string): number | undefined {
  if (text === undefined) return undefined;
  // A decimal number only: Number() would also read "0x10" as 16 and "" as 0.
  const v = /^\+?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/.test(text) ? Number(text) : Number.NaN;
  if (!(v > 0) || !Number.isFinite(v)) throw new RequestError(field, `expected ${what}, got ${quoteName(text)}`);
  return v;
}

/**
 * The project and report of `importBvhProject`, with a malformed file's line (under `field` in
 * a JSON request) or a bad stature or scale as a RequestError.
 */
function convert(text: string, stature: number | undefined, scale: number | undefined, field: string, simplify = true) {
  try {
    return importBvhProject(text, { stature, scale, simplify });
  } catch (e) {
    if (!(e instanceof FieldError)) throw e;
    // stature and scale are the request's own fields (options on the command line); anything
    // else is about the file's text.
    if (e.field === "stature" || e.field === "scale") throw field === "" ? new FieldError(`--${e.field}`, e.problem) : e;
    if (field === "") throw e;
    throw new FieldError(field, e.message);
  }
}

/** A .vrma or .glb file → a project; a bad file or stature is a FieldError naming its field. */
async function importAnimationFile(format: "vrma" | "glb", bytes: Uint8Array, stature: number | undefined) {
  // Reading glTF needs three.js (a peer dependency of the package): loaded only when asked for.
  const { importAnimationProject } = await import("../../adapters/three/animationProject.ts");
  return importAnimationProject(format, bytes, { stature });
}

export const importCommand: Command = {
  summary: '--format bvh|vrma|glb [--stature m] [--scale m] [--simplify on|off]: BVH / .vrma / glTF humanoid on stdin → project on stdout ({ "bvh" } → { "project", "mapping", … } as JSON)',
  options: ["format", "stature", "scale", "simplify"],
  run(request) {
    const req = parseRequest(
      { bvh: z.string().optional(), stature: z.number().optional(), scale: z.number().optional(), simplify: z.boolean().optional() },
      'an import request { "bvh", "stature"?, "scale"?, "simplify"? }',
      request,
    );
    const text = requirePresent(req.bvh, "bvh", "the text of a BVH file");
    const { project, report } = convert(text, req.stature, req.scale, "bvh", req.simplify ?? true);
    return {
      project: projectToJson(project),
      mapping: report.mapping,
      missing: report.missing,
      ignored: report.ignored,
      scale: report.scale,
      rules: report.rules,
      projections: report.projections,
      hinges: report.hinges,
      keys: report.keys && {
        before: report.keys.before,
        after: report.keys.after,
        pathSegments: report.keys.pathSegments,
        error: { fingertipMm: report.keys.error.fingertipMetres * 1000, jointDegrees: (report.keys.error.jointRadians * 180) / Math.PI },
      },
    };
  },
  async stream(input, options, bytes) {
    if (options.avatar !== undefined) throw new RequestError("--avatar", "import makes a project on the default figure; sample or export it with --avatar");
    if (options.format === "vrma" || options.format === "glb") {
      if (options.scale !== undefined) throw new RequestError("--scale", `is for BVH files; a ${options.format} file is in metres`);
      const stature = positive(options.stature, "--stature", "a standing height in metres");
      return serializeProject((await importAnimationFile(options.format, bytes ?? new TextEncoder().encode(input), stature)).project);
    }
    if (options.format !== "bvh") throw new RequestError("--format", `expected bvh, vrma or glb, got ${quoteName(options.format ?? "")}`);
    const stature = positive(options.stature, "--stature", "a standing height in metres");
    const scale = positive(options.scale, "--scale", "metres per unit of the file");
    const simplify = options.simplify ?? "on";
    if (simplify !== "on" && simplify !== "off") throw new RequestError("--simplify", `expected on or off, got "${simplify}"`);
    return serializeProject(convert(input, stature, scale, "", simplify === "on").project);
  },
};
