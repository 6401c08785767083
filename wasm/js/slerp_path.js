// slerp's common path in JS: quatkit/slerp.hpp's slerp (normalized ends, the
// arc chosen, then slerp_unit's midpoint formula) transcribed operation for
// operation — the wasm rounds each double operation as JS does and does not
// contract into FMA, and its atan2, sin and cos are the engine's Math
// (wasm/src/js_math.c), so the bits are the core's.  Whatever the
// transcription does not cover is left to the core: a sum of squares out of
// the normal range (zero, tiny, huge ends; (nearly) antipodal or equal
// ends after the arc choice), half-angles below the series cutoff (slerp_unit's
// sinc branch), |t|·θ overflowing.  Proven equal on 10⁶ inputs by
// tests/wasm/js_path_identity.test.js.

/** The operands a (0–3, w x y z), b (4–7) and t (8) in; the result (0–3) out. */
export const SL = new Float64Array(9);

/** std::isnormal(s2) for a sum of squares s2 (≥ 0 or NaN). */
const normalSquare = (s2) => s2 >= 2.2250738585072014e-308 && s2 < Infinity; // 2^−1022
/** exp_log_series_cutoff<double>(): 1/2^⌊53/4⌋. */
const seriesCutoff = 1.220703125e-4; // 2^−13

/** slerp(a, b, t, which) of SL's operands into SL[0..3]; false (SL unchanged) where the core must compute it. */
export function slerpInJS(which) {
  const P = SL;
  const aw = P[0], ax = P[1], ay = P[2], az = P[3], bw = P[4], bx = P[5], by = P[6], bz = P[7], t = P[8];
  // normalized(a), normalized(b): q · (1/√‖q‖²).
  const sa = aw * aw + ax * ax + ay * ay + az * az, sb = bw * bw + bx * bx + by * by + bz * bz;
  if (!(normalSquare(sa) && normalSquare(sb))) return false;
  const ka = 1 / Math.sqrt(sa);
  const kb = 1 / Math.sqrt(sb);
  const a0 = ka * aw, a1 = ka * ax, a2 = ka * ay, a3 = ka * az;
  let b0 = kb * bw, b1 = kb * bx, b2 = kb * by, b3 = kb * bz;
  // slerp_choose_arc: −b̂ for shortest (0) when â·b̂ < 0, for longest (1) when > 0.
  const c = a0 * b0 + a1 * b1 + a2 * b2 + a3 * b3;
  if ((which === 0 && c < 0) || (which === 1 && c > 0)) {
    b0 = -b0;
    b1 = -b1;
    b2 = -b2;
    b3 = -b3;
  }
  if (t === 0) return store(a0, a1, a2, a3);
  if (t === 1) return store(b0, b1, b2, b3);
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
  const q0 = cp * (km * s0) + kd * d0, q1 = cp * (km * s1) + kd * d1, q2 = cp * (km * s2) + kd * d2, q3 = cp * (km * s3) + kd * d3;
  const sq = q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3;
  if (!normalSquare(sq)) return false;
  const kq = 1 / Math.sqrt(sq);
  return store(kq * q0, kq * q1, kq * q2, kq * q3);
}

function store(w, x, y, z) {
  SL[0] = w;
  SL[1] = x;
  SL[2] = y;
  SL[3] = z;
  return true;
}
