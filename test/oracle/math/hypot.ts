// FROZEN ORACLE — do not edit. A verbatim copy of src/core/math/hypot.ts at commit 7aaf815 (before the
// issue 17 optimisation), imports redirected: test/armOracle.test.ts checks that the live solver and
// recovery agree with it within 1e-12. Delete this folder once issue 17's rewrite has landed.
/**
 * √(x² + y² [+ z² [+ w²]]) without Math.hypot: V8 11 (Node 20) runs Math.hypot as a generic
 * builtin that allocates (~64 bytes) and costs ~45 ns a call. The plain sum of squares is exact
 * to rounding away from overflow and underflow; outside that range (zero included: a tiny sum of
 * squares may have underflowed to it) Math.hypot takes over.
 */
export function hypot2(x: number, y: number): number {
  const s = x * x + y * y;
  return s > 1e-280 && s < 1e280 ? Math.sqrt(s) : Math.hypot(x, y);
}

export function hypot3(x: number, y: number, z: number): number {
  const s = x * x + y * y + z * z;
  return s > 1e-280 && s < 1e280 ? Math.sqrt(s) : Math.hypot(x, y, z);
}

export function hypot4(x: number, y: number, z: number, w: number): number {
  const s = x * x + y * y + z * z + w * w;
  return s > 1e-280 && s < 1e280 ? Math.sqrt(s) : Math.hypot(x, y, z, w);
}
