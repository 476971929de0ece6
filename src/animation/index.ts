export * from "./track.ts";
export * from "./interpolation.ts";
export * from "./pathCurve.ts";
export * from "./contact.ts";
export * from "./key.ts";
export * from "./animation.ts";
export * from "./keyPose.ts";
export * from "./evaluator.ts";
