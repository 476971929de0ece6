// The package a three.js user installs: `npm pack` (its prepack builds dist/), the tarball
// installed into a temporary project, each entry point imported in Node, a consumer TypeScript
// file type-checked against the shipped .d.ts, and the CLI run from the package. Offline: the
// tarball's dependencies (zod; three, @pixiv/three-vrm, @types/three as the consumer's) are
// linked from this checkout's node_modules rather than fetched.
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { afterAll, beforeAll, describe, expect, it } from "vitest";

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const NM = path.join(ROOT, "node_modules");
let dir = "", tarball = "";

function npm(args: string[], cwd: string): string {
  return execFileSync("npm", args, { cwd, encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });
}
function node(code: string, cwd: string): string {
  return execFileSync(process.execPath, ["--input-type=module", "-e", code], { cwd, encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });
}
function consumer(name: string, deps: Record<string, string>): string {
  const cwd = path.join(dir, name);
  execFileSync("mkdir", ["-p", cwd]);
  writeFileSync(path.join(cwd, "package.json"), JSON.stringify({ name, private: true, type: "module", dependencies: { elbowroom: `file:${tarball}`, zod: `file:${NM}/zod`, ...deps } }));
  npm(["install", "--offline", "--no-audit", "--no-fund", "--ignore-scripts"], cwd);
  return cwd;
}

beforeAll(() => {
  dir = mkdtempSync(path.join(tmpdir(), "elbowroom-pack-"));
  const out = npm(["pack", "--json", "--pack-destination", dir], ROOT);
  const info = JSON.parse(out.slice(out.indexOf("["))) as { filename: string; files: { path: string }[] }[];
  tarball = path.join(dir, info[0].filename);
  files = info[0].files.map((f) => f.path);
}, 600_000);
afterAll(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});
let files: string[] = [];

