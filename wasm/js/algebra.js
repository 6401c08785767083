// Construction, component order, and the algebra of the sheet's sections
// 3–4 (quatkit/algebra.hpp): sums, products, norms, conjugate, inverse,
// normalization, comparisons, canonical form.
import { isQuat, isQuatType, badQuat, recheck, num, vec, choice, tolerance, describe, checkOut } from './validate.js';

const orders = ['wxyz', 'xyzw'];

function fromArray(fn, order, a) {
  if (!Array.isArray(a) && !(ArrayBuffer.isView(a) && !(a instanceof DataView))) {
    throw new TypeError(`${fn}: \`array\` must be an array [${order.split('').join(', ')}], got ${describe(a)}`);
  }
  if (a.length !== 4) throw new RangeError(`${fn}: \`array\` must have 4 components, got ${a.length}`);
  for (let i = 0; i < 4; ++i) num(fn, `array[${i}]`, a[i]);
}

export function algebra({ raw, out, coreError, quatResult, pairScalar }) {
  const add = raw('add'), subtract = raw('subtract'), negate = raw('negate'), scale = raw('scale'), divide = raw('divide');
  const multiply = raw('multiply'), compose = raw('compose'), dot = raw('dot'), norm = raw('norm');
  const squaredNorm = raw('squared_norm'), conjugate = raw('conjugate'), inverse = raw('inverse');
  const normalize = raw('normalize'), isUnit = raw('is_unit'), approxEqual = raw('approx_equal');
  const sameRotation = raw('same_rotation'), canonical = raw('canonical');
  const V = new Float64Array(3);

  /** One-quaternion export that cannot fail (finite input, finite result), quaternion result. */
  const total = (fn, f) => (q, o) => {
    if (!isQuat(q)) badQuat(fn, 'q', q);
    f(q.w, q.x, q.y, q.z);
    return quatResult(fn, o);
  };
  /** Two-quaternion export with a quaternion result. */
  const pair = (fn, f) => (a, b, o) => {
    if (!isQuat(a)) badQuat(fn, 'a', a);
    if (!isQuat(b)) badQuat(fn, 'b', b);
    checkOut(fn, o);
    const status = f(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z);
    if (status !== 0) throw coreError(fn);
    return quatResult(fn, o);
  };
  /** One-quaternion export with a scalar result. */
  const measure = (fn, f) => (q) => {
    if (!isQuat(q)) badQuat(fn, 'q', q);
    const status = f(q.w, q.x, q.y, q.z);
    if (status !== 0) throw coreError(fn);
    return out()[0];
  };
  const scaled = (fn, f, nonZero) => (q, k) => {
    if (!isQuat(q)) badQuat(fn, 'q', q);
    num(fn, 'k', k);
    if (nonZero && k === 0) throw new RangeError(`${fn}: \`k\` must be non-zero`);
    const status = f(q.w, q.x, q.y, q.z, k);
    if (status !== 0) throw coreError(fn);
    return quatResult(fn);
  };
  const compare = (fn, f) => (a, b, tol) => {
    if (!isQuat(a)) badQuat(fn, 'a', a);
    if (!isQuat(b)) badQuat(fn, 'b', b);
    return f(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z, tolerance(fn, 'tol', tol, false)) !== 0;
  };

  return {
    identity: () => ({ w: 1, x: 0, y: 0, z: 0 }),
    fromWXYZ(a) {
      fromArray('fromWXYZ', 'wxyz', a);
      return { w: a[0], x: a[1], y: a[2], z: a[3] };
    },
    fromXYZW(a) {
      fromArray('fromXYZW', 'xyzw', a);
      return { w: a[3], x: a[0], y: a[1], z: a[2] };
    },
    fromScalarVector(s, v) {
      num('fromScalarVector', 's', s);
      vec('fromScalarVector', 'v', v, V, 0);
      return { w: s, x: V[0], y: V[1], z: V[2] };
    },
    toArray(q, order) {
      if (!isQuat(q)) badQuat('toArray', 'q', q);
      return choice('toArray', 'order', order, orders, 0) === 0 ? [q.w, q.x, q.y, q.z] : [q.x, q.y, q.z, q.w];
    },

    add: pair('add', add),
    subtract: pair('subtract', subtract),
    negate: total('negate', negate),
    scale: scaled('scale', scale, false),
    divide: scaled('divide', divide, true),
    multiply(a, b, o) {
      if (!isQuatType(a)) badQuat('multiply', 'a', a);
      if (!isQuatType(b)) badQuat('multiply', 'b', b);
      checkOut('multiply', o);
      const status = multiply(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z);
      if (status !== 0) {
        recheck('multiply', 'a', a, 'b', b);
        throw coreError('multiply');
      }
      return quatResult('multiply', o);
    },
    compose(second, first, o) {
      if (!isQuat(second)) badQuat('compose', 'second', second);
      if (!isQuat(first)) badQuat('compose', 'first', first);
      checkOut('compose', o);
      const status = compose(second.w, second.x, second.y, second.z, first.w, first.x, first.y, first.z);
      if (status !== 0) throw coreError('compose');
      return quatResult('compose', o);
    },
    dot: pairScalar('dot', dot),
    norm: measure('norm', norm),
    squaredNorm: measure('squaredNorm', squaredNorm),
    conjugate(q, o) {
      if (!isQuatType(q)) badQuat('conjugate', 'q', q);
      if (conjugate(q.w, q.x, q.y, q.z) !== 0) recheck('conjugate', 'q', q);
      return quatResult('conjugate', o);
    },
    inverse(q, o) {
      if (!isQuat(q)) badQuat('inverse', 'q', q);
      checkOut('inverse', o);
      const status = inverse(q.w, q.x, q.y, q.z);
      if (status !== 0) throw coreError('inverse');
      return quatResult('inverse', o);
    },
    normalize(q, o) {
      if (!isQuatType(q)) badQuat('normalize', 'q', q);
      checkOut('normalize', o);
      const status = normalize(q.w, q.x, q.y, q.z);
      if (status !== 0) {
        recheck('normalize', 'q', q);
        throw coreError('normalize');
      }
      return quatResult('normalize', o);
    },
    isUnit(q, tol) {
      if (!isQuat(q)) badQuat('isUnit', 'q', q);
      return isUnit(q.w, q.x, q.y, q.z, tolerance('isUnit', 'tol', tol, true)) !== 0;
    },
    approxEqual: compare('approxEqual', approxEqual),
    sameRotation: compare('sameRotation', sameRotation),
    canonical: total('canonical', canonical),
  };
}
