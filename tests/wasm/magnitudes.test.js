// "Never a silent NaN", at every magnitude, through the package: every
// scalar function documented for any non-zero q is swept over q·2^k for
// every double exponent k (subnormal components, 1e-300, components next to
// the largest double, mixed magnitudes) and must give what it gives for the
// same bits brought back to the normal range (exactly rescaled, so the
// reference is independent of the code under test); every batch function,
// in float and in double, gives its scalar function's answer or its error,
// never NaN; and `parse` refuses "nan", "inf" and "Infinity" in every
// notation.  (Float scalars do not exist in the package: its scalar API is
// double; the float kernels are the batch ones.)
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import createQuatkitDefault, { QuatkitError } from 'quatkit';

let qk;
before(async () => {
  qk = await createQuatkitDefault();
});

/** x · 2^n exactly (in steps, so that 2^n itself need not be representable). */
function ldexp(x, n) {
  while (n > 1000) { x *= 2 ** 1000; n -= 1000; }
  while (n < -1000) { x *= 2 ** -1000; n += 1000; }
  return x * 2 ** n;
}
const scaled = (q, k) => ({ w: ldexp(q.w, k), x: ldexp(q.x, k), y: ldexp(q.y, k), z: ldexp(q.z, k) });
const isZero = (q) => q.w === 0 && q.x === 0 && q.y === 0 && q.z === 0;
const comps = (o) => (Array.isArray(o) ? o : 'w' in o ? [o.w, o.x, o.y, o.z] : [o.x, o.y, o.z]);
const EPS = 2 ** -52;

function close(actual, expected, tol, what) {
  const a = comps(actual), e = comps(expected);
  assert.equal(a.length, e.length, what);
  for (let i = 0; i < a.length; ++i) {
    assert.ok(Number.isFinite(a[i]), `${what}: component ${i} is ${a[i]}`);
    assert.ok(Math.abs(a[i] - e[i]) <= tol, `${what}: component ${i} is ${a[i]}, want ${e[i]} (±${tol})`);
  }
}

// Max |component| in [1, 2): a 120° rotation, a generic one, 180° (w = 0),
// a tiny angle, mixed magnitudes (2^40 and more apart), all at the top of the binade.
const bases = [
  { w: 1, x: 1, y: 1, z: 1 },
  { w: 1.5, x: -0.25, y: 0.75, z: 1.25 },
  { w: 0, x: 1, y: -1.5, z: 0.5 },
  { w: 1, x: 2 ** -20, y: 0, z: 0 },
  { w: 1, x: 2 ** -40, y: -(2 ** -45), z: 2 ** -50 },
  { w: 1.9375, x: -1.9375, y: 1.9375, z: -1.9375 },
];
const ks = [];
for (let k = -1074; k <= 1023; k += k < -1000 || k > 1000 ? 1 : 7) ks.push(k);

