/**
 * Fuzz of the CLI's request handling: random and hostile requests, in-process. Every response is
 * either a valid result with only finite numbers (articulator within 1e-9 m of the target when
 * the status is "ok"), or a RequestError naming the field that was broken.
 */
import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { type FkData, createBodyModel, createFkData, forwardKinematics, handLandmarkNames, isInHand, rotateVec3 } from "../src/core/index.ts";
import { commands } from "../src/cli/commands/index.ts";
import { assertFiniteJson } from "../src/cli/finiteJson.ts";
import { respond } from "../src/cli/main.ts";
import { RequestError } from "../src/cli/requestError.ts";
import { MAX_COORDINATE } from "../src/formats/jsonValues.ts";
import { readPose } from "../src/formats/poseDocument.ts";

type Json = any; // eslint-disable-line @typescript-eslint/no-explicit-any
type Side = "left" | "right";

const model = createBodyModel();
/** Statures the valid requests use (besides the default), each with its model for placing targets. */
const STATURES = [0.5, 1.2, 2.5];
const placing = new Map([undefined, ...STATURES].map((stature) => {
  const m = createBodyModel(stature === undefined ? {} : { stature });
  return [stature, { model: m, fk: createFkData(m) }] as const;
}));
const REACH_TOLERANCE = 1e-9;
/** Replaced by the literal 1e400 in the JSON text (which JSON.parse reads as Infinity). */
const OVERFLOW = "__overflow__";

const unit = fc.double({ min: -1, max: 1, noNaN: true });
const anyDouble = (m: number) => fc.double({ min: -m, max: m, noNaN: true });

/** A valid pose document: a few joints (anywhere within ±360°), sometimes a root placed far away. */
function poseArb() {
  // Three angles per entry, cut to the joint's DOF count (cheaper to generate than a chain).
  const posed = model.joints.filter((j) => j.dofs.length > 0);
  // Angles in steps of 1e-4° over ±360° (integers are several times cheaper to generate than doubles).
  const angle = fc.integer({ min: -3_600_000, max: 3_600_000 }).map((n) => n / 10_000);
  const entry = fc.tuple(fc.nat(posed.length - 1), fc.tuple(angle, angle, angle)).map(([j, a]) => [posed[j].name, a.slice(0, posed[j].dofs.length)] as const);
  const root = fc.record(
    {
      position: fc.tuple(
        fc.oneof({ weight: 6, arbitrary: anyDouble(2) }, fc.constantFrom(MAX_COORDINATE, -MAX_COORDINATE, 1e-300), anyDouble(MAX_COORDINATE)),
        anyDouble(2),
        anyDouble(2),
      ),
      rotation: fc.tuple(unit, unit, unit, unit).filter((q) => Math.hypot(...q) > 0.1).map((q) => q.map((v) => v / Math.hypot(...q))),
    },
    { requiredKeys: [] },
  );
  return fc.record({ root, joints: fc.array(entry, { maxLength: 8 }).map((e) => Object.fromEntries(e.map(([n, a]) => [n, { angles: a }]))) }, { requiredKeys: [] });
}

function articulatorArb(side: Side) {
  const hand = model.joints.filter((j) => isInHand(model, side, j.index)).map((j) => j.name);
  return fc.oneof(
    { weight: 3, arbitrary: fc.constantFrom(...handLandmarkNames(model, side)) },
    fc.record({ joint: fc.constantFrom(...hand), offset: fc.tuple(anyDouble(0.05), anyDouble(0.05), anyDouble(0.05)) }),
    fc.record({ joint: fc.constantFrom(...hand), offset: fc.constantFrom([0, 0, 0], [1e-300, 0, -1e-300], [0.3, 0, 0]) }),
  );
}

