// Every export under hostile arguments: a seeded random sweep.  Each call
// replaces one or two arguments of a valid call with values from a pool of
// wrong types, null, undefined, strings, NaN, ±Infinity, −0, huge and tiny
// numbers, arrays of the wrong length, typed arrays of the wrong kind,
// detached buffers, views of wasm memory no HeapArray owns, and objects
// whose getters throw.  A model of each parameter (below) says whether the
// value is acceptable; then
//   - acceptable: the call returns the same as with the plain equivalent
//     (a typed array as an array, a getter as a data property, …) — or both
//     throw the same QuatkitError — and a returned number is finite;
//   - not acceptable: a TypeError or RangeError whose message starts with
//     the function's name and names the argument;
//   - a getter that throws: its own error comes through, or one of the above;
// and after every call a known-good computation (scalar, text, staging,
// batch) still gives its answer: the instance never aborts.  A second test
// makes 1,000,000 hostile calls on a fresh instance and checks the wasm heap
// does not grow.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import createQuatkitDefault, { createQuatkit, QuatkitError, simdSupported } from 'quatkit';
import { createRigid } from 'quatkit/rigid';
import { createMotion } from 'quatkit/motion';
import { createRng } from './support/rng.js';
import { validArgs } from './support/valid_calls.js';

class GetterError extends Error {}

