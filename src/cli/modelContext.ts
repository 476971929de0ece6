/**
 * The model and its preallocated per-pose data for a stature, built once and reused by every
 * request of that stature (a `--lines` stream of thousands of poses builds one model).
 */
import {
  type ArmChain,
  type BodyModel,
  type FkData,
  type Side,
  DEFAULT_STATURE,
  createArmChain,
  createBodyModel,
  createFkData,
} from "../core/index.ts";
import { asRequestError } from "./requestError.ts";

export interface ModelContext {
  readonly model: BodyModel;
  /** Scratch FK data: valid only within one handler call. */
  readonly fk: FkData;
  readonly chains: Readonly<Record<Side, ArmChain>>;
}

/** Statures kept at once; a stream cycling through more rebuilds models, which is only slower. */
const CACHE_SIZE = 8;
const cache = new Map<number, ModelContext>();

export function modelContext(stature: number = DEFAULT_STATURE): ModelContext {
  let context = cache.get(stature);
  if (!context) {
    const model = asRequestError("stature", () => createBodyModel({ stature }));
    context = { model, fk: createFkData(model), chains: { left: createArmChain(model, "left"), right: createArmChain(model, "right") } };
    if (cache.size >= CACHE_SIZE) cache.delete(cache.keys().next().value!);
    cache.set(stature, context);
  }
  return context;
}
