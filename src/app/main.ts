/** Entry point of the posing app page. */
import { createApp } from "./app.ts";
import { createDevHook } from "./devHook.ts";
import { mountTimeline } from "./timeline/mountTimeline.ts";
import { AvatarFiles } from "./ui/avatarFiles.ts";
import { mountAnimatorViews } from "./timeline/animatorViews.ts";
import "./styles.css";

const host = document.getElementById("app");
if (!host) throw new Error("index.html: missing <div id=\"app\">");
const app = createApp(host);
// Before the timeline: its drop handler takes any file; an avatar file stops at this one first.
new AvatarFiles(app);
const timeline = mountTimeline(app);
const views = mountAnimatorViews(app, timeline.state);
if (import.meta.env.DEV || import.meta.env.MODE === "test") window.__elbowroom = createDevHook(app, { views });
