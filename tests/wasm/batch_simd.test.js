// The batch kernels whose SIMD build runs code of its own — normalizeArray's
// wasm SIMD kernel (wasm/src/batch_normalize.hpp: two doubles or four floats
// per root and division) and slerpPairs's staged polynomial body
// (core detail/slerp_block.hpp, vectorized by clang in the SIMD build only) —
// must give the scalar build's numbers bit for bit: every group size and
// remainder (N = 1 … 9 and 1000), both component orders, float and double,
// groups that mix common elements with zero, tiny, huge and subnormal ones
// (normalized's rare path), in place, and the same error for a NaN.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { createQuatkit } from 'quatkit';
import { createRng } from './support/rng.js';

let builds;
before(async () => {
  builds = [await createQuatkit({ simd: true }), await createQuatkit({ simd: false })];
  assert.deepEqual(builds.map((b) => b.build), ['simd', 'scalar']);
});

const rng = createRng(0x51d);
/** Bits of each value (so −0 and NaN payloads compare exactly). */
const bits = (array) => Array.from(new BigUint64Array(Float64Array.from(array).buffer), String);
/** 4n components: seeded random quaternions of any norm, the rare ones (zero, tiny, huge, subnormal) mixed in at seeded places. */
function quaternions(n, Kind) {
  const rare = Kind === Float32Array ? [0, 1e-25, 3e-39, 1e19] : [0, 1e-170, 5e-310, 1e160];
  const out = new Kind(4 * n);
  for (let i = 0; i < n; ++i) {
    const q = rng.unitQuat(), s = rng.float() < 0.2 ? rare[rng.int(rare.length)] : Math.pow(2, rng.range(-3, 3));
    out.set([q.w * s, q.x * s, q.y * s, q.z * s], 4 * i);
  }
  return out;
}
const sizes = [1, 2, 3, 4, 5, 7, 8, 9, 1000];

for (const Kind of [Float32Array, Float64Array]) {
  for (const order of ['wxyz', 'xyzw']) {
    test(`normalizeArray and slerpPairs, ${Kind.name} ${order}: the SIMD build equals the scalar build bit for bit, in place included`, () => {
      for (const n of sizes) {
        const a = quaternions(n, Kind), b = quaternions(n, Kind);
        const ts = Kind.from({ length: n }, (_, i) => [0, 1, 0.5, 1.5, -0.25][i % 7] ?? rng.float());
        const run = (qk) => [qk.normalizeArray(a, { order }), qk.slerpPairs(a, b, 0.3, { order }), qk.slerpPairs(a, b, ts, { order })];
        const [simd, scalar] = builds.map(run);
        simd.forEach((r, k) => assert.deepEqual(bits(r), bits(scalar[k]), `${['normalizeArray', 'slerpPairs', 'slerpPairs (t per pair)'][k]} n = ${n}`));
        // In place in each build (HeapArrays, out = the input): the same numbers.
        for (const qk of builds) {
          const heap = (Kind === Float32Array ? qk.allocF32 : qk.allocF64)(4 * n);
          heap.array.set(a);
          qk.normalizeArray(heap, { order, out: heap });
          assert.deepEqual(bits(heap.array), bits(simd[0]), `normalizeArray in place n = ${n} (${qk.build})`);
          heap.array.set(a);
          const other = (Kind === Float32Array ? qk.allocF32 : qk.allocF64)(4 * n);
          other.array.set(b);
          qk.slerpPairs(heap, other, 0.3, { order, out: heap });
          assert.deepEqual(bits(heap.array), bits(simd[1]), `slerpPairs in place n = ${n} (${qk.build})`);
          heap.dispose();
          other.dispose();
        }
      }
      // A NaN anywhere in a group: both builds refuse it, naming the same element.
      const a = quaternions(9, Kind);
      a[4 * 6 + 2] = NaN;
      const errors = builds.map((qk) => { try { qk.normalizeArray(a, { order }); } catch (e) { return e.message; } return 'no error'; });
      assert.match(errors[0], /^normalizeArray: .*6/);
      assert.equal(errors[0], errors[1]);
    });
  }
}
