// The batch functions of quatkit/batch_algebra.hpp and batch_conversions.hpp
// through the package: element i of each is the scalar function's result on
// element i, bit for bit — for Float64Array data the JS function of the same
// name, for Float32Array data that result (on the float inputs) rounded to
// float once, as wasm/src/batch_kernels.cpp computes it — in both component
// orders, on seeded random inputs and the named edge cases (identity, 180°,
// −q, non-unit, tiny, huge, zero; gimbal lock in all 24 Euler conventions),
// through typed arrays and through HeapArrays; with { degrees: true } the
// single functions with { degrees: true }.  NaN, bad conventions, bad
// lengths and kinds are refused as the other batch functions refuse them.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import createQuatkitDefault, { QuatkitError } from 'quatkit';
import { createRng } from './support/rng.js';

let qk;
before(async () => {
  qk = await createQuatkitDefault();
});

const rng = createRng(0xb4a7);
const Q = (w, x, y, z) => ({ w, x, y, z });
const scaled = (q, s) => Q(q.w * s, q.x * s, q.y * s, q.z * s);
const zero = Q(0, 0, 0, 0);
const isZero = (q) => q.w === 0 && q.x === 0 && q.y === 0 && q.z === 0;
/** Edge cases, then seeded random unit and non-unit quaternions. */
function quaternions(count) {
  const q = rng.unitQuat();
  const list = [Q(1, 0, 0, 0), Q(-1, 0, 0, 0), Q(0, 1, 0, 0), Q(0, 0, -1, 0), Q(0, 0.6, 0, -0.8), Q(-0, -0, 0.6, 0.8), Q(0.5, 0.5, 0.5, 0.5),
    q, scaled(q, -1), scaled(q, 3), scaled(q, 1e-3), scaled(q, 1e-30), scaled(q, 1e30), zero];
  while (list.length < count) list.push(rng.float() < 0.5 ? rng.unitQuat() : rng.quat());
  return list;
}
const vectors = (count) => [[0, 0, 0], [Math.PI, 0, 0], [0, -Math.PI, 0], [1e-20, 0, -1e-20], [1e3, -2e3, 5],
  ...Array.from({ length: count - 5 }, () => Object.values(rng.vec3(4)))];
const flatQ = (qs, order) => qs.flatMap((q) => qk.toArray(q, order));
const bits = (values) => Array.from(Float64Array.from(values), (x) => (Object.is(x, -0) ? '-0' : String(x)));
const kinds = [['f64', Float64Array, (x) => x], ['f32', Float32Array, Math.fround]];
/** The float values the kernel sees for Float32Array data (and the same numbers for the JS function). */
const asKind = (Kind, q) => (Kind === Float64Array ? q : Q(...Array.from(Float32Array.of(q.w, q.x, q.y, q.z))));
const vecAs = (Kind, v) => Array.from(Kind.from(v));

/** Checks fn's result for the inputs against `want` (a list of numbers): typed arrays and HeapArrays with `out`, same bits. */
function same(label, Kind, call, inputs, want) {
  assert.deepEqual(bits(call(...inputs.map((x) => Kind.from(x)))), bits(want), `${label}: typed arrays`);
  const alloc = Kind === Float32Array ? qk.allocF32 : qk.allocF64;
  const heaps = inputs.map((x) => {
    const h = alloc(x.length);
    h.array.set(x);
    return h;
  });
  const out = alloc(want.length);
  try {
    assert.equal(call(...heaps, out), out);
    assert.deepEqual(bits(out.array), bits(want), `${label}: HeapArrays`);
  } finally {
    for (const h of [...heaps, out]) h.dispose();
  }
}

