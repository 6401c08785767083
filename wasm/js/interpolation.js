// Interpolation (quatkit/slerp.hpp, squad.hpp) and the exponential,
// logarithm and real power (exp_log.hpp).
import { R, readQuat, badQuat, finite4, finite8, num, choice, integer, arrayLength, checkOut } from './validate.js';
import { isNormalSquare } from './algebra.js';
import { sin, cos, atan2, hypot, TRIG_LIMIT } from './musl_math.js';

const arcs = ['shortest', 'longest', 'as_given'];
/** The error for `a`, `b` (read as aw … bz) when one of them is not a quaternion of finite numbers. */
function badPair(fn, a, b, aw, ax, ay, az, bw, bx, by, bz) {
  if (!finite4(aw, ax, ay, az)) badQuat(fn, 'a', a, aw, ax, ay, az);
  badQuat(fn, 'b', b, bw, bx, by, bz);
}

/** exp_log.hpp's sinc for |x| < TRIG_LIMIT: the series below 2^−13, sin(x)/x above. */
const sinc = (x) => {
  if (Math.abs(x) < 1 / 8192) {
    const x2 = x * x;
    return 1 - (x2 / 6) * (1 - x2 / 20);
  }
  return sin(x) / x;
};
const S = new Float64Array(4); // slerpInJs's result
/**
 * try_slerp of finite a, b, t (slerp.hpp) on its common path, the core's
 * operations in the same order, into S; false where the core must compute:
 * a zero input (the error), an input or an end sum whose ‖·‖² is not a normal
 * number (the rescaled norms), |(t − ½)θ| ≥ TRIG_LIMIT.
 */
function slerpInJs(aw, ax, ay, az, bw, bx, by, bz, t, which) {
  let s2 = aw * aw + ax * ax + ay * ay + az * az;
  if (!isNormalSquare(s2)) return false;
  let k = 1 / Math.sqrt(s2);
  const nw = k * aw, nx = k * ax, ny = k * ay, nz = k * az;
  s2 = bw * bw + bx * bx + by * by + bz * bz;
  if (!isNormalSquare(s2)) return false;
  k = 1 / Math.sqrt(s2);
  let mw = k * bw, mx = k * bx, my = k * by, mz = k * bz;
  const d = nw * mw + nx * mx + ny * my + nz * mz;
  if ((which === 0 && d < 0) || (which === 1 && d > 0)) {
    mw = -mw;
    mx = -mx;
    my = -my;
    mz = -mz;
  }
  if (t === 0 || t === 1) {
    S[0] = t === 0 ? nw : mw;
    S[1] = t === 0 ? nx : mx;
    S[2] = t === 0 ? ny : my;
    S[3] = t === 0 ? nz : mz;
    return true;
  }
  // slerp_unit: s = a + b, d = b − a, θ/2 = atan2(‖d‖, ‖s‖), about the midpoint s/‖s‖.
  const sw = nw + mw, sx = nx + mx, sy = ny + my, sz = nz + mz, dw = mw - nw, dx = mx - nx, dy = my - ny, dz = mz - nz;
  const ss = sw * sw + sx * sx + sy * sy + sz * sz, dd = dw * dw + dx * dx + dy * dy + dz * dz;
  // ‖d‖ = 0 for a = b exactly: norm's rare path gives 0 too; a tiny non-zero d takes the core's rescaled norm.
  if (!isNormalSquare(ss) || !(isNormalSquare(dd) || (dw === 0 && dx === 0 && dy === 0 && dz === 0))) return false;
  const ns = Math.sqrt(ss), nd = Math.sqrt(dd);
  const h = atan2(nd, ns), tc = 2 * t - 1, phi = tc * h;
  if (!(Math.abs(phi) < TRIG_LIMIT)) return false;
  k = 1 / ns;
  const kd = h >= 1 / 8192 ? sin(phi) / nd : (tc * sinc(phi)) / (hypot(ns, nd) * sinc(h));
  const c = cos(phi);
  const qw = c * (k * sw) + kd * dw, qx = c * (k * sx) + kd * dx, qy = c * (k * sy) + kd * dy, qz = c * (k * sz) + kd * dz;
  s2 = qw * qw + qx * qx + qy * qy + qz * qz;
  if (!isNormalSquare(s2)) return false;
  k = 1 / Math.sqrt(s2);
  S[0] = k * qw;
  S[1] = k * qx;
  S[2] = k * qy;
  S[3] = k * qz;
  return true;
}

