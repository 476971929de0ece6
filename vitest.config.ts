import { defineConfig } from "vitest/config";

export default defineConfig({
  test: {
    include: ["test/**/*.test.ts"],
    environment: "node",
    // Safety nets against a hang, not speed checks (speed lives in bench/): the property and fuzz
    // suites run minutes on a loaded 2-core machine, and the avatar suites build files in hooks.
    testTimeout: 600_000,
    hookTimeout: 300_000,
  },
});
