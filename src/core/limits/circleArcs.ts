/**
 * Sets of arcs on the circle of angles: what a limit condition on the elevation gives (each
 * condition a·cos δ + b·sin δ ≥ c is one arc), and their intersection. Fixed capacity, no
 * allocation after creation.
 */
const TURN = 2 * Math.PI;

/** Capacity: the arm's conditions intersect to a handful of arcs (see `feasibleElevation.ts`). */
export const ARC_CAPACITY = 16;

export interface ArcSet {
  count: number;
  /** Arc k is [start[k], start[k] + length[k]], length in [0, 2π]. */
  readonly start: Float64Array;
  readonly length: Float64Array;
}

export function createArcSet(): ArcSet {
  return { count: 0, start: new Float64Array(ARC_CAPACITY), length: new Float64Array(ARC_CAPACITY) };
}

export function setFullCircle(set: ArcSet): ArcSet {
  set.count = 1;
  set.start[0] = -Math.PI;
  set.length[0] = TURN;
  return set;
}

/** x − lo wrapped into [0, 2π). */
export function wrapFrom(x: number, lo: number): number {
  const r = (x - lo) % TURN;
  return r < 0 ? r + TURN : r;
}

const _start = new Float64Array(ARC_CAPACITY);
const _length = new Float64Array(ARC_CAPACITY);

/** Intersects `set` in place with the arc [start, start + length]. */
export function intersectArc(set: ArcSet, start: number, length: number): ArcSet {
  _arcIn[0] = start;
  _arcIn[1] = length;
  return intersectArcIn(set, _arcIn);
}

const _arcIn = new Float64Array(2);

/**
 * `intersectArc` with the arc as [start, length] in `arc`: for hot callers, since a double passed
 * to a call V8 does not inline is boxed on the heap.
 */
export function intersectArcIn(set: ArcSet, arc: Float64Array): ArcSet {
  const start = arc[0], length = arc[1];
  if (length >= TURN) return set;
  // (wrapFrom written out below: its double result would be boxed the same way)
  let n = 0;
  for (let k = 0; k < set.count; k++) {
    const a = set.start[k], la = set.length[k];
    if (la >= TURN) {
      _start[n] = start;
      _length[n++] = length;
      continue;
    }
    const r = (start - a) % TURN;
    const b = a + (r < 0 ? r + TURN : r); // the other arc's start, moved into [a, a + 2π): a + wrapFrom(start, a)
    // The other arc overlaps [a, a + la] from b onwards, and (wrapped) from a up to b − 2π + length.
    const end1 = Math.min(a + la, b + length);
    if (end1 >= b && n < ARC_CAPACITY) {
      _start[n] = b;
      _length[n++] = end1 - b;
    }
    const end2 = Math.min(a + la, b - TURN + length);
    if (end2 >= a && n < ARC_CAPACITY) {
      _start[n] = a;
      _length[n++] = end2 - a;
    }
  }
  set.count = n;
  for (let k = 0; k < n; k++) {
    set.start[k] = _start[k];
    set.length[k] = _length[k];
  }
  return set;
}

/** Intersects `set` with the angles where A·cos x + B·sin x ≥ C. */
export function intersectCosineCondition(set: ArcSet, A: number, B: number, C: number): ArcSet {
  _abc[0] = A;
  _abc[1] = B;
  _abc[2] = C;
  return intersectCosineConditionIn(set, _abc);
}

const _abc = new Float64Array(3);
const _cosArc = new Float64Array(2);

/** `intersectCosineCondition` with [A, B, C] in `abc` (no double crosses a call). */
export function intersectCosineConditionIn(set: ArcSet, abc: Float64Array): ArcSet {
  const A = abc[0], B = abc[1], C = abc[2];
  const rr = A * A + B * B;
  const R = rr > 1e-280 && rr < 1e280 ? Math.sqrt(rr) : Math.hypot(A, B); // hypot2, written out
  if (C <= -R) return set; // holds everywhere (also A = B = 0 with C ≤ 0)
  if (C > R) {
    set.count = 0;
    return set;
  }
  const half = Math.acos(C / R); // R cos(x − ψ) ≥ C ⇔ |x − ψ| ≤ acos(C/R)
  _cosArc[0] = Math.atan2(B, A) - half;
  _cosArc[1] = 2 * half;
  return intersectArcIn(set, _cosArc);
}

/** Whether angle x lies in the set (within `slack` of an arc counts). */
export function arcSetContains(set: ArcSet, x: number, slack = 0): boolean {
  for (let k = 0; k < set.count; k++) {
    const off = wrapFrom(x, set.start[k] - slack);
    if (off <= set.length[k] + 2 * slack) return true;
  }
  return false;
}

/** The point of the set nearest to x, unwrapped to lie within π of x; NaN for an empty set. */
export function nearestInArcSet(set: ArcSet, x: number): number {
  _nearestIo[0] = x;
  nearestInArcSetIn(set, _nearestIo);
  return _nearestIo[1];
}

const _nearestIo = new Float64Array(2);

/**
 * `nearestInArcSet` with x in io[0] and the result written to io[1]: for hot callers (a double
 * passed to or returned from a call V8 does not inline is boxed on the heap).
 */
export function nearestInArcSetIn(set: ArcSet, io: Float64Array): void {
  const x = io[0];
  let best = Number.NaN;
  let bestDistance = Infinity;
  for (let k = 0; k < set.count; k++) {
    const r = (x - set.start[k]) % TURN; // wrapFrom(x, start), written out
    const off = r < 0 ? r + TURN : r;
    if (off <= set.length[k]) {
      io[1] = x;
      return;
    }
    const toEnd = off - set.length[k]; // x lies this far past the arc's end
    const toStart = TURN - off; // and this far before its start
    if (toEnd < bestDistance) {
      bestDistance = toEnd;
      best = x - toEnd;
    }
    if (toStart < bestDistance) {
      bestDistance = toStart;
      best = x + toStart;
    }
  }
  io[1] = best;
}