export function interpolation({ module, raw, coreError, quatResult, quatOf }, staging) {
  const slerp = raw('slerp'), nlerp = raw('nlerp'), squad = raw('squad'), squadControlPoint = raw('squad_control_point');
  const squadKeys = raw('squad_keys'), makeSignConsistent = raw('make_sign_consistent');
  const exp = raw('exp'), log = raw('log'), pow = raw('pow');

  // slerp(a, b, t, arc?, out?) — or slerp(a, b, t, out).
  // A hot path: the components read into locals, checked by finite8 (see validate.js).
  // `inJs`: the common path in JS (slerpInJs), where there is one.
  const interpolator = (fn, f, inJs) => (a, b, t, arc, o) => {
    if (typeof a !== 'object' || a === null) badQuat(fn, 'a', a);
    const aw = a.w, ax = a.x, ay = a.y, az = a.z;
    if (typeof b !== 'object' || b === null) badQuat(fn, 'b', b);
    const bw = b.w, bx = b.x, by = b.y, bz = b.z;
    if (!finite8(aw, ax, ay, az, bw, bx, by, bz)) badPair(fn, a, b, aw, ax, ay, az, bw, bx, by, bz);
    if (typeof t !== 'number' || t - t !== 0) num(fn, 't', t);
    let which = 0;
    if (arc !== undefined) {
      if (typeof arc === 'object' && arc !== null && o === undefined) o = arc;
      else which = choice(fn, 'arc', arc, arcs, 0);
    }
    checkOut(fn, o);
    if (inJs !== undefined && inJs(aw, ax, ay, az, bw, bx, by, bz, t, which)) return quatOf(fn, o, S[0], S[1], S[2], S[3]);
    if (f(aw, ax, ay, az, bw, bx, by, bz, t, which) !== 0) throw coreError(fn);
    return quatResult(fn, o);
  };
  const unary = (fn, f) => (q) => {
    readQuat(fn, 'q', q);
    if (f(R[0], R[1], R[2], R[3]) !== 0) throw coreError(fn);
    return quatResult(fn);
  };
  /** Reads the quaternions `qs` (named `names`), each once, in order, into an array of this call's own. */
  const readQuats = (fn, names, qs) => {
    const k = new Float64Array(4 * qs.length); // not a shared scratch: a later argument's getter may call quatkit
    for (let i = 0; i < qs.length; ++i) readQuat(fn, names[i], qs[i], k, 4 * i);
    return k;
  };

  return {
    slerp: interpolator('slerp', slerp, slerpInJs),
    nlerp: interpolator('nlerp', nlerp),
    squad(q1, q2, s1, s2, t) {
      const k = readQuats('squad', ['q1', 'q2', 's1', 's2'], [q1, q2, s1, s2]);
      num('squad', 't', t);
      const status = squad(k[0], k[1], k[2], k[3], k[4], k[5], k[6], k[7], k[8], k[9], k[10], k[11], k[12], k[13], k[14], k[15], t);
      if (status !== 0) throw coreError('squad');
      return quatResult('squad');
    },
    squadControlPoint(prev, q, next) {
      const k = readQuats('squadControlPoint', ['prev', 'q', 'next'], [prev, q, next]);
      const status = squadControlPoint(k[0], k[1], k[2], k[3], k[4], k[5], k[6], k[7], k[8], k[9], k[10], k[11]);
      if (status !== 0) throw coreError('squadControlPoint');
      return quatResult('squadControlPoint');
    },
    squadKeys(keys, i, t) {
      const n = arrayLength('squadKeys', 'keys', keys);
      // With fewer than 2 keys the core says why (no keys, or no segment).
      if (n > 1) integer('squadKeys', 'i', i, 0, n - 2);
      num('squadKeys', 't', t);
      const status = staging.withQuats('squadKeys', 'keys', keys, n, (p) => squadKeys(p, n, n > 1 ? i : 0, t));
      if (status !== 0) throw coreError('squadKeys');
      return quatResult('squadKeys');
    },
    makeSignConsistent(keys) {
      const n = arrayLength('makeSignConsistent', 'keys', keys);
      return staging.withQuats('makeSignConsistent', 'keys', keys, n, (p) => {
        makeSignConsistent(p, n);
        const h = module.HEAPF64;
        const result = new Array(n);
        for (let k = 0, at = p >> 3; k < n; ++k, at += 4) result[k] = { w: h[at], x: h[at + 1], y: h[at + 2], z: h[at + 3] };
        return result;
      });
    },
    exp: unary('exp', exp),
    log: unary('log', log),
    pow(q, t) {
      readQuat('pow', 'q', q);
      const w = R[0], x = R[1], y = R[2], z = R[3];
      if (pow(w, x, y, z, num('pow', 't', t)) !== 0) throw coreError('pow');
      return quatResult('pow');
    },
  };
}
