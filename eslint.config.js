import js from "@eslint/js";
import tseslint from "typescript-eslint";

export default tseslint.config(
  { ignores: ["node_modules/", "dist/", "test-results/", "docs/"] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: {
      globals: { console: "readonly", process: "readonly", performance: "readonly", window: "readonly", document: "readonly" },
    },
    rules: {
      "@typescript-eslint/no-unused-vars": ["error", { argsIgnorePattern: "^_" }],
      "@typescript-eslint/no-non-null-assertion": "off",
    },
  },
  // The layers of docs/architecture.md: a layer imports only from the layers below it.
  ...layerRules(),
);

function layerRules() {
  const above = {
    core: ["animation", "formats", "adapters", "cli", "app"],
    animation: ["formats", "adapters", "cli", "app"],
    formats: ["adapters", "cli", "app"],
    adapters: ["cli", "app"],
    cli: ["app"],
  };
  const noDom = { group: ["three", "three/*", "@pixiv/*"], message: "src/core and src/animation use no three.js (docs/architecture.md)." };
  return Object.entries(above).map(([layer, banned]) => ({
    files: [`src/${layer}/**/*.ts`],
    rules: {
      "no-restricted-imports": [
        "error",
        {
          patterns: [
            ...banned.map((b) => ({ group: [`**/${b}/**`, `**/${b}`], message: `src/${layer} may not import from src/${b} (docs/architecture.md, layers).` })),
            ...(layer === "core" || layer === "animation" ? [noDom] : []),
          ],
        },
      ],
    },
  }));
}
