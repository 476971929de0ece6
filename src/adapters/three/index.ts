export * from "./humanoidPoseAdapter.ts";
export * from "./vrmPoseAdapter.ts";
export * from "./vrmPose.ts";
export * from "./avatarPoseAdapter.ts";
