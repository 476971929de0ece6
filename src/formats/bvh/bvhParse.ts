/**
 * A BVH (Biovision Hierarchy) parser: HIERARCHY (ROOT/JOINT/End Site blocks with OFFSET and
 * CHANNELS) and MOTION (Frames, Frame Time, one line of channel values per frame). Strict where
 * files can be wrong in a way that would shift the motion (token order, channel counts, numbers,
 * values per frame) and every error names its line, `line 12: expected "OFFSET", got "OFSET"`.
 * It returns the whole document or throws: nothing is half-read.
 */
import { DocumentError } from "../documentError.ts";
import { INPUT_BOUNDS, bytesText } from "../inputBounds.ts";

export type BvhChannel = "Xposition" | "Yposition" | "Zposition" | "Xrotation" | "Yrotation" | "Zrotation";
const CHANNELS: readonly string[] = ["Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"];

export interface BvhJoint {
  readonly name: string;
  /** Index of the parent joint, −1 for the root. Parents come before children. */
  readonly parent: number;
  /** Rest offset from the parent, in the file's units, in the parent's (rest, world-aligned) frame. */
  readonly offset: readonly [number, number, number];
  readonly channels: readonly BvhChannel[];
  /** Index of this joint's first value in a frame. */
  readonly channelOffset: number;
  /** Offset of its End Site, if it has one. */
  readonly endSite: readonly [number, number, number] | null;
  /** Line of its ROOT/JOINT keyword, for messages about it. */
  readonly line: number;
}

export interface BvhDocument {
  readonly joints: readonly BvhJoint[];
  /** Values per frame (the sum of every joint's channels). */
  readonly channelCount: number;
  readonly frameCount: number;
  /** Seconds per frame. */
  readonly frameTime: number;
  /** frameCount × channelCount values, frame-major; rotations in degrees as in the file. */
  readonly values: Float64Array;
  /** The line (from 1) of each frame, and of "Frame Time", for messages about them. */
  readonly frameLines?: Int32Array;
  readonly frameTimeLine?: number;
}

interface Token {
  readonly text: string;
  readonly line: number;
}

class Tokens {
  private index = 0;
  constructor(
    private readonly tokens: readonly Token[],
    private readonly lastLine: number,
  ) {}
  peek(): Token | undefined {
    return this.tokens[this.index];
  }
  next(what: string): Token {
    const t = this.tokens[this.index++];
    if (!t) throw new DocumentError(`line ${this.lastLine}`, `expected ${what}, got the end of the file`);
    return t;
  }
  expect(word: string): Token {
    const t = this.next(`"${word}"`);
    if (t.text !== word) throw new DocumentError(`line ${t.line}`, `expected "${word}", got ${quote(t.text)}`);
    return t;
  }
  number(what: string): number {
    const t = this.next(what);
    const v = Number(t.text);
    if (t.text === "" || !Number.isFinite(v)) throw new DocumentError(`line ${t.line}`, `expected ${what}, got ${quote(t.text)}`);
    return v;
  }
  get position(): number {
    return this.index;
  }
}

function quote(text: string): string {
  return JSON.stringify(text.length > 30 ? `${text.slice(0, 30)}…` : text);
}