test('every scalar function for "any non-zero q" gives the answer of 2^−k q at q = 2^k base, over the whole double range', () => {
  const v = { x: 0.25, y: -2, z: 1.5 };
  const axis = { x: 0.5, y: 1, z: -0.75 };
  const other = qk.normalize({ w: 0.3, x: -0.6, y: 0.2, z: 0.7 });
  const tol = 8 * EPS;
  for (const base of bases) {
    for (const k of ks) {
      const q = scaled(base, k);
      if (isZero(q)) continue;
      const ref = scaled(q, -k); // q's own bits, exactly, in the normal range
      const at = `base ${JSON.stringify(base)}, k = ${k}`;
      close(qk.normalize(q), qk.normalize(ref), tol, `normalize ${at}`);
      close(qk.toMat3Normalized(q), qk.toMat3Normalized(ref), tol, `toMat3Normalized ${at}`);
      close(qk.rotateSandwich(q, v), qk.rotateSandwich(ref, v), 32 * tol, `rotateSandwich ${at}`);
      const aa = qk.toAxisAngle(q), aaRef = qk.toAxisAngle(ref);
      close(aa.axis, aaRef.axis, tol, `toAxisAngle axis ${at}`);
      close([aa.angle], [aaRef.angle], tol, `toAxisAngle angle ${at}`);
      close([qk.angle(q)], [qk.angle(ref)], tol, `angle ${at}`);
      // The swing carries ‖q‖: it may overflow only when ‖q‖ does (then the checked call says so).
      let st = null;
      try {
        st = qk.swingTwist(q, axis);
      } catch (e) {
        assert.ok(e instanceof QuatkitError && e.code === 'non_finite' && Math.log2(qk.norm(ref)) + k > 1023.9, `swingTwist ${at}: ${e}`);
      }
      if (st !== null) close(st.twist, qk.swingTwist(ref, axis).twist, tol, `swingTwist twist ${at}`);
      close(qk.toEuler(q, 'zyx').angles, qk.toEuler(ref, 'zyx').angles, 4 * tol, `toEuler ${at}`);
      close(qk.toRotationVector(q), qk.toRotationVector(ref), 4 * tol, `toRotationVector ${at}`);
      close([qk.angularDistance(q, other)], [qk.angularDistance(ref, other)], 4 * tol, `angularDistance ${at}`);
      close(qk.slerp(q, other, 0.3), qk.slerp(ref, other, 0.3), tol, `slerp ${at}`);
      close(qk.nlerp(q, other, 0.3), qk.nlerp(ref, other, 0.3), tol, `nlerp ${at}`);
      close(qk.mean([q, other]), qk.mean([ref, other]), 4 * tol, `mean ${at}`);
      const l = qk.log(q), lRef = qk.log(ref);
      close([l.x, l.y, l.z], [lRef.x, lRef.y, lRef.z], 4 * tol, `log vector part ${at}`);
      close([l.w], [lRef.w + k * Math.LN2], 4 * tol * Math.max(1, Math.abs(l.w)), `log scalar part ${at}`);
    }
  }
});

test('inverse(2^k q) = 2^−k inverse(q) wherever that is a finite double; QuatkitError non_finite where it overflows', () => {
  for (const base of bases) {
    for (const k of ks) {
      const q = scaled(base, k);
      if (isZero(q)) continue;
      const at = `base ${JSON.stringify(base)}, k = ${k}`;
      const invRef = qk.inverse(scaled(q, -k));
      const big = Math.max(...comps(invRef).map(Math.abs));
      // |inverse| ≈ big · 2^−k: representable, overflowing, or too close to the limit to call.
      const log2 = Math.log2(big) - k;
      if (log2 < 1023.9) {
        const inv = qk.inverse(q);
        const want = comps(invRef).map((c) => ldexp(c, -k));
        const slack = 4 * EPS * Math.max(...want.map(Math.abs)) + 2 * Number.MIN_VALUE;
        close(inv, want, slack, `inverse ${at}`);
      } else if (log2 > 1024.1) {
        assert.throws(() => qk.inverse(q), (e) => e instanceof QuatkitError && e.code === 'non_finite' && /^inverse: /.test(e.message), at);
      }
    }
  }
});