for (const [kind, Kind, round] of kinds) {
  for (const order of ['wxyz', 'xyzw']) {
    const tag = `${kind} ${order}`;
    const opts = (out) => (out === undefined ? { order } : { order, out });

    test(`${tag}: conjugateArray, inverseArray, canonicalArray = conjugate, inverse, canonical for each element`, () => {
      const qs = quaternions(300).map((q) => asKind(Kind, q)).filter((q) => kind === 'f64' || (Math.abs(q.w) < 1e30 && Math.abs(q.w) > 1e-30) || isZero(q));
      const input = flatQ(qs, order);
      same(`conjugateArray ${tag}`, Kind, (a, out) => qk.conjugateArray(a, opts(out)), [input], qs.flatMap((q) => qk.toArray(qk.conjugate(q), order).map(round)));
      same(`canonicalArray ${tag}`, Kind, (a, out) => qk.canonicalArray(a, opts(out)), [input], qs.flatMap((q) => qk.toArray(qk.canonical(q), order).map(round)));
      // inverse(0) throws; the batch takes the core's fallback, zero.
      const inverses = qs.flatMap((q) => (isZero(q) ? [0, 0, 0, 0] : qk.toArray(qk.inverse(q), order).map(round)));
      same(`inverseArray ${tag}`, Kind, (a, out) => qk.inverseArray(a, opts(out)), [input], inverses);
      // In place: out is the input.
      const io = Kind.from(input);
      assert.equal(qk.canonicalArray(io, { order, out: io }), io);
      assert.deepEqual(bits(io), bits(qs.flatMap((q) => qk.toArray(qk.canonical(q), order).map(round))));
    });

    test(`${tag}: rotateVectorsInverse and rotateVectorsInverseEach = rotateInverse for each vector`, () => {
      const qs = Array.from({ length: 200 }, () => asKind(Kind, rng.unitQuat()));
      const vs = Array.from({ length: 200 }, () => vecAs(Kind, Object.values(rng.vec3(3))));
      const each = qs.flatMap((q, i) => Object.values(qk.rotateInverse(q, vs[i])).map(round));
      same(`rotateVectorsInverseEach ${tag}`, Kind, (a, v, out) => qk.rotateVectorsInverseEach(a, v, opts(out)), [flatQ(qs, order), vs.flat()], each);
      const q = qs[0];
      // One quaternion: rotateVectors by the conjugate (the same arithmetic, float for Float32Array data).
      const byConjugate = Array.from(qk.rotateVectors(qk.conjugate(q), Kind.from(vs.flat())));
      if (kind === 'f64') assert.deepEqual(bits(byConjugate), bits(vs.flatMap((v) => Object.values(qk.rotateInverse(q, v)))));
      same(`rotateVectorsInverse ${tag}`, Kind, (v, out) => qk.rotateVectorsInverse(q, v, opts(out)), [vs.flat()], byConjugate);
    });

    test(`${tag}: angularDistancePairs = angularDistance for each pair (q, −q, zero, non-unit)`, () => {
      const a = quaternions(300).map((q) => asKind(Kind, q));
      const b = [...a.slice(3), ...a.slice(0, 3)].map((q, i) => (i >= 20 && i < 30 ? (i % 2 ? a[i] : scaled(a[i], -1)) : q));
      const safe = (q) => (isZero(q) ? Q(1, 0, 0, 0) : q); // a zero quaternion counts as the identity (angularDistance throws)
      const want = a.map((p, i) => round(qk.angularDistance(safe(p), safe(b[i]))));
      same(`angularDistancePairs ${tag}`, Kind, (x, y, out) => qk.angularDistancePairs(x, y, opts(out)), [flatQ(a, order), flatQ(b, order)], want);
    });

    test(`${tag}: fromRotationVectorArray and toRotationVectorArray = the scalar functions`, () => {
      const qs = quaternions(300).map((q) => asKind(Kind, q));
      const rs = vectors(300).map((v) => vecAs(Kind, v));
      same(`fromRotationVectorArray ${tag}`, Kind, (v, out) => qk.fromRotationVectorArray(v, opts(out)), [rs.flat()],
        rs.flatMap((r) => qk.toArray(qk.fromRotationVector(r), order).map(round)));
      const want = qs.flatMap((q) => (isZero(q) ? [0, 0, 0] : Object.values(qk.toRotationVector(q)).map(round)));
      same(`toRotationVectorArray ${tag}`, Kind, (x, out) => qk.toRotationVectorArray(x, opts(out)), [flatQ(qs, order)], want);
    });

    test(`${tag}: fromMat3Array = fromMat3 for each rotation matrix (column-major), 180° included`, () => {
      const qs = [Q(0, 1, 0, 0), Q(0, 0, 1, 0), Q(0, 0, 0, 1), Q(0, Math.SQRT1_2, Math.SQRT1_2, 0), Q(1, 0, 0, 0), ...Array.from({ length: 200 }, () => rng.unitQuat())];
      const mats = qs.map((q) => Array.from(Kind.from(qk.toMat3(q))));
      same(`fromMat3Array ${tag}`, Kind, (m, out) => qk.fromMat3Array(m, opts(out)), [mats.flat()], mats.flatMap((m) => qk.toArray(qk.fromMat3(m, 1e-6), order).map(round)));
      // Row-major (numpy's) matrices: each read transposed.
      const rows = mats.flatMap((m) => [0, 3, 6, 1, 4, 7, 2, 5, 8].map((j) => m[j]));
      same(`fromMat3Array row-major ${tag}`, Kind, (m, out) => qk.fromMat3Array(m, { order, layout: 'row-major', out }), [rows],
        mats.flatMap((m) => qk.toArray(qk.fromMat3(m, 1e-6), order).map(round)));
      assert.throws(() => qk.fromMat3Array(Kind.from(rows), { layout: 'rows' }), /^RangeError: fromMat3Array: `options.layout` must be one of 'column-major', 'row-major'/);
      // Not checked, as from_mat3: a scaled rotation gives its rotation, the zero matrix the identity.
      const r = qk.fromMat3Array(Kind.from([...mats[7].map((x) => 2 * x), ...new Array(9).fill(0)]), { order });
      assert.deepEqual(bits(r), bits([...qk.toArray(qk.fromMat3(mats[7], 1e-6), order).map(round), ...qk.toArray(Q(1, 0, 0, 0), order)]));
    });

    test(`${tag}: fromEulerArray and toEulerArray = fromEuler and toEuler in all 24 conventions, gimbal lock included`, () => {
      for (const seq of qk.eulerConventions) {
        const proper = seq[0].toLowerCase() === seq[2].toLowerCase();
        const locked = (proper ? [0, Math.PI] : [Math.PI / 2, -Math.PI / 2]).flatMap((m) => [[0.7, m, -1.1], [-2.5, m, 0.4]]);
        const angles = [...locked, ...Array.from({ length: 60 }, () => [rng.range(-4, 4), rng.range(-2, 2), rng.range(-4, 4)])].map((a) => vecAs(Kind, a));
        const qs = [...angles.slice(0, 4).map((a) => asKind(Kind, qk.fromEuler(a, seq))), ...quaternions(60).map((q) => asKind(Kind, q))];
        assert.ok(qs.slice(0, 4).every((q) => qk.toEuler(q, seq).gimbalLock || kind === 'f32'), `${seq}: the locked cases are at gimbal lock`);
        same(`fromEulerArray ${seq} ${tag}`, Kind, (x, out) => qk.fromEulerArray(x, seq, opts(out)), [angles.flat()],
          angles.flatMap((a) => qk.toArray(qk.fromEuler(a, seq), order).map(round)));
        const want = qs.flatMap((q) => qk.toEuler(isZero(q) ? Q(1, 0, 0, 0) : q, seq).angles.map(round));
        same(`toEulerArray ${seq} ${tag}`, Kind, (x, out) => qk.toEulerArray(x, seq, opts(out)), [flatQ(qs, order)], want);
      }
    });

    test(`${tag}: { degrees: true } = the single functions with { degrees: true } for each element (fromEuler, toEuler, angularDistance, rotation vectors)`, () => {
      const deg = (out) => ({ order, out, degrees: true });
      const D = { degrees: true };
      // Degrees as given (whole, large, tiny, ±180, the gimbal-lock 90), converted per element as the single functions convert.
      const angles = [[0, 0, 0], [90, 0, 0], [30, 45, 60], [180, -180, 90], [-90, 90, 720], [1e-20, -3600, 1e5],
        ...Array.from({ length: 60 }, () => [rng.range(-400, 400), rng.range(-200, 200), rng.range(-400, 400)])].map((a) => vecAs(Kind, a));
      const qs = quaternions(200).map((q) => asKind(Kind, q));
      const safe = (q) => (isZero(q) ? Q(1, 0, 0, 0) : q);
      for (const seq of ['ZYX', 'xyz', 'ZXZ']) {
        same(`fromEulerArray degrees ${seq} ${tag}`, Kind, (x, out) => qk.fromEulerArray(x, seq, deg(out)), [angles.flat()],
          angles.flatMap((a) => qk.toArray(qk.fromEuler(a, seq, D), order).map(round)));
        same(`toEulerArray degrees ${seq} ${tag}`, Kind, (x, out) => qk.toEulerArray(x, seq, deg(out)), [flatQ(qs, order)],
          qs.flatMap((q) => qk.toEuler(safe(q), seq, D).angles.map(round)));
      }
      same(`fromRotationVectorArray degrees ${tag}`, Kind, (v, out) => qk.fromRotationVectorArray(v, deg(out)), [angles.flat()],
        angles.flatMap((r) => qk.toArray(qk.fromRotationVector(r, D), order).map(round)));
      same(`toRotationVectorArray degrees ${tag}`, Kind, (x, out) => qk.toRotationVectorArray(x, deg(out)), [flatQ(qs, order)],
        qs.flatMap((q) => (isZero(q) ? [0, 0, 0] : Object.values(qk.toRotationVector(q, D)).map(round))));
      const b = [...qs.slice(5), ...qs.slice(0, 5)];
      same(`angularDistancePairs degrees ${tag}`, Kind, (x, y, out) => qk.angularDistancePairs(x, y, deg(out)), [flatQ(qs, order), flatQ(b, order)],
        qs.map((p, i) => round(qk.angularDistance(safe(p), safe(b[i]), D))));
      // { degrees: false } is radians, as no option.
      assert.deepEqual(bits(qk.toEulerArray(Kind.from(flatQ(qs, order)), 'ZYX', { order, degrees: false })), bits(qk.toEulerArray(Kind.from(flatQ(qs, order)), 'ZYX', { order })));
    });
  }
}

