// A batch call whose operands are HeapArrays of this instance and whose
// `options.out` is one takes an allocation-free path (wasm/js/batch.js,
// heapCount): no operand records, no staging of the data, no closures.  It
// must be the general path in every observable way: the same results bit for
// bit (the general path is reached here with ordinary typed arrays, copied
// in and out), in place too, in both orders and kinds, and the same errors —
// a NaN element, a size that does not match, a partial overlap, a disposed
// array, a float `t` or `q` beyond the float range — each of which the fast
// path either reports alike or leaves to the general path.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import createQuatkitDefault from 'quatkit';
import { createRng } from './support/rng.js';

let qk;
before(async () => {
  qk = await createQuatkitDefault();
});

const rng = createRng(0xba7c);
const n = 37;
/** Seeded data: unit quaternions (some not unit, one NaN when `nan`), vectors, parameters. */
function data(Kind, nan = false) {
  const quats = Kind.from(rng.unitQuats(n), (x, i) => (i % 9 === 0 ? 1.5 * x : x));
  const others = Kind.from(rng.unitQuats(n));
  if (nan) quats[4 * 11 + 2] = NaN;
  const mats = Kind.from(rng.f64(9 * n, 1)); // any matrices: fromMat3Array does not check them
  return { quats, others, vectors: Kind.from(rng.f64(3 * n, 2)), ts: Kind.from(rng.f64(n, 1)), mats };
}
const heapOf = (array) => {
  const h = (array instanceof Float32Array ? qk.allocF32 : qk.allocF64)(array.length);
  h.array.set(array);
  return h;
};
const q = { w: 0.5, x: -0.5, y: 0.5, z: 0.5 };
/** Each batch function as [name, width of its result per element, call(inputs, options)]. */
const calls = [
  ['rotateVectors', 3, (d, o) => qk.rotateVectors(q, d.vectors, o)],
  ['rotateVectorsEach', 3, (d, o) => qk.rotateVectorsEach(d.quats, d.vectors, o)],
  ['multiplyPairs', 4, (d, o) => qk.multiplyPairs(d.quats, d.others, o)],
  ['slerpPairs', 4, (d, o) => qk.slerpPairs(d.quats, d.others, 0.3, o)],
  ['slerpPairs (t per element)', 4, (d, o) => qk.slerpPairs(d.quats, d.others, d.ts, o)],
  ['normalizeArray', 4, (d, o) => qk.normalizeArray(d.quats, o)],
  ['toMat3Array', 9, (d, o) => qk.toMat3Array(d.quats, o)],
  ['toMat4Array', 16, (d, o) => qk.toMat4Array(d.quats, o)],
  ['rotateVectorsInverse', 3, (d, o) => qk.rotateVectorsInverse(q, d.vectors, o)],
  ['rotateVectorsInverseEach', 3, (d, o) => qk.rotateVectorsInverseEach(d.quats, d.vectors, o)],
  ['conjugateArray', 4, (d, o) => qk.conjugateArray(d.quats, o)],
  ['inverseArray', 4, (d, o) => qk.inverseArray(d.quats, o)],
  ['canonicalArray', 4, (d, o) => qk.canonicalArray(d.quats, o)],
  ['angularDistancePairs', 1, (d, o) => qk.angularDistancePairs(d.quats, d.others, o)],
  ['fromMat3Array', 4, (d, o) => qk.fromMat3Array(d.mats, o)],
  ['fromEulerArray', 4, (d, o) => qk.fromEulerArray(d.vectors, 'ZXZ', o)],
  ['toEulerArray', 3, (d, o) => qk.toEulerArray(d.quats, 'yxz', o)],
  ['fromRotationVectorArray', 4, (d, o) => qk.fromRotationVectorArray(d.vectors, o)],
  ['toRotationVectorArray', 3, (d, o) => qk.toRotationVectorArray(d.quats, o)],
];
const outcome = (f) => {
  try {
    return { value: Array.from(f()) };
  } catch (error) {
    return { error: `${error.constructor.name} ${error.code ?? ''} ${error.message}` };
  }
};
const bits = (values) => Array.from(new BigUint64Array(Float64Array.from(values).buffer));