test('named magnitudes: 1e-300, 4.9e-324 and 1.7e308 components give the 120° rotation of (1, 1, 1, 1)', () => {
  for (const s of [1e-300, 1e-200, 1e-160, 4.9e-324, 2.2250738585072014e-308, 1e300, Number.MAX_VALUE / 2, Number.MAX_VALUE]) {
    const q = { w: s, x: s, y: s, z: s };
    assert.ok(Math.abs(qk.angle(q) - (2 * Math.PI) / 3) < 1e-15, `angle at ${s}: ${qk.angle(q)}`);
    assert.ok(Math.abs(qk.toAxisAngle(q).angle - (2 * Math.PI) / 3) < 1e-15, `toAxisAngle at ${s}`);
    close(qk.rotateSandwich(q, { x: 1, y: 0, z: 0 }), [0, 1, 0], 8 * EPS, `rotateSandwich at ${s}`);
    close(qk.toMat3Normalized(q), [0, 1, 0, 0, 0, 1, 1, 0, 0], 8 * EPS, `toMat3Normalized at ${s}`);
    if (s === 4.9e-324) {
      assert.throws(() => qk.inverse(q), (e) => e instanceof QuatkitError && e.code === 'non_finite'); // 1/‖q‖ overflows
      continue;
    }
    const inv = qk.inverse(q);
    assert.ok(!isZero(inv) && comps(inv).every(Number.isFinite), `inverse at ${s}: ${JSON.stringify(inv)}`);
    if (s <= 1e300) {
      // q q⁻¹ = 1 (as (q/s)(s q⁻¹), to stay in range; near the largest double q⁻¹ is subnormal, and only a few digits)
      close(qk.multiply(scaled(q, -Math.floor(Math.log2(s))), scaled(inv, Math.floor(Math.log2(s)))), [1, 0, 0, 0], 8 * EPS, `q q⁻¹ at ${s}`);
    }
  }
});

// ---- batch functions, float and double ----

const F32_MAX = 3.4028234663852886e38;
const kinds = [
  ['f32', Float32Array, -149, 127],
  ['f64', Float64Array, -1074, 1023],
];

function flat(Kind, quats, order = 'wxyz') {
  const a = new Kind(4 * quats.length);
  quats.forEach((q, i) => a.set(order === 'wxyz' ? [q.w, q.x, q.y, q.z] : [q.x, q.y, q.z, q.w], 4 * i));
  return a;
}
const at = (a, i, n = 4) => Array.from(a.subarray(n * i, n * i + n));

test('normalizeArray and slerpPairs over every exponent, float and double: finite, unit, the scalar answers', () => {
  const other = qk.normalize({ w: 0.3, x: -0.6, y: 0.2, z: 0.7 });
  for (const [kind, Kind, lo, hi] of kinds) {
    const quats = [];
    for (const base of bases) for (let k = lo; k <= hi; ++k) quats.push(scaled(base, k));
    const input = flat(Kind, quats);
    const stored = []; // the values as the array holds them (float-rounded)
    for (let i = 0; i < quats.length; ++i) { const [w, x, y, z] = at(input, i); stored.push({ w, x, y, z }); }
    const n = qk.normalizeArray(input);
    const tol = kind === 'f32' ? 4e-7 : 8 * EPS;
    stored.forEach((q, i) => {
      if (isZero(q)) return close(at(n, i), [1, 0, 0, 0], 0, `${kind} normalizeArray zero → identity`);
      close(at(n, i), qk.normalize(q), tol, `${kind} normalizeArray element ${i}`);
    });
    for (const t of [0.3, 0.5, 2.5, kind === 'f32' ? 3e38 : 1e300]) {
      const s = qk.slerpPairs(input, flat(Kind, quats.map(() => other)), t);
      stored.forEach((q, i) => {
        const row = at(s, i);
        assert.ok(row.every(Number.isFinite), `${kind} slerpPairs t = ${t} element ${i}: ${row}`);
        if (!isZero(q) && t <= 2.5) close(row, qk.slerp(q, other, t), kind === 'f32' ? 1e-6 : 16 * EPS, `${kind} slerpPairs t = ${t} element ${i}`);
      });
    }
  }
});

const nonFinite = (start, position = 0) => (e) => e instanceof QuatkitError && e.code === 'non_finite' && e.position === position && e.message.startsWith(start);

