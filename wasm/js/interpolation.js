// Interpolation (quatkit/slerp.hpp, squad.hpp) and the exponential,
// logarithm and real power (exp_log.hpp).
import { isQuat, isQuatType, badQuat, recheck, num, choice, integer, list } from './validate.js';

const arcs = ['shortest', 'longest', 'as_given'];

export function interpolation({ module, raw, coreError, quatResult }, staging) {
  const slerp = raw('slerp'), nlerp = raw('nlerp'), squad = raw('squad'), squadControlPoint = raw('squad_control_point');
  const squadKeys = raw('squad_keys'), makeSignConsistent = raw('make_sign_consistent');
  const exp = raw('exp'), log = raw('log'), pow = raw('pow');

  // slerp(a, b, t, arc?, out?) — or slerp(a, b, t, out).
  const interpolator = (fn, f) => (a, b, t, arc, o) => {
    if (!isQuatType(a)) badQuat(fn, 'a', a);
    if (!isQuatType(b)) badQuat(fn, 'b', b);
    if (typeof t !== 'number' || t - t !== 0) num(fn, 't', t);
    let which = 0;
    if (arc !== undefined) {
      if (typeof arc === 'object' && arc !== null && o === undefined) o = arc;
      else which = choice(fn, 'arc', arc, arcs, 0);
    }
    const status = f(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z, t, which);
    if (status !== 0) {
      recheck(fn, 'a', a, 'b', b);
      throw coreError(fn);
    }
    return quatResult(fn, o);
  };
  const unary = (fn, f) => (q) => {
    if (!isQuat(q)) badQuat(fn, 'q', q);
    const status = f(q.w, q.x, q.y, q.z);
    if (status !== 0) throw coreError(fn);
    return quatResult(fn);
  };

  return {
    slerp: interpolator('slerp', slerp),
    nlerp: interpolator('nlerp', nlerp),
    squad(q1, q2, s1, s2, t) {
      if (!isQuat(q1)) badQuat('squad', 'q1', q1);
      if (!isQuat(q2)) badQuat('squad', 'q2', q2);
      if (!isQuat(s1)) badQuat('squad', 's1', s1);
      if (!isQuat(s2)) badQuat('squad', 's2', s2);
      num('squad', 't', t);
      const status = squad(q1.w, q1.x, q1.y, q1.z, q2.w, q2.x, q2.y, q2.z, s1.w, s1.x, s1.y, s1.z, s2.w, s2.x, s2.y, s2.z, t);
      if (status !== 0) throw coreError('squad');
      return quatResult('squad');
    },
    squadControlPoint(prev, q, next) {
      if (!isQuat(prev)) badQuat('squadControlPoint', 'prev', prev);
      if (!isQuat(q)) badQuat('squadControlPoint', 'q', q);
      if (!isQuat(next)) badQuat('squadControlPoint', 'next', next);
      const status = squadControlPoint(prev.w, prev.x, prev.y, prev.z, q.w, q.x, q.y, q.z, next.w, next.x, next.y, next.z);
      if (status !== 0) throw coreError('squadControlPoint');
      return quatResult('squadControlPoint');
    },
    squadKeys(keys, i, t) {
      list('squadKeys', 'keys', keys);
      if (keys.length > 0) integer('squadKeys', 'i', i, 0, keys.length - 2);
      num('squadKeys', 't', t);
      staging.begin();
      staging.quats('squadKeys', 'keys', keys);
      const p = staging.commit();
      const status = squadKeys(p, keys.length, keys.length > 0 ? i : 0, t);
      staging.done();
      if (status !== 0) throw coreError('squadKeys');
      return quatResult('squadKeys');
    },
    makeSignConsistent(keys) {
      list('makeSignConsistent', 'keys', keys);
      staging.begin();
      staging.quats('makeSignConsistent', 'keys', keys);
      const p = staging.commit();
      makeSignConsistent(p, keys.length);
      const h = module.HEAPF64;
      const result = new Array(keys.length);
      for (let k = 0, at = p >> 3; k < keys.length; ++k, at += 4) result[k] = { w: h[at], x: h[at + 1], y: h[at + 2], z: h[at + 3] };
      staging.done();
      return result;
    },
    exp: unary('exp', exp),
    log: unary('log', log),
    pow(q, t) {
      if (!isQuat(q)) badQuat('pow', 'q', q);
      const status = pow(q.w, q.x, q.y, q.z, num('pow', 't', t));
      if (status !== 0) throw coreError('pow');
      return quatResult('pow');
    },
  };
}
