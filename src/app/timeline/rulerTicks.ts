/**
 * The ruler's labelled ticks: seconds and frames, at a step of whole frames chosen so that
 * labels stay at least `minPx` apart on screen.
 */
export interface RulerTick {
  readonly frame: number;
  /** Seconds. */
  readonly time: number;
  /** "0.5 s · 15". */
  readonly label: string;
}

/** Frame steps tried, smallest first: 1, 2, 5 frames, then whole seconds' worth of fps multiples. */
function steps(fps: number): number[] {
  const out = [1, 2, 5, 10];
  for (const s of [0.25, 0.5, 1, 2, 5, 10, 30, 60, 300, 600]) out.push(Math.max(1, Math.round(s * fps)));
  return [...new Set(out)].sort((a, b) => a - b);
}

function seconds(t: number): string {
  return `${Number(t.toFixed(3))} s`;
}

export function rulerTicks(spanSeconds: number, fps: number, widthPx: number, minPx = 64): RulerTick[] {
  if (!(spanSeconds > 0) || !(fps > 0) || !(widthPx > 0)) return [];
  const frames = Math.floor(spanSeconds * fps + 1e-9);
  const pxPerFrame = widthPx / (spanSeconds * fps);
  const step = steps(fps).find((s) => s * pxPerFrame >= minPx) ?? Math.ceil(minPx / pxPerFrame);
  const ticks: RulerTick[] = [];
  for (let f = 0; f <= frames; f += step) ticks.push({ frame: f, time: f / fps, label: `${seconds(f / fps)} · ${f}` });
  return ticks;
}
