export * from "./shoulderLimit.ts";
export * from "./rangeLimits.ts";
export * from "./limitModel.ts";
export * from "./violations.ts";
export { type ArcSet, createArcSet, arcSetContains, nearestInArcSet } from "./circleArcs.ts";
export * from "./feasibleElevation.ts";
export * from "./limitedSolve.ts";
export * from "./heldHand.ts";
export * from "./angleStop.ts";
