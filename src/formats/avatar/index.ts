export * from "./avatarBoneNames.ts";
export * from "./avatarFile.ts";
