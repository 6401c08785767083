// Seeded pseudo-random inputs for the wasm suites: the same seed gives the
// same inputs on every run and every machine (xoshiro128**, seeded through
// splitmix32), so a failure names a seed and a case that reproduce it.
// Test support only: no quatkit function is used here.

function splitmix32(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x9e3779b9) >>> 0;
    let z = s;
    z = Math.imul(z ^ (z >>> 16), 0x85ebca6b) >>> 0;
    z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35) >>> 0;
    return (z ^ (z >>> 16)) >>> 0;
  };
}

/** A seeded generator of the inputs the suites need. */
export function createRng(seed = 1) {
  const init = splitmix32(seed);
  let a = init(), b = init(), c = init(), d = init();
  if ((a | b | c | d) === 0) a = 1;
  const rotl = (x, k) => ((x << k) | (x >>> (32 - k))) >>> 0;

  /** A uniform 32-bit unsigned integer. */
  function u32() {
    const result = Math.imul(rotl(Math.imul(b, 5) >>> 0, 7), 9) >>> 0;
    const t = (b << 9) >>> 0;
    c ^= a;
    d ^= b;
    b ^= c;
    a ^= d;
    c ^= t;
    d = rotl(d, 11);
    a >>>= 0; b >>>= 0; c >>>= 0; d >>>= 0;
    return result;
  }
  /** A uniform double in [0, 1) with 53 random bits. */
  function float() {
    return ((u32() >>> 5) * 67108864 + (u32() >>> 6)) / 9007199254740992;
  }
  /** A uniform double in [lo, hi). */
  const range = (lo, hi) => lo + (hi - lo) * float();
  /** A uniform integer in [0, n). */
  const int = (n) => Math.floor(float() * n);
  /** A standard normal deviate (Box–Muller). */
  function normal() {
    let u = 0;
    while (u === 0) u = float();
    return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * float());
  }
  /** One element of `items`. */
  const pick = (items) => items[int(items.length)];

  /** A uniformly distributed unit quaternion {w, x, y, z} (normalized in JS: a test input, not a result). */
  function unitQuat() {
    for (;;) {
      const w = normal(), x = normal(), y = normal(), z = normal();
      const n = Math.hypot(w, x, y, z);
      if (n > 1e-3) return { w: w / n, x: x / n, y: y / n, z: z / n };
    }
  }
  /** A non-unit, non-zero quaternion: a random direction with a norm in [0.25, 4). */
  function quat() {
    const u = unitQuat(), s = Math.pow(2, range(-2, 2));
    return { w: u.w * s, x: u.x * s, y: u.y * s, z: u.z * s };
  }
  /** A vector with components in [-scale, scale). */
  const vec3 = (scale = 1) => ({ x: range(-scale, scale), y: range(-scale, scale), z: range(-scale, scale) });
  /** A uniformly distributed unit vector. */
  function unitVec3() {
    for (;;) {
      const x = normal(), y = normal(), z = normal();
      const n = Math.hypot(x, y, z);
      if (n > 1e-3) return { x: x / n, y: y / n, z: z / n };
    }
  }
  /** A Float64Array of n values in [-scale, scale). */
  function f64(n, scale = 1) {
    const out = new Float64Array(n);
    for (let i = 0; i < n; ++i) out[i] = range(-scale, scale);
    return out;
  }
  /** n unit quaternions, interleaved in `order`, as a Float64Array. */
  function unitQuats(n, order = 'wxyz') {
    const out = new Float64Array(4 * n);
    for (let i = 0; i < n; ++i) {
      const q = unitQuat();
      out.set(order === 'xyzw' ? [q.x, q.y, q.z, q.w] : [q.w, q.x, q.y, q.z], 4 * i);
    }
    return out;
  }

  return { u32, float, range, int, normal, pick, unitQuat, quat, vec3, unitVec3, f64, unitQuats };
}