for (const Kind of [Float32Array, Float64Array]) {
  for (const order of ['wxyz', 'xyzw']) {
    test(`${Kind.name}, ${order}: HeapArrays with \`out\` give the general path's results and errors, bit for bit`, () => {
      for (const nan of [false, true]) {
        const d = data(Kind, nan);
        for (const [name, width, call] of calls) {
          const general = outcome(() => call(d, { order, out: new Kind(width * n) }));
          const heaps = Object.fromEntries(Object.entries(d).map(([k, v]) => [k, heapOf(v)]));
          const out = (Kind === Float32Array ? qk.allocF32 : qk.allocF64)(width * n);
          const fast = outcome(() => {
            const r = call(heaps, { order, out });
            assert.equal(r, out, `${name}: returns \`out\``);
            return out.array;
          });
          if (general.value) assert.deepEqual(bits(fast.value ?? []), bits(general.value), `${name} (${nan ? 'a NaN element' : 'finite'}): the results differ`);
          else assert.equal(fast.error, general.error, `${name}: the errors differ`);
          if (width === 4 && !['slerpPairs (t per element)', 'fromMat3Array', 'fromEulerArray', 'fromRotationVectorArray'].includes(name)) {
            // In place: `out` is the first input itself.
            const inPlace = heapOf(d.quats);
            const r = outcome(() => (call({ ...heaps, quats: inPlace }, { order, out: inPlace }), inPlace.array));
            if (general.value) assert.deepEqual(bits(r.value), bits(general.value), `${name}: in place`);
            inPlace.dispose();
          }
          for (const h of [...Object.values(heaps), out]) h.dispose();
        }
      }
    });
  }
}

test('what the fast path does not take, the general path refuses as before (sizes, overlap, disposed, float range)', () => {
  const a = qk.allocF32(8), b = qk.allocF32(8), out = qk.allocF32(8), short = qk.allocF32(4), both = qk.allocF32(12);
  a.array.set([1, 0, 0, 0, 0, 1, 0, 0]);
  b.array.set(a.array);
  assert.throws(() => qk.multiplyPairs(a, short, { out }), /^RangeError: multiplyPairs: `b` must hold 2 elements/);
  assert.throws(() => qk.multiplyPairs(a, b, { out: short }), /^RangeError: multiplyPairs: `options.out` must have 8 numbers/);
  assert.throws(() => qk.multiplyPairs(a, b, { out: qk.allocF64(8) }), /^TypeError: multiplyPairs: `options.out` is a Float64Array but `a` is a Float32Array/);
  assert.throws(() => qk.normalizeArray(both.array.subarray(0, 8), { out: both.array.subarray(4, 12) }), /partially overlaps/);
  assert.throws(() => qk.rotateVectors({ w: 1e39, x: 0, y: 0, z: 0 }, qk.allocF32(3), { out: qk.allocF32(3) }), /^QuatkitError: rotateVectors: `q.w` = 1e\+39 is beyond the float range/);
  assert.throws(() => qk.slerpPairs(a, b, 1e39, { out }), /^QuatkitError: slerpPairs: `t` = 1e\+39 is beyond the float range/);
  assert.throws(() => qk.slerpPairs(a, b, NaN, { out }), /^RangeError: slerpPairs: `t` must be finite, got NaN/);
  out.dispose();
  assert.throws(() => qk.multiplyPairs(a, b, { out }), /^TypeError: multiplyPairs: `options.out` is a HeapArray that was disposed/);
  a.array[2] = NaN;
  assert.throws(() => qk.normalizeArray(a, { out: b }), (e) => e.name === 'QuatkitError' && e.code === 'non_finite' && e.position === 0 && /`quats`\[0\] has a NaN/.test(e.message));
});