test('{ degrees } must be a boolean; the kernels without angles do not read it', () => {
  const f64 = Float64Array.of(1, 0, 0, 0);
  assert.throws(() => qk.toEulerArray(f64, 'ZYX', { degrees: 1 }), /^TypeError: toEulerArray: `options.degrees` must be a boolean, got 1/);
  assert.throws(() => qk.angularDistancePairs(f64, f64, { degrees: 'yes' }), /^TypeError: angularDistancePairs: `options.degrees` must be a boolean/);
  assert.throws(() => qk.fromRotationVectorArray(new Float64Array(3), 7), /^TypeError: fromRotationVectorArray: `options` must be an object \{order\?, out\?, degrees\?\}, got 7/);
  let reads = 0;
  const counted = { get degrees() { reads += 1; return true; } };
  qk.fromEulerArray(new Float64Array(3), 'xyz', counted);
  qk.conjugateArray(f64, counted); // no angles: not read (and not refused)
  assert.equal(reads, 1);
});

test('NaN or infinite elements, overflow: QuatkitError non_finite naming the array and the element', () => {
  const fails = (f, name, i) =>
    assert.throws(f, (e) => e instanceof QuatkitError && e.code === 'non_finite' && e.position === i && e.message.includes(name), name);
  const quats = Float64Array.of(1, 0, 0, 0, 0.5, NaN, 0.5, 0.5);
  fails(() => qk.conjugateArray(quats), '`quats`[1]', 1);
  fails(() => qk.canonicalArray(Float32Array.from(quats)), '`quats`[1]', 1);
  fails(() => qk.toEulerArray(quats, 'XYZ'), '`quats`[1]', 1);
  fails(() => qk.toRotationVectorArray(quats, { order: 'xyzw' }), '`quats`[1]', 1);
  fails(() => qk.angularDistancePairs(Float64Array.of(1, 0, 0, 0, 1, 0, 0, 0), quats), '`b`[1]', 1);
  fails(() => qk.fromEulerArray(Float64Array.of(0, 0, 0, 0, Infinity, 0), 'zyz'), '`angles`[1]', 1);
  fails(() => qk.fromRotationVectorArray(Float64Array.of(NaN, 0, 0)), '`vectors`[0]', 0);
  fails(() => qk.fromMat3Array(Float64Array.of(1, 0, 0, 0, 1, 0, 0, 0, NaN)), '`mats`[0]', 0);
  fails(() => qk.rotateVectorsInverseEach(quats, new Float64Array(6)), '`quats`[1]', 1);
  // A finite float input whose inverse is beyond the float range.
  fails(() => qk.inverseArray(Float32Array.of(1e-39, 0, 0, 0)), 'overflows', 0);
});

