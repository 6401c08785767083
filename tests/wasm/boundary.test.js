// The package's boundary with user code, attacked class by class:
//   - memory ownership: a view never outlives its memory (a child process
//     under --expose-gc runs the idioms that keep only a view); sizes near
//     2^31 bytes with the memory grown; what a failed call leaves behind;
//   - identity: lying typed arrays (a subclass or a Proxy whose `length`
//     says more) and forged HeapArrays (a prototype, a Proxy, a subclass
//     overriding `pointer`, another instance's) never reach a kernel;
//   - reentrancy and time of check: every argument of every function wrapped
//     in a Proxy that counts its reads and calls quatkit from inside each
//     one; `out` objects whose setters call quatkit; arrays that grow while
//     they are read; `next()` generators that call quatkit;
//   - messages: every refusal names the function and the argument, also for
//     the look-alikes above, detached and shrunk buffers, allocation failure,
//     a foreign wasmBinary and non-ASCII Euler strings.
// Each generator is seeded; each fixed case is a problem found on the way.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { createQuatkit, QuatkitError, simdSupported } from 'quatkit';
import { createRng } from './support/rng.js';
import { validArgs } from './support/valid_calls.js';
import { createRigid } from 'quatkit/rigid';
import { createMotion } from 'quatkit/motion';

const root = fileURLToPath(new URL('../..', import.meta.url));
const MiB = 1 << 20;
/** An error that starts with `fn: ` and names the argument `name` (in backquotes). */
const names = (Kind, fn, name) => (e) => {
  assert.ok(e instanceof Kind, `${fn}: a ${Kind.name} expected, got ${e?.name}: ${e?.message}`);
  assert.ok(e.message.startsWith(`${fn}: `), `the message names ${fn}: ${e.message}`);
  assert.ok(e.message.includes(`\`${name}`), `the message names \`${name}\`: ${e.message}`);
  return true;
};
/** A fixed computation through each path, to check an instance still works (compared with a fresh one). */
const knownGood = (qk) => [
  qk.multiply({ w: 0.5, x: 0.5, y: -0.5, z: 0.5 }, { w: Math.SQRT1_2, x: 0, y: Math.SQRT1_2, z: 0 }),
  qk.mean([qk.identity(), { w: 0, x: 1, y: 0, z: 0 }], [1, 3]),
  Array.from(qk.multiplyPairs(Float64Array.of(0.5, 0.5, -0.5, 0.5), Float64Array.of(0, 1, 0, 0))),
  qk.format(qk.parse('[0.25, (-1, 2, 0.5)]')),
];

// ---- memory ownership ----

