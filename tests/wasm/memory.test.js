// Memory: nothing leaks and nothing dangles.
//   - the wasm heap does not grow over 1,000,000 mixed calls, error paths included;
//   - HeapArray views stay valid after memory growth;
//   - dispose() frees (100,000 alloc/dispose cycles without growth);
//   - the staging buffers of copy-in/copy-out batch calls are released;
//   - the FinalizationRegistry frees forgotten heap arrays.
// The heap is measured through the public API: qk.heapBytes(), the bytes
// malloc'd and not yet freed, so a single leaked allocation of any size
// shows (the memory's size would only show a leak once it forced growth).
// Each test uses a fresh instance.
import { test, beforeEach } from 'node:test';
import assert from 'node:assert/strict';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { createQuatkit, QuatkitError } from 'quatkit';
import { createRng } from './support/rng.js';

let qk;
beforeEach(async () => {
  qk = await createQuatkit({}); // a fresh instance, not the shared one
});
const heap = () => qk.heapBytes();
const MiB = 1 << 20;

/**
 * A mixed workload: single operations, text, batches, and every kind of
 * error: [API function, call, the error it must throw or null].
 */
function workload(rng) {
  const a = rng.unitQuat(), b = rng.quat(), v = [rng.range(-1, 1), rng.range(-1, 1), rng.range(-1, 1)];
  const zero = { w: 0, x: 0, y: 0, z: 0 };
  const f64 = new Float64Array(8), f32 = new Float32Array(12);
  return [
    ['multiply', () => qk.multiply(a, b), null],
    ['rotate', () => qk.rotate(a, v), null],
    ['normalize', () => qk.normalize(b), null],
    ['slerp', () => qk.slerp(a, b, 0.3), null],
    ['toMat3', () => qk.toMat3(a), null],
    ['fromAxisAngle', () => qk.fromAxisAngle(v, 1.2), null],
    ['toEuler', () => qk.toEuler(a, 'ZYX'), null],
    ['fromEuler', () => qk.fromEuler(v, 'xyz'), null],
    ['inverse', () => qk.inverse(b), null],
    ['log', () => qk.log(b), null],
    ['exp', () => qk.exp(b), null],
    ['toRotationVector', () => qk.toRotationVector(a), null],
    ['format', () => qk.format(b), null],
    ['parse', () => qk.parse('[0.5, (0.5, -0.5, 0.5)]'), null],
    ['multiplyPairs', () => qk.multiplyPairs(f64, f64, { order: 'xyzw' }), null],
    ['rotateVectors', () => qk.rotateVectors(a, f32, { order: 'wxyz' }), null],
    ['mean', () => qk.mean([a, b]), null],
    // error paths: degenerate math (QuatkitError), bad arguments (TypeError / RangeError)
    ['normalize', () => qk.normalize(zero), QuatkitError],
    ['inverse', () => qk.inverse(zero), QuatkitError],
    ['fromAxisAngle', () => qk.fromAxisAngle([0, 0, 0], 1), QuatkitError],
    ['parse', () => qk.parse('[1, (2, 3)'), QuatkitError],
    ['fromMat3', () => qk.fromMat3([1, 0, 0, 0, 1, 0, 0, 0, -1]), QuatkitError],
    ['toEuler', () => qk.toEuler(a, 'xxz'), Error],
    ['multiply', () => qk.multiply(a, [1, 0, 0, 0]), TypeError],
    ['rotate', () => qk.rotate(a, [1, NaN, 0]), RangeError],
    ['slerp', () => qk.slerp(a, b, Infinity), RangeError],
    ['mean', () => qk.mean([]), Error],
    ['multiplyPairs', () => qk.multiplyPairs(f64, new Float64Array(4), { order: 'xyzw' }), RangeError],
  ];
}

function runMixed(calls, seed, { verify = false } = {}) {
  const rng = createRng(seed);
  let errors = 0;
  let ops = workload(rng);
  for (let k = 0; k < calls; ++k) {
    if (k % 1000 === 0) ops = workload(rng); // fresh inputs now and then
    const [name, call, expected] = ops[k % ops.length];
    try {
      call();
      if (verify) assert.equal(expected, null, `${name} must throw ${expected?.name}`);
    } catch (e) {
      if (e instanceof assert.AssertionError) throw e;
      if (verify && !(expected !== null && e instanceof expected)) throw e;
      ++errors;
    }
  }
  return errors;
}

test('the heap is stable over 1,000,000 mixed calls, error paths included, and the module still works', () => {
  const missing = [...new Set(workload(createRng(0)).map(([name]) => name))].filter((name) => typeof qk[name] !== 'function');
  assert.deepEqual(missing, [], 'API functions of the workload');
  // warm up (first-use allocations: staging buffers), checking that every call succeeds or fails as it must
  runMixed(30_000, 1, { verify: true });
  const before = heap();
  const errors = runMixed(1_000_000, 2);
  const after = heap();
  assert.ok(errors > 350_000, `error paths exercised: ${errors}`);
  assert.equal(after, before, `heap grew from ${before} to ${after} bytes over 1,000,000 calls`);
  assert.deepEqual(qk.multiply(qk.identity(), { w: 0, x: 1, y: 0, z: 0 }), { w: 0, x: 1, y: 0, z: 0 });
});

