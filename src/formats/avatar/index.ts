export * from "./avatarBoneNames.ts";
export * from "./avatarFile.ts";
export * from "./avatarCollisionFit.ts";
