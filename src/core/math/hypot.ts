/**
 * √(x² + y² [+ z² [+ w²]]) without Math.hypot: V8 11 (Node 20) runs Math.hypot as a generic
 * builtin that allocates (~64 bytes) and costs ~45 ns a call. The plain sum of squares is exact
 * to rounding away from overflow and underflow; outside that range (zero included: a tiny sum of
 * squares may have underflowed to it) Math.hypot takes over — except for all-zero components
 * (a vector that is exactly zero is common: a wrist at rest, an axis on a plane), which give +0,
 * as Math.hypot does, without the allocating call.
 */
export function hypot2(x: number, y: number): number {
  const s = x * x + y * y;
  return s > 1e-280 && s < 1e280 ? Math.sqrt(s) : x === 0 && y === 0 ? 0 : Math.hypot(x, y);
}

export function hypot3(x: number, y: number, z: number): number {
  const s = x * x + y * y + z * z;
  return s > 1e-280 && s < 1e280 ? Math.sqrt(s) : x === 0 && y === 0 && z === 0 ? 0 : Math.hypot(x, y, z);
}

export function hypot4(x: number, y: number, z: number, w: number): number {
  const s = x * x + y * y + z * z + w * w;
  return s > 1e-280 && s < 1e280 ? Math.sqrt(s) : x === 0 && y === 0 && z === 0 && w === 0 ? 0 : Math.hypot(x, y, z, w);
}
