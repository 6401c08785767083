// Construction, component order, and the algebra of the sheet's sections
// 3–4 (quatkit/algebra.hpp): sums, products, norms, conjugate, inverse,
// normalization, comparisons, canonical form.
import { R, readQuat, badQuat, badPair, finite4, finite8, numbers4, isObject, readVec, readNumbers, num, choice, tolerance, checkOut } from './validate.js';

const orders = ['wxyz', 'xyzw'];

/** Reads an array of 4 components in `order` into R[0..3]. */
const fromArray = (fn, order, a) => readNumbers(fn, 'array', a, 4, R, `an array [${order.split('').join(', ')}]`, 'components');

/** std::isnormal(s2) for a sum of squares s2 (≥ 0 or NaN): the common path of norm, normalized. */
const isNormalSquare = (s2) => s2 >= 2 ** -1022 && s2 < Infinity;

export function algebra({ raw, out, coreError, quatResult, quatOf }) {
  const add = raw('add'), subtract = raw('subtract'), negate = raw('negate'), scale = raw('scale'), divide = raw('divide');
  const multiply = raw('multiply'), compose = raw('compose'), dot = raw('dot'), norm = raw('norm');
  const squaredNorm = raw('squared_norm'), inverse = raw('inverse');
  const normalize = raw('normalize'), isUnit = raw('is_unit'), approxEqual = raw('approx_equal');
  const sameRotation = raw('same_rotation'), canonical = raw('canonical');

  /** multiply whose product is not finite: a NaN or infinite component (named; it reaches the product), or an overflow (the core's error). */
  function multiplyInCore(a, b, o, aw, ax, ay, az, bw, bx, by, bz) {
    if (!finite8(aw, ax, ay, az, bw, bx, by, bz)) badPair('multiply', a, b, aw, ax, ay, az, bw, bx, by, bz);
    checkOut('multiply', o);
    if (multiply(aw, ax, ay, az, bw, bx, by, bz) !== 0) throw coreError('multiply');
    return quatResult('multiply', o);
  }
  /** dot whose sum is not finite: a NaN or infinite component (named), or an overflow (the core's error). */
  function dotInCore(a, b, aw, ax, ay, az, bw, bx, by, bz) {
    if (!finite8(aw, ax, ay, az, bw, bx, by, bz)) badPair('dot', a, b, aw, ax, ay, az, bw, bx, by, bz);
    if (dot(aw, ax, ay, az, bw, bx, by, bz) !== 0) throw coreError('dot');
    return out()[0];
  }
  /**
   * inverse or normalize of a q whose sum of squares s2 is out of the JS
   * path's range: a NaN or infinite component (named; it makes s2 NaN or
   * infinite), or a tiny, huge or zero q (the core's rescaling, or its error).
   */
  function unitInCore(fn, f, q, o, w, x, y, z) {
    if (!finite4(w, x, y, z)) badQuat(fn, 'q', q, w, x, y, z);
    checkOut(fn, o);
    if (f(w, x, y, z) !== 0) throw coreError(fn);
    return quatResult(fn, o);
  }
  /**
   * One-quaternion export with a quaternion result, written into `o` when
   * given; `total`: the export cannot fail and returns no status.
   */
  const unary = (fn, f, total = false) => (q, o) => {
    readQuat(fn, 'q', q);
    const w = R[0], x = R[1], y = R[2], z = R[3];
    checkOut(fn, o);
    if (f(w, x, y, z) !== 0 && !total) throw coreError(fn);
    return quatResult(fn, o);
  };
  /** Two-quaternion export with a quaternion result, written into `o` when given. */
  const pair = (fn, f, first = 'a', second = 'b') => (a, b, o) => {
    readQuat(fn, first, a);
    const aw = R[0], ax = R[1], ay = R[2], az = R[3];
    readQuat(fn, second, b);
    const bw = R[0], bx = R[1], by = R[2], bz = R[3];
    checkOut(fn, o);
    if (f(aw, ax, ay, az, bw, bx, by, bz) !== 0) throw coreError(fn);
    return quatResult(fn, o);
  };
  /** One-quaternion export with a scalar result. */
  const measure = (fn, f) => (q) => {
    readQuat(fn, 'q', q);
    if (f(R[0], R[1], R[2], R[3]) !== 0) throw coreError(fn);
    return out()[0];
  };
  const scaled = (fn, f, nonZero) => (q, k) => {
    readQuat(fn, 'q', q);
    const w = R[0], x = R[1], y = R[2], z = R[3];
    num(fn, 'k', k);
    if (nonZero && k === 0) throw new RangeError(`${fn}: \`k\` must be non-zero`);
    if (f(w, x, y, z, k) !== 0) throw coreError(fn);
    return quatResult(fn);
  };
  const compare = (fn, f) => (a, b, tol) => {
    readQuat(fn, 'a', a);
    const aw = R[0], ax = R[1], ay = R[2], az = R[3];
    readQuat(fn, 'b', b);
    const bw = R[0], bx = R[1], by = R[2], bz = R[3];
    return f(aw, ax, ay, az, bw, bx, by, bz, tolerance(fn, 'tol', tol, false)) !== 0;
  };

  return {
    identity: () => ({ w: 1, x: 0, y: 0, z: 0 }),
    fromWXYZ(a) {
      fromArray('fromWXYZ', 'wxyz', a);
      return { w: R[0], x: R[1], y: R[2], z: R[3] };
    },
    fromXYZW(a) {
      fromArray('fromXYZW', 'xyzw', a);
      return { w: R[3], x: R[0], y: R[1], z: R[2] };
    },
    fromScalarVector(s, v) {
      num('fromScalarVector', 's', s);
      readVec('fromScalarVector', 'v', v);
      return { w: s, x: R[0], y: R[1], z: R[2] };
    },
    toArray(q, order) {
      readQuat('toArray', 'q', q);
      const w = R[0], x = R[1], y = R[2], z = R[3];
      return choice('toArray', 'order', order, orders, 0) === 0 ? [w, x, y, z] : [x, y, z, w];
    },

    add: pair('add', add),
    subtract: pair('subtract', subtract),
    negate: unary('negate', negate, true),
    scale: scaled('scale', scale, false),
    divide: scaled('divide', divide, true),
    // The hot paths (bench/): their own functions, so each call site in them sees one wasm function,
    // and their own locals.  multiply, dot, inverse and normalize check types in place (numbers4) and take
    // finiteness from their result, which every NaN or ±∞ component reaches; the way to the core
    // (multiplyInCore, dotInCore, unitInCore) names the argument.  conjugate computes nothing: finite4.
    multiply(a, b, o) {
      if (typeof a !== 'object' || a === null) badQuat('multiply', 'a', a);
      const aw = a.w, ax = a.x, ay = a.y, az = a.z;
      if (!numbers4(aw, ax, ay, az)) badQuat('multiply', 'a', a, aw, ax, ay, az);
      if (typeof b !== 'object' || b === null) badQuat('multiply', 'b', b);
      const bw = b.w, bx = b.x, by = b.y, bz = b.z;
      if (!numbers4(bw, bx, by, bz)) badQuat('multiply', 'b', b, bw, bx, by, bz);
      // The core's Hamilton product (algebra.hpp), the same operations in the same order.
      const w = aw * bw - ax * bx - ay * by - az * bz, x = aw * bx + ax * bw + ay * bz - az * by;
      const y = aw * by - ax * bz + ay * bw + az * bx, z = aw * bz + ax * by - ay * bx + az * bw;
      if (w - w + (x - x) + (y - y) + (z - z) === 0) return quatOf('multiply', o, w, x, y, z);
      return multiplyInCore(a, b, o, aw, ax, ay, az, bw, bx, by, bz);
    },
    compose: pair('compose', compose, 'second', 'first'),
    dot(a, b) {
      if (typeof a !== 'object' || a === null) badQuat('dot', 'a', a);
      const aw = a.w, ax = a.x, ay = a.y, az = a.z;
      if (!numbers4(aw, ax, ay, az)) badQuat('dot', 'a', a, aw, ax, ay, az);
      if (typeof b !== 'object' || b === null) badPair('dot', a, b, aw, ax, ay, az);
      const bw = b.w, bx = b.x, by = b.y, bz = b.z;
      if (!numbers4(bw, bx, by, bz)) badPair('dot', a, b, aw, ax, ay, az, bw, bx, by, bz);
      const d = aw * bw + ax * bx + ay * by + az * bz;
      // A NaN or infinite component makes d NaN or infinite (∞ · 0 is NaN): d finite, the operands were.
      if (d - d === 0) return d;
      return dotInCore(a, b, aw, ax, ay, az, bw, bx, by, bz);
    },
    norm: measure('norm', norm),
    squaredNorm: measure('squaredNorm', squaredNorm),
    conjugate(q, o) {
      if (typeof q !== 'object' || q === null) badQuat('conjugate', 'q', q);
      const w = q.w, x = q.x, y = q.y, z = q.z;
      if (!finite4(w, x, y, z)) badQuat('conjugate', 'q', q, w, x, y, z);
      return quatOf('conjugate', o, w, -x, -y, -z);
    },
    inverse(q, o) {
      if (typeof q !== 'object' || q === null) badQuat('inverse', 'q', q);
      const w = q.w, x = q.x, y = q.y, z = q.z;
      if (!numbers4(w, x, y, z)) badQuat('inverse', 'q', q, w, x, y, z);
      const s2 = w * w + x * x + y * y + z * z;
      // detail::square_sum_in_range: conjugate(q) · (1/s2); tiny, huge, zero or non-finite q go to unitInCore.
      if (s2 >= 2 ** -1020 && s2 <= 2 ** 1020) {
        const k = 1 / s2;
        return quatOf('inverse', o, w * k, -x * k, -y * k, -z * k);
      }
      return unitInCore('inverse', inverse, q, o, w, x, y, z);
    },
    normalize(q, o) {
      if (typeof q !== 'object' || q === null) badQuat('normalize', 'q', q);
      const w = q.w, x = q.x, y = q.y, z = q.z;
      if (!numbers4(w, x, y, z)) badQuat('normalize', 'q', q, w, x, y, z);
      const s2 = w * w + x * x + y * y + z * z;
      if (isNormalSquare(s2)) {
        // try_normalized's common path: q · (1/√s2); the rest (rescaling, zero, non-finite) is unitInCore's.
        const k = 1 / Math.sqrt(s2);
        return quatOf('normalize', o, k * w, k * x, k * y, k * z);
      }
      return unitInCore('normalize', normalize, q, o, w, x, y, z);
    },
    isUnit(q, tol) {
      readQuat('isUnit', 'q', q);
      const w = R[0], x = R[1], y = R[2], z = R[3];
      return isUnit(w, x, y, z, tolerance('isUnit', 'tol', tol, true)) !== 0;
    },
    approxEqual: compare('approxEqual', approxEqual),
    sameRotation: compare('sameRotation', sameRotation),
    canonical: unary('canonical', canonical, true),
  };
}