describe("the npm package", () => {
  it("holds ES modules with .d.ts types in dist/ and the CLI, and no sources or app", () => {
    for (const entry of ["core", "animation", "formats", "formats/gltf", "adapters/three", "cli/main"].map((e) => (e.endsWith("main") ? `dist/${e}` : `dist/${e}/index`))) {
      expect(files, entry).toContain(`${entry}.js`);
      expect(files, entry).toContain(`${entry}.d.ts`);
    }
    expect(files).toContain("bin/elbowroom.mjs");
    expect(files.filter((f) => f.startsWith("src/") || f.startsWith("dist/app") || f.startsWith("test/"))).toEqual([]);
    const pkg = JSON.parse(readFileSync(path.join(ROOT, "package.json"), "utf8"));
    expect(Object.keys(pkg.peerDependencies).sort()).toEqual(["@pixiv/three-vrm", "@pixiv/three-vrm-animation", "three"]);
    expect(pkg.dependencies.three).toBeUndefined();
    expect(pkg.devDependencies.three).toBeDefined();
  });

  it("imports core, animation and formats without three.js installed; the three.js entry points need it", () => {
    const cwd = consumer("no-three", {});
    const out = node(
      "const c = await import('elbowroom/core'); const r = await import('elbowroom'); const a = await import('elbowroom/animation'); const f = await import('elbowroom/formats');" +
        "const m = c.createBodyModel({ stature: 1.6 }); const p = a.createAnimation(m);" +
        "console.log(JSON.stringify({ stature: m.stature, same: r.createBodyModel === c.createBodyModel, tracks: Object.keys(p.tracks).length, bvh: typeof f.parseBvh, simplify: typeof a.simplifyKeys }));",
      cwd,
    );
    expect(JSON.parse(out)).toEqual({ stature: 1.6, same: true, tracks: 5, bvh: "function", simplify: "function" });
    expect(() => node("await import('elbowroom/three')", cwd)).toThrow(/Cannot find package 'three'/);
  });

  it("imports the three.js/VRM adapter and glTF export with three and @pixiv/three-vrm as peers, and type-checks a consumer against the shipped types", () => {
    const cwd = consumer("with-three", { three: `file:${NM}/three`, "@pixiv/three-vrm": `file:${NM}/@pixiv/three-vrm`, "@types/three": `file:${NM}/@types/three` });
    const out = node(
      "const t = await import('elbowroom/three'); const g = await import('elbowroom/formats/gltf');" +
        "console.log(JSON.stringify({ adapter: typeof t.HumanoidPoseAdapter, vrm: typeof t.createVrmPoseAdapter, glb: typeof g.exportGlb }));",
      cwd,
    );
    expect(JSON.parse(out)).toEqual({ adapter: "function", vrm: "function", glb: "function" });
    writeFileSync(
      path.join(cwd, "consumer.ts"),
      [
        'import { createBodyModel, createPose, forwardKinematics, createFkData, type Pose } from "elbowroom/core";',
        'import { createAnimation, keyPose, simplifyKeys, type SimplifyResult } from "elbowroom/animation";',
        'import { parseBvh, importBvh, exportBvh } from "elbowroom/formats";',
        'import { HumanoidPoseAdapter } from "elbowroom/three";',
        'import { Object3D } from "three";',
        "const model = createBodyModel({ stature: 1.7 });",
        "const pose: Pose = createPose(model);",
        "const fk = forwardKinematics(model, pose, createFkData(model));",
        "const height: number = fk.worldPosition[0][1];",
        "const animation = createAnimation(model);",
        'keyPose(animation, { part: "body", time: 0, pose });',
        "const result: SimplifyResult = simplifyKeys(animation, 30);",
        "const text: string = exportBvh(model, { fps: 30, frames: [pose] });",
        "const imported = importBvh(model, parseBvh(text));",
        "const rule: \"name\" | \"structure\" | \"root\" | undefined = imported.rules.leftUpperArm?.rule;",
        "const adapter: HumanoidPoseAdapter = HumanoidPoseAdapter.fromObject(model, new Object3D());",
        "// @ts-expect-error: a stature is a number",
        'createBodyModel({ stature: "tall" });',
        "export { height, result, rule, adapter };",
      ].join("\n"),
    );
    writeFileSync(
      path.join(cwd, "tsconfig.json"),
      JSON.stringify({ compilerOptions: { target: "ES2022", module: "NodeNext", moduleResolution: "NodeNext", strict: true, noEmit: true, skipLibCheck: true, types: [], lib: ["ES2022", "DOM"] }, files: ["consumer.ts"] }),
    );
    execFileSync(process.execPath, [path.join(NM, "typescript/bin/tsc"), "-p", cwd], { cwd, encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });
  });

  it("is tree-shakable: a bundle of one core function holds no three.js, animation or formats code", async () => {
    const cwd = path.join(dir, "with-three");
    writeFileSync(path.join(cwd, "entry.js"), 'import { createBodyModel } from "elbowroom";\nconsole.log(createBodyModel().stature);\n');
    const { build } = await import("vite");
    const bundle = async (entry: string) => {
      const out = await build({ root: cwd, configFile: false, logLevel: "silent", build: { write: false, minify: false, lib: { entry: path.join(cwd, entry), formats: ["es"], fileName: "out" } } });
      const outputs = (Array.isArray(out) ? out : [out]) as { output: { type: string; code?: string }[] }[];
      return outputs.flatMap((o) => o.output).map((c) => c.code ?? "").join("\n");
    };
    const code = await bundle("entry.js");
    expect(code).toContain("createBodyModel");
    for (const absent of ["GLTFExporter", "WebGLRenderer", "VRMHumanBoneName", "simplifyKeys", "parseBvh", "keyPose", "solveArm"]) expect(code, absent).not.toContain(absent);
    // The same bundler keeps what is used: the check above can fail.
    writeFileSync(path.join(cwd, "entry2.js"), 'import { parseBvh } from "elbowroom/formats";\nimport { createVrmPoseAdapter } from "elbowroom/three";\nconsole.log(parseBvh, createVrmPoseAdapter);\n');
    const both = await bundle("entry2.js");
    expect(both).toContain("parseBvh");
    expect(both).toContain("createVrmPoseAdapter");
  });

  it("runs the CLI from the package (npx elbowroom)", () => {
    const cwd = path.join(dir, "no-three");
    const help = execFileSync("npx", ["--offline", "--no-install", "elbowroom", "--help"], { cwd, encoding: "utf8" });
    expect(help).toMatch(/simplify/);
    const skeleton = JSON.parse(execFileSync(path.join(cwd, "node_modules/.bin/elbowroom"), ["skeleton"], { cwd, input: "{}", encoding: "utf8" }));
    expect(skeleton).toHaveProperty("joints");
  });
});