test('HeapArray views stay valid after memory growth', () => {
  const rng = createRng(3);
  const n = 1000;
  const qs = qk.allocF64(4 * n), vs = qk.allocF32(3 * n), out = qk.allocF32(3 * n);
  for (let i = 0; i < n; ++i) qs.array.set(qk.toArray(rng.unitQuat(), 'xyzw'), 4 * i);
  vs.array.set(Float32Array.from({ length: 3 * n }, () => rng.range(-1, 1)));
  const before = heap();
  const oldView = qs.array;
  const snapshot = Float64Array.from(qs.array);
  // force growth: allocate well past the current size
  const big = [];
  while (heap() < before + 64 * MiB) big.push(qk.allocF64(4 * MiB / 8));
  assert.ok(heap() > before, 'the heap grew');
  assert.equal(oldView.length, 0, 'a view taken before growth is detached (re-read .array)');
  assert.deepEqual(Float64Array.from(qs.array), snapshot, 'the data survived the growth');
  assert.equal(qs.array.buffer, big[0].array.buffer, 'the fresh view is on the current memory');
  // and it is still usable for zero-copy batch calls
  const q0 = qk.fromXYZW(qs.array.subarray(0, 4));
  qk.rotateVectors(q0, vs.array, { order: 'xyzw', out: out.array });
  const r = qk.rotate(q0, Array.from(vs.array.subarray(9, 12)));
  for (const [k, c] of ['x', 'y', 'z'].entries()) assert.ok(Math.abs(out.array[9 + k] - r[c]) < 1e-6, `rotated vector 3, ${c}`);
  qk.normalizeArray(qs.array, { order: 'xyzw', out: qs.array });
  // HeapArrays themselves as operands: the result is a new HeapArray, valid across a further growth
  const product = qk.multiplyPairs(qs, qs, { order: 'xyzw' });
  assert.ok(product instanceof qk.HeapArray && product.length === 4 * n, 'a HeapArray result');
  const q1 = qk.fromXYZW(qs.array.subarray(0, 4)); // normalized above
  const expected = qk.toArray(qk.multiply(q1, q1), 'xyzw');
  const firstFour = () => Array.from(product.array.subarray(0, 4));
  assert.deepEqual(firstFour(), expected);
  big.push(qk.allocF64(16 * MiB / 8));
  assert.deepEqual(firstFour(), expected, 'still readable after another growth');
  product.dispose();
  for (const h of big) h.dispose();
  for (const h of [qs, vs, out]) h.dispose();
  assert.equal(qs.disposed, true);
  assert.throws(() => qs.array, TypeError, 'a disposed array refuses access');
});

test('dispose() frees: 100,000 alloc/dispose cycles without growth', () => {
  const sizes = [1, 4, 16, 1000, 4096, 30_000];
  for (const n of sizes) qk.allocF64(n).dispose(); // warm up the allocator's size classes
  const before = heap();
  for (let k = 0; k < 100_000; ++k) {
    const h = k % 2 ? qk.allocF32(sizes[k % sizes.length]) : qk.allocF64(sizes[k % sizes.length]);
    h.array[0] = k;
    h.dispose();
    h.dispose(); // idempotent
  }
  assert.equal(heap(), before, 'heap size after 100,000 alloc/dispose cycles');
});

test('copy-in batch calls release their staging buffers (10,000 calls of varying sizes)', () => {
  const rng = createRng(4);
  const maxN = 5000;
  const data = {
    q64: new Float64Array(4 * maxN).map(() => rng.range(-1, 1)),
    q32: new Float32Array(4 * maxN).map(() => rng.range(-1, 1)),
    v64: new Float64Array(3 * maxN).map(() => rng.range(-1, 1)),
    v32: new Float32Array(3 * maxN).map(() => rng.range(-1, 1)),
    t64: new Float64Array(maxN).map(() => rng.float()),
  };
  const q = rng.unitQuat();
  const call = (k, n) => {
    const q64 = data.q64.subarray(0, 4 * n), q32 = data.q32.subarray(0, 4 * n);
    const order = k % 2 ? 'xyzw' : 'wxyz';
    switch (k % 8) {
      case 0: return qk.rotateVectors(q, data.v64.subarray(0, 3 * n), { order });
      case 1: return qk.rotateVectorsEach(q32, data.v32.subarray(0, 3 * n), { order });
      case 2: return qk.multiplyPairs(q64, q64, { order });
      case 3: return qk.slerpPairs(q32, q32, 0.25, { order });
      case 4: return qk.slerpPairs(q64, q64, data.t64.subarray(0, n), { order });
      case 5: return qk.normalizeArray(q32, { order });
      case 6: return qk.toMat3Array(q64, { order });
      default: return qk.toMat4Array(q32, { order, out: new Float32Array(16 * n) });
    }
  };
  for (let k = 0; k < 16; ++k) call(k, maxN); // warm up at the largest size
  const before = heap();
  for (let k = 0; k < 10_000; ++k) {
    const n = k % 10 === 0 ? maxN : rng.int(300);
    const r = call(k, n);
    assert.ok(ArrayBuffer.isView(r), 'a typed array comes back');
  }
  assert.equal(heap(), before, 'heap size after 10,000 copy-in batch calls');
});

test('forgotten heap arrays are freed by the FinalizationRegistry', async () => {
  setFlagsFromString('--expose-gc');
  const gc = runInNewContext('gc');
  const before = heap();
  // 400 MiB allocated in all, never disposed; the registry must give it back as they are collected
  for (let k = 0; k < 100; ++k) {
    qk.allocF64(4 * MiB / 8).array[0] = k;
    if (k % 10 === 9) {
      gc();
      await new Promise((resolve) => setTimeout(resolve, 0));
    }
  }
  const grown = heap() - before;
  assert.ok(grown <= 64 * MiB, `the heap grew by ${grown / MiB} MiB for 400 MiB of forgotten arrays`);
});