test('float batches: a finite double beyond the float range is refused by name, not turned into NaN', () => {
  const unit = new Float32Array([1, 0, 0, 0]);
  assert.throws(() => qk.slerpPairs(unit, unit, 1e39), nonFinite('slerpPairs: `t` = 1e+39 is beyond the float range'));
  assert.throws(() => qk.slerpPairs(unit, unit, -1e39), nonFinite('slerpPairs: `t` = -1e+39 is beyond the float range'));
  assert.ok(Array.from(qk.slerpPairs(unit, new Float32Array([0, 1, 0, 0]), 3e38)).every(Number.isFinite)); // the largest floats: slerp's fallback
  // The double kernels take it (extrapolation far out: finite, unit).
  const d = qk.slerpPairs(new Float64Array([1, 0, 0, 0]), new Float64Array([0, 1, 0, 0]), 1e39);
  assert.ok(Array.from(d).every(Number.isFinite));
  assert.throws(() => qk.rotateVectors({ w: 1e39, x: 0, y: 0, z: 0 }, new Float32Array([1, 2, 3])), nonFinite('rotateVectors: `q.w` = 1e+39 is beyond the float range'));
  // The same q in double is finite input whose result overflows M_q: the scalar rotate's error.
  const big = { w: 1e200, x: 1e200, y: 0, z: 0 };
  assert.throws(() => qk.rotate(big, { x: 1, y: 2, z: 3 }), (e) => e instanceof QuatkitError && e.code === 'non_finite');
  assert.throws(() => qk.rotateVectors(big, new Float64Array([1, 2, 3])), (e) => e instanceof QuatkitError && e.code === 'non_finite' && e.position === 0);
});

test('multiplyPairs, toMat3Array, toMat4Array and rotateVectorsEach near overflow: the scalar function\'s error, naming the element', () => {
  for (const [kind, Kind] of kinds) {
    const limit = kind === 'f32' ? F32_MAX : Number.MAX_VALUE;
    const edge = Math.sqrt(limit) / 2; // the stated domain: |component| ≤ √max / 2
    const inside = { w: edge, x: -edge, y: edge, z: -edge };
    const past = { w: limit / 2, x: limit / 2, y: limit / 2, z: limit / 2 };
    const good = { w: 0.5, x: 0.5, y: 0.5, z: 0.5 };
    // Inside the domain: finite, and the scalar answers (in double; float rounds them).
    const m = qk.multiplyPairs(flat(Kind, [inside, good]), flat(Kind, [inside, good]));
    assert.ok(Array.from(m).every(Number.isFinite), `${kind} multiplyPairs inside the domain`);
    assert.ok(Array.from(qk.toMat3Array(flat(Kind, [inside]))).every(Number.isFinite), `${kind} toMat3Array inside`);
    assert.ok(Array.from(qk.toMat4Array(flat(Kind, [inside]))).every(Number.isFinite), `${kind} toMat4Array inside`);
    // Past it: the error the scalar call gives, with the element's index.
    const overflow = (fn, i) => (e) => e instanceof QuatkitError && e.code === 'non_finite' && e.position === i && e.message.startsWith(`${fn}: the result for element ${i} overflows`);
    assert.throws(() => qk.multiplyPairs(flat(Kind, [good, past]), flat(Kind, [good, past])), overflow('multiplyPairs', 1));
    assert.throws(() => qk.toMat3Array(flat(Kind, [good, good, past])), overflow('toMat3Array', 2));
    assert.throws(() => qk.toMat4Array(flat(Kind, [past])), overflow('toMat4Array', 0));
    assert.throws(() => qk.rotateVectorsEach(flat(Kind, [good, past]), new Kind([1, 2, 3, 1, 2, 3])), overflow('rotateVectorsEach', 1));
    if (kind === 'f64') {
      assert.throws(() => qk.multiply(past, past), (e) => e instanceof QuatkitError && e.code === 'non_finite');
      assert.throws(() => qk.toMat3(past), (e) => e instanceof QuatkitError && e.code === 'non_finite');
      assert.throws(() => qk.toMat4(past), (e) => e instanceof QuatkitError && e.code === 'non_finite');
    }
  }
});