// wasm/src/batch_kernels.cpp runs conjugate, inverse, canonical and rotateVectorsInverseEach on
// float data without its double scratch (64 elements at a time): the same bits, in place too,
// across the output scan's 512-element chunks, and the first non-finite element found in a later chunk.
test('conjugateArray, inverseArray, canonicalArray, rotateVectorsInverseEach: 1,100 elements, in place, both kinds and orders; NaN, ∞ and overflow past the first chunk', () => {
  const fails = (f, i) => assert.throws(f, (e) => e instanceof QuatkitError && e.code === 'non_finite' && e.position === i);
  for (const [kind, Kind, round] of kinds) {
    const alloc = Kind === Float32Array ? qk.allocF32 : qk.allocF64;
    const qs = quaternions(1100).map((q) => asKind(Kind, q)).filter((q) => kind === 'f64' || (Math.abs(q.w) < 1e30 && Math.abs(q.w) > 1e-30) || isZero(q));
    const vs = qs.map(() => vecAs(Kind, Object.values(rng.vec3(3))));
    for (const order of ['wxyz', 'xyzw']) {
      const tag = `${kind} ${order}`;
      const input = flatQ(qs, order);
      const cases = [
        ['conjugateArray', (q) => qk.toArray(qk.conjugate(q), order)],
        ['inverseArray', (q) => (isZero(q) ? [0, 0, 0, 0] : qk.toArray(qk.inverse(q), order))],
        ['canonicalArray', (q) => qk.toArray(qk.canonical(q), order)],
      ];
      for (const [name, single] of cases) {
        const want = bits(qs.flatMap((q) => single(q).map(round)));
        const io = Kind.from(input);
        assert.equal(qk[name](io, { order, out: io }), io);
        assert.deepEqual(bits(io), want, `${name} ${tag}: typed array in place`);
        const h = alloc(input.length);
        try {
          h.array.set(input);
          assert.equal(qk[name](h, { order, out: h }), h);
          assert.deepEqual(bits(h.array), want, `${name} ${tag}: HeapArray in place`);
        } finally {
          h.dispose();
        }
        for (const [at, value] of [[700, NaN], [1000, -Infinity]]) {
          const bad = Kind.from(input);
          bad[4 * at + (order === 'xyzw' ? 3 : 0)] = value;
          fails(() => qk[name](bad, { order }), at);
        }
      }
      // Rotations: the huge quaternions (whose rotation overflows) replaced by the identity.
      const rs = qs.map((q) => ([q.w, q.x, q.y, q.z].every((c) => Math.abs(c) <= 10) ? q : Q(1, 0, 0, 0)));
      const vectors = Kind.from(vs.flat());
      assert.equal(qk.rotateVectorsInverseEach(Kind.from(flatQ(rs, order)), vectors, { order, out: vectors }), vectors);
      assert.deepEqual(bits(vectors), bits(rs.flatMap((q, i) => Object.values(qk.rotateInverse(q, vs[i])).map(round))),
        `rotateVectorsInverseEach ${tag}: in place`);
      const bad = Kind.from(flatQ(rs, order));
      bad[4 * 900 + 2] = Infinity;
      fails(() => qk.rotateVectorsInverseEach(bad, Kind.from(vs.flat()), { order }), 900);
      // A finite float element whose inverse is beyond the float range, in the second chunk.
      if (kind === 'f32') {
        const tiny = Kind.from(input);
        tiny.set(qk.toArray(Q(1e-39, 0, 0, 0), order), 4 * 800);
        fails(() => qk.inverseArray(tiny, { order }), 800);
      }
    }
  }
});

