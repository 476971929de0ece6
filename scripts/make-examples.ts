/**
 * Builds the sign examples, examples/signs/*.json, with the library the app uses: the app's
 * signing posture, handshape presets, the arm solve onto points near body landmarks, and keys
 * with contacts and per-segment interpolation. Run: `npx tsx scripts/make-examples.ts`; a test
 * checks that the committed files are exactly what this makes.
 * Signs and timings: ../shared/docs/anatomy.md (ASL-LEX 2.0 coding, dictionary prose).
 */
import { writeFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import {
  type Articulator,
  type ArmIk,
  type Pose,
  type Side,
  createArmChain,
  createArmIk,
  createArticulator,
  createFkData,
  createPose,
  forwardKinematics,
  recoverArm,
  rotateVec3Inverse,
  setAngle,
  solveArm,
} from "../src/core/index.ts";
import { type Contact, type Interpolation, type MarkerName, applyMarker, createContact, createGazeTarget, figureExpressions, keyExpression, keyGaze, keyPose, resolveMarkerMappings } from "../src/animation/index.ts";
import { findHandshape, writeHandshape } from "../src/animation/handshapes.ts";
import { type Project, createProject, serializeProject } from "../src/formats/projectDocument.ts";

const deg = Math.PI / 180;
const outDir = path.join(path.dirname(fileURLToPath(import.meta.url)), "..", "examples", "signs");

type Offset = readonly [number, number, number];

/** How one arm is placed at a key: its articulator on a point, with a wrist and an elevation. */
interface Placement {
  readonly at: Float64Array;
  /** Wrist [twist, flexion, deviation], degrees. */
  readonly wrist: Offset;
  /** Added to the elevation the signing posture recovers to, degrees. */
  readonly elevation: number;
  readonly contact?: Contact;
  readonly segment?: Partial<Interpolation>;
}

/** One sign being built: a project, the arms' articulators, and the signing posture keys start from. */
export class Sign {
  readonly project: Project = createProject();
  readonly model = this.project.model;
  private readonly fk = createFkData(this.model);
  private readonly posture: Pose;
  private readonly articulators: Partial<Record<Side, Articulator>> = {};

  constructor(hands: Partial<Record<Side, { handshape: string; articulator: string }>>) {
    this.posture = signingPosture(this);
    for (const side of ["left", "right"] as const) {
      const hand = hands[side];
      if (!hand) continue;
      writeHandshape(this.model, side, findHandshape(hand.handshape), this.posture.angles);
      this.articulators[side] = createArticulator(this.model, side, hand.articulator);
    }
    forwardKinematics(this.model, this.posture, this.fk);
  }

  /** A landmark's position at rest torso, moved by `offset` (metres, world axes). */
  near(landmark: string, offset: Offset = [0, 0, 0]): Float64Array {
    const p = this.fk.landmarkPosition[this.landmark(landmark)].slice();
    for (let c = 0; c < 3; c++) p[c] += offset[c];
    return p;
  }

  /** A contact on a landmark. */
  on(landmark: string): Contact {
    return createContact(this.model, { landmark });
  }

  /** A contact at world point `p` (at rest torso), carried by `joint`. */
  pointOn(joint: "upperChest" | "head", p: Float64Array): Contact {
    const j = this.model.jointIndex[joint];
    const local = new Float64Array(3);
    for (let c = 0; c < 3; c++) local[c] = p[c] - this.fk.worldPosition[j][c];
    rotateVec3Inverse(local, this.fk.worldRotation[j], local);
    return createContact(this.model, { joint, offset: local });
  }

  private landmark(name: string): number {
    const i = this.model.landmarkIndex.get(name);
    if (i === undefined) throw new Error(`no landmark ${name}`);
    return i;
  }

  /** Keys the whole body at `time` with each given arm solved to its placement. */
  key(time: number, arms: Partial<Record<Side, Placement>>): this {
    const pose = createPose(this.model);
    pose.angles.set(this.posture.angles);
    const settings: Partial<Record<Side, { articulator: Articulator; contact?: Contact }>> = {};
    const interpolation: { leftArm?: Partial<Interpolation>; rightArm?: Partial<Interpolation> } = {};
    for (const side of ["left", "right"] as const) {
      const articulator = this.articulators[side];
      if (!articulator) continue;
      const place = arms[side];
      if (place) this.solve(pose, side, articulator, place);
      settings[side] = { articulator, contact: place?.contact };
      interpolation[`${side}Arm`] = place?.segment;
    }
    keyPose(this.project.animation, { part: "body", time, pose, arms: settings, interpolation });
    return this;
  }

  private solve(pose: Pose, side: Side, articulator: Articulator, place: Placement): ArmIk {
    const chain = createArmChain(this.model, side);
    const ik = createArmIk(side, articulator);
    recoverArm(this.model, chain, pose, this.fk, ik);
    ik.target.set(place.at);
    for (let c = 0; c < 3; c++) ik.wrist[c] = place.wrist[c] * deg;
    ik.elevation += place.elevation * deg;
    solveArm(this.model, chain, pose, this.fk, ik);
    if (ik.status !== "ok") throw new Error(`${side} arm cannot reach ${Array.from(place.at)} (${ik.distance.toFixed(3)} m short)`);
    return ik;
  }

  /** The non-manual marker `marker` (the default figure's mapping) over [start, end] seconds. */
  marker(marker: MarkerName, start: number, end: number): this {
    const mapping = resolveMarkerMappings(undefined, figureExpressions)[marker];
    const { notices } = applyMarker(this.project.animation, this.project.face, { marker, start, end, mapping, available: figureExpressions });
    if (notices.length > 0) throw new Error(notices.join("; "));
    return this;
  }

  /** The eyes look at the viewer from `time` on. */
  lookAtViewer(time: number): this {
    keyGaze(this.project.face, { time, target: createGazeTarget(this.model, { kind: "viewer" }) });
    return this;
  }

  save(name: string): void {
    built.push({ name, project: this.project });
  }
}

const built: { name: string; project: Project }[] = [];

/** The app's default posture: arms lowered, elbows bent, hands in front of the body. */
function signingPosture(sign: Sign): Pose {
  const { model } = sign;
  const pose = createPose(model);
  for (const side of ["left", "right"] as const) {
    setAngle(model, pose, `${side}UpperArm`, "swingUp", -62 * deg);
    setAngle(model, pose, `${side}UpperArm`, "swingForward", 18 * deg);
    setAngle(model, pose, `${side}UpperArm`, "twist", 20 * deg);
    setAngle(model, pose, `${side}LowerArm`, "flexion", 75 * deg);
    setAngle(model, pose, `${side}Hand`, "twist", 40 * deg);
    writeHandshape(model, side, findHandshape("B"), pose.angles);
  }
  return pose;
}

/** The mirror image of a point through the body's midplane. */
function mirrored(p: Float64Array): Float64Array {
  return Float64Array.of(-p[0], p[1], p[2]);
}

/** Seconds rounded to the millisecond, so key times read as written (0.6, not 0.6000000000000001). */
function ms(seconds: number): number {
  return Math.round(seconds * 1000) / 1000;
}

/** Taps: away, touch, away, touch, away — `tap` seconds per touch-and-back, from `start` seconds. */
export function taps(sign: Sign, touch: Placement, away: Placement, tap: number, start = 0): Sign {
  const seg = { mode: "joint" as const, ease: "inOut" as const };
  for (let n = 0; n <= 4; n++) sign.key(ms(start + (n * tap) / 2), { right: { ...(n % 2 === 1 ? touch : away), segment: seg } });
  return sign;
}

/** FOOD's hand: flat O, fingertips to the lips, two taps of ≈0.4 s from `start`. */
function foodTaps(sign: Sign, start: number): Sign {
  // The wrist deviated so that the curled index and ring fingers stay off the lips and cheek.
  const wrist = [30, 0, 20] as const;
  return taps(
    sign,
    { at: sign.near("mouth"), wrist, elevation: -20, contact: sign.on("mouth") },
    { at: sign.near("mouth", [0, -0.02, 0.07]), wrist, elevation: -20 },
    0.4,
    start,
  );
}

function food(): void {
  // The mouth opens as the hand arrives at the lips (and closes a little as it leaves), twice.
  const sign = foodTaps(new Sign({ right: { handshape: "flat O", articulator: "rightMiddleTip" } }), 0);
  const face = sign.project.face;
  // Opening eases out (arriving open), closing eases in (staying open while the fingertips touch).
  const mouth = (time: number, weight: number, ease: "in" | "out") => keyExpression(face, { expression: "mouthOpen", time, weight, interpolation: { mode: "blend", ease } });
  for (const [t, w, e] of [[0, 0, "out"], [0.2, 0.6, "in"], [0.4, 0.15, "out"], [0.6, 0.6, "in"], [0.8, 0, "in"]] as const) mouth(t, w, e);
  sign.lookAtViewer(0).save("food");
}

function yesNoQuestion(): void {
  // "FOOD?" (is it food?): FOOD's two taps, the last sign held, under the yes/no-question marker —
  // brows raised, eyes wide and the head forward from just before the first sign to the end of the held one.
  const sign = foodTaps(new Sign({ right: { handshape: "flat O", articulator: "rightMiddleTip" } }), 0.2);
  const held = { at: sign.near("mouth", [0, -0.02, 0.07]), wrist: [30, 0, 20] as const, elevation: -20 };
  sign.key(1.3, { right: held }).marker("yesNoQuestion", 0.15, 1.3).lookAtViewer(0).save("yes-no-question");
}

function whQuestion(): void {
  // "WHO?": L hand, thumb tip tapping the chin twice, under the wh-question marker — brows furrowed
  // (knit and lowered) and the head tilted, across the question.
  const sign = new Sign({ right: { handshape: "L", articulator: "rightThumbTip" } });
  const wrist = [70, 0, 0] as const;
  taps(sign, { at: sign.near("chin"), wrist, elevation: -10, contact: sign.on("chin") }, { at: sign.near("chin", [-0.01, 0, 0.06]), wrist, elevation: -10 }, 0.4, 0.2);
  sign.marker("whQuestion", 0.15, 1.0).lookAtViewer(0).save("wh-question");
}

function idea(): void {
  // I hand, little fingertip at the side of the forehead, then forward and up away from the head (≈0.7 s).
  const sign = new Sign({ right: { handshape: "I", articulator: "rightLittleTip" } });
  const wrist = [60, 0, 0] as const;
  const temple = { at: sign.near("rightTemple"), wrist, elevation: -10, contact: sign.on("rightTemple") };
  sign
    .key(0, { right: { ...temple, segment: { mode: "joint" } } })
    .key(0.15, { right: { ...temple, segment: { mode: "path", curve: "line", ease: "out" } } })
    .key(0.7, { right: { at: sign.near("rightTemple", [-0.04, 0.1, 0.16]), wrist: [70, -10, 0], elevation: -10 } })
    .save("idea");
}

function clothes(): void {
  // Both 5 hands, palms to the body: thumb tips brush down the upper chest, lift on a curve with a
  // wrist twist, brush down again (≈1.1 s). The thumbs 2 cm out from the upper-chest landmarks and the
  // wrists twisted 20° more and flexed 20° less so that the two spread hands pass beside each other.
  const sign = new Sign({ left: { handshape: "5", articulator: "leftThumbTip" }, right: { handshape: "5", articulator: "rightThumbTip" } });
  const high = sign.near("rightUpperChest", [-0.01, 0.03, 0.002]);
  const low = sign.near("rightUpperChest", [0, -0.05, 0.01]);
  const lifted = sign.near("rightUpperChest", [-0.03, 0.08, 0.07]);
  const brush = { mode: "path", curve: "line", ease: "inOut" } as const;
  const lift = { mode: "path", curve: "spline", ease: "inOut" } as const;
  const both = (p: Float64Array, wrist: Offset, contact: boolean, segment: Partial<Interpolation>) => ({
    right: { at: p, wrist, elevation: -15, contact: contact ? sign.pointOn("upperChest", p) : undefined, segment },
    left: { at: mirrored(p), wrist, elevation: -15, contact: contact ? sign.pointOn("upperChest", mirrored(p)) : undefined, segment },
  });
  sign
    .key(0, both(high, [-40, 0, -30], true, brush))
    .key(0.3, both(low, [-30, 0, -30], true, lift))
    .key(0.55, both(lifted, [-55, 0, -30], false, lift))
    .key(0.8, both(high, [-40, 0, -30], true, brush))
    .key(1.1, both(low, [-30, 0, -30], true, brush))
    .save("clothes");
}

function thumbTaps(name: string, landmark: string, wrist: Offset, elevation: number): void {
  // 5 hand, the thumb tip taps the landmark twice.
  const sign = new Sign({ right: { handshape: "5", articulator: "rightThumbTip" } });
  taps(
    sign,
    { at: sign.near(landmark), wrist, elevation, contact: sign.on(landmark) },
    { at: sign.near(landmark, [-0.01, 0, 0.06]), wrist, elevation },
    0.4,
  ).save(name);
}

function thankYou(): void {
  // Flat (B) hand, fingertips at the chin, then forward and down (≈0.6 s).
  const sign = new Sign({ right: { handshape: "B", articulator: "rightMiddleTip" } });
  const chin = { at: sign.near("chin"), wrist: [30, 0, 0] as const, elevation: -20, contact: sign.on("chin") };
  sign
    .key(0, { right: { ...chin, segment: { mode: "joint" } } })
    .key(0.15, { right: { ...chin, segment: { mode: "joint", ease: "out" } } })
    .key(0.65, { right: { at: sign.near("chin", [-0.03, -0.12, 0.25]), wrist: [60, -20, 0], elevation: -20 } })
    .save("thank-you");
}

/** Every sign example, built afresh. */
export function buildSigns(): { name: string; project: Project }[] {
  built.length = 0;
  food();
  idea();
  clothes();
  thumbTaps("mother", "chin", [70, 0, -10], -20); // deviated and lowered so the spread index stays off the cheek
  thumbTaps("father", "forehead", [70, 0, 0], -10);
  thankYou();
  yesNoQuestion();
  whQuestion();
  return [...built];
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  for (const { name, project } of buildSigns()) writeFileSync(path.join(outDir, `${name}.json`), serializeProject(project));
}
