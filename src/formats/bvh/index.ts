export * from "./bvhExport.ts";
export * from "./bvhImport.ts";
export * from "./bvhNames.ts";
export * from "./bvhParse.ts";
export * from "./motionClip.ts";
export * from "./projectClip.ts";
export * from "./restAlignment.ts";
