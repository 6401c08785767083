// Interpolation (quatkit/slerp.hpp, squad.hpp) and the exponential,
// logarithm and real power (exp_log.hpp).
import { R, readQuat, badQuat, badPair, finite8, num, choice, integer, arrayLength, checkOut } from './validate.js';
import { slerpInJS, nlerpInJS, SL } from './slerp_path.js';

const arcs = ['shortest', 'longest', 'as_given'];

export function interpolation({ module, raw, coreError, quatResult, quatOf }, staging) {
  const slerp = raw('slerp'), nlerp = raw('nlerp'), squad = raw('squad'), squadControlPoint = raw('squad_control_point');
  const squadKeys = raw('squad_keys'), makeSignConsistent = raw('make_sign_consistent');
  const exp = raw('exp'), log = raw('log'), pow = raw('pow');

  /** slerp or nlerp (`f`, named `fn`) by the core, of the operands in SL: its rare paths (see slerp_path.js) and its errors. */
  function inCore(fn, f, o, which) {
    const P = SL, aw = P[0], ax = P[1], ay = P[2], az = P[3], bw = P[4], bx = P[5], by = P[6], bz = P[7], t = P[8];
    checkOut(fn, o); // (its getters may call quatkit, which reuses SL)
    if (f(aw, ax, ay, az, bw, bx, by, bz, t, which) !== 0) throw coreError(fn);
    return quatResult(fn, o);
  }
  // slerp(a, b, t, arc?, out?) — or slerp(a, b, t, out) — and nlerp the same (`f` the export, `inJS` the
  // JS path).  Hot paths: the components read into locals, checked by finite8 (see validate.js), then
  // the core's formula in JS on them (slerp_path.js, through SL), the rare paths in the core.
  const interpolator = (fn, f, inJS) => (a, b, t, arc, o) => {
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
    const P = SL;
    P[0] = aw;
    P[1] = ax;
    P[2] = ay;
    P[3] = az;
    P[4] = bw;
    P[5] = bx;
    P[6] = by;
    P[7] = bz;
    P[8] = t;
    return inJS(which) ? quatOf(fn, o, P[0], P[1], P[2], P[3]) : inCore(fn, f, o, which);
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
    slerp: interpolator('slerp', slerp, slerpInJS),
    nlerp: interpolator('nlerp', nlerp, nlerpInJS),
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