/** How the target is placed relative to the solved arm's shoulder in the given pose. */
const targetKind = fc.oneof(
  fc.record({ kind: fc.constant("near" as const), dir: fc.tuple(unit, unit, unit), r: fc.double({ min: 0, max: 0.8, noNaN: true }) }),
  fc.record({ kind: fc.constant("beyond" as const), dir: fc.tuple(unit, unit, unit), r: fc.oneof(fc.double({ min: 0.8, max: 5, noNaN: true }), fc.constantFrom(10, 1e3, 1.5e4)) }),
  fc.record({ kind: fc.constant("insideMinimum" as const), dir: fc.tuple(unit, unit, unit), r: fc.oneof(fc.double({ min: 0, max: 0.1, noNaN: true }), fc.constantFrom(0, 1e-300, 1e-15, 1e-9)) }),
  // Straight behind (the swing reference's singular direction), below and above (the spherical
  // reference's) in the collar's frame, at any distance.
  fc.record({
    kind: fc.constant("singular" as const),
    axis: fc.constantFrom([0, 0, -1], [0, -1, 0], [0, 1, 0]),
    r: fc.oneof(fc.double({ min: 0, max: 1, noNaN: true }), fc.constantFrom(0, 1e-300, 1e-12, 0.3, 0.5)),
  }),
  fc.record({ kind: fc.constant("point" as const), p: fc.oneof(fc.tuple(anyDouble(3), anyDouble(3), anyDouble(3)), fc.constantFrom([1e-300, 1e-300, -1e-300], [MAX_COORDINATE, -MAX_COORDINATE, MAX_COORDINATE], [0, 0, 0])) }),
  fc.record({ kind: fc.constant("landmark" as const), name: fc.constantFrom(...model.landmarks.map((l) => l.name)) }),
  fc.record({ kind: fc.constant("omitted" as const) }),
);

const validArb = fc
  .record(
    {
      arm: fc.constantFrom<Side>("left", "right"),
      articulators: fc.tuple(articulatorArb("left"), articulatorArb("right")),
      pose: poseArb(),
      elevation: fc.oneof(anyDouble(360), fc.constantFrom(0, 90, -90, 180, -180, 360, -360, 1e-300)),
      elevationMode: fc.constantFrom("swing", "spherical"),
      wrist: fc.tuple(anyDouble(360), anyDouble(360), anyDouble(360)),
      limits: fc.constantFrom("off", "clamp"),
      stature: fc.constantFrom(...STATURES),
      target: targetKind,
    },
    { requiredKeys: ["arm", "articulators", "target"] },
  )
  // Both hands' articulators are drawn and one kept: cheaper for fast-check than a chain on the arm.
  .map(({ articulators, ...rest }) => ({ ...rest, articulator: articulators[rest.arm === "left" ? 0 : 1] }));

/** The world target of a kind, for the pose of `request` (FK of it must be in `fk`). */
function placeTarget(request: Json, t: Json, fk: FkData): unknown {
  const chain = { left: "left", right: "right" }[request.arm as Side];
  const shoulder = fk.worldPosition[model.jointIndex[`${chain}UpperArm` as "leftUpperArm"]];
  const collar = fk.worldRotation[model.jointIndex[`${chain}Shoulder` as "leftShoulder"]];
  const along = (dir: number[], r: number) => {
    const n = Math.hypot(dir[0], dir[1], dir[2]) || 1;
    return [0, 1, 2].map((k) => shoulder[k] + (dir[k] / n) * r);
  };
  switch (t.kind) {
    case "near":
    case "beyond":
    case "insideMinimum":
      return along(t.dir, t.r);
    case "singular":
      return along(Array.from(rotateVec3(new Float64Array(3), collar, t.axis)), t.r);
    case "point":
      return t.p;
    case "landmark":
      return { landmark: t.name };
    default:
      return undefined;
  }
}

/** Values that are wrong for each field, so that a request carrying one must fail on that field. */
const invalid: Record<string, unknown[]> = {
  stature: [Number.NaN, OVERFLOW, "1.7", null, 0, 3, 1e300, -1, [1.7]],
  pose: [
    Number.NaN, "x", null, [], 5,
    { joints: { leftElbow: { angles: [1] } } },
    { joints: { leftHand: { angles: [1, 2] } } },
    { joints: { leftHand: { angles: [Number.NaN, 0, 0] } } },
    { joints: { rightHand: { angles: [1e300, 0, 0] } } },
    { joints: { rightHand: { angles: [0, OVERFLOW, 0] } } },
    { joints: { spine: { angles: [0, 0, "1"] } } },
    { joints: { hips: { angles: [1] } } },
    { joints: { leftHand: { angles: [0, 0, 0], rotation: [0, 0, 0] } } },
    { joints: { leftHand: {} } },
    { joints: [] },
    { root: { rotation: [0, 0, 0, 0] } },
    { root: { rotation: [0, 0, 0, 2] } },
    { root: { position: [1e300, 0, 0] } },
    { root: { position: [0, 1] } },
    { root: { position: [0, -1e-300, 1.0001 * MAX_COORDINATE] } },
    { extra: 1 },
  ],
  arm: [undefined, Number.NaN, "middle", null, 0, ["left"], "Left"],
  articulator: [
    undefined, Number.NaN, null, 5, "", "leftElbow", "mouth", [0, 0, 0],
    { joint: "head", offset: [0, 0, 0] },
    { joint: "leftHand" },
    { joint: 3, offset: [0, 0, 0] },
  ],
  target: [
    Number.NaN, "x", null, 5, true, [], [0, 1], [0, 1, 2, 3], [Number.NaN, 0, 0], [1e300, 0, 0], [0, -1e300, 0], [0, 0, OVERFLOW],
    { landmark: "nowhere" }, { landmark: 5 }, {}, { landmark: "mouth", extra: 1 },
  ],
  elevation: [Number.NaN, OVERFLOW, "10", null, 361, -1e300, [10]],
  elevationMode: ["polar", null, 5, "", "SWING"],
  wrist: [Number.NaN, [1, 2], [1, 2, 3, 4], [Number.NaN, 0, 0], [0, 1e300, 0], ["1", 0, 0], null, "x", {}, [0, 0, 361]],
  limits: ["on", null, true, 1, ""],
};

