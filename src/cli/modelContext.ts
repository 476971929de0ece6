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
import { avatarContext } from "./avatarContext.ts";
import { RequestError, asRequestError } from "./requestError.ts";

export interface ModelContext {
  readonly model: BodyModel;
  /** Scratch FK data: valid only within one handler call. */
  readonly fk: FkData;
  readonly chains: Readonly<Record<Side, ArmChain>>;
}

/** Statures kept at once; a stream cycling through more rebuilds models, which is only slower. */
const CACHE_SIZE = 8;
const cache = new Map<number, ModelContext>();

/**
 * The model of a request: the avatar's if it names one (loaded by `main` beforehand), else the
 * default figure of `stature`. An avatar has its own height, so a stature beside it is an error.
 */
export function modelContext(stature?: number, avatar?: string): ModelContext {
  if (avatar !== undefined) {
    if (stature !== undefined) throw new RequestError("stature", "not with an avatar: the avatar's model has the avatar's own height");
    return avatarContext(avatar);
  }
  return defaultModelContext(stature);
}

function defaultModelContext(stature: number = DEFAULT_STATURE): ModelContext {
  let context = cache.get(stature);
  if (!context) {
    const model = asRequestError("stature", () => createBodyModel({ stature }));
    context = { model, fk: createFkData(model), chains: { left: createArmChain(model, "left"), right: createArmChain(model, "right") } };
    if (cache.size >= CACHE_SIZE) cache.delete(cache.keys().next().value!);
    cache.set(stature, context);
  }
  return context;
}