test('NaN and ±Infinity inside batch arrays: QuatkitError non_finite naming the array and the element; an ordinary out is not written', () => {
  for (const [kind, Kind] of kinds) {
    for (const bad of [NaN, Infinity, -Infinity]) {
      const good = [1, 0, 0, 0, 0.5, 0.5, 0.5, 0.5];
      const poisoned = new Kind([...good, 0, bad, 0, 1]);
      const clean = new Kind([...good, 1, 0, 0, 0]);
      const out = new Kind(12).fill(7);
      const refused = (fn, name) => nonFinite(`${fn}: \`${name}\`[2] has a NaN or infinite component`, 2);
      assert.throws(() => qk.normalizeArray(poisoned, { out }), refused('normalizeArray', 'quats'));
      assert.throws(() => qk.multiplyPairs(clean, poisoned, { out }), refused('multiplyPairs', 'b'));
      assert.throws(() => qk.slerpPairs(poisoned, clean, 0, { out }), refused('slerpPairs', 'a'));
      assert.throws(() => qk.slerpPairs(clean, clean, new Kind([0.5, 0.5, bad]), { out }), refused('slerpPairs', 't'));
      assert.throws(() => qk.toMat3Array(poisoned), refused('toMat3Array', 'quats'));
      assert.throws(() => qk.toMat4Array(poisoned), refused('toMat4Array', 'quats'));
      assert.throws(() => qk.rotateVectorsEach(poisoned, new Kind(9)), refused('rotateVectorsEach', 'quats'));
      assert.throws(() => qk.rotateVectors({ w: 1, x: 0, y: 0, z: 0 }, new Kind([0, 0, 0, 1, 1, 1, 2, bad, 2])), refused('rotateVectors', 'vectors'));
      assert.deepEqual(Array.from(out), new Array(12).fill(7), `${kind}: out untouched`);
      // An input the result does not depend on is not an error (the core's slerp at t = 0 is â, whatever b is).
      assert.deepEqual(Array.from(qk.slerpPairs(clean, poisoned, 0)), Array.from(qk.normalizeArray(clean)));
    }
  }
  // In the heap, too (zero-copy operands), and the instance keeps working.
  const h = qk.allocF64(8);
  h.array.set([1, 0, 0, 0, NaN, 0, 0, 0]);
  assert.throws(() => qk.normalizeArray(h), nonFinite('normalizeArray: `quats`[1] has a NaN', 1));
  assert.throws(() => qk.normalizeArray(h, { out: h }), nonFinite('normalizeArray: the result for element 1 is not finite', 1)); // in place: the input is gone
  h.array.set([1, 0, 0, 0, 2, 0, 0, 0]);
  assert.deepEqual(Array.from(qk.normalizeArray(h).array), [1, 0, 0, 0, 1, 0, 0, 0]);
  h.dispose();
});

test('parse refuses nan, inf and Infinity in every notation, any case, signed, naming the component', () => {
  const cases = [
    ['nan', 'scalar part'], ['NaN', 'scalar part'], ['-nan', 'scalar part'], ['nan(0x1)', 'scalar part'],
    ['inf', 'scalar part'], ['-Infinity', 'scalar part'], ['+INF', 'scalar part'],
    ['1 + infi', 'x component'], ['1 - NaNj', 'y component'], ['Infinityk', 'z component'],
    ['[inf, (0, 0, 0)]', 'scalar part'], ['[1, (0, -inf, 0)]', 'y component'], ['[1, 0, 0, nan]', 'z component'],
  ];
  for (const [text, component] of cases) {
    assert.throws(() => qk.parse(text), (e) => e instanceof QuatkitError && e.code === 'parse_error' && e.message.startsWith('parse: ') &&
      e.message.includes(`the ${component}`) && e.message.includes('not a finite number'), text);
  }
  // Finite text still parses, including the extremes; format of a finite q reads back.
  assert.deepEqual(qk.parse('[1.7976931348623157e308, (5e-324, -0, 1)]'), { w: Number.MAX_VALUE, x: 5e-324, y: -0, z: 1 });
  const q = { w: 1e-300, x: -Number.MAX_VALUE, y: 5e-324, z: 0.1 };
  for (const n of ['sheet', 'hamilton', 'array_wxyz']) assert.deepEqual(qk.parse(qk.format(q, n)), q);
});