/** Invalid values that depend on the arm: the other hand's points, and this hand's landmarks as targets. */
function armInvalid(field: string, arm: Side): unknown[] {
  const other: Side = arm === "left" ? "right" : "left";
  if (field === "articulator") {
    return [handLandmarkNames(model, other)[0], { joint: `${other}Hand`, offset: [0, 0, 0] }, { joint: `${arm}Hand`, offset: [0, 0] }, { joint: `${arm}Hand`, offset: [Number.NaN, 0, 0] }, { joint: `${arm}Hand`, offset: [1e300, 0, 0] }, { joint: `${arm}Hand`, offset: [0, 0, 0], extra: 1 }];
  }
  if (field === "target") return handLandmarkNames(model, arm).map((landmark) => ({ landmark }));
  return [];
}

const hostileArb = fc.record({ field: fc.constantFrom(...Object.keys(invalid), "request"), pick: fc.nat() });

function toText(request: unknown): string {
  return JSON.stringify(request).replaceAll(`"${OVERFLOW}"`, "1e400");
}

function hasNaN(v: unknown): boolean {
  if (typeof v === "number") return Number.isNaN(v);
  if (Array.isArray(v)) return v.some(hasNaN);
  if (v && typeof v === "object") return Object.values(v).some(hasNaN);
  return false;
}

let calls = 0;

/**
 * Runs a request as the CLI would, through JSON text — every fourth one, and all with a value
 * only JSON text can carry (1e400); others, and those with NaN (which JSON cannot carry), are
 * handed to the handler as objects, with the same final finiteness check. (Text round trips cost
 * more than the solve; this keeps the run short.)
 */
function call(name: string, request: unknown): Json {
  const text = toText(request);
  if (hasNaN(request) || (calls++ % 4 !== 0 && !text.includes("1e400"))) {
    const response = commands[name].run(request);
    assertFiniteJson(response);
    return response;
  }
  return JSON.parse(respond(commands[name], text));
}

const dist = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

let worstReach = 0;
/** Largest |FK miss − reported distance| (relative beyond 1 m): the response agrees with itself. */
let worstDisagreement = 0;

/** Plain checks (not `expect`) in the hot loop: fast-check reports the failing request. */
function check(condition: boolean, message: string): void {
  if (!condition) throw new Error(message);
}

function checkSolved(request: Json, response: Json): void {
  const statuses = request.limits === "clamp" ? ["ok", "unreachable", "limited"] : ["ok", "unreachable"];
  check(statuses.includes(response.status), `status ${response.status}`);
  check(response.distance >= 0, `distance ${response.distance}`);
  const target = response.ik.target;
  if (Array.isArray(request.target)) check(dist(target, request.target) === 0, "ik.target is not the requested target");
  const miss = dist(response.articulator, target);
  // The reported distance is the real miss (tiny for "ok", the remaining gap for "unreachable",
  // where the arm points at the target).
  const disagreement = Math.abs(miss - response.distance);
  worstDisagreement = Math.max(worstDisagreement, disagreement / Math.max(1, miss));
  check(disagreement <= 1e-10 * Math.max(1, miss), `miss ${miss} but distance ${response.distance}`);
  if (response.status === "ok") {
    worstReach = Math.max(worstReach, miss);
    check(miss <= REACH_TOLERANCE, `status ok but ${miss} m from the target`);
  }
  if (typeof request.articulator === "string") check(dist(response.articulator, response.landmarks[request.articulator]) === 0, "articulator is not its landmark");
}

