/** SVG rendering of the result plots (heat maps over directions, line charts); no dependencies. */
import type { HeatmapPlot, LinePlot, Plot } from "./harness.ts";

// Perceptually ordered stops (after matplotlib's viridis), interpolated linearly.
const STOPS: readonly (readonly [number, number, number])[] = [
  [68, 1, 84],
  [59, 82, 139],
  [33, 145, 140],
  [94, 201, 98],
  [253, 231, 37],
];

function colour(t: number): string {
  const x = Math.min(1, Math.max(0, t)) * (STOPS.length - 1);
  const k = Math.min(STOPS.length - 2, Math.floor(x));
  const f = x - k;
  const c = STOPS[k].map((v, i) => Math.round(v + (STOPS[k + 1][i] - v) * f));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

function esc(s: string): string {
  return s.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;");
}

function tickText(v: number): string {
  const a = Math.abs(v);
  if (a !== 0 && (a >= 1e6 || a < 1e-2)) return v.toExponential(0);
  return String(Number(v.toPrecision(3)));
}

const LEVELS = 48;

function heatmap(p: HeatmapPlot): string {
  // Whole-pixel cells: each colour level is one path of cell squares, which keeps the file small.
  const cellW = Math.max(1, Math.round(640 / p.lon.length)), cellH = Math.max(1, Math.round(320 / p.lat.length));
  const left = 60, top = 40, w = cellW * p.lon.length, h = cellH * p.lat.length;
  const flat = p.values.flat().filter((v): v is number => v !== null && Number.isFinite(v));
  const tf = (v: number) => (p.logScale ? Math.log10(Math.max(v, 1e-12)) : v);
  let lo = p.range ? tf(p.range[0]) : Math.min(...flat.map(tf));
  let hi = p.range ? tf(p.range[1]) : Math.max(...flat.map(tf));
  if (!(hi > lo)) hi = lo + 1;
  if (!Number.isFinite(lo)) lo = 0;
  const out: string[] = [];
  out.push(`<svg xmlns="http://www.w3.org/2000/svg" width="${left + w + 110}" height="${top + h + 50}" font-family="sans-serif" font-size="11">`);
  out.push(`<text x="${left}" y="20" font-size="13">${esc(p.title)}</text>`);
  const paths: string[][] = Array.from({ length: LEVELS + 1 }, () => []); // the last: no value
  // Rows from the top: highest latitude first.
  for (let r = 0; r < p.lat.length; r++) {
    const y = top + (p.lat.length - 1 - r) * cellH;
    for (let c = 0; c < p.lon.length; c++) {
      const v = p.values[r][c];
      const level = v === null || !Number.isFinite(v) ? LEVELS : Math.min(LEVELS - 1, Math.max(0, Math.floor(((tf(v) - lo) / (hi - lo)) * LEVELS)));
      paths[level].push(`M${left + c * cellW} ${y}h${cellW}v${cellH}h-${cellW}z`);
    }
  }
  paths.forEach((d, level) => {
    if (d.length) out.push(`<path fill="${level === LEVELS ? "#e8e8e8" : colour((level + 0.5) / LEVELS)}" d="${d.join("")}"/>`);
  });
  out.push(`<rect x="${left}" y="${top}" width="${w}" height="${h}" fill="none" stroke="#333"/>`);
  const lonMin = p.lon[0] - (p.lon[1] - p.lon[0]) / 2, lonMax = p.lon[p.lon.length - 1] + (p.lon[1] - p.lon[0]) / 2;
  const latMin = p.lat[0] - (p.lat[1] - p.lat[0]) / 2, latMax = p.lat[p.lat.length - 1] + (p.lat[1] - p.lat[0]) / 2;
  for (let v = Math.ceil(lonMin / 45) * 45; v <= lonMax; v += 45) {
    const x = left + ((v - lonMin) / (lonMax - lonMin)) * w;
    out.push(`<line x1="${x}" y1="${top + h}" x2="${x}" y2="${top + h + 4}" stroke="#333"/><text x="${x}" y="${top + h + 16}" text-anchor="middle">${v}°</text>`);
  }
  for (let v = Math.ceil(latMin / 30) * 30; v <= latMax; v += 30) {
    const y = top + h - ((v - latMin) / (latMax - latMin)) * h;
    out.push(`<line x1="${left - 4}" y1="${y}" x2="${left}" y2="${y}" stroke="#333"/><text x="${left - 6}" y="${y + 4}" text-anchor="end">${v}°</text>`);
  }
  if (p.lonLabel) out.push(`<text x="${left + w / 2}" y="${top + h + 34}" text-anchor="middle">${esc(p.lonLabel)}</text>`);
  if (p.latLabel) out.push(`<text transform="translate(16 ${top + h / 2}) rotate(-90)" text-anchor="middle">${esc(p.latLabel)}</text>`);
  // Colour bar.
  const bx = left + w + 20, steps = 40;
  for (let k = 0; k < steps; k++) {
    out.push(`<rect x="${bx}" y="${(top + h - ((k + 1) * h) / steps).toFixed(1)}" width="14" height="${(h / steps + 0.3).toFixed(1)}" fill="${colour((k + 0.5) / steps)}"/>`);
  }
  for (let k = 0; k <= 4; k++) {
    const v = lo + ((hi - lo) * k) / 4;
    const y = top + h - (h * k) / 4;
    out.push(`<text x="${bx + 18}" y="${y + 4}">${tickText(p.logScale ? 10 ** v : v)}</text>`);
  }
  out.push(`<text x="${bx}" y="${top - 8}">${esc(p.unit)}</text>`);
  out.push("</svg>");
  return out.join("\n");
}

const PALETTE = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"];

function line(p: LinePlot): string {
  const left = 70, top = 40, w = 520, h = 300;
  const pts = p.series.flatMap((s) => s.points);
  const fx = (x: number) => (p.logX ? Math.log10(x) : x);
  const fy = (y: number) => (p.logY ? Math.log10(y) : y);
  const xs = pts.map((q) => fx(q[0])), ys = pts.map((q) => fy(q[1]));
  const x0 = Math.min(...xs);
  let x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
  if (p.logY) {
    y0 = Math.floor(y0);
    y1 = Math.ceil(y1);
  }
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > y0)) y1 = y0 + 1;
  if (!p.logY) y0 = Math.min(0, y0);
  const X = (x: number) => left + ((fx(x) - x0) / (x1 - x0)) * w;
  const Y = (y: number) => top + h - ((fy(y) - y0) / (y1 - y0)) * h;
  const out: string[] = [];
  out.push(`<svg xmlns="http://www.w3.org/2000/svg" width="${left + w + 180}" height="${top + h + 50}" font-family="sans-serif" font-size="11">`);
  out.push(`<text x="${left}" y="20" font-size="13">${esc(p.title)}</text>`);
  out.push(`<rect x="${left}" y="${top}" width="${w}" height="${h}" fill="none" stroke="#333"/>`);
  const xTicks = p.logX ? range(Math.ceil(x0), Math.floor(x1)).map((e) => 10 ** e) : [...new Set(pts.map((q) => q[0]))];
  for (const v of xTicks) out.push(`<text x="${X(v)}" y="${top + h + 16}" text-anchor="middle">${tickText(v)}</text>`);
  const yTicks = p.logY ? range(y0, y1).map((e) => 10 ** e) : range(0, 4).map((k) => y0 + ((y1 - y0) * k) / 4);
  for (const v of yTicks) {
    out.push(`<line x1="${left}" y1="${Y(v)}" x2="${left + w}" y2="${Y(v)}" stroke="#ddd"/><text x="${left - 6}" y="${Y(v) + 4}" text-anchor="end">${tickText(v)}</text>`);
  }
  out.push(`<text x="${left + w / 2}" y="${top + h + 34}" text-anchor="middle">${esc(p.xLabel)}</text>`);
  out.push(`<text transform="translate(16 ${top + h / 2}) rotate(-90)" text-anchor="middle">${esc(p.yLabel)}</text>`);
  p.series.forEach((s, k) => {
    const c = PALETTE[k % PALETTE.length];
    out.push(`<polyline fill="none" stroke="${c}" stroke-width="2" points="${s.points.map((q) => `${X(q[0]).toFixed(1)},${Y(q[1]).toFixed(1)}`).join(" ")}"/>`);
    for (const q of s.points) out.push(`<circle cx="${X(q[0]).toFixed(1)}" cy="${Y(q[1]).toFixed(1)}" r="3" fill="${c}"/>`);
    out.push(`<rect x="${left + w + 14}" y="${top + 8 + k * 18}" width="12" height="3" fill="${c}"/><text x="${left + w + 30}" y="${top + 13 + k * 18}">${esc(s.name)}</text>`);
  });
  out.push("</svg>");
  return out.join("\n");
}

function range(a: number, b: number): number[] {
  const out: number[] = [];
  for (let k = a; k <= b; k++) out.push(k);
  return out;
}

export function renderPlot(p: Plot): string {
  return (p.kind === "heatmap" ? heatmap(p) : line(p)) + "\n";
}
