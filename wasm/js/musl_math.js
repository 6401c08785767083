// sin, cos, atan2 and hypot as the WebAssembly build computes them: musl's
// routines (Emscripten's libc, system/lib/libc/musl/src/math: sin.c, cos.c,
// __sin.c, __cos.c, __rem_pio2.c, atan.c, atan2.c, hypot.c), transcribed
// operation for operation.  Math.sin and friends are not specified to the
// bit and V8's differ from musl's, so the JS paths of fromAxisAngle and slerp
// use these to give the wasm core's bits (tests/wasm/js_path_identity.test.js).
// Plain double arithmetic: wasm has no fused multiply-add, and neither has JS.
// Domain: sin and cos take |x| < TRIG_LIMIT (musl's "medium" reduction; beyond
// it the callers let the core compute); atan2 and hypot take y, x ≥ +0, not
// NaN (the norms slerp passes).

const F = new Float64Array(1), U = new Uint32Array(F.buffer);
const HI = new Uint8Array(new Uint16Array([1]).buffer)[0]; // the high word's index: 1 on a little-endian machine
/** The high 32 bits of x (sign, exponent, 20 bits of mantissa), as musl's GET_HIGH_WORD. */
const high = (x) => ((F[0] = x), U[HI]);

/** |x| below this takes __rem_pio2's arithmetic paths (2^20·π/2 ≈ 1647099.3). */
export const TRIG_LIMIT = 1647099;

function kSin(x, y, iy) {
  const z = x * x, w = z * z;
  const r = 8.33333333332248946124e-3 + z * (-1.98412698298579493134e-4 + z * 2.75573137070700676789e-6) + z * w * (-2.50507602534068634195e-8 + z * 1.58969099521155010221e-10);
  const v = z * x;
  if (iy === 0) return x + v * (-1.66666666666666324348e-1 + z * r);
  return x - ((z * (0.5 * y - v * r) - y) - v * -1.66666666666666324348e-1);
}
function kCos(x, y) {
  const z = x * x;
  let w = z * z;
  const r = z * (4.16666666666666019037e-2 + z * (-1.38888888888741095749e-3 + z * 2.48015872894767294178e-5)) + w * w * (-2.75573143513906633035e-7 + z * (2.08757232129817482790e-9 + z * -1.13596475577881948265e-11));
  const hz = 0.5 * z;
  w = 1.0 - hz;
  return w + (((1.0 - w) - hz) + (z * r - x * y));
}

const pio2_1 = 1.57079632673412561417e0, pio2_1t = 6.07710050650619224932e-11;
const pio2_2 = 6.07710050630396597660e-11, pio2_2t = 2.02226624879595063154e-21;
const pio2_3 = 2.02226624871116645580e-21, pio2_3t = 8.47842766036889956997e-32;
const pio4 = 0.78539816339744827900, invpio2 = 6.36619772367581382433e-1, toint = 1.5 / 2 ** -52;
const y = new Float64Array(2); // __rem_pio2's y[0], y[1] (a typed array: a module-level `let` would box each double)
/** x = n·π/2 + y[0] + y[1] (|x| > π/4, |x| < TRIG_LIMIT); returns n. */
function remPio2(x) {
  const ix = high(x) & 0x7fffffff, k = x < 0 ? -1 : 1;
  // |x| ≲ 9π/4, away from the multiples of π/2 where the subtraction cancels: x − k·π/2 in two parts.
  let m = 0;
  if (ix <= 0x400f6a7a) {
    if ((ix & 0xfffff) !== 0x921fb) m = ix <= 0x4002d97c ? 1 : 2;
  } else if (ix <= 0x401c463b) {
    if (ix <= 0x4015fdbc) m = ix !== 0x4012d97c ? 3 : 0;
    else m = ix !== 0x401921fb ? 4 : 0;
  }
  if (m !== 0) {
    // musl spells x − m·pio2_1 with the constant m·pio2_1 folded, and x + … for negative x: the same roundings.
    const z = x - k * (m * pio2_1), y0 = z - k * (m * pio2_1t);
    y[0] = y0;
    y[1] = (z - y0) - k * (m * pio2_1t);
    return k * m;
  }
  let fn = x * invpio2 + toint - toint;
  let n = fn | 0;
  let r = x - fn * pio2_1, w = fn * pio2_1t;
  if (r - w < -pio4) {
    n--;
    fn--;
    r = x - fn * pio2_1;
    w = fn * pio2_1t;
  } else if (r - w > pio4) {
    n++;
    fn++;
    r = x - fn * pio2_1;
    w = fn * pio2_1t;
  }
  let y0 = r - w;
  const ex = ix >>> 20;
  if (ex - ((high(y0) >>> 20) & 0x7ff) > 16) {
    let t = r;
    w = fn * pio2_2;
    r = t - w;
    w = fn * pio2_2t - ((t - r) - w);
    y0 = r - w;
    if (ex - ((high(y0) >>> 20) & 0x7ff) > 49) {
      t = r;
      w = fn * pio2_3;
      r = t - w;
      w = fn * pio2_3t - ((t - r) - w);
      y0 = r - w;
    }
  }
  y[0] = y0;
  y[1] = (r - y0) - w;
  return n;
}