function expectFieldError(run: () => unknown, field: string): void {
  let error: unknown;
  try {
    run();
  } catch (e) {
    error = e;
  }
  check(error instanceof RequestError, `no RequestError for a bad ${field}: ${String(error)}`);
  const f = (error as RequestError).field;
  check(f === field || f.startsWith(`${field}.`) || f.startsWith(`${field}[`), `${(error as Error).message} (broken: ${field})`);
}

/**
 * A request with the target placed for its pose, and whether it must be refused: a landmark on
 * the solved hand, or a point placed past the largest coordinate accepted (from a far root).
 */
function build(valid: Json): { request: Json; refuse: boolean } {
  const { target, ...rest } = valid;
  const request: Json = { ...rest };
  const { model: m, fk } = placing.get(request.stature)!;
  forwardKinematics(m, readPose(m, request.pose ?? {}), fk);
  const placed = placeTarget(request, target, fk);
  if (placed !== undefined) request.target = placed;
  const sameHand = target.kind === "landmark" && isInHand(model, request.arm, model.landmarks[model.landmarkIndex.get(target.name)!].joint);
  const outside = Array.isArray(placed) && placed.some((v) => Math.abs(v) > MAX_COORDINATE);
  return { request, refuse: sameHand || outside };
}

describe("CLI fuzz", () => {
  it("solve: 60 000 random requests give finite results on target or reported unreachable (seed 20261214)", () => {
    let ok = 0, unreachable = 0, limited = 0, refused = 0;
    fc.assert(
      fc.property(validArb, (valid) => {
        const { request, refuse } = build(valid);
        if (refuse) {
          expectFieldError(() => call("solve", request), "target");
          refused++;
          return;
        }
        const response = call("solve", request);
        checkSolved(request, response);
        if (response.status === "ok") ok++;
        else if (response.status === "limited") limited++;
        else unreachable++;
      }),
      { seed: 20261214, numRuns: 60_000 },
    );
    // The run must have exercised both outcomes in quantity, not one branch only.
    expect(ok).toBeGreaterThan(10_000);
    expect(unreachable).toBeGreaterThan(10_000);
    expect(limited).toBeGreaterThan(1000);
    expect(refused).toBeGreaterThan(100);
    console.log(`solve fuzz: ${ok} ok, ${unreachable} unreachable, ${limited} limited, ${refused} refused; worst reach error ${worstReach.toExponential(2)} m among "ok" (a target up to 1e-9 m past the reach is "ok"), worst |miss − distance| ${worstDisagreement.toExponential(2)}`);
  });

  it("solve, recover, fk: 40 000 hostile requests each fail with a RequestError naming the broken field (seed 4242)", () => {
    fc.assert(
      fc.property(validArb, hostileArb, (valid, hostile) => {
        const request: Json = { ...valid, target: [0.2, 1.3, 0.3] };
        const { field } = hostile;
        if (field === "request") {
          const bad = [null, [], "x", 5, { ...request, pose: request.pose ?? {}, targte: [0, 0, 0] }][hostile.pick % 5];
          for (const name of ["solve", "recover", "fk", "skeleton"]) expectFieldError(() => call(name, bad), "request");
          return;
        }
        const values = [...invalid[field], ...armInvalid(field, request.arm)];
        const value = values[hostile.pick % values.length];
        const broken = { ...request };
        if (value === undefined) delete broken[field];
        else broken[field] = value;
        expectFieldError(() => call("solve", broken), field);
        const solveOnly = ["target", "elevation", "wrist", "limits"];
        if (!solveOnly.includes(field)) {
          const recoverRequest: Json = { ...broken };
          for (const f of solveOnly) delete recoverRequest[f];
          if (!("pose" in recoverRequest)) recoverRequest.pose = {};
          expectFieldError(() => call("recover", recoverRequest), field);
        }
        if (field === "pose") expectFieldError(() => call("fk", { pose: broken.pose }), field);
        if (field === "stature") expectFieldError(() => call("fk", { pose: broken.pose ?? {}, stature: broken.stature }), field);
      }),
      { seed: 4242, numRuns: 40_000 },
    );
  });
});
