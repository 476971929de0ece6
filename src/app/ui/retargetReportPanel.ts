/**
 * The retarget report of the project on screen, when it was carried onto another body (an avatar
 * opened over it, or a project opened on the avatar): per key and per contact the error before the
 * new solve (the joint angles copied as they were) and after it, in mm; the keys a joint limit
 * made infeasible; the keys needing an animator's look; what the body lacks. Plain tables, so a
 * screen reader reads it as it is shown.
 */
import type { RetargetReport } from "../../animation/retarget.ts";
import { button, el } from "./dom.ts";

const mm = (v: number) => v.toFixed(v < 10 ? 3 : 1);

export class RetargetReportPanel {
  readonly element = el("section", { class: "retarget-report", "aria-label": "Retarget report", hidden: "" });
  private shown: RetargetReport | null = null;

  get report(): RetargetReport | null {
    return this.element.hidden ? null : this.shown;
  }

  show(report: RetargetReport, summary: string | null): void {
    this.shown = report;
    const infeasible = report.keys.filter((k) => k.infeasible.length > 0);
    const look = report.keys.filter((k) => k.look.length > 0);
    const head = el("div", { class: "retarget-head" }, [el("h2", { text: "Retarget report" }), button("Close", () => this.hide(), { "aria-label": "close the retarget report" })]);
    const parts: HTMLElement[] = [head];
    if (summary) parts.push(el("p", { class: "retarget-summary", text: summary }));
    parts.push(
      el("p", {
        class: "retarget-counts",
        text: `${report.keys.length} key${report.keys.length === 1 ? "" : "s"}, ${report.contacts.length} contact${report.contacts.length === 1 ? "" : "s"}; worst after the new solve ${mm(report.worstMm)} mm; ${infeasible.length} infeasible; ${look.length} needing a look.`,
      }),
    );
    if (report.keys.length > 0) {
      parts.push(
        table(
          "keys",
          ["key", "time (s)", "arm", "goal", "before (mm)", "after (mm)", "status", "infeasible", "look"],
          report.keys.map((k) => [
            k.id,
            k.time.toFixed(3),
            k.track === "leftArm" ? "left" : "right",
            k.goal === "none" ? "—" : `${k.goal} ${k.anchor}`,
            mm(k.beforeMm),
            mm(k.afterMm),
            k.status,
            k.infeasible.map((v) => `${v.joint} ${v.limit} by ${v.by.toFixed(1)}°`).join(", "),
            k.look.join("; "),
          ]),
          (i) => (report.keys[i].look.length > 0 ? "needs-look" : report.keys[i].infeasible.length > 0 ? "infeasible" : ""),
        ),
      );
    }
    if (report.contacts.length > 0) {
      parts.push(
        table(
          "contacts",
          ["key", "time (s)", "arm", "contact", "before (mm)", "after (mm)", "worst while active (mm)"],
          report.contacts.map((c) => [c.key, c.time.toFixed(3), c.track === "leftArm" ? "left" : "right", c.contact, mm(c.beforeMm), mm(c.afterMm), mm(c.worstActiveMm)]),
        ),
      );
    }
    if (report.missing.length > 0) {
      parts.push(el("ul", { class: "retarget-missing" }, report.missing.map((m) => el("li", { text: `${m.key ? `${m.key}: ` : ""}${m.what} ${m.name} missing (${m.field}) — ${m.action}` }))));
    }
    this.element.replaceChildren(...parts);
    this.element.hidden = false;
  }

  hide(): void {
    this.element.hidden = true;
  }
}

function table(name: string, header: readonly string[], rows: readonly (readonly string[])[], rowClass: (i: number) => string = () => ""): HTMLTableElement {
  return el("table", { class: `retarget-${name}`, "aria-label": `retargeted ${name}` }, [
    el("thead", {}, [el("tr", {}, header.map((h) => el("th", { text: h })))]),
    el(
      "tbody",
      {},
      rows.map((r, i) => el("tr", rowClass(i) ? { class: rowClass(i) } : {}, r.map((c) => el("td", { text: c })))),
    ),
  ]);
}
