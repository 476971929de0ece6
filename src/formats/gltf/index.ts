export * from "./figureScene.ts";
export * from "./glbExport.ts";
export * from "./nodeShims.ts";