// ---- the pool of hostile values (each made fresh: detached buffers, getters) ----
function detachedF64(n) {
  const a = new Float64Array(n);
  structuredClone(a.buffer, { transfer: [a.buffer] });
  return a;
}
const throwing = (props, base = {}) => {
  const o = { ...base };
  for (const p of props) Object.defineProperty(o, p, { get() { throw new GetterError(`getter ${p}`); }, enumerable: true });
  return o;
};
const throwingIndex = (values, index) => {
  const a = [...values];
  Object.defineProperty(a, index, { get() { throw new GetterError(`getter [${index}]`); } });
  return a;
};
class GetterQuat {
  #c;
  constructor(w, x, y, z) { this.#c = [w, x, y, z]; }
  get w() { return this.#c[0]; }
  get x() { return this.#c[1]; }
  get y() { return this.#c[2]; }
  get z() { return this.#c[3]; }
}
const big = Number.MAX_VALUE, tiny = Number.MIN_VALUE;

/** Values any parameter may be handed; [make, isGetter]. */
function hostilePool(qk, heap) {
  const v = (make) => [make, false];
  const g = (make) => [make, true];
  return [
    v(() => undefined), v(() => null), v(() => true), v(() => false), v(() => ''), v(() => '   '), v(() => 'abc'),
    v(() => '1'), v(() => '∞ñ😀'), v(() => 'x'.repeat(5000)), v(() => 'wxyz'), v(() => 'xyzw'), v(() => 'shortest'),
    v(() => 'xyz'), v(() => 'ZYX'), v(() => 'body'), v(() => 'sheet'), v(() => '+z'),
    v(() => NaN), v(() => Infinity), v(() => -Infinity), v(() => 0), v(() => -0), v(() => 1), v(() => 0.5), v(() => -1),
    v(() => 3), v(() => 17), v(() => 1.5), v(() => big), v(() => -big), v(() => tiny), v(() => -tiny), v(() => 2.2250738585072014e-308),
    v(() => 1e300), v(() => 2 ** 53), v(() => 2 ** 29 + 1), v(() => 2 ** 32),
    v(() => Symbol('s')), v(() => 10n), v(() => () => 0.5), v(() => () => 'x'), v(() => () => { throw new GetterError('next'); }),
    v(() => []), v(() => [1, 2]), v(() => [1, 2, 3]), v(() => [1, 0, 0, 0]), v(() => [0.5, 0.5, 0.5, 0.5]), v(() => [1, NaN, 3]),
    v(() => ['1', '2', '3']), v(() => [1, 2, 3, 4, 5]), v(() => new Array(3)), v(() => [1e308, -1e308, 1e308]),
    v(() => Array.from({ length: 9 }, (_, i) => (i % 4 === 0 ? 1 : 0))), v(() => Array.from({ length: 16 }, (_, i) => (i % 5 === 0 ? 1 : 0))),
    v(() => new Array(9).fill(-0)), v(() => new Array(9).fill(big)), v(() => Float64Array.of(0, 1, 0, -1, 0, 0, 0, 0, 1)),
    v(() => Float32Array.of(1, 0, 0, 0, 0, -1, 0, 1, 0)), v(() => Int16Array.of(2, 0, 0, 0, 2, 0, 0, 0, 2)), v(() => new Float64Array(16).fill(tiny)),
    v(() => Float64Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, -5, big, 1)), v(() => [1, 0, 0, 0, 1, 0, 0, 0, NaN]),
    v(() => Float64Array.of(1, 2, 3)), v(() => Float32Array.of(1, 0, 0, 0)), v(() => Float64Array.of(0.5, -0.5, 0.5, -0.5)),
    v(() => new Float64Array(0)), v(() => new Float64Array(5)), v(() => Float64Array.of(1, 0, 0, 0, 0, 1, 0, 0)),
    v(() => Float64Array.of(NaN, 0, 0, 1)), v(() => new Float32Array(3)), v(() => Int8Array.of(1, 2, 3)), v(() => Int32Array.of(1, 0, 0, 0)),
    v(() => Uint8ClampedArray.of(0, 1, 0)), v(() => new BigInt64Array(3)), v(() => new BigInt64Array(4)), v(() => detachedF64(3)),
    v(() => detachedF64(4)), v(() => new DataView(new ArrayBuffer(32))), v(() => new ArrayBuffer(24)),
    v(() => ({})), v(() => Object.create(null)), v(() => new Date(0)), v(() => new Map()), v(() => ({ length: 4 })),
    v(() => ({ valueOf: () => 1 })), v(() => ({ toString: () => 'xyz' })),
    v(() => ({ w: 1, x: 0, y: 0, z: 0 })), v(() => ({ w: -0, x: -0, y: -0, z: -0 })), v(() => ({ w: 0.5, x: -0.5, y: 0.5, z: 0.5 })),
    v(() => ({ w: big, x: -big, y: big, z: 1 })), v(() => ({ w: tiny, x: -tiny, y: tiny, z: 0 })), v(() => ({ w: 1, x: 0, y: 0 })),
    v(() => ({ w: '1', x: 0, y: 0, z: 0 })), v(() => ({ w: NaN, x: 0, y: 0, z: 0 })), v(() => ({ w: Infinity, x: 0, y: 0, z: 0 })),
    v(() => ({ w: 1, x: 0, y: 0, z: -Infinity })), v(() => ({ w: 1n, x: 0, y: 0, z: 0 })), v(() => new GetterQuat(0, 0.6, 0, 0.8)),
    v(() => Object.create({ w: 0, x: 0, y: 1, z: 0 })), v(() => Object.freeze({ w: 0, x: 0, y: 0, z: 1 })),
    v(() => ({ x: 1, y: 2, z: 3 })), v(() => ({ x: -0, y: tiny, z: big })), v(() => ({ x: 1, y: 2 })), v(() => ({ x: 1, y: '2', z: 3 })),
    v(() => ({ x: 0, y: 0, z: 0 })), v(() => ({ order: 'xyzw' })), v(() => ({ order: 'zyxw' })), v(() => ({ order: 7 })),
    v(() => ({ out: new Float64Array(4) })), v(() => ({ out: new Float32Array(4) })), v(() => ({ out: 'x' })),
    v(() => [{ w: 1, x: 0, y: 0, z: 0 }, { w: 0, x: 1, y: 0, z: 0 }]), v(() => [{ w: 1, x: 0, y: 0, z: 0 }]),
    v(() => [{ w: 1, x: 0, y: 0, z: 0 }, null]), v(() => [[1, 0, 0], [0, 1, 0]]), v(() => [{ x: 1, y: 0, z: 0 }, [0, 0, 1]]),
    v(() => [1, -1]), v(() => [0, 0]), v(() => Float64Array.of(2, 1)),
    v(() => heap.f64q.array), v(() => heap.f64q.array.subarray(0, 4)), v(() => new Float64Array(heap.f64q.array.buffer, 0, 4)),
    v(() => heap.f64q), v(() => heap.f32q), v(() => heap.f64v), v(() => heap.disposed),
    g(() => throwing(['w'])), g(() => throwing(['z'], { w: 1, x: 0, y: 0 })), g(() => throwing(['x'])), g(() => throwing(['z'], { x: 1, y: 0 })),
    g(() => throwingIndex([1, 2, 3], 1)), g(() => throwingIndex([1, 0, 0, 0], 3)), g(() => throwingIndex(new Array(9).fill(0), 8)),
    g(() => throwing(['order'])), g(() => throwing(['out'], { order: 'wxyz' })), g(() => throwing(['length'])),
    g(() => throwingIndex([{ w: 1, x: 0, y: 0, z: 0 }, { w: 0, x: 1, y: 0, z: 0 }], 1)), g(() => throwing(['constructor'])),
    v(() => [[1, 0, 0], [0, 1, 0], [0, 0, 1]]), v(() => [1, 2, 3]),  // three vectors, three weights (alignVectors, mean)
    v(() => 'combined'), v(() => 'dual'), v(() => 'CUBICSPLINE'), v(() => 'world'),  // dualQuatConjugate's, gltfSample's and the frames' names
    // Rigid motion (wasm/js/rigid.js): poses, dual quaternions, TRS, screws, JOINTS_0 arrays.
    v(() => ({ rotation: { w: 0.5, x: 0.5, y: 0.5, z: 0.5 }, translation: [1, -2, 3] })), v(() => ({ rotation: { w: 1, x: 0, y: 0, z: 0 }, translation: { x: 0, y: 0, z: 0 } })),
    v(() => ({ rotation: { w: 0, x: 0, y: 0, z: 0 }, translation: [1, 2, 3] })), v(() => ({ rotation: { w: 1, x: 0, y: 0, z: 0 }, translation: [NaN, 0, 0] })),
    v(() => ({ rotation: { w: 0.6, x: 0, y: 0.8, z: 0 }, translation: [big, -big, 1] })), v(() => ({ rotation: [1, 0, 0, 0], translation: [0, 0, 0] })),
    v(() => ({ real: { w: 0.5, x: 0.5, y: 0.5, z: 0.5 }, dual: { w: 0, x: 1, y: 0, z: 0 } })), v(() => ({ real: { w: 0, x: 0, y: 0, z: 0 }, dual: { w: 1, x: 0, y: 0, z: 0 } })),
    v(() => ({ real: { w: tiny, x: 0, y: 0, z: 0 }, dual: { w: big, x: big, y: 0, z: 0 } })), v(() => ({ real: { w: 1, x: 0, y: 0, z: 0 } })),
    v(() => [{ real: { w: 1, x: 0, y: 0, z: 0 }, dual: { w: 0, x: 0, y: 0, z: 0 } }, { real: { w: -1, x: 0, y: 0, z: 0 }, dual: { w: 0, x: 1, y: 0, z: 0 } }]),
    v(() => ({ translation: [1, 2, 3], rotation: { w: 1, x: 0, y: 0, z: 0 }, scale: [1, -2, 3] })), v(() => ({ translation: [0, 0, 0], rotation: { w: 1, x: 0, y: 0, z: 0 }, scale: [0, 1, 1] })),
    v(() => ({ direction: [0, 0, 1], moment: [0, -1, 0], angle: 1, displacement: 2 })), v(() => ({ direction: [0, 0, 0], moment: [0, 0, 0], angle: 1, displacement: 0 })),
    v(() => [0, 0, 0, 1, 0.5, 1, 1.5, 0]), v(() => [0.5, 0.5, 0.5, 0.5, 0, 1, -1, 0]), v(() => [0.1, 0, 0, 1, 2, 3]), v(() => [Math.PI, 0, 0, 0, 0, 1]),
    v(() => ({ elements: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1] })), v(() => Uint16Array.of(0, 1, 0, 0)), v(() => Uint8Array.of(0, 0, 0, 0)), v(() => Uint16Array.of(0, 9, 0, 0)),
    v(() => Float64Array.of(0, 0, 0, 1, 1, 2, 3)), v(() => Float32Array.of(1, 0, 0, 0, 0, 0, 0)), v(() => Float64Array.of(1, 2, 3, 0.5, 0.5, 0, 0)),
  ];
}

// ---- the model: what each parameter accepts ----
// A parameter is { name, ok(value, args), plain(value) }: ok says whether the
// API must accept the value (it may read the other arguments), plain gives
// the plain equivalent the result is compared with.
const isList = (v) => Array.isArray(v) || (ArrayBuffer.isView(v) && !(v instanceof DataView));
const finite = (x) => typeof x === 'number' && Number.isFinite(x);
const elements = (v) => Array.from({ length: v.length }, (_, i) => v[i]);
const isQuatValue = (v) => typeof v === 'object' && v !== null && ['w', 'x', 'y', 'z'].every((c) => finite(v[c]));
const isVecValue = (v) => {
  if (typeof v !== 'object' || v === null) return false;
  if (typeof v.x === 'number') return finite(v.x) && finite(v.y) && finite(v.z);
  return isList(v) && v.length === 3 && elements(v).every(finite);
};
const isNumbers = (v, n) => isList(v) && v.length === n && elements(v).every(finite);
/** Assignable: a writable data property or a setter on the chain, or none and an extensible object. */
const writable = (o, key) => {
  for (let p = o; p !== null; p = Object.getPrototypeOf(p)) {
    const d = Object.getOwnPropertyDescriptor(p, key);
    if (d !== undefined) return 'value' in d ? d.writable && (p === o || Object.isExtensible(o)) : d.set !== undefined;
  }
  return Object.isExtensible(o);
};
const isOutValue = (v) => typeof v === 'object' && v !== null && typeof v.length !== 'number' && ['w', 'x', 'y', 'z'].every((k) => writable(v, k));
/**
 * An out the API checks before computing (an object without a length, not
 * frozen) but that still refuses a write (a getter without a setter): the
 * TypeError comes when it is written, so degenerate math may report first.
 */
const outVerdict = (v) => v === undefined || isOutValue(v) || (typeof v === 'object' && v !== null && typeof v.length !== 'number' && !Object.isFrozen(v) ? 'late' : false);
/** A vector result's out: also an Array, Float32Array or Float64Array of 3, written by index (a frozen array refuses late). */
const vecOutVerdict = (v) => {
  if (Array.isArray(v) && v.length === 3) return Object.isFrozen(v) ? 'late' : true;
  if ((v instanceof Float32Array || v instanceof Float64Array) && v.length === 3) return true;
  return outVerdict(v);
};
const plainQuat = (v) => ({ w: v.w, x: v.x, y: v.y, z: v.z });
const plainVec = (v) => (typeof v.x === 'number' ? { x: v.x, y: v.y, z: v.z } : [v[0], v[1], v[2]]);
const same = (v) => v;

const param = (name, ok, plain = same) => ({ name, ok, plain });
const num = (name) => param(name, finite);
const quat = (name) => param(name, isQuatValue, plainQuat);
const vec = (name) => param(name, isVecValue, plainVec);
const numbers = (name, n) => param(name, (v) => isNumbers(v, n), elements);
const out = param('out', outVerdict, () => undefined);
/** { layout?: 'column-major' | 'row-major' } of the matrix conversions. */
const layoutOptions = param('options', (v) => v === undefined || (typeof v === 'object' && v !== null && [undefined, 'column-major', 'row-major'].includes(v.layout)));
/** { degrees?: boolean } of the functions that take or return angles. */
const angleOptions = param('options', (v) => {
  if (v === undefined) return true;
  if (typeof v !== 'object' || v === null) return false;
  return v.degrees === undefined || typeof v.degrees === 'boolean';
});
const vecOut = param('out', vecOutVerdict, () => undefined);
const oneOf = (name, values, optional = true) => param(name, (v) => (optional && v === undefined) || values.includes(v));
const tol = (name, optional) => param(name, (v) => (optional && v === undefined) || (finite(v) && v >= 0));
const quatList = (name) => param(name, (v) => Array.isArray(v) && elements(v).every(isQuatValue), (v) => elements(v).map(plainQuat));
const weights = param('weights', (v, args) => v === undefined || (isList(v) && v.length === args[0]?.length && elements(v).every((w) => finite(w) && w >= 0)), (v) => (v === undefined ? v : elements(v)));
const plainOf = (v, keys) => Object.fromEntries(keys.map(([k, plain]) => [k, plain(v[k])]));
const isObject = (v) => typeof v === 'object' && v !== null && !isList(v);
const isPoseValue = (v) => isObject(v) && isQuatValue(v.rotation) && isVecValue(v.translation);
const isDualQuatValue = (v) => isObject(v) && isQuatValue(v.real) && isQuatValue(v.dual);
const pose = (name) => param(name, isPoseValue, (v) => plainOf(v, [['rotation', plainQuat], ['translation', plainVec]]));
const dualQuat = (name) => param(name, isDualQuatValue, (v) => plainOf(v, [['real', plainQuat], ['dual', plainQuat]]));
/** 16 numbers, or a three.js-like {elements} of 16 numbers. */
const mat4 = (name) => param(name, (v) => isNumbers(v, 16) || (isObject(v) && isNumbers(v.elements, 16)), (v) => elements(isList(v) ? v : v.elements));
const trsValue = param('trs', (v) => isObject(v) && isVecValue(v.translation) && isQuatValue(v.rotation) && isVecValue(v.scale),
  (v) => plainOf(v, [['translation', plainVec], ['rotation', plainQuat], ['scale', plainVec]]));
const screwValue = param('screw', (v) => isObject(v) && isVecValue(v.direction) && isVecValue(v.moment) && finite(v.angle) && finite(v.displacement),
  (v) => plainOf(v, [['direction', plainVec], ['moment', plainVec], ['angle', same], ['displacement', same]]));
const dualQuatList = param('influences', (v) => Array.isArray(v) && elements(v).every(isDualQuatValue), (v) => elements(v).map(dualQuat('d').plain));
const blendWeights = param('weights', (v, args) => isList(v) && v.length === args[0]?.length && elements(v).every(finite), elements);
const arcs = ['shortest', 'longest', 'as_given'];
// slerp(a, b, t, arc?, out?) or slerp(a, b, t, out): an object in arc's place is the out.
const arc = param('arc', (v, args) => v === undefined || arcs.includes(v) || (typeof v === 'object' && v !== null && args[4] === undefined && outVerdict(v)), (v) => (typeof v === 'object' ? undefined : v));
const heapLength = (bytes) => (n) => Number.isInteger(n) && n >= 0 && n * bytes <= 2 ** 31 && n < 1e6;
/** A generator: acceptable if it returns numbers in [0, 1]; 'own' if it throws its own error. */
const generator = (f) => {
  try {
    const u = f();
    return typeof u === 'number' && u >= 0 && u <= 1;
  } catch (e) {
    return e instanceof GetterError ? 'own' : false;
  }
};

/** The members every entry has for its own heap (instance.js). */
const heapSpecs = {
    allocF32: [param('length', heapLength(4))], allocF64: [param('length', heapLength(8))],
    HeapArray: [oneOf('kind', ['f32', 'f64'], false), param('length', (n, args) => heapLength(args[0] === 'f32' ? 4 : 8)(n))],
    heapBytes: [],
};

/** Every function of the main entry's API object: its parameters, or a batch description. */
function specs(qk) {
  const q = quat('q'), a = quat('a'), b = quat('b'), v = vec('v'), t = num('t'), m = numbers('m', 9);
  const seq = oneOf('seq', qk.eulerConventions, false);
  const batch = (arrays, outStride, names) => ({ batch: true, arrays, outStride, names });
  return {
    identity: [],
    fromWXYZ: [numbers('array', 4)], fromXYZW: [numbers('array', 4)],
    fromScalarVector: [num('s'), v],
    toArray: [q, oneOf('order', ['wxyz', 'xyzw'])],
    add: [a, b, out], subtract: [a, b, out], negate: [q, out],
    scale: [q, num('k')], divide: [q, param('k', (k) => finite(k) && k !== 0)],
    multiply: [a, b, out], compose: [quat('second'), quat('first'), out],
    dot: [a, b], norm: [q], squaredNorm: [q],
    conjugate: [q, out], inverse: [q, out], normalize: [q, out], canonical: [q, out],
    isUnit: [q, tol('tol', true)], approxEqual: [a, b, tol('tol', false)], sameRotation: [a, b, tol('tol', false)],
    rotate: [q, v, vecOut], rotateSandwich: [q, v, vecOut], rotateInverse: [q, v, vecOut],
    fromAxisAngle: [vec('axis'), num('angle'), angleOptions], toAxisAngle: [q, angleOptions], angle: [q, angleOptions],
    fromRotationVector: [vec('r'), angleOptions], toRotationVector: [q, angleOptions],
    toMat3: [q, layoutOptions], toMat3Normalized: [q, layoutOptions],
    toMat4: [q, param('translation', (x) => x === undefined || isVecValue(x), (x) => (x === undefined ? x : plainVec(x))), layoutOptions],
    fromMat3: [m, tol('tol', true), layoutOptions], fromMat3Orthogonalized: [m, layoutOptions], fromMat4: [numbers('m', 16), tol('tol', true), layoutOptions],
    orthogonalityError: [m], determinant: [m], isRotation: [m, tol('tol', false)],
    slerp: [a, b, t, arc, out], nlerp: [a, b, t, arc, out],
    squad: [quat('q1'), quat('q2'), quat('s1'), quat('s2'), t],
    squadControlPoint: [quat('prev'), q, quat('next')],
    // With fewer than two keys `i` is not looked at (the core's QuatkitError says why).
    squadKeys: [quatList('keys'), param('i', (i, args) => !(Array.isArray(args[0]) && args[0].length > 1) || (Number.isInteger(i) && i >= 0 && i <= args[0].length - 2)), t],
    makeSignConsistent: [quatList('keys')],
    exp: [q], log: [q], pow: [q, t],
    fromEuler: [numbers('angles', 3), seq, angleOptions], toEuler: [q, seq, angleOptions],
    angularDistance: [a, b, angleOptions], fromTwoVectors: [vec('from'), vec('to')],
    lookRotation: [vec('forward'), vec('up'), oneOf('forwardAxis', ['-z', '+z'])], swingTwist: [q, vec('axis')],
    mean: [quatList('quats'), weights],
    alignVectors: [param('from', (x) => Array.isArray(x) && elements(x).every(isVecValue), (x) => elements(x).map(plainVec)),
      param('to', (x, args) => Array.isArray(x) && elements(x).every(isVecValue) && x.length === args[0]?.length, (x) => elements(x).map(plainVec)), weights],
    // randomRotation(u1, u2, u3) or randomRotation(next?).
    randomRotation: [param('u1', (u) => (typeof u === 'number' ? finite(u) && u >= 0 && u <= 1 : u === undefined || (typeof u === 'function' && generator(u)))),
      param('u2', (u, args) => typeof args[0] !== 'number' || finite(u)), param('u3', (u, args) => typeof args[0] !== 'number' || finite(u))],
    integrate: [q, vec('omega'), num('dt'), oneOf('frame', ['body', 'world'], false)],
    angularVelocity: [quat('q0'), quat('q1'), num('dt'), oneOf('frame', ['body', 'world'], false)],
    format: [q, oneOf('notation', ['sheet', 'hamilton', 'array_wxyz']), param('digits', (d) => d === undefined || (Number.isInteger(d) && d >= 0 && d <= 17))],
    parse: [param('text', (s) => typeof s === 'string'), param('options', (o) => o === undefined || (typeof o === 'object' && o !== null && [undefined, 'wxyz', 'xyzw'].includes(o.order)))],
    rotateVectors: { ...batch([[1, 3]], 3, ['q', 'vectors']), quat: 0 },
    rotateVectorsEach: batch([[0, 4], [1, 3]], 3, ['quats', 'vectors']),
    multiplyPairs: batch([[0, 4], [1, 4]], 4, ['a', 'b']),
    slerpPairs: { ...batch([[0, 4], [1, 4]], 4, ['a', 'b', 't']), t: 2 },
    normalizeArray: batch([[0, 4]], 4, ['quats']),
    toMat3Array: batch([[0, 4]], 9, ['quats']),
    toMat4Array: batch([[0, 4]], 16, ['quats']),
    rotateVectorsInverse: { ...batch([[1, 3]], 3, ['q', 'vectors']), quat: 0 },
    rotateVectorsInverseEach: batch([[0, 4], [1, 3]], 3, ['quats', 'vectors']),
    conjugateArray: batch([[0, 4]], 4, ['quats']), inverseArray: batch([[0, 4]], 4, ['quats']), canonicalArray: batch([[0, 4]], 4, ['quats']),
    angularDistancePairs: { ...batch([[0, 4], [1, 4]], 1, ['a', 'b']), angles: true },
    fromMat3Array: batch([[0, 9]], 4, ['mats']),
    // angles: options.degrees (a boolean) is read too.
    fromEulerArray: { ...batch([[0, 3]], 4, ['angles', 'seq']), seq: 1, angles: true }, toEulerArray: { ...batch([[0, 4]], 3, ['quats', 'seq']), seq: 1, angles: true },
    fromRotationVectorArray: { ...batch([[0, 3]], 4, ['vectors']), angles: true }, toRotationVectorArray: { ...batch([[0, 4]], 3, ['quats']), angles: true },
    ...heapSpecs,
    radiansFromDegrees: [num('degrees')], degreesFromRadians: [param('radians', (r) => finite(r) && Number.isFinite(r * (180 / Math.PI)))],
  };
}

/** Every function of quatkit/rigid's API object (wasm/js/rigid.js). */
function rigidSpecs() {
  const v = vec('v'), t = num('t');
  const batch = (arrays, outStride, names) => ({ batch: true, arrays, outStride, names });
  return {
    identityPose: [], makePose: [quat('rotation'), vec('translation')], composePoses: [pose('a'), pose('b')], invertPose: [pose('p')],
    transformPoint: [pose('p'), v], transformDirection: [pose('p'), v], posesApproxEqual: [pose('a'), pose('b'), tol('tol', false)],
    formatPose: [pose('p')], parsePose: [param('text', (x) => typeof x === 'string')],
    poseToMat4: [pose('p')], poseFromMat4: [mat4('m'), tol('tol', true)], fromMat4WithoutTranslation: [mat4('m'), tol('tol', true)],
    composeTrs: [trsValue], decomposeTrs: [mat4('m'), tol('tol', true)],
    dualQuatFromPose: [pose('p')], dualQuatToPose: [dualQuat('d')], multiplyDualQuats: [dualQuat('a'), dualQuat('b')],
    dualQuatConjugate: [dualQuat('d'), oneOf('which', ['quaternion', 'dual', 'combined'])], dualQuatNorm: [dualQuat('d')],
    normalizeDualQuat: [dualQuat('d')], invertDualQuat: [dualQuat('d')], dualQuatExp: [dualQuat('d')], dualQuatLog: [dualQuat('d')],
    dualQuatPow: [dualQuat('d'), t], blendDualQuats: [dualQuatList, blendWeights],
    dualQuatFromXYZW: [numbers('a', 8)], dualQuatFromWXYZ: [numbers('a', 8)], dualQuatToXYZW: [dualQuat('d')], dualQuatToWXYZ: [dualQuat('d')],
    sclerp: [pose('a'), pose('b'), t], toExpCoords: [pose('p')], fromExpCoords: [numbers('xi', 6)], toScrew: [pose('p')], fromScrew: [screwValue],
    transformPoints: { custom: (qk, args, owned) => isPoseValue(args[0]) && batchAcceptable(qk, { arrays: [[0, 3]], outStride: 3 }, args.slice(1), owned), names: ['pose', 'points'] },
    transformPointsEach: batch([[0, 7], [1, 3]], 3, ['poses', 'points']),
    composePosePairs: batch([[0, 7], [1, 7]], 7, ['a', 'b']),
    skinDualQuat: { custom: skinAcceptable(7), names: ['positions', 'joints', 'weights', 'bones'] },
    skinLinear: { custom: skinAcceptable(16), names: ['positions', 'joints', 'weights', 'boneMatrices'] },
    ...heapSpecs,
  };
}

// The motion functions (wasm/js/motion.js): typed arrays or HeapArrays of one kind, rotations 4 per time.
const isDetached = (v) => {
  try {
    new Uint8Array(v.buffer);
    return false;
  } catch {
    return true;
  }
};
const motionKind = (v) => (v instanceof Float32Array || v instanceof Float64Array ? (isDetached(v) ? null : v instanceof Float32Array ? 'f32' : 'f64') : null);
/** A function of time: acceptable when it returns a vector; 'own' when it throws its own error. */
const omegaParam = param('omega', (f) => {
  if (typeof f !== 'function') return false;
  try {
    return isVecValue(f(0.5));
  } catch (e) {
    return e instanceof GetterError ? 'own' : false;
  }
});

/**
 * Every function of quatkit/motion's API object.  `owned` (makeHeap's): a
 * view of the wasm memory is acceptable only inside a live HeapArray of this
 * instance; `options.out` must not view the wasm memory at all.
 */
function motionSpecs(qk, owned) {
  const kind = (v) => (v instanceof qk.HeapArray ? (v.disposed ? null : v.kind) : motionKind(v) !== null && owned(v) ? motionKind(v) : null);
  const plain = (v) => (v instanceof qk.HeapArray ? (v.kind === 'f32' ? Float32Array.from(v.array) : Float64Array.from(v.array)) : motionKind(v) ? v.slice() : v);
  const array = (name) => param(name, (v) => kind(v) !== null, plain);
  const rotations = (name, of = 0) => param(name, (v, args) => kind(v) !== null && kind(v) === kind(args[of]) && v.length === 4 * args[of]?.length, plain);
  const sameKind = (name, of = 0) => param(name, (v, args) => kind(v) !== null && kind(v) === kind(args[of]), plain);
  const at = (of = 0) => param('at', (v, args) => (typeof v === 'number' ? finite(v) : kind(v) !== null && kind(v) === kind(args[of])), plain);
  const inWasm = (v) => motionKind(v) !== null && !(v instanceof qk.HeapArray) && v.buffer === qk.allocF64(0).array.buffer;
  /** options: an object whose fields are valid; `out` (checked when the result is an array of `outLength(args)` numbers). */
  const options = (outLength) => param('options', (o, args) => {
    if (o === undefined) return true;
    if (typeof o !== 'object' || o === null) return false;
    if (![undefined, 'wxyz', 'xyzw'].includes(o.order) || ![undefined, true, false].includes(o.extrapolate)) return false;
    if (![undefined, 'shortest', 'longest', 'as_given'].includes(o.path) || ![undefined, 'slerp', 'squad'].includes(o.method)) return false;
    if (![undefined, 'body', 'world'].includes(o.frame)) return false;
    const n = outLength?.(args);
    if (o.out === undefined || n === undefined) return true;
    return kind(o.out) !== null && !inWasm(o.out) && kind(o.out) === kind(args[0]) && o.out.length === n;
  }, (o) => (typeof o === 'object' && o !== null ? { order: o.order, extrapolate: o.extrapolate, path: o.path, method: o.method, frame: o.frame } : o));
  /** The length of an array result for the times `at` (none for one time). */
  const arrayAt = (times, per) => (typeof times === 'number' ? undefined : per * times?.length);
  const track = [array('times'), rotations('rotations')];
  return {
    sampleTrack: [...track, at(), options((args) => arrayAt(args[2], 4))],
    resampleTrack: [...track, num('start'), num('step'), param('count', (n) => Number.isInteger(n) && n >= 0 && n <= 2 ** 24), options((args) => (typeof args[4] === 'number' ? 4 * args[4] : undefined))],
    rotationSpline: [...track, at(), options()],
    angularVelocities: [...track, options((args) => (motionKind(args[0]) !== null || args[0] instanceof qk.HeapArray ? 3 * args[0].length : undefined))],
    gltfSample: [array('input'), sameKind('output'), oneOf('interpolation', ['STEP', 'LINEAR', 'CUBICSPLINE'], false), at(), options((args) => arrayAt(args[3], 4))],
    rotateTowards: [quat('from'), quat('to'), param('maxAngle', (x) => typeof x === 'number' && !Number.isNaN(x)), out],
    integrateAngularVelocity: [quat('q0'), omegaParam, num('t0'), num('t1'), param('steps', (n) => Number.isInteger(n) && n >= 1 && n <= 2 ** 20), options()],
    ...heapSpecs,
  };
}

/**
 * The skinning kernels (positions, joints, weights, bones, options): positions
 * and weights as a batch of 3 and 4 per vertex; bones of positions' kind,
 * `boneStride` numbers each; JOINTS_0 a Uint8Array or Uint16Array of 4 per
 * vertex.  (Out-of-range joints, zero or negative weights are the core's
 * QuatkitErrors: acceptable arguments.)
 */
function skinAcceptable(boneStride) {
  return (qk, [positions, joints, weights, bones, options], owned) => {
    if (!batchAcceptable(qk, { arrays: [[0, 3], [1, 4]], outStride: 3 }, [positions, weights, options], owned)) return false;
    const kindOf = (x) => (x instanceof qk.HeapArray ? (x.disposed ? null : x.kind) : x instanceof Float32Array ? 'f32' : x instanceof Float64Array ? 'f64' : null);
    if (kindOf(bones) === null || !(bones instanceof qk.HeapArray || owned(bones))) return false;
    if (kindOf(bones) !== kindOf(positions) || bones.length % boneStride !== 0) return false;
    return (joints instanceof Uint8Array || joints instanceof Uint16Array) && joints.length === (positions.length / 3) * 4;
  };
}

/** The batch functions' arguments as wasm/js/batch.js must accept them (`owned`: a view inside a live HeapArray). */
/** The arguments of a batch function: its arrays, `q`, `t` or `seq` where it has one, then `options`. */
const batchArity = (spec) => (spec.t !== undefined ? 4 : spec.arrays.length + (spec.quat !== undefined || spec.seq !== undefined ? 1 : 0) + 1);

function batchAcceptable(qk, spec, args, owned) {
  const kindOf = (x) => (x instanceof qk.HeapArray ? (x.disposed ? null : x.kind) : x instanceof Float32Array ? 'f32' : x instanceof Float64Array ? 'f64' : null);
  const usable = (x) => kindOf(x) !== null && (x instanceof qk.HeapArray || owned(x));
  if (spec.quat !== undefined && !isQuatValue(args[spec.quat])) return false;
  if (spec.seq !== undefined && !qk.eulerConventions.includes(args[spec.seq])) return false;
  const inputs = spec.arrays.map(([i, stride]) => [args[i], stride]);
  if (spec.t !== undefined) {
    if (typeof args[spec.t] === 'number') {
      if (!finite(args[spec.t])) return false;
    } else inputs.push([args[spec.t], 1]);
  }
  const options = args[batchArity(spec) - 1];
  if (!inputs.every(([x]) => usable(x))) return false;
  const kind = kindOf(inputs[0][0]);
  if (inputs.some(([x, s]) => kindOf(x) !== kind || x.length % s !== 0)) return false;
  const n = inputs[0][0].length / inputs[0][1];
  if (inputs.some(([x, s]) => x.length / s !== n)) return false;
  if (options === undefined) return true;
  if (typeof options !== 'object' || options === null || !['wxyz', 'xyzw', undefined].includes(options.order)) return false;
  if (spec.angles && ![true, false, undefined].includes(options.degrees)) return false;
  const o = options.out;
  if (o === undefined) return true;
  if (!usable(o) || kindOf(o) !== kind || o.length !== n * spec.outStride) return false;
  if (inputs.some(([x]) => x instanceof qk.HeapArray) && !(o instanceof qk.HeapArray)) return false;
  // An out that is exactly an input is in place (allowed); a partial overlap is refused.
  return !inputs.some(([x]) => x instanceof qk.HeapArray && o instanceof qk.HeapArray && x !== o && x.pointer === o.pointer);
}

/** A batch argument as a plain typed array of its own (not in the heap). */
function plainBatch(qk, x) {
  if (x instanceof qk.HeapArray) return x.kind === 'f32' ? Float32Array.from(x.array) : Float64Array.from(x.array);
  if (x instanceof Float32Array) return Float32Array.from(x);
  if (x instanceof Float64Array) return Float64Array.from(x);
  return x;
}

// ---- the sweep ----
/** Heap arrays the pool hands out: live ones (f64 and f32 quaternion, f64 vector) and a disposed one. */
function makeHeap(qk, rng) {
  const f64q = qk.allocF64(4), f32q = qk.allocF32(4), f64v = qk.allocF64(3), disposed = qk.allocF64(4);
  const u = rng.unitQuat();
  f64q.array.set([u.w, u.x, u.y, u.z]);
  f32q.array.set([u.w, u.x, u.y, u.z]);
  f64v.array.set([1, -2, 3]);
  disposed.dispose();
  const live = [f64q, f32q, f64v];
  const detached = isDetached;
  /** Usable by a batch call: a live HeapArray, an ordinary typed array, or a view inside a live HeapArray. */
  const owned = (x) => {
    if (x instanceof qk.HeapArray) return !x.disposed;
    if (detached(x)) return false;
    if (x.buffer !== f64q.array.buffer) return true;
    return live.some((h) => x.byteOffset >= h.pointer && x.byteOffset + x.byteLength <= h.pointer + h.length * (h.kind === 'f32' ? 4 : 8));
  };
  return { f64q, f32q, f64v, disposed, live, owned };
}

const safe = (x) => {
  try {
    if (typeof x === 'bigint') return `${x}n`;
    if (typeof x === 'symbol' || typeof x === 'function') return String(x);
    if (ArrayBuffer.isView(x)) return `${x.constructor.name}(${x.length})`;
    return JSON.stringify(x)?.slice(0, 80) ?? String(x);
  } catch {
    return '<unprintable>';
  }
};

/** One hostile case: the call, and what it must do. */
function makeCase(qk, rng, pool, heap, name, spec, replace = true) {
  const arity = spec.batch ? batchArity(spec) : spec.length;
  const custom = spec.custom !== undefined; // rigid.js's transformPoints and skinning: their own acceptance model, batch outcomes
  const arityOf = custom ? spec.names.length + 1 : arity;
  const args = validArgs(name, rng).slice();
  while (args.length < Math.max(arityOf, 1)) args.push(undefined);
  const positions = new Set(replace ? [rng.int(args.length)] : []);
  if (replace && args.length > 1 && rng.float() < 0.2) positions.add(rng.int(args.length));
  let getter = false;
  for (const i of positions) {
    const [make, isGetter] = rng.pick(pool);
    args[i] = make();
    getter ||= isGetter;
  }
  let expect, names;
  if (getter) expect = 'own';
  else if (custom) {
    expect = spec.custom(qk, args, heap.owned) ? 'ok' : 'bad';
    names = [...spec.names, 'options'];
  } else if (spec.batch) {
    expect = batchAcceptable(qk, spec, args, heap.owned) ? 'ok' : 'bad';
    names = [...spec.names, 'options'];
  } else {
    const verdicts = spec.map((p, i) => p.ok(args[i], args));
    expect = verdicts.every((x) => x === true) ? 'ok' : verdicts.includes(false) ? 'bad' : verdicts.includes('own') ? 'own' : 'late';
    names = spec.filter((p, i) => verdicts[i] !== true).flatMap((p) => (p.name === 'arc' ? ['arc', 'out'] : p.name === 'u1' ? ['u1', 'next'] : [p.name]));
  }
  const plainArgs = () => {
    if (spec.batch) return args.map((x, i) => (i === arity - 1 ? (typeof x === 'object' && x !== null ? { order: x.order, degrees: x.degrees } : x) : plainBatch(qk, x)));
    if (custom) return args.map((x, i) => (i === arityOf - 1 ? (typeof x === 'object' && x !== null ? { order: x.order } : x) : i === 0 && isPoseValue(x) ? pose('pose').plain(x) : plainBatch(qk, x)));
    return args.slice(0, spec.length).map((x, i) => spec[i].plain(x));
  };
  return { name, batch: spec.batch === true || custom, args, expect, names, plainArgs, describe: `${name}(${args.map(safe).join(', ')})` };
}

const invoke = (qk, name, args) => (name === 'HeapArray' ? new qk.HeapArray(...args) : qk[name](...args));
const outcome = (f) => {
  try {
    return { value: f() };
  } catch (error) {
    return { error };
  }
};
/** Result contents, comparable: HeapArrays and typed arrays as plain arrays. */
const contents = (qk, r) => (r instanceof qk.HeapArray ? { heap: r.kind, length: r.length } : ArrayBuffer.isView(r) ? Array.from(r) : r);
const allFinite = (r) => (typeof r === 'number' ? Number.isFinite(r) : typeof r === 'object' && r !== null ? Object.values(r).every(allFinite) : true);
const prefixOf = (name) => (name === 'HeapArray' ? /^(HeapArray|allocF32|allocF64): / : new RegExp(`^${name}: `));
const isArgumentError = (e) => e instanceof TypeError || e instanceof RangeError;

/** Runs one case and checks what it did; returns its outcome kind. */
function check(qk, heap, c, { compare = true } = {}) {
  const ours = (r) => r instanceof qk.HeapArray && !heap.live.includes(r) && !c.args.includes(r);
  const got = outcome(() => invoke(qk, c.name, c.args));
  const where = `${c.describe} [expected ${c.expect}]`;
  try {
    if (c.expect === 'bad') {
      assert.ok('error' in got, `${where}: accepted, returned ${safe(got.value)}`);
      assert.ok(isArgumentError(got.error), `${where}: threw ${got.error?.name}: ${got.error?.message}`);
      if (compare) {
        assert.match(got.error.message, prefixOf(c.name), where);
        assert.ok(c.names.some((n) => got.error.message.includes(`\`${n}`)), `${where}: the message names none of ${c.names}: ${got.error.message}`);
      }
      return 'bad';
    }
    if (c.expect === 'late') {
      if (!('error' in got && got.error instanceof QuatkitError)) {
        assert.ok('error' in got && got.error instanceof TypeError, `${where}: ${got.error?.message ?? 'accepted'}`);
        assert.match(got.error.message, prefixOf(c.name), where);
        assert.ok(got.error.message.includes('`out`'), `${where}: ${got.error.message}`);
      }
      return 'late';
    }
    if (c.expect === 'own') {
      // (A getter that is never read — a throwing `w` on an options object — lets the call go on to the core's own verdict.)
      if ('error' in got && !(got.error instanceof GetterError)) {
        assert.ok(isArgumentError(got.error) || got.error instanceof QuatkitError, `${where}: threw ${got.error?.name}: ${got.error?.message}`);
        assert.match(got.error.message, prefixOf(c.name), where);
      }
      return 'own';
    }
    // Acceptable arguments: the same as the plain call, or the same QuatkitError.
    if ('error' in got) assert.ok(got.error instanceof QuatkitError, `${where}: threw ${got.error?.name}: ${got.error?.message}`);
    if (!compare) return 'ok';
    const random = c.name === 'randomRotation' && typeof c.args[0] !== 'number';
    const plain = outcome(() => invoke(qk, c.name, c.plainArgs()));
    try {
      if ('error' in got) {
        assert.ok('error' in plain && plain.error.code === got.error.code, `${where}: QuatkitError ${got.error.code}, the plain call gave ${plain.error?.code ?? 'a value'}`);
      } else if (random) {
        assert.ok(qk.isUnit(got.value, 1e-12), `${where}: not unit`);
      } else {
        assert.ok(!('error' in plain), `${where}: returned, but the plain call threw ${plain.error?.message}`);
        if (c.batch) {
          const numbers = (x) => Array.from(x instanceof qk.HeapArray ? x.array : x);
          assert.deepStrictEqual(numbers(got.value), numbers(plain.value), `${where}: differs from the plain call`);
        } else {
          // Written into an `out` of the caller's: compare the fields a new result has.
          // An array of 3 holds x, y, z by index; a Float32Array rounds them to float.
          const fields = (r, like) => (typeof r === 'object' && r !== null && c.args.includes(r) ? Object.fromEntries(Object.keys(like).map((k, i) => [k, isList(r) ? r[i] : r[k]])) : r);
          const result = fields(got.value, plain.value);
          // (A Float32Array `out` of a vector rounds the plain result's fields; a Float32Array result — float track data — is compared as it is.)
          const rounded = got.value instanceof Float32Array && !ArrayBuffer.isView(plain.value) ? Object.fromEntries(Object.entries(plain.value).map(([k, x]) => [k, Math.fround(x)])) : plain.value;
          assert.deepStrictEqual(contents(qk, result), contents(qk, rounded), `${where}: differs from the plain call`);
          assert.ok(allFinite(result), `${where}: a non-finite number in ${safe(result)}`);
        }
      }
    } finally {
      if (ours(plain.value)) plain.value.dispose();
    }
    return 'ok';
  } finally {
    if (ours(got.value)) got.value.dispose();
  }
}

/** A fixed computation through each path (scalar, text, staging, batch, Euler), and its answer on a fresh instance. */
function knownGood(qk) {
  const a = { w: 0.5, x: 0.5, y: -0.5, z: 0.5 }, b = { w: Math.SQRT1_2, x: 0, y: Math.SQRT1_2, z: 0 };
  return [
    qk.multiply(a, b),
    qk.parse('[0.25, (-1, 2, 0.5)]'),
    qk.mean([a, b], [1, 3]),
    Array.from(qk.multiplyPairs(Float64Array.of(0.5, 0.5, -0.5, 0.5, 1, 0, 0, 0), Float64Array.of(0, 1, 0, 0, 0, 0, 1, 0))),
    qk.toEuler(b, 'ZYX'),
    qk.format(b, 'hamilton', 5),
  ];
}

// ---- the tests ----
const functionsOf = (qk) => Object.keys(qk).filter((k) => typeof qk[k] === 'function').sort();

/** A fixed computation through each path of quatkit/rigid (poses, text, staging, batch, skinning). */
function rigidKnownGood(rk) {
  const p = { rotation: { w: 0.5, x: 0.5, y: -0.5, z: 0.5 }, translation: { x: 1, y: -2, z: 0.5 } };
  return [
    rk.composePoses(p, rk.invertPose(p)), rk.parsePose('{q: [1, (0, 0, 0)], t: (1, 2, 3)}'), rk.decomposeTrs(rk.poseToMat4(p)),
    rk.blendDualQuats([rk.dualQuatFromPose(p), rk.dualQuatFromPose(rk.identityPose())], [1, 3]),
    Array.from(rk.transformPoints(p, Float64Array.of(1, 2, 3, -1, 0, 4))), rk.formatPose(p),
    Array.from(rk.skinDualQuat(Float32Array.of(1, 2, 3), Uint16Array.of(0, 1, 0, 0), Float32Array.of(0.5, 0.5, 0, 0), Float32Array.of(1, 0, 0, 0, 0, 0, 0, 0.5, 0.5, -0.5, 0.5, 1, -2, 0.5))),
  ];
}
/** A fixed computation through each path of quatkit/motion (float and double tracks, spline, glTF, stepping). */
function motionKnownGood(mk) {
  const times = Float64Array.of(0, 0.5, 2), keys = Float64Array.of(1, 0, 0, 0, 0.5, 0.5, -0.5, 0.5, 0, 0, 1, 0);
  return [
    Array.from(mk.sampleTrack(times, keys, Float64Array.of(0.25, 1, 3))), Array.from(mk.sampleTrack(Float32Array.from(times), Float32Array.from(keys), Float32Array.of(0.7), { method: 'squad' })),
    mk.rotationSpline(times, keys, 1.2), Array.from(mk.angularVelocities(times, keys)),
    mk.gltfSample(Float32Array.of(0, 1), Float32Array.of(0, 0, 0, 1, 0.6, 0, 0, 0.8), 'LINEAR', 0.25),
    mk.rotateTowards({ w: 1, x: 0, y: 0, z: 0 }, { w: 0, x: 0, y: 1, z: 0 }, 0.5),
    mk.integrateAngularVelocity({ w: 1, x: 0, y: 0, z: 0 }, (t) => [t, 0.5, -0.25], 0, 1, 3),
  ];
}

/**
 * The entries the sweep runs over: each instance's functions and their
 * specs, its fixed computation, and the non-function members of its API.
 * (A HeapArray of another entry is one more hostile value: refused.)
 */
const entries = [
  { entry: 'quatkit', create: createQuatkit, specs: (qk) => specs(qk), knownGood, others: ['build', 'eulerConventions'], seed: 20261216 },
  { entry: 'quatkit/rigid', create: createRigid, specs: () => rigidSpecs(), knownGood: rigidKnownGood, others: ['build'], seed: 20261216 },
  { entry: 'quatkit/motion', create: createMotion, specs: (qk, heap) => motionSpecs(qk, heap.owned), knownGood: motionKnownGood, others: ['build'], seed: 20261218 },
];

for (const { entry, create, specs: specsOf, others } of entries) {
  test(`${entry}: every function of the API is in the sweep; the API object is frozen`, async () => {
    const qk = await create({});
    const heap = makeHeap(qk, createRng(1));
    assert.deepEqual(functionsOf(qk), Object.keys(specsOf(qk, heap)).sort());
    assert.deepEqual(Object.keys(qk).filter((k) => typeof qk[k] !== 'function').sort(), others);
    assert.throws(() => { qk.heapBytes = null; }, TypeError);
    assert.ok(Object.isFrozen(qk));
    if (entry === 'quatkit') {
      assert.throws(() => { qk.eulerConventions[0] = 'xxx'; }, TypeError);
      assert.ok(Object.isFrozen(qk.eulerConventions));
    }
  });
}

for (const { entry, create, specs: specsOf, knownGood: good, seed } of entries) {
  test(`${entry}: seeded hostile sweep, 300 calls per function, each checked, the instance still right after each`, async () => {
    const qk = await create({});
    const expected = good(await create({}));
    const rng = createRng(seed);
    const heap = makeHeap(qk, rng);
    const pool = hostilePool(qk, heap);
    // HeapArrays of the other entries' modules: refused (or, as a typed array's .array, read as a copy).
    for (const other of entries.filter((e) => e.entry !== entry)) {
      const foreign = (await other.create()).allocF64(4);
      foreign.array.set([1, 0, 0, 0]);
      pool.push([() => foreign, false], [() => foreign.array, false]);
    }
    const all = specsOf(qk, heap);
    const tally = {};
    for (const [name, spec] of Object.entries(all)) {
      tally[name] = { ok: 0, bad: 0, own: 0, late: 0 };
      for (let k = 0; k < 300; ++k) {
        const c = makeCase(qk, rng, pool, heap, name, spec, k > 0); // the first: the valid call itself
        ++tally[name][check(qk, heap, c)];
        assert.deepStrictEqual(good(qk), expected, `after ${c.describe}`);
      }
    }
    // Both sides of every function were exercised (functions without arguments ignore extra ones),
    // acceptable calls other than the valid one included.
    for (const [name, t] of Object.entries(tally)) {
      assert.ok(t.ok > 1, `${name}: no acceptable hostile call`);
      if (!(Array.isArray(all[name]) && all[name].length === 0)) assert.ok(t.bad > 0, `${name}: no refused call`);
    }
    const sum = (k) => Object.values(tally).reduce((s, t) => s + t[k], 0);
    console.log(`hostile sweep of ${entry}: ${sum('ok')} accepted, ${sum('bad')} refused, ${sum('own')} with a throwing getter, over ${Object.keys(tally).length} functions`);
  });
}

for (const { entry, create, specs: specsOf, knownGood: good, seed } of entries) {
  // The main entry: a million calls; the area entries (fewer, heavier functions): 200,000.
  const calls = entry === 'quatkit' ? 1_000_000 : 200_000;
  test(`${entry}: the heap does not grow across ${calls.toLocaleString('en')} hostile calls, and the instance still computes`, async () => {
    const qk = await create({});
    const expected = good(await create({}));
    const rng = createRng(seed + 7);
    const heap = makeHeap(qk, rng);
    const pool = hostilePool(qk, heap);
    const all = Object.entries(specsOf(qk, heap));
    const cases = Array.from({ length: 4000 }, (_, k) => makeCase(qk, rng, pool, heap, ...all[k % all.length]));
    const bytes = () => qk.heapBytes();
    const run = (n) => {
      for (let k = 0; k < n; ++k) {
        check(qk, heap, cases[k % cases.length], { compare: false });
        if (k % 20_000 === 0) assert.deepStrictEqual(good(qk), expected, `after call ${k}`);
      }
    };
    run(40_000); // warm-up: the staging buffer reaches its size for the longest text and lists
    const before = bytes();
    run(calls / 2);
    const half = bytes();
    run(calls / 2);
    // The main entry's count is exact.  The area entries' may settle a few
    // bytes after the warm-up (emmalloc counts region headers, which depend on
    // how the free space is split): it must then stay put — a leak grows
    // with the calls (one 8-byte block per call would be 800 KB here).
    if (entry === 'quatkit') assert.equal(bytes(), before, `heap grew from ${before} to ${bytes()} bytes over ${calls} hostile calls`);
    else {
      assert.equal(bytes(), half, `heap grew from ${half} to ${bytes()} bytes over the last ${calls / 2} hostile calls`);
      assert.ok(half - before <= 64, `heap grew from ${before} to ${half} bytes over ${calls / 2} hostile calls`);
    }
    assert.deepStrictEqual(good(qk), expected);
  });
}

test('the module exports: createQuatkit refuses hostile options (a rejected promise, the argument named)', async () => {
  assert.equal(createQuatkitDefault, createQuatkit);
  assert.equal(typeof simdSupported, 'boolean');
  const wasm = (await import('node:fs')).readFileSync(new URL('../../dist/quatkit_scalar.wasm', import.meta.url));
  const refused = [
    [null, TypeError, '`options`'], ['abc', TypeError, '`options`'], [42, TypeError, '`options`'], [() => 1, TypeError, '`options`'],
    [{ simd: 'yes' }, TypeError, '`options.simd`'], [{ simd: 1 }, TypeError, '`options.simd`'],
    [{ wasmBinary: 'bytes' }, TypeError, '`options.wasmBinary`'], [{ wasmBinary: [0, 97, 115, 109] }, TypeError, '`options.wasmBinary`'],
    [{ wasmBinary: new Uint8Array(16) }, RangeError, '`options.wasmBinary`'], [{ wasmBinary: new Float64Array(4) }, TypeError, '`options.wasmBinary`'],
    [{ simd: false, wasmBinary: new Uint8Array(wasm).subarray(0, 100) }, RangeError, '`options.wasmBinary`'],
  ];
  for (const [options, Kind, name] of refused) {
    const p = createQuatkit(options);
    assert.ok(p instanceof Promise, `createQuatkit(${safe(options)}) returns a promise`);
    await assert.rejects(p, (e) => e instanceof Kind && e.message.startsWith('createQuatkit: ') && e.message.includes(name), safe(options));
  }
  // Accepted: the right bytes for the build asked for, and {} / an unknown key (ignored).
  const qk = await createQuatkit({ simd: false, wasmBinary: new Uint8Array(wasm) });
  assert.equal(qk.build, 'scalar');
  assert.deepEqual(qk.multiply(qk.identity(), { w: 0, x: 1, y: 0, z: 0 }), { w: 0, x: 1, y: 0, z: 0 });
  assert.equal((await createQuatkit({ colour: 'red' })).multiply.length, 3);
  // QuatkitError is an Error with the core's code.
  const e = new QuatkitError('m', 'zero_norm', 3);
  assert.ok(e instanceof Error && e.name === 'QuatkitError' && e.code === 'zero_norm' && e.position === 3);
});

test('each problem the sweep found, as a fixed case', async () => {
  const qk = await createQuatkit({});
  const named = (Kind, fn, name) => (e) => e instanceof Kind && e.message.startsWith(`${fn}: `) && e.message.includes(`\`${name}`);
  // A length whose byte count passes 2^32 reached malloc wrapped (2^32 + 8 bytes → 8): a tiny block for a huge array.
  for (const n of [2 ** 29 + 1, 2 ** 30, 2 ** 32]) assert.throws(() => qk.allocF64(n), named(RangeError, 'allocF64', 'length'));
  assert.throws(() => qk.allocF32(2 ** 30 + 1), named(RangeError, 'allocF32', 'length'));
  // A view of wasm memory that no HeapArray owns: the kernel would have written over the module's data.
  const h = qk.allocF64(8);
  const stray = new Float64Array(h.array.buffer, 0, 4);
  assert.throws(() => qk.normalizeArray(Float64Array.of(1, 0, 0, 0), { out: stray }), named(RangeError, 'normalizeArray', 'options.out'));
  assert.throws(() => qk.multiplyPairs(stray, stray), named(RangeError, 'multiplyPairs', 'a'));
  // An out overlapping an input by half an element would read what it had overwritten; exactly in place is fine.
  const a = h.array.subarray(0, 4), b = h.array.subarray(4, 8);
  a.set([0.5, 0.5, 0.5, 0.5]);
  b.set([1, 0, 0, 0]);
  assert.deepEqual(Array.from(qk.normalizeArray(a, { out: a })), [0.5, 0.5, 0.5, 0.5]);
  assert.throws(() => qk.normalizeArray(h.array.subarray(0, 4), { out: h.array.subarray(2, 6) }), named(RangeError, 'normalizeArray', 'options.out'));
  h.dispose();
  // A bad `out` is reported before the math (normalize(0) is a QuatkitError), and a frozen one by name.
  assert.throws(() => qk.normalize({ w: 0, x: 0, y: 0, z: 0 }, 'x'), named(TypeError, 'normalize', 'out'));
  assert.throws(() => qk.multiply(qk.identity(), qk.identity(), Object.freeze({ w: 0, x: 0, y: 0, z: 0 })), named(TypeError, 'multiply', 'out'));
  const getterOnly = { get w() { return 0; }, x: 0, y: 0, z: 0 };
  assert.throws(() => qk.inverse(qk.identity(), getterOnly), named(TypeError, 'inverse', 'out'));
  // Messages that failed on the value they describe, or named the wrong thing.
  assert.throws(() => qk.fromEuler(new DataView(new ArrayBuffer(24)), 'xyz'), named(TypeError, 'fromEuler', 'angles'));
  assert.throws(() => new qk.HeapArray(detachedF64(2), 2), named(RangeError, 'HeapArray', 'kind'));
  assert.throws(() => qk.squadKeys([qk.identity()], 0, 0.5), (e) => e instanceof QuatkitError && e.code === 'invalid_argument');
  // The core: finite input, and a NaN (or inf) came back unannounced.
  const d = Number.MIN_VALUE;
  const aa = qk.toAxisAngle({ w: d, x: -d, y: d, z: 0 });
  assert.ok(Math.abs(Math.hypot(aa.axis.x, aa.axis.y, aa.axis.z) - 1) < 1e-15 && Number.isFinite(aa.angle), 'to_axis_angle of a subnormal q');
  assert.throws(() => qk.inverse({ w: d, x: -d, y: d, z: 0 }), (e) => e instanceof QuatkitError && e.code === 'non_finite');
  assert.ok(qk.isUnit(qk.randomRotation(0.5, Number.MAX_VALUE, -Number.MAX_VALUE)), 'random_rotation with huge u2, u3');
  const u = { w: 0.5, x: 0.5, y: 0.5, z: 0.5 };
  assert.ok(qk.isUnit(qk.squadKeys([qk.identity(), u, qk.identity()], 1, Number.MAX_VALUE)), 'squad with huge t');
  assert.ok(qk.isUnit(qk.integrate({ w: Number.MAX_VALUE, x: -Number.MAX_VALUE, y: Number.MAX_VALUE, z: 1 }, [0.2, 0.6, 0.5], 0.6, 'body')), 'integrate a huge q');
});