test('bad arguments are refused as by the other batch functions', () => {
  const f64 = new Float64Array(8);
  assert.throws(() => qk.toEulerArray(f64, 'xyy'), /^RangeError: toEulerArray: `seq` /);
  assert.throws(() => qk.fromEulerArray(new Float64Array(3), 5), /^TypeError: fromEulerArray: `seq` must be a string/);
  assert.throws(() => qk.fromEulerArray(new Float64Array(4), 'ZYX'), /^RangeError: fromEulerArray: `angles`'s length must be a multiple of 3, got 4/);
  assert.throws(() => qk.fromMat3Array(new Float32Array(10)), /^RangeError: fromMat3Array: `mats`'s length must be a multiple of 9, got 10/);
  assert.throws(() => qk.angularDistancePairs(f64, new Float32Array(8)), /^TypeError: angularDistancePairs: `b` is a Float32Array but `a` is a Float64Array/);
  assert.throws(() => qk.angularDistancePairs(f64, new Float64Array(4)), /^RangeError: angularDistancePairs: `b` must hold 2 elements/);
  assert.throws(() => qk.conjugateArray([1, 0, 0, 0]), /^TypeError: conjugateArray: `quats` must be a Float32Array, a Float64Array or a HeapArray/);
  assert.throws(() => qk.inverseArray(f64, { out: new Float64Array(4) }), /^RangeError: inverseArray: `options.out` must have 8 numbers \(2 × 4\), got 4/);
  assert.throws(() => qk.toRotationVectorArray(f64, { order: 'zyxw' }), /^RangeError: toRotationVectorArray: `options.order` must be one of 'wxyz', 'xyzw'/);
  assert.throws(() => qk.rotateVectorsInverse({ w: 1e39, x: 0, y: 0, z: 0 }, new Float32Array(3)), /^QuatkitError: rotateVectorsInverse: `q.w` = 1e\+39 is beyond the float range/);
  assert.throws(() => qk.rotateVectorsInverseEach(f64, new Float64Array(3)), /^RangeError: rotateVectorsInverseEach: `vectors` must hold 2 elements/);
  assert.deepEqual(Array.from(qk.toEulerArray(new Float64Array(0), 'ZYX')), []);
});
