export * from "./segmentDistance.ts";
export * from "./bodyCollisionModel.ts";
export * from "./capsulePlacement.ts";
export * from "./penetrations.ts";
export * from "./collisionFreeElevation.ts";
export * from "./skinContact.ts";
export * from "./avoidingElevation.ts";
export * from "./fitCapsules.ts";
