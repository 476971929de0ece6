export * from "./humanoidPoseAdapter.ts";
export * from "./vrmPoseAdapter.ts";
export * from "./vrmPose.ts";
export * from "./avatarPoseAdapter.ts";
export * from "./faceDriver.ts";
export * from "./vrmFace.ts";