/** Parses a BVH file; throws a DocumentError whose path is `line N` for the first problem. */
export function parseBvh(text: string): BvhDocument {
  // Bounds first, before any work that grows with them (docs/cli.md, "Bounds on input").
  if (text.length > INPUT_BOUNDS.inputBytes) throw new DocumentError("bvh", `larger than ${bytesText(INPUT_BOUNDS.inputBytes)}, the limit`);
  const lines = text.split(/\r\n|\n|\r/);
  for (let i = 0; i < lines.length; i++) {
    if (lines[i].length > INPUT_BOUNDS.bvhLineLength) throw new DocumentError(`line ${i + 1}`, `longer than ${bytesText(INPUT_BOUNDS.bvhLineLength)} characters, the limit`);
  }
  const motionLine = lines.findIndex((l) => l.trim() === "MOTION");
  const headerEnd = motionLine < 0 ? lines.length : motionLine;
  const tokens: Token[] = [];
  for (let i = 0; i < headerEnd; i++) {
    for (const word of lines[i].trim().split(/\s+/)) if (word) tokens.push({ text: word, line: i + 1 });
  }
  const t = new Tokens(tokens, headerEnd);
  t.expect("HIERARCHY");
  const joints: BvhJoint[] = [];
  let channelCount = 0;

  const readOffset = (): [number, number, number] => {
    t.expect("OFFSET");
    return [t.number("the offset's x"), t.number("the offset's y"), t.number("the offset's z")];
  };

  const readJoint = (keyword: Token, parent: number, depth: number): void => {
    if (depth > INPUT_BOUNDS.bvhDepth) throw new DocumentError(`line ${keyword.line}`, `the hierarchy is nested deeper than ${INPUT_BOUNDS.bvhDepth} joints, the limit`);
    if (joints.length >= INPUT_BOUNDS.bvhJoints) throw new DocumentError(`line ${keyword.line}`, `more than ${INPUT_BOUNDS.bvhJoints} joints, the limit`);
    const nameToken = t.next("a joint name");
    if (nameToken.text === "{") throw new DocumentError(`line ${nameToken.line}`, `expected a joint name after "${keyword.text}", got "{"`);
    // Names may hold spaces (3ds Max writes "Bip01 L UpperArm"): the rest of the keyword's line.
    let name = nameToken.text;
    for (let next = t.peek(); next && next.line === keyword.line && next.text !== "{"; next = t.peek()) name += ` ${t.next("").text}`;
    if (name.length > INPUT_BOUNDS.nameLength) throw new DocumentError(`line ${keyword.line}`, `joint name ${quote(name)} is longer than ${INPUT_BOUNDS.nameLength} characters, the limit`);
    t.expect("{");
    const offset = readOffset();
    const channelsToken = t.expect("CHANNELS");
    const count = t.number("the number of channels");
    if (!Number.isInteger(count) || count < 0 || count > 6) {
      throw new DocumentError(`line ${channelsToken.line}`, `expected a channel count from 0 to 6, got ${count}`);
    }
    const channels: BvhChannel[] = [];
    for (let k = 0; k < count; k++) {
      const c = t.next(`channel ${k + 1} of ${count}`);
      if (!CHANNELS.includes(c.text)) {
        throw new DocumentError(`line ${c.line}`, `expected a channel (${CHANNELS.join(", ")}), got ${quote(c.text)}`);
      }
      if (channels.includes(c.text as BvhChannel)) throw new DocumentError(`line ${c.line}`, `channel ${c.text} is listed twice`);
      channels.push(c.text as BvhChannel);
    }
    const index = joints.length;
    const joint = { name, parent, offset, channels, channelOffset: channelCount, endSite: null as [number, number, number] | null, line: keyword.line };
    joints.push(joint);
    channelCount += count;
    for (;;) {
      const next = t.next(`"JOINT", "End Site" or "}" in ${quote(joint.name)}`);
      if (next.text === "}") return;
      if (next.text === "JOINT") readJoint(next, index, depth + 1);
      else if (next.text === "End") {
        const site = t.next('"Site"');
        if (site.text.toLowerCase() !== "site") throw new DocumentError(`line ${site.line}`, `expected "Site" after "End", got ${quote(site.text)}`);
        t.expect("{");
        if (joint.endSite) throw new DocumentError(`line ${next.line}`, `joint ${quote(joint.name)} has a second End Site`);
        joint.endSite = readOffset();
        t.expect("}");
      } else {
        throw new DocumentError(`line ${next.line}`, `expected "JOINT", "End Site" or "}" in ${quote(joint.name)}, got ${quote(next.text)}`);
      }
    }
  };

  readJoint(t.expect("ROOT"), -1, 1);
  const extra = t.peek();
  if (extra) throw new DocumentError(`line ${extra.line}`, `expected "MOTION" after the root's closing "}", got ${quote(extra.text)}`);
  if (motionLine < 0) throw new DocumentError(`line ${lines.length}`, `expected "MOTION", got the end of the file`);

  // MOTION: "Frames: N", "Frame Time: t", then one line per frame.
  let i = motionLine + 1;
  const nextLine = (what: string): [string, number] => {
    while (i < lines.length && lines[i].trim() === "") i++;
    if (i >= lines.length) throw new DocumentError(`line ${lines.length}`, `expected ${what}, got the end of the file`);
    return [lines[i].trim(), ++i];
  };
  const [framesText, framesLine] = nextLine('"Frames: <count>"');
  const frames = /^Frames:\s*(\S+)$/.exec(framesText);
  const frameCount = frames ? Number(frames[1]) : NaN;
  if (!frames || !Number.isInteger(frameCount) || frameCount < 1) {
    throw new DocumentError(`line ${framesLine}`, `expected "Frames: <count>" with a whole count of at least 1, got ${quote(framesText)}`);
  }
  const [timeText, timeLine] = nextLine('"Frame Time: <seconds>"');
  const time = /^Frame\s+Time:\s*(\S+)$/.exec(timeText);
  const frameTime = time ? Number(time[1]) : NaN;
  if (!time || !(frameTime > 0) || !Number.isFinite(frameTime)) {
    throw new DocumentError(`line ${timeLine}`, `expected "Frame Time: <seconds>" with a positive number, got ${quote(timeText)}`);
  }

  if (frameCount > INPUT_BOUNDS.bvhImportFrames) {
    throw new DocumentError(`line ${framesLine}`, `${frameCount} frames, over the limit of ${INPUT_BOUNDS.bvhImportFrames}`);
  }
  // `Frames:` is only a claim: count the frame lines there are before reserving room for them.
  let present = 0;
  for (let k = i; k < lines.length && present < frameCount; k++) if (lines[k].trim() !== "") present++;
  if (present < frameCount) {
    throw new DocumentError(`line ${lines.length}`, `expected frame ${present + 1} of ${frameCount}, got the end of the file`);
  }
  const values = new Float64Array(frameCount * channelCount);
  const frameLines = new Int32Array(frameCount);
  for (let f = 0; f < frameCount; f++) {
    const [row, line] = nextLine(`frame ${f + 1} of ${frameCount}`);
    frameLines[f] = line;
    const words = row.split(/\s+/);
    if (words.length !== channelCount) {
      throw new DocumentError(`line ${line}`, `frame ${f + 1} has ${words.length} values, expected ${channelCount} (one per channel)`);
    }
    for (let k = 0; k < channelCount; k++) {
      const v = Number(words[k]);
      if (!Number.isFinite(v)) throw new DocumentError(`line ${line}`, `value ${k + 1} of frame ${f + 1}: expected a number, got ${quote(words[k])}`);
      values[f * channelCount + k] = v;
    }
  }
  for (; i < lines.length; i++) {
    if (lines[i].trim() !== "") throw new DocumentError(`line ${i + 1}`, `expected the end of the file after ${frameCount} frames, got more values`);
  }
  return { joints, channelCount, frameCount, frameTime, values, frameLines, frameTimeLine: timeLine };
}
