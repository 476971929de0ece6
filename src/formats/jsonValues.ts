/**
 * Zod schemas for the values every JSON document shares: points in metres, angles in degrees,
 * unit quaternions, and closed objects whose unknown keys are reported with a close match.
 * Messages state only what is expected; `documentErrorFromZod` adds the path and what came.
 */
import { z } from "zod";
import { quoteName } from "../core/fieldError.ts";
import { suggestName } from "./documentError.ts";

/**
 * Largest coordinate accepted, metres (10 km from the origin). Positions carry about 2e-16 of
 * their size in rounding through every joint of the chain; the fuzz test measured reach errors
 * near 1e-9 m with the root at 1e6 m, so this keeps the solver's 1e-9 m guarantee with a wide
 * margin — and keeps squares of coordinates far from overflow.
 */
export const MAX_COORDINATE = 1e4;

/** Radians per degree: JSON documents are in degrees, the core in radians. */
export const DEG = Math.PI / 180;

/**
 * Radians → degrees for writing: the shortest decimal that reads back (× DEG) to exactly the same
 * radians, so 30° written, read and written again is 30 and not 29.999999999999996, and a
 * document → pose → document trip is exact.
 */
export function toDegrees(radians: number): number {
  const degrees = radians / DEG;
  const micro = Math.round(degrees * 1e6) / 1e6; // most angles people type
  if (micro * DEG === radians) return micro;
  for (let digits = 15; digits <= 16; digits++) {
    const short = Number(degrees.toPrecision(digits));
    if (short * DEG === radians) return short;
  }
  return degrees;
}

/** Largest angle accepted, degrees: a whole turn either way; beyond is a unit mistake, not a pose. */
export const MAX_DEGREES = 360;

/** A root quaternion within this of unit length is normalised; further off it is an error. */
export const UNIT_TOLERANCE = 1e-3;

export function finiteNumber(expected: string) {
  return z.number({ error: `expected ${expected}` });
}

export function metres(expected = "a finite number of metres") {
  return finiteNumber(expected)
    .min(-MAX_COORDINATE, { error: `expected metres within ±${MAX_COORDINATE}` })
    .max(MAX_COORDINATE, { error: `expected metres within ±${MAX_COORDINATE}` });
}

export function degrees(expected = "a finite number of degrees") {
  return finiteNumber(expected)
    .min(-MAX_DEGREES, { error: `expected degrees within ±${MAX_DEGREES}` })
    .max(MAX_DEGREES, { error: `expected degrees within ±${MAX_DEGREES}` });
}

/** `[x, y, z]` in metres. */
export function point3(what = "[x, y, z] in metres") {
  return z.array(metres(), { error: `expected ${what}` }).length(3, { error: `expected 3 numbers (${what})` });
}

/** `n` angles in degrees, named in the message so a wrong count says which is which. */
export function degreeList(names: readonly string[]) {
  const expected = names.length === 0 ? "an empty array (this joint has no DOFs)" : `${names.length} numbers (${names.join(", ")})`;
  return z.array(degrees(), { error: `expected an array of ${expected}` }).length(names.length, { error: `expected ${expected}` });
}

/** `[x, y, z, w]`, normalised when within UNIT_TOLERANCE of unit length. */
export function unitQuaternion() {
  return z
    .array(finiteNumber("a finite number"), { error: "expected a quaternion [x, y, z, w]" })
    .length(4, { error: "expected 4 numbers (a quaternion [x, y, z, w])" })
    .superRefine((q, ctx) => {
      const n = Math.hypot(q[0], q[1], q[2], q[3]);
      if (!(Math.abs(n - 1) <= UNIT_TOLERANCE)) {
        ctx.addIssue({ code: "custom", message: `expected a unit quaternion [x, y, z, w], got one of length ${n}` });
      }
    })
    .transform((q) => {
      const n = Math.hypot(q[0], q[1], q[2], q[3]);
      return [q[0] / n, q[1] / n, q[2] / n, q[3] / n] as [number, number, number, number];
    });
}

/** An object with exactly the given optional/required keys; an unknown key names a close match. */
export function closedObject<S extends z.ZodRawShape>(shape: S, what: string, keyKind = "field") {
  const names = Object.keys(shape);
  return z.strictObject(shape, {
    error: (issue) => {
      if (issue.code === "unrecognized_keys") {
        const key = issue.keys[0];
        const known = names.length <= 12 ? `; ${what} has ${names.join(", ")}` : "";
        return `unknown ${keyKind} ${quoteName(key)}${suggestName(key, names)}${known}`;
      }
      return `expected ${what}`;
    },
  });
}
