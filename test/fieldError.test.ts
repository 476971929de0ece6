/**
 * One error class for bad input (issue 14): FieldError with `.field` and `.problem`, one line,
 * in our words, with names cut to an excerpt. Each case here failed before the fix.
 */
import { describe, expect, it } from "vitest";
import {
  FieldError,
  MAX_MESSAGE_LENGTH,
  createArmChain,
  createArmIk,
  createArticulator,
  createBodyModel,
  createFkData,
  createPose,
  recoverArm,
  solveArm,
} from "../src/core/index.ts";
import { commands } from "../src/cli/commands/index.ts";
import { respond } from "../src/cli/main.ts";
import { RequestError } from "../src/cli/requestError.ts";
import { DocumentError, suggestName } from "../src/formats/documentError.ts";
import { projectFromJson } from "../src/formats/projectDocument.ts";

function thrown(fn: () => unknown): FieldError {
  try {
    fn();
  } catch (e) {
    expect(e).toBeInstanceOf(FieldError);
    return e as FieldError;
  }
  throw new Error("expected a FieldError");
}

const model = createBodyModel();

describe("FieldError", () => {
  it("is the class DocumentError and RequestError name, and still a RangeError", () => {
    const e = new FieldError("target", "expected three finite numbers");
    expect(e).toBeInstanceOf(DocumentError);
    expect(e).toBeInstanceOf(RequestError);
    expect(e).toBeInstanceOf(RangeError);
    expect([e.field, e.problem, e.message]).toEqual(["target", "expected three finite numbers", "target: expected three finite numbers"]);
    expect(e.under("project").field).toBe("project.target");
    expect(new FieldError("[2]", "x").under("keys").field).toBe("keys[2]");
  });

  it("keeps its message on one line and bounded, whatever the problem holds", () => {
    const e = new FieldError("line 3", `expected a number, got "a\nb\r\nc\rd\u2028e"${"x".repeat(10_000)}`);
    expect(e.message).not.toMatch(/[\r\n\u2028]/);
    expect(e.message.length).toBeLessThanOrEqual(MAX_MESSAGE_LENGTH);
  });
});

describe("the solver names ik.side for an IK state of the other arm", () => {
  for (const [chainSide, ikSide] of [["left", "right"], ["right", "left"]] as const) {
    it(`${chainSide} chain, ${ikSide} IK: solveArm and recoverArm throw on ik.side`, () => {
      const chain = createArmChain(model, chainSide);
      const ik = createArmIk(ikSide, createArticulator(model, ikSide, `${ikSide}IndexTip`));
      ik.target.set([0.2, 1.3, 0.3]);
      const pose = createPose(model);
      const fk = createFkData(model);
      expect(thrown(() => solveArm(model, chain, pose, fk, ik)).field).toBe("ik.side");
      expect(thrown(() => recoverArm(model, chain, pose, fk, ik)).field).toBe("ik.side");
    });
  }
});

describe("messages", () => {
  it("a top-level unknown field of a project is named (not `: unknown field`)", () => {
    const e = thrown(() => projectFromJson({ version: 1, foo: 1 }));
    expect(e.field).toBe("project");
    expect(e.message).toMatch(/^project: unknown field "foo"/);
    expect(thrown(() => commands.sample.run({ project: { version: 1, foo: 1 } })).message).toMatch(/^project: unknown field "foo"/);
    expect(thrown(() => commands.skeleton.run({ foo: 1 })).message).toMatch(/^request: unknown field "foo"/);
  });

  it("a 1 MB unknown name is cut to an excerpt, with no suggestion work on it", () => {
    const name = "a".repeat(1_000_000);
    const e = thrown(() => commands.solve.run({ arm: "left", articulator: name, target: [0, 1, 0] }));
    expect(e.field).toBe("articulator");
    expect(e.message.length).toBeLessThanOrEqual(MAX_MESSAGE_LENGTH);
    expect(e.message).toContain(`"${"a".repeat(39)}…"`);
    const key = thrown(() => commands.skeleton.run({ [name]: 1 }));
    expect(key.message.length).toBeLessThanOrEqual(MAX_MESSAGE_LENGTH);
    // The suggestion skips names no known name can be close to.
    expect(suggestName(name, ["leftIndexTip"])).toBe("");
    expect(suggestName("leftIndexTipp", ["leftIndexTip", "x".repeat(100)])).toBe(' (did you mean "leftIndexTip"?)');
  });

  it("says in its own words what zod would have worded (no \"Invalid input\")", () => {
    const cases: [keyof typeof commands, unknown, RegExp][] = [
      ["export", { project: {}, fps: "x" }, /^fps: expected a number, got "x"$/],
      ["export", { project: {}, fps: 2.5 }, /^fps: expected a whole number/],
      ["import", { bvh: 5 }, /^bvh: expected a string, got 5$/],
      ["import", { bvh: "", scale: "1" }, /^scale: expected a number/],
      ["sample", { project: { version: 3 } }, /^project.version: /],
    ];
    for (const [name, request, pattern] of cases) {
      const e = thrown(() => commands[name].run(request));
      expect(e.message).toMatch(pattern);
      expect(e.message).not.toMatch(/Invalid|received/);
    }
  });

  it("an invalid JSON request that spans lines gets a one-line message", () => {
    const e = thrown(() => respond(commands.fk, '{\n  "pose":\n\n  x\n}'));
    expect(e.field).toBe("request");
    expect(e.message).toMatch(/^request: invalid JSON/);
    expect(e.message).not.toMatch(/[\r\n]/);
  });
});
