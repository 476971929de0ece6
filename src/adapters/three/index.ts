export * from "./humanoidPoseAdapter.ts";
export * from "./vrmPoseAdapter.ts";
