// slerp's and nlerp's common paths in JS: quatkit/slerp.hpp's slerp
// (normalized ends, the arc chosen, then slerp_unit's midpoint formula) and
// nlerp (the same ends, then nlerp_unit) transcribed operation for operation
// — the wasm rounds each double operation as JS does and does not contract
// into FMA, and its atan2, sin and cos are the engine's Math
// (wasm/src/js_math.c), so the bits are the core's.  Whatever the
// transcription does not cover is left to the core: a sum of squares out of
// the normal range (zero, tiny, huge ends; (nearly) antipodal or equal ends
// after the arc choice), half-angles below the series cutoff (slerp_unit's
// sinc branch), |t|·θ overflowing, nlerp's exactly antipodal ends.  Proven
// equal on 10⁶ inputs by tests/wasm/js_path_identity.test.js.

/**
 * The operands a (0–3, w x y z), b (4–7) and t (8) in, left as they are for
 * the core until a result (0–3) is written; the unit ends â, b̃ (9–16).
 */
export const SL = new Float64Array(17);

/** std::isnormal(s2) for a sum of squares s2 (≥ 0 or NaN). */
const normalSquare = (s2) => s2 >= 2.2250738585072014e-308 && s2 < Infinity; // 2^−1022
/** exp_log_series_cutoff<double>(): 1/2^⌊53/4⌋. */
const seriesCutoff = 1.220703125e-4; // 2^−13

/**
 * The ends of slerp and nlerp: SL's a and b normalized (q · (1/√‖q‖²)), b
 * negated per the arc (slerp_choose_arc: shortest (0) when â·b̂ < 0, longest
 * (1) when > 0), into SL[9..16];
 * false where a sum of squares is not normal (the core's).  Small enough for
 * V8 to inline (under 460 bytes of bytecode: the endpoints are the callers').
 */
function unitEnds(which) {
  const P = SL;
  const aw = P[0], ax = P[1], ay = P[2], az = P[3], bw = P[4], bx = P[5], by = P[6], bz = P[7];
  const sa = aw * aw + ax * ax + ay * ay + az * az, sb = bw * bw + bx * bx + by * by + bz * bz;
  if (!(normalSquare(sa) && normalSquare(sb))) return false;
  const ka = 1 / Math.sqrt(sa), kb = 1 / Math.sqrt(sb);
  const a0 = ka * aw, a1 = ka * ax, a2 = ka * ay, a3 = ka * az;
  let b0 = kb * bw, b1 = kb * bx, b2 = kb * by, b3 = kb * bz;
  const c = a0 * b0 + a1 * b1 + a2 * b2 + a3 * b3;
  if ((which === 0 && c < 0) || (which === 1 && c > 0)) {
    b0 = -b0;
    b1 = -b1;
    b2 = -b2;
    b3 = -b3;
  }
  put4(9, a0, a1, a2, a3);
  put4(13, b0, b1, b2, b3);
  return true;
}

/** slerp(a, b, t, which) of SL's operands into SL[0..3]; false where the core must compute it. */
export function slerpInJS(which) {
  if (!unitEnds(which)) return false;
  const P = SL;
  const a0 = P[9], a1 = P[10], a2 = P[11], a3 = P[12], b0 = P[13], b1 = P[14], b2 = P[15], b3 = P[16], t = P[8];
  if (t === 0) return put4(0, a0, a1, a2, a3) === 1;
  if (t === 1) return put4(0, b0, b1, b2, b3) === 1;
  // slerp_unit: s = a + b, d = b − a, θ/2 = atan2(‖d‖, ‖s‖), φ = (2t − 1)·θ/2.
  const s0 = a0 + b0, s1 = a1 + b1, s2 = a2 + b2, s3 = a3 + b3;
  const d0 = b0 - a0, d1 = b1 - a1, d2 = b2 - a2, d3 = b3 - a3;
  const ss = s0 * s0 + s1 * s1 + s2 * s2 + s3 * s3, dd = d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3;
  if (!(normalSquare(ss) && normalSquare(dd))) return false;
  const ns = Math.sqrt(ss), nd = Math.sqrt(dd);
  const h = Math.atan2(nd, ns);
  if (!(h >= seriesCutoff)) return false;
  const phi = (2 * t - 1) * h;
  if (phi - phi !== 0) return false;
  // cos φ · s/‖s‖ + (sin φ/‖d‖) · d, normalized.
  const km = 1 / ns, kd = Math.sin(phi) / nd, cp = Math.cos(phi);
  return normalizedInto(cp * (km * s0) + kd * d0, cp * (km * s1) + kd * d1, cp * (km * s2) + kd * d2, cp * (km * s3) + kd * d3);
}

/** nlerp(a, b, t, which) of SL's operands into SL[0..3]; false where the core must compute it. */
export function nlerpInJS(which) {
  if (!unitEnds(which)) return false;
  const P = SL;
  const a0 = P[9], a1 = P[10], a2 = P[11], a3 = P[12], b0 = P[13], b1 = P[14], b2 = P[15], b3 = P[16], t = P[8];
  if (t === 0) return put4(0, a0, a1, a2, a3) === 1;
  if (t === 1) return put4(0, b0, b1, b2, b3) === 1;
  // â + b̃ = 0 exactly: nlerp's path through the perpendicular, the core's.
  if (a0 + b0 === 0 && a1 + b1 === 0 && a2 + b2 === 0 && a3 + b3 === 0) return false;
  // nlerp_unit: (1 − t)·â + t·b̃, or â/2 + t·((b̃ − â)/2) when extrapolating.
  if (Math.abs(t) <= 1) {
    const u = 1 - t;
    return normalizedInto(u * a0 + t * b0, u * a1 + t * b1, u * a2 + t * b2, u * a3 + t * b3);
  }
  return normalizedInto(0.5 * a0 + t * (0.5 * (b0 - a0)), 0.5 * a1 + t * (0.5 * (b1 - a1)), 0.5 * a2 + t * (0.5 * (b2 - a2)), 0.5 * a3 + t * (0.5 * (b3 - a3)));
}

/** normalized(q) into SL[0..3] when ‖q‖² is normal (q · (1/√‖q‖²)); false otherwise (the core's rare path, or the zero fallback). */
function normalizedInto(w, x, y, z) {
  const s2 = w * w + x * x + y * y + z * z;
  if (!normalSquare(s2)) return false;
  const k = 1 / Math.sqrt(s2);
  return put4(0, k * w, k * x, k * y, k * z) === 1;
}

/** SL[at .. at + 4) = w, x, y, z; returns 1. */
export function put4(at, w, x, y, z) {
  const P = SL;
  P[at] = w;
  P[at + 1] = x;
  P[at + 2] = y;
  P[at + 3] = z;
  return 1;
}
