/// <reference types="vite/client" />

/** Example pages found by vite.config.ts: path relative to the app, and the page's title. */
declare const __EXAMPLE_PAGES__: readonly { path: string; title: string }[];
