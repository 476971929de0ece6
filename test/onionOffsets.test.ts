import { describe, expect, it } from "vitest";
import { FieldError } from "../src/core/fieldError.ts";
import { MAX_ONION_OFFSET, MAX_ONION_SKINS, parseOnionOffsets } from "../src/app/scene/onionOffsets.ts";

describe("parseOnionOffsets", () => {
  it("reads frames with spaces, commas, + and the typographic minus, sorted and without duplicates", () => {
    expect(parseOnionOffsets("−2 −1 +1 +2")).toEqual([-2, -1, 1, 2]);
    expect(parseOnionOffsets(" 6,-6 , 6 ")).toEqual([-6, 6]);
    expect(parseOnionOffsets(`-${MAX_ONION_OFFSET} ${MAX_ONION_OFFSET}`)).toEqual([-MAX_ONION_OFFSET, MAX_ONION_OFFSET]);
  });

  it.each([
    ["", "expected frame offsets"],
    ["0", `"0" is not a whole number`],
    ["1.5", `"1.5" is not a whole number`],
    ["two", `"two" is not a whole number`],
    [`${MAX_ONION_OFFSET + 1}`, `"${MAX_ONION_OFFSET + 1}" is not a whole number`],
    [Array.from({ length: MAX_ONION_SKINS + 1 }, (_, i) => i + 1).join(" "), `at most ${MAX_ONION_SKINS} offsets`],
    ["1 ".repeat(600), "at most 1000 characters"],
  ])("refuses %j with a FieldError naming the field", (text, message) => {
    let error: unknown;
    try {
      parseOnionOffsets(text);
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(FieldError);
    expect(String((error as Error).message)).toContain("onion skin offsets");
    expect(String((error as Error).message)).toContain(message);
  });
});