/** musl's sin(x), |x| < TRIG_LIMIT. */
export function sin(x) {
  const ix = high(x) & 0x7fffffff;
  if (ix <= 0x3fe921fb) return ix < 0x3e500000 ? x : kSin(x, 0.0, 0);
  const n = remPio2(x) & 3;
  if (n === 0) return kSin(y[0], y[1], 1);
  if (n === 1) return kCos(y[0], y[1]);
  if (n === 2) return -kSin(y[0], y[1], 1);
  return -kCos(y[0], y[1]);
}
/** musl's cos(x), |x| < TRIG_LIMIT. */
export function cos(x) {
  const ix = high(x) & 0x7fffffff;
  if (ix <= 0x3fe921fb) return ix < 0x3e46a09e ? 1.0 : kCos(x, 0);
  const n = remPio2(x) & 3;
  if (n === 0) return kCos(y[0], y[1]);
  if (n === 1) return -kSin(y[0], y[1], 1);
  if (n === 2) return -kCos(y[0], y[1]);
  return kSin(y[0], y[1], 1);
}

const atanhi = [4.63647609000806093515e-1, 7.85398163397448278999e-1, 9.82793723247329054082e-1, 1.57079632679489655800e0];
const atanlo = [2.26987774529616870924e-17, 3.06161699786838301793e-17, 1.39033110312309984516e-17, 6.12323399573676603587e-17];
/** musl's atan(x), x ≥ +0. */
function atan(x) {
  const ix = high(x);
  if (ix >= 0x44100000) return atanhi[3] + 2 ** -120;
  let id = -1;
  if (ix < 0x3fdc0000) {
    if (ix < 0x3e400000) return x;
  } else if (ix < 0x3ff30000) {
    if (ix < 0x3fe60000) {
      id = 0;
      x = (2.0 * x - 1.0) / (2.0 + x);
    } else {
      id = 1;
      x = (x - 1.0) / (x + 1.0);
    }
  } else if (ix < 0x40038000) {
    id = 2;
    x = (x - 1.5) / (1.0 + 1.5 * x);
  } else {
    id = 3;
    x = -1.0 / x;
  }
  const z = x * x, w = z * z;
  const s1 = z * (3.33333333333329318027e-1 + w * (1.42857142725034663711e-1 + w * (9.09088713343650656196e-2 + w * (6.66107313738753120669e-2 + w * (4.97687799461593236017e-2 + w * 1.62858201153657823623e-2)))));
  const s2 = w * (-1.99999999998764832476e-1 + w * (-1.11111104054623557880e-1 + w * (-7.69187620504482999495e-2 + w * (-5.83357013379057348645e-2 + w * -3.65315727442169155270e-2))));
  if (id < 0) return x - x * (s1 + s2);
  return atanhi[id] - (x * (s1 + s2) - atanlo[id] - x);
}

/** musl's atan2(y, x) for y, x ≥ +0 (its case m = 0). */
export function atan2(y, x) {
  if (x === 1) return atan(y);
  if (y === 0) return y;
  if (x === 0) return Math.PI / 2;
  if (x === Infinity) return y === Infinity ? Math.PI / 4 : 0;
  const iy = high(y);
  if (high(x) + (64 << 20) < iy || iy === 0x7ff00000) return Math.PI / 2;
  return atan(y / x);
}

/** musl's sq: x² = hi + lo exactly (Dekker's split); returns lo. */
function sqLow(x) {
  const xc = x * 134217729; // 2^27 + 1
  const xh = x - xc + xc, xl = x - xh;
  return xh * xh - x * x + 2 * xh * xl + xl * xl;
}
/** musl's hypot(x, y), x, y ≥ +0. */
export function hypot(x, y) {
  if (x < y) {
    const t = x;
    x = y;
    y = t;
  }
  const ex = high(x) >>> 20, ey = high(y) >>> 20;
  if (ey === 0x7ff) return y;
  if (ex === 0x7ff || y === 0) return x;
  if (ex - ey > 64) return x + y;
  let z = 1;
  if (ex > 0x3ff + 510) {
    z = 2 ** 700;
    x *= 2 ** -700;
    y *= 2 ** -700;
  } else if (ey < 0x3ff - 450) {
    z = 2 ** -700;
    x *= 2 ** 700;
    y *= 2 ** 700;
  }
  return z * Math.sqrt(sqLow(y) + sqLow(x) + y * y + x * x);
}
