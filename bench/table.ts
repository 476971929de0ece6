/** Plain-text and Markdown rendering of result tables. */
import type { Cell, Table } from "./harness.ts";

export function cellText(c: Cell): string {
  if (c === null) return "–";
  if (typeof c === "string") return c;
  if (!Number.isFinite(c)) return String(c);
  if (c === 0) return "0";
  const a = Math.abs(c);
  if (Number.isInteger(c) && a < 1e15) return c.toLocaleString("en-US");
  if (a >= 1e5 || a < 1e-3) return c.toExponential(2);
  return c.toPrecision(4);
}

export function formatTable(t: Table): string {
  const text = [t.columns, ...t.rows.map((r) => r.map(cellText))];
  const widths = t.columns.map((_, k) => Math.max(...text.map((r) => String(r[k] ?? "").length)));
  const line = (r: readonly string[]) => r.map((c, k) => (k === 0 ? String(c).padEnd(widths[k]) : String(c).padStart(widths[k]))).join("  ");
  const out = [line(text[0] as string[]), widths.map((w) => "-".repeat(w)).join("  "), ...text.slice(1).map((r) => line(r as string[]))];
  if (t.title) out.unshift(t.title);
  for (const n of t.notes ?? []) out.push(`  ${n}`);
  return out.join("\n");
}

export function printTable(t: Table): void {
  console.log(`\n${formatTable(t)}`);
}

export function markdownTable(t: Table): string {
  const esc = (s: string) => s.replace(/\|/g, "\\|");
  const out: string[] = [];
  if (t.title) out.push(`**${t.title}**`, "");
  out.push(`| ${t.columns.map(esc).join(" | ")} |`);
  out.push(`| ${t.columns.map((_, k) => (k === 0 ? "---" : "---:")).join(" | ")} |`);
  for (const r of t.rows) out.push(`| ${r.map((c) => esc(cellText(c))).join(" | ")} |`);
  for (const n of t.notes ?? []) out.push("", n);
  return out.join("\n");
}
