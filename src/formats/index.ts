/**
 * The file formats without three.js: BVH (parse, export, import with retargeting, key
 * reduction on import), the project and pose documents. glTF export needs three.js and has its
 * own entry point (`elbowroom/formats/gltf`).
 */
export * from "./bvh/index.ts";
export * from "./documentError.ts";
export * from "./poseDocument.ts";
export * from "./projectDocument.ts";
export * from "./sampleProject.ts";
