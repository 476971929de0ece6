/** The benchmark harness's pure parts: statistics, seeded inputs, and the rendering of results. */
import { describe, expect, it } from "vitest";
import { quantile, seededRandom } from "../bench/harness.ts";
import { distribution } from "../bench/stats.ts";
import { renderPlot } from "../bench/svg.ts";
import { formatTable, markdownTable } from "../bench/table.ts";

describe("benchmark statistics", () => {
  it("quantiles interpolate between order statistics", () => {
    const sorted = [1, 2, 3, 4, 5];
    expect(quantile(sorted, 0.5)).toBe(3);
    expect(quantile(sorted, 0)).toBe(1);
    expect(quantile(sorted, 1)).toBe(5);
    expect(quantile([0, 10], 0.95)).toBeCloseTo(9.5, 12);
  });

  it("distribution sorts its input and reports median, p99 and max", () => {
    const d = distribution(Float64Array.from({ length: 101 }, (_, i) => 100 - i));
    expect(d.median).toBe(50);
    expect(d.p99).toBe(99);
    expect(d.max).toBe(100);
    expect(d.mean).toBe(50);
  });

  it("seeded random numbers repeat for a seed and stay in [0, 1)", () => {
    const a = seededRandom(7), b = seededRandom(7), c = seededRandom(8);
    const xs = Array.from({ length: 1000 }, a);
    expect(Array.from({ length: 1000 }, b)).toEqual(xs);
    expect(Array.from({ length: 1000 }, c)).not.toEqual(xs);
    expect(Math.min(...xs)).toBeGreaterThanOrEqual(0);
    expect(Math.max(...xs)).toBeLessThan(1);
  });
});

describe("benchmark rendering", () => {
  it("a heat map has one cell per value, grey for unreachable cells, and a colour bar", () => {
    const svg = renderPlot({
      kind: "heatmap",
      id: "t",
      title: "a < b",
      unit: "mm",
      lon: [-90, 90],
      lat: [-45, 45],
      values: [
        [1, null],
        [10, 100],
      ],
      logScale: true,
    });
    expect(svg.startsWith("<svg")).toBe(true);
    expect(svg).toContain("a &lt; b");
    expect(svg.match(/<path fill="#e8e8e8" d="M[^"]*"/g)?.length).toBe(1);
    expect(svg.match(/<path /g)!.length).toBe(4); // 1, 10 and 100 are three colour levels, plus the grey
    expect(svg.match(/h\d+v\d+h-\d+z/g)!.length).toBe(4); // one square per cell
    expect(svg.match(/<rect /g)!.length).toBe(1 + 40); // frame, colour bar
  });

  it("a line plot draws one polyline per series", () => {
    const svg = renderPlot({
      kind: "line",
      id: "l",
      title: "cost",
      xLabel: "n",
      yLabel: "ns",
      logX: true,
      logY: true,
      series: [
        { name: "a", points: [[1, 10], [100, 20], [10_000, 40]] },
        { name: "b", points: [[1, 30], [100, 60], [10_000, 90]] },
      ],
    });
    expect(svg.match(/<polyline /g)!.length).toBe(2);
    expect(svg).not.toContain("NaN");
  });

  it("tables render as aligned text and as Markdown", () => {
    const t = { columns: ["case", "ns"], rows: [["solve", 812.345], ["fk | all", null]] };
    const text = formatTable(t);
    expect(text.split("\n")).toHaveLength(4);
    expect(text).toContain("812.3");
    const md = markdownTable(t);
    expect(md).toContain("| --- | ---: |");
    expect(md).toContain("fk \\| all");
    expect(md).toContain("–");
  });
});