test('a view keeps its memory: no block is freed or reused while a view of it is reachable (node --expose-gc)', () => {
  const r = spawnSync(process.execPath, ['--expose-gc', fileURLToPath(new URL('./support/ownership_child.mjs', import.meta.url))], { cwd: root, encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
  const results = JSON.parse(r.stdout.trim().split('\n').pop());
  assert.ok(Object.keys(results).length >= 6);
  for (const [idiom, { length, kept, bytes, intact, freedAfterDrop }] of Object.entries(results)) {
    assert.ok(length > 0, `${idiom}: a view of data`);
    assert.ok(kept >= bytes, `${idiom}: the block stays allocated while only the view is kept (${kept} bytes kept for a ${bytes}-byte view)`);
    assert.ok(intact, `${idiom}: the view still shows its own data after collection and churn`);
    assert.ok(freedAfterDrop, `${idiom}: once the view is dropped too, the block is freed`);
  }
});

test('views: lent views are Float32Array / Float64Array subclasses whose copies are ordinary arrays', async () => {
  const qk = await createQuatkit({});
  const h = qk.allocF64(8);
  const v = h.array;
  assert.ok(v instanceof Float64Array && v.constructor.name === 'HeapFloat64Array');
  assert.equal(v, h.array, 'the same view until the memory grows');
  assert.equal(v.subarray(2, 4).constructor, v.constructor, 'a subarray is lent too');
  assert.equal(v.subarray(-2).length, 2);
  for (const copy of [v.slice(), v.map((x) => x), Float64Array.from(v)]) assert.equal(Object.getPrototypeOf(copy), Float64Array.prototype);
  assert.equal(qk.allocF32(4).array.constructor.name, 'HeapFloat32Array');
  h.dispose();
  assert.throws(() => qk.normalizeArray(v), names(TypeError, 'normalizeArray', 'quats'), 'a view of a disposed HeapArray is refused');
});

/**
 * Fills the heap with HeapArrays until it is full, 64 MiB blocks first, then
 * 1 MiB, then 16 KiB ones (the memory grows to its maximum; the pages are
 * only touched by the allocator's headers).  Returns them, largest first.
 */
function fillHeap(qk) {
  const blocks = [];
  for (const scalars of [8 * MiB, MiB / 8, 2048]) {
    for (;;) {
      try {
        blocks.push(qk.allocF64(scalars));
      } catch (e) {
        assert.ok(e instanceof RangeError && e.message.startsWith('allocF64: ') && e.message.includes('`length`'), e.message);
        break;
      }
    }
  }
  return blocks;
}

test('sizes near 2^31 bytes, with the memory grown to its maximum: a RangeError naming the function, nothing left behind, the instance still works', async () => {
  const qk = await createQuatkit({});
  const expected = knownGood(await createQuatkit({}));
  // 2 GiB of floats (virtual memory: never touched, refused before any copy).
  let huge = new Float32Array(2 ** 29);
  for (const call of [
    () => qk.normalizeArray(huge),
    () => qk.toMat3Array(huge.subarray(0, 2 ** 29 - 4 * 7)),
    () => qk.rotateVectors(qk.identity(), huge.subarray(0, 3 * 2 ** 27)),
    () => qk.multiplyPairs(huge.subarray(0, 2 ** 28), huge.subarray(2 ** 28)),
    () => qk.slerpPairs(huge.subarray(0, 2 ** 28), huge.subarray(2 ** 28), 0.5),
  ]) {
    const before = qk.heapBytes();
    assert.throws(call, (e) => e instanceof RangeError && /^(normalizeArray|toMat3Array|rotateVectors|multiplyPairs|slerpPairs): /.test(e.message) && /wasm heap/.test(e.message), 'refused');
    assert.equal(qk.heapBytes(), before, 'nothing allocated');
    assert.deepStrictEqual(knownGood(qk), expected);
  }
  huge = null;
  for (const [n, fn] of [[2 ** 28, 'allocF64'], [2 ** 29, 'allocF32'], [2 ** 31 / 8 - 1, 'allocF64']]) {
    assert.throws(() => (fn === 'allocF64' ? qk.allocF64(n) : qk.allocF32(n)), names(RangeError, fn, 'length'));
  }
  // The memory grown to its maximum: every allocation that cannot fit names its function.
  const blocks = fillHeap(qk);
  assert.ok(blocks.length >= 20, `the heap held ${blocks.length} blocks of 64 MiB`);
  // Free one 64 MiB block: the 32 MiB result fits, but not the 32 MiB of staging its input then needs.
  blocks.shift().dispose();
  const quats = qk.allocF32(8 * MiB - 1024); // 4 KiB short of half of it, so the result of the same size fits
  const before = qk.heapBytes();
  assert.throws(() => qk.multiplyPairs(quats, new Float32Array(8 * MiB - 1024)), (e) => e instanceof RangeError && /^multiplyPairs: cannot allocate .* staging/.test(e.message), 'the staging cannot be allocated');
  // (At most the few bytes of the staging region it had: reserve frees the old region before asking for the new one.)
  assert.ok(qk.heapBytes() <= before, 'the result HeapArray allocated before the staging failed is released at once');
  const plug = qk.allocF32(8 * MiB); // where the result was: the heap is full again
  assert.throws(() => qk.mean(Array.from({ length: 200_000 }, () => qk.identity())), (e) => e instanceof RangeError && e.message.startsWith('mean: ') && /staging/.test(e.message));
  assert.ok(qk.heapBytes() <= before + 32 * MiB + 8);
  plug.dispose();
  for (const b of blocks) b.dispose();
  quats.dispose();
  assert.deepStrictEqual(knownGood(qk), expected, 'the instance works after the heap was full');
});

test('rotateVectors reads q once, before it measures or stages anything: a getter of q cannot detach `out` under a staged call', async () => {
  const qk = await createQuatkit({});
  const n = 1 << 18; // 3 MiB of vectors in f32: staged (more than the 1 MiB kept)
  const vectors = new Float32Array(3 * n);
  const base = qk.heapBytes();
  // The output's buffer is detached by a getter of q (which reads before anything is measured):
  // the call is refused without staging anything, where it used to stage 6 MiB and keep it.
  const out = new Float32Array(3 * n);
  let reads = 0;
  const q = { get w() { if (++reads === 2) structuredClone(out.buffer, { transfer: [out.buffer] }); return 1; }, x: 0, y: 0, z: 0 };
  const outcome = (() => {
    try {
      return qk.rotateVectors(q, vectors, { out });
    } catch (e) {
      return e;
    }
  })();
  assert.equal(reads, 1, 'q.w read once');
  assert.ok(outcome === out, 'q was read once, before anything was measured: the call succeeded');
  assert.equal(qk.heapBytes(), base, 'the staging is released');
});

// ---- identity: lying typed arrays, forged HeapArrays ----

test('lying typed arrays and forged HeapArrays never make a kernel write outside its block (seeded generator)', async () => {
  const qk = await createQuatkit({});
  const other = await createQuatkit({});
  const expected = knownGood(await createQuatkit({}));
  const rng = createRng(10);
  class LongF64 extends Float64Array { get length() { return 4 * super.length; } get byteLength() { return 4 * super.byteLength; } }
  class ShortF32 extends Float32Array { get length() { return 0; } }
  const liars = [
    ['a Float64Array subclass whose length says 4×', (h) => new LongF64(h.array.buffer, h.array.byteOffset, h.length)],
    ['a Float32Array subclass whose length says 0', () => new ShortF32(8)],
    ['a Proxy of a view whose length says 4×', (h) => new Proxy(h.array, { get: (t, k) => (k === 'length' ? 4 * t.length : k === 'byteLength' ? 4 * t.byteLength : Reflect.get(t, k)) })],
    ['a transparent Proxy of a typed array', () => new Proxy(new Float64Array(8), {})],
    ['an object with HeapArray.prototype', () => Object.create(qk.HeapArray.prototype, { kind: { value: 'f64' }, length: { value: 1 << 20 }, pointer: { value: 8 }, disposed: { value: false } })],
    ['a bare HeapArray-like object', () => ({ kind: 'f64', length: 1 << 20, pointer: 8, disposed: false, array: new Float64Array(8), constructor: qk.HeapArray })],
    ['a Proxy of a HeapArray', (h) => new Proxy(h, {})],
    ['a HeapArray subclass whose pointer is 8', () => new (class extends qk.HeapArray { get pointer() { return 8; } get length() { return 1 << 20; } })('f64', 8)],
    ['a HeapArray of another instance', () => other.allocF64(8)],
    ['a view of another instance', () => other.allocF64(8).array],
  ];
  const calls = [
    (x, h) => qk.normalizeArray(x, { out: x }),
    (x, h) => qk.normalizeArray(h, { out: x }),
    (x) => qk.multiplyPairs(x, x),
    (x) => qk.toMat4Array(x),
    (x, h) => qk.slerpPairs(h, h, x, { out: qk.allocF64(h.length) }),
    (x) => qk.rotateVectorsEach(x, x),
  ];
  let refused = 0;
  for (let k = 0; k < 200; ++k) {
    // A victim and its neighbours, written with a pattern the kernels would change.
    const [before, victim, after] = [qk.allocF64(8), qk.allocF64(8), qk.allocF64(8)];
    for (const h of [before, victim, after]) h.array.set([2, 0, 0, 0, 0, 2, 0, 0]);
    const [label, make] = rng.pick(liars);
    const call = rng.pick(calls);
    const x = make(victim);
    try {
      const r = call(x, victim);
      // Accepted (a view of another instance is an ordinary typed array): measured by the engine, not by the liar.
      if (r instanceof qk.HeapArray && r !== x) r.dispose();
    } catch (e) {
      assert.ok(e instanceof TypeError || e instanceof RangeError, `${label}: ${e.message}`);
      assert.match(e.message, /^(normalizeArray|multiplyPairs|toMat4Array|slerpPairs|rotateVectorsEach): `(quats|a|b|t|vectors|options\.out)/, label);
      ++refused;
    }
    for (const h of [before, after]) assert.deepEqual(Array.from(h.array), [2, 0, 0, 0, 0, 2, 0, 0], `${label}: a neighbour was written`);
    assert.deepStrictEqual(knownGood(qk), expected, `${label}: the instance still works`);
    for (const h of [before, victim, after]) h.dispose();
  }
  assert.ok(refused > 100, `${refused} refused`);
});

// ---- reentrancy and time of check ----

/**
 * `value` behind a Proxy that counts its reads per key and, at every read,
 * calls `reenter` (a quatkit call of its own).  Arrays and objects inside are
 * wrapped too, so the elements of a list are counted and reentrant as well.
 */
function reentrant(value, reenter, counts, path) {
  if (typeof value !== 'object' || value === null || ArrayBuffer.isView(value)) return value;
  const inner = Array.isArray(value) ? value.map((x, i) => reentrant(x, reenter, counts, `${path}[${i}]`)) : value;
  return new Proxy(inner, {
    get(target, key, receiver) {
      if (typeof key === 'string') {
        const where = `${path}.${key}`;
        counts.set(where, (counts.get(where) ?? 0) + 1);
        reenter();
      }
      return Reflect.get(target, key, receiver);
    },
  });
}

/**
 * Calls every function of `qk` 20 times with validArgs wrapped so that each
 * read of an argument (or of a property of it) runs one of `others` — a call
 * of the same instance through a path that shares its state — and counts the
 * reads; each result must be that of `plainQk` on the plain arguments.
 * Returns the number of calls checked.
 */
function reentrancySweep(qk, plainQk, rng, others) {
  const fns = Object.keys(qk).filter((k) => typeof qk[k] === 'function' && !['HeapArray', 'heapBytes', 'allocF32', 'allocF64'].includes(k));
  let checked = 0;
  for (const name of fns) {
    for (let k = 0; k < 20; ++k) {
      const args = validArgs(name, rng);
      const counts = new Map();
      const wrapped = args.map((a, i) => reentrant(a, () => rng.pick(others)(), counts, `arg${i}`));
      const run = (api, xs) => {
        try {
          return { value: api[name](...xs) };
        } catch (error) {
          return { error };
        }
      };
      const plain = run(plainQk, args.map((a) => (ArrayBuffer.isView(a) ? a.slice() : a)));
      const got = run(qk, wrapped);
      if ('error' in plain) {
        assert.ok('error' in got && got.error.constructor === plain.error.constructor && got.error.message === plain.error.message, `${name}: ${got.error?.message ?? 'returned'} vs ${plain.error.message}`);
      } else {
        assert.ok(!('error' in got), `${name}: threw ${got.error?.message}`);
        const values = (r) => (ArrayBuffer.isView(r) ? Array.from(r) : r instanceof qk.HeapArray || r instanceof plainQk.HeapArray ? Array.from(r.array) : r);
        if (name !== 'randomRotation' || typeof args[0] === 'number') assert.deepStrictEqual(values(got.value), values(plain.value), `${name}: the result changed`);
      }
      for (const [where, count] of counts) assert.ok(count <= 1, `${name}: ${where} read ${count} times`);
      ++checked;
    }
  }
  return checked;
}

test('every function reads each argument exactly once, and getters that call quatkit do not change any result (seeded sweep)', async () => {
  const qk = await createQuatkit({});
  const plainQk = await createQuatkit({});
  const rng = createRng(1010);
  // The reentrant calls: every path that shares state (output area, scratch, staging, packing, batch).
  const others = [
    () => qk.multiply(rng.quat(), rng.quat()), () => qk.rotate(rng.unitQuat(), [1, 2, 3]), () => qk.fromTwoVectors([1, 0, 0], rng.vec3(1)),
    () => qk.mean([rng.unitQuat(), rng.unitQuat()], [1, 2]), () => qk.squadKeys([rng.unitQuat(), rng.unitQuat(), rng.unitQuat()], 1, 0.5),
    () => qk.toEuler(rng.unitQuat(), 'ZYX'), () => qk.fromMat3(qk.toMat3(rng.unitQuat())), () => qk.randomRotation(() => 0.5),
    () => qk.multiplyPairs(rng.f64(8), rng.f64(8)), () => qk.allocF64(64).dispose(), () => qk.format(rng.quat()),
  ];
  assert.ok(reentrancySweep(qk, plainQk, rng, others) >= 20 * 60);
});

test('quatkit/rigid and quatkit/motion: every function reads each argument once; getters that call the same instance do not change any result', async () => {
  const rng = createRng(1011);
  const rk = await createRigid({});
  const p = () => ({ rotation: rng.unitQuat(), translation: rng.vec3(2) });
  const rigidOthers = [
    () => rk.composePoses(p(), p()), () => rk.poseToMat4(p()), () => rk.parsePose('{q: [1, (0, 0, 0)], t: (1, 2, 3)}'), () => rk.formatPose(p()),
    () => rk.blendDualQuats([rk.dualQuatFromPose(p()), rk.dualQuatFromPose(p())], [1, 2]), () => rk.transformPoints(p(), rng.f64(9)),
    () => rk.skinLinear(rng.f64(3), Uint8Array.of(0, 0, 0, 0), Float64Array.of(1, 0, 0, 0), Float64Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1)),
    () => rk.allocF64(64).dispose(),
  ];
  const rigidChecked = reentrancySweep(rk, await createRigid({}), rng, rigidOthers);
  const mk = await createMotion({});
  const motionOthers = [
    () => mk.sampleTrack(Float64Array.of(0, 1), rng.unitQuats(2), Float64Array.of(0.25, 0.75)), () => mk.rotationSpline(Float64Array.of(0, 1, 3), rng.unitQuats(3), 2),
    () => mk.rotateTowards(rng.unitQuat(), rng.unitQuat(), 0.1), () => mk.angularVelocities(Float64Array.of(0, 1, 2), rng.unitQuats(3)),
    () => mk.gltfSample(Float32Array.of(0, 1), Float32Array.of(0, 0, 0, 1, 0, 0, 1, 0), 'LINEAR', 0.5), () => mk.allocF64(64).dispose(),
  ];
  const motionChecked = reentrancySweep(mk, await createMotion({}), rng, motionOthers);
  assert.ok(rigidChecked >= 20 * 39 && motionChecked >= 20 * 7, `${rigidChecked} rigid, ${motionChecked} motion calls`);
});

test('`out` whose setters call quatkit (reactive stores): the result written is the plain one, every component of it', async () => {
  const qk = await createQuatkit({});
  const rng = createRng(11);
  const withOut = {
    multiply: (o) => [rng.quat(), rng.quat(), o], add: (o) => [rng.quat(), rng.quat(), o], conjugate: (o) => [rng.quat(), o],
    inverse: (o) => [rng.quat(), o], normalize: (o) => [rng.quat(), o], canonical: (o) => [rng.quat(), o], negate: (o) => [rng.quat(), o],
    compose: (o) => [rng.unitQuat(), rng.unitQuat(), o], slerp: (o) => [rng.unitQuat(), rng.unitQuat(), 0.3, o],
    nlerp: (o) => [rng.unitQuat(), rng.unitQuat(), 0.3, 'longest', o], rotate: (o) => [rng.unitQuat(), [1, 2, 3], o],
    rotateSandwich: (o) => [rng.quat(), [1, 2, 3], o], rotateInverse: (o) => [rng.unitQuat(), [3, 2, 1], o],
  };
  for (const [name, make] of Object.entries(withOut)) {
    for (let k = 0; k < 30; ++k) {
      const seen = {};
      // Each write calls quatkit first (overwriting its output area, growing the memory now and then).
      const target = {};
      const o = new Proxy(target, {
        set(t, key, value) {
          qk.multiply(rng.quat(), rng.quat());
          if (k % 10 === 0) qk.allocF64(4 * MiB).dispose();
          seen[key] = value;
          t[key] = value;
          return true;
        },
      });
      const args = make(o);
      const plain = qk[name](...args.map((a) => (a === o ? undefined : a)));
      assert.equal(qk[name](...args), o);
      assert.deepStrictEqual({ ...target }, plain, `${name}: the components written`);
    }
  }
});

test('time of check: arrays that grow while read, getters that dispose or shrink what was checked, next() that calls quatkit', async () => {
  const qk = await createQuatkit({});
  const u = (a) => qk.fromAxisAngle([0, 0, 1], a);
  // squadKeys / mean / makeSignConsistent: the list grows while its first element is read; its length was read once.
  const growing = (list, extra) => {
    const first = list[0];
    list[0] = { get w() { list.push(...extra); return first.w; }, x: first.x, y: first.y, z: first.z };
    return list;
  };
  const keys = () => [u(0.1), u(0.7), u(1.3)];
  assert.deepEqual(qk.squadKeys(growing(keys(), [u(2), u(3), u(-1)]), 1, 0.5), qk.squadKeys(keys(), 1, 0.5));
  assert.deepEqual(qk.mean(growing(keys(), [u(2)])), qk.mean(keys()));
  assert.deepEqual(qk.makeSignConsistent(growing(keys(), [u(2)])), qk.makeSignConsistent(keys()));
  // rotateVectors: q is read once, before `vectors` is measured; a getter cannot dispose vectors under the kernel.
  const vectors = qk.allocF64(3 * 4);
  vectors.array.set([1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1]);
  let reads = 0;
  const q = { get w() { if (++reads > 1) vectors.dispose(); return Math.SQRT1_2; }, x: 0, y: 0, z: Math.SQRT1_2 };
  const r = qk.rotateVectors(q, vectors);
  assert.equal(reads, 1);
  assert.equal(vectors.disposed, false);
  const plain = qk.rotateVectors({ w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 }, Float64Array.from(vectors.array));
  assert.deepEqual(Array.from(r.array), Array.from(plain));
  // A resizable buffer shrunk by a getter of options: measured after options were read, so the shrink is seen.
  const buffer = new ArrayBuffer(64, { maxByteLength: 64 });
  const data = new Float64Array(buffer, 0, 8);
  data.set([1, 0, 0, 0, 0, 1, 0, 0]);
  const options = { get order() { buffer.resize(16); return 'wxyz'; } };
  assert.throws(() => qk.normalizeArray(data, options), names(TypeError, 'normalizeArray', 'quats'));
  // randomRotation(next): next() calls randomRotation with its own generator; the draws stay the caller's.
  const draws = [0.25, 0.5, 0.75];
  let i = 0;
  const next = () => {
    qk.randomRotation(() => 0.9);
    return draws[i++];
  };
  assert.deepEqual(qk.randomRotation(next), qk.randomRotation(...draws));
  // fromTwoVectors: a getter of `to` calls quatkit, which reads vectors of its own.
  const to = { get x() { qk.fromTwoVectors([0, 1, 0], [0, 0, 1]); return 0; }, y: 1, z: 0 };
  assert.deepEqual(qk.fromTwoVectors([1, 0, 0], to), qk.fromTwoVectors([1, 0, 0], [0, 1, 0]));
});

// ---- messages ----

test('messages name the function and the argument: look-alikes, other instances, detached and shrunk buffers, allocation failure', async () => {
  const qk = await createQuatkit({});
  const other = await createQuatkit({});
  const proxyF64 = (n) => new Proxy(new Float64Array(n), {});
  assert.throws(() => qk.normalizeArray(proxyF64(4)), names(TypeError, 'normalizeArray', 'quats'));
  assert.throws(() => qk.multiplyPairs(Float64Array.of(1, 0, 0, 0), proxyF64(4)), names(TypeError, 'multiplyPairs', 'b'));
  assert.throws(() => qk.rotate(qk.identity(), proxyF64(3)), names(TypeError, 'rotate', 'v'));
  assert.throws(() => qk.fromWXYZ(proxyF64(4)), names(TypeError, 'fromWXYZ', 'array'));
  assert.throws(() => qk.fromMat3(proxyF64(9)), names(TypeError, 'fromMat3', 'm'));
  assert.throws(() => qk.mean([qk.identity()], proxyF64(1)), names(TypeError, 'mean', 'weights'));
  assert.throws(() => qk.normalizeArray(proxyF64(4)), /posing as a Float64Array/);
  const h = qk.allocF64(4);
  assert.throws(() => qk.toMat3Array(new Proxy(h, {})), (e) => names(TypeError, 'toMat3Array', 'quats')(e) && /only looks like a HeapArray/.test(e.message));
  assert.throws(() => qk.toMat3Array({ kind: 'f64', length: 4, pointer: h.pointer, constructor: qk.HeapArray }), names(TypeError, 'toMat3Array', 'quats'));
  assert.throws(() => qk.toMat3Array(other.allocF64(4)), (e) => names(TypeError, 'toMat3Array', 'quats')(e) && /another quatkit instance/.test(e.message));
  assert.throws(() => qk.normalizeArray(h, { out: other.allocF64(4) }), names(TypeError, 'normalizeArray', 'options.out'));
  // Detached and shrunk buffers.
  const detached = new Float64Array(4);
  structuredClone(detached.buffer, { transfer: [detached.buffer] });
  const shrunk = new Float64Array(new ArrayBuffer(32, { maxByteLength: 32 }), 0, 4);
  shrunk.buffer.resize(8);
  for (const bad of [detached, shrunk]) {
    assert.throws(() => qk.normalizeArray(bad), (e) => names(TypeError, 'normalizeArray', 'quats')(e) && /detached or was shrunk/.test(e.message));
    assert.throws(() => qk.fromWXYZ(bad), (e) => names(TypeError, 'fromWXYZ', 'array')(e) && /detached or was shrunk/.test(e.message));
    assert.throws(() => qk.rotate(qk.identity(), bad), names(TypeError, 'rotate', 'v'));
    assert.throws(() => qk.normalizeArray(Float64Array.of(1, 0, 0, 0), { out: bad }), names(TypeError, 'normalizeArray', 'options.out'));
  }
  // Getters and traps that throw while a message is made: the message still comes.
  const revoked = Proxy.revocable({}, {});
  revoked.revoke();
  assert.throws(() => qk.normalizeArray(revoked.proxy), names(TypeError, 'normalizeArray', 'quats'));
  // Allocation failure names the function (staging used to say "quatkit: cannot allocate").
  const blocks = fillHeap(qk);
  assert.throws(() => qk.multiplyPairs(new Float64Array(16 * MiB), new Float64Array(16 * MiB)), (e) => e instanceof RangeError && e.message.startsWith('multiplyPairs: '));
  assert.throws(() => qk.allocF32(32 * MiB), names(RangeError, 'allocF32', 'length'));
  for (const b of blocks) b.dispose();
  h.dispose();
});

test('a sealed, frozen or non-extensible `out` is not half written before the error; other refused writes name `out`', async () => {
  const qk = await createQuatkit({});
  const a = { w: 0.5, x: 0.5, y: 0.5, z: 0.5 };
  const sealed = Object.seal({ w: 7, x: 8 });
  assert.throws(() => qk.multiply(a, a, sealed), names(TypeError, 'multiply', 'out'));
  assert.deepEqual(sealed, { w: 7, x: 8 });
  const closed = Object.preventExtensions({ x: 1, y: 2 });
  assert.throws(() => qk.rotate(qk.identity(), [1, 2, 3], closed), names(TypeError, 'rotate', 'out'));
  assert.deepEqual(closed, { x: 1, y: 2 });
  const frozen = Object.freeze({ w: 1, x: 2, y: 3, z: 4 });
  assert.throws(() => qk.normalize(a, frozen), names(TypeError, 'normalize', 'out'));
  assert.deepEqual(frozen, { w: 1, x: 2, y: 3, z: 4 });
  const frozenArray = Object.freeze([1, 2, 3]);
  assert.throws(() => qk.rotate(qk.identity(), [3, 2, 1], frozenArray), names(TypeError, 'rotate', 'out'));
  assert.deepEqual(frozenArray, [1, 2, 3]);
  // A component that refuses on its own (documented: the ones before it are written) is still named.
  const lastReadOnly = Object.defineProperty({ w: 1, x: 2, y: 3 }, 'z', { value: 4, writable: false, enumerable: true });
  assert.throws(() => qk.normalize(a, lastReadOnly), names(TypeError, 'normalize', 'out'));
  const throwingSetter = { w: 0, x: 0, y: 0, set z(v) { throw new Error('no'); } };
  assert.throws(() => qk.slerp(a, qk.identity(), 0.5, throwingSetter), (e) => names(TypeError, 'slerp', 'out')(e) && /no/.test(e.message));
});

test('Euler conventions with non-ASCII letters are judged by their length in UTF-16 units', async () => {
  const qk = await createQuatkit({});
  const letters = /may contain only x, y, z/;
  const three = /must be exactly 3 letters/;
  for (const [seq, why] of [['xyé', letters], ['éyz', letters], ['XÝZ', letters], ['xé', three], ['é', three], ['xy😀', three], ['😀z', letters], ['ｘｙｚ', letters]]) {
    for (const call of [() => qk.toEuler(qk.identity(), seq), () => qk.fromEuler([0, 0, 0], seq)]) {
      assert.throws(call, (e) => e instanceof RangeError && /^(toEuler|fromEuler): `seq`/.test(e.message) && why.test(e.message), `${seq}: ${why}`);
    }
  }
});

test('createQuatkit: a foreign wasmBinary is named; qk.build is the build actually loaded', async () => {
  const probe = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 127, 3, 2, 1, 0, 7, 5, 1, 1, 102, 0, 0, 10, 6, 1, 4, 0, 65, 7, 11]); // exports f() = 7
  await assert.rejects(createQuatkit({ wasmBinary: probe }), (e) => e instanceof RangeError && e.message.startsWith('createQuatkit: `options.wasmBinary` is not a quatkit build'));
  await assert.rejects(createQuatkit({ wasmBinary: new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0]) }), (e) => e instanceof RangeError && e.message.includes('`options.wasmBinary`'));
  const dist = (f) => new Uint8Array(readFileSync(new URL(`../../dist/${f}`, import.meta.url)));
  assert.equal((await createQuatkit({ simd: false })).build, 'scalar');
  if (simdSupported) {
    assert.equal((await createQuatkit({ simd: true })).build, 'simd');
    // The SIMD glue handed the scalar binary: it runs, and says which binary it runs.
    const mixed = await createQuatkit({ simd: true, wasmBinary: dist('quatkit_scalar.wasm') });
    assert.equal(mixed.build, 'scalar');
    assert.deepEqual(mixed.multiply(mixed.identity(), { w: 0, x: 1, y: 0, z: 0 }), { w: 0, x: 1, y: 0, z: 0 });
  }
  const e = new QuatkitError('m', 'zero_norm');
  assert.equal(e.position, 0);
});
