// The single operations whose common path is the core's formula transcribed
// into JS (multiply, dot, conjugate, inverse, normalize, rotate,
// fromAxisAngle, slerp, nlerp: see wasm/js/api.js) give the wasm core's results bit
// for bit, and its errors.  (The sin, cos and atan2 of fromAxisAngle and
// slerp are the engine's Math in the wasm too, wasm/src/js_math.c: the JS
// paths call the same functions.)
// Each is run on 10⁶ seeded inputs (plus the named edge cases) through the
// API and through its raw wasm export (reached by the non-enumerable
// Symbol.for('quatkit.core') hook, no part of the API),
// and the two are compared as bits (BigUint64Array views: −0 ≠ +0) and as
// errors: the core's error (class, code, message) where the inputs are
// finite, and where one is NaN or ±Infinity, an argument error from the API
// (TypeError/RangeError: validate.js, tested by hostile.test.js) exactly
// where the export refuses it too.
// The inputs reach every path: unit and non-unit, 0°, 180°, q and −q,
// equal, antipodal and nearly antipodal pairs, zero, subnormal and huge
// components (the rescaled paths, which the JS paths leave to the core),
// products that overflow, NaN and ±Infinity (whose errors must be the same
// errors).  The package's scalar API is double only
// (the float kernels are batch ones, all in wasm), so there is no float run.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import createQuatkitDefault from 'quatkit';
import { createRng } from './support/rng.js';

const N = 1_000_000;
let qk, core;
before(async () => {
  qk = await createQuatkitDefault();
  core = qk[Symbol.for('quatkit.core')];
});

/**
 * The reference of a JS path: `call(i)` calls the raw wasm export of the
 * i-th inputs and returns its status; `inputs(i)` lists those inputs (numbers).
 * Its outcome is the export's first `width` outputs, or the error the API must
 * throw: the core's (named `fn`), or an argument error when an input is not finite.
 */
const viaCore = (fn, call, inputs) => ({ fn, call, inputs });
const Q = (q) => [q.w, q.x, q.y, q.z];
const V = (v) => [v.x, v.y, v.z];
/** The references of a one-quaternion export over `qs`, a two-quaternion one over `pairs`, and rotate's over [q, v] `cases`. */
function quatRef(fn, qs) {
  const f = core.raw(fn);
  return viaCore(fn, (i) => { const q = qs[i]; return f(q.w, q.x, q.y, q.z); }, (i) => Q(qs[i]));
}
function pairRef(fn, pairs) {
  const f = core.raw(fn);
  return viaCore(fn, (i) => { const [a, b] = pairs[i]; return f(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z); }, (i) => [...Q(pairs[i][0]), ...Q(pairs[i][1])]);
}
function axisAngleRef(cases) {
  const f = core.raw('from_axis_angle');
  return viaCore('fromAxisAngle', (i) => { const [v, a] = cases[i]; return f(v.x, v.y, v.z, a); }, (i) => [...V(cases[i][0]), cases[i][1]]);
}
const arcs = ['shortest', 'longest', 'as_given'];
/** slerp's (or nlerp's) reference over [a, b, t, arc] `cases` (arc: an index into arcs). */
function slerpRef(cases, fn = 'slerp') {
  const f = core.raw(fn);
  return viaCore(fn, (i) => { const [a, b, t, arc] = cases[i]; return f(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z, t, arc); }, (i) => [...Q(cases[i][0]), ...Q(cases[i][1]), cases[i][2]]);
}
function rotateRef(cases) {
  const f = core.raw('rotate');
  return viaCore('rotate', (i) => { const [q, v] = cases[i]; return f(q.w, q.x, q.y, q.z, v.x, v.y, v.z); }, (i) => [...Q(cases[i][0]), ...V(cases[i][1])]);
}

const rng = createRng(0x11d);
/** 2^k, exactly, for any k ≥ −1074 (in steps: 2^k itself need not be a double). */
const pow2 = (k) => (k < -1000 ? 2 ** (k + 1000) * 2 ** -1000 : 2 ** k);
const edges = [0, -0, 1, -1, 0.5, 5e-324, -5e-324, 2 ** -1022, 2 ** -1060, 1e-160, 1e-300, 1.7976931348623157e308, -1.7976931348623157e308, 1e154, 1e300, 2 ** 510];
const nonFinite = [NaN, Infinity, -Infinity];

/** A component: mostly ordinary, sometimes of a random binade (subnormal to huge), an edge value, or (rarely) NaN/±inf. */
function component(scale) {
  const r = rng.float();
  if (r < 0.8) return scale * rng.range(-1, 1);
  if (r < 0.9) return rng.range(-2, 2) * pow2(rng.int(2098) - 1074);
  if (r < 0.998) return rng.pick(edges);
  return rng.pick(nonFinite);
}
/** A quaternion: unit, scaled, per-component wild, 0°/180°, or a mix. */
function quat() {
  const r = rng.float();
  if (r < 0.45) return rng.unitQuat();
  if (r < 0.6) {
    const u = rng.unitQuat(), s = pow2(rng.int(2040) - 1020);
    return { w: u.w * s, x: u.x * s, y: u.y * s, z: u.z * s };
  }
  if (r < 0.65) return { w: 0, x: rng.range(-1, 1), y: rng.range(-1, 1), z: rng.range(-1, 1) }; // 180°
  if (r < 0.68) return rng.pick([{ w: 1, x: 0, y: 0, z: 0 }, { w: -1, x: 0, y: 0, z: 0 }, { w: 0, x: 0, y: 0, z: 0 }, { w: -0, x: -0, y: 0, z: -0 }]);
  const scale = rng.pick([1, 1e-150, 1e150, 2 ** -1030]);
  return { w: component(scale), x: component(scale), y: component(scale), z: component(scale) };
}
const neg = (q) => ({ w: -q.w, x: -q.x, y: -q.y, z: -q.z });
/** A second quaternion related to a: equal, −a, a nudged, −a nudged, or independent. */
function partner(a) {
  const r = rng.float();
  if (r < 0.1) return { ...a };
  if (r < 0.2) return neg(a);
  if (r < 0.35) {
    const e = pow2(-rng.int(60) - 1), s = r < 0.28 ? 1 : -1;
    return { w: s * a.w + e * rng.normal(), x: s * a.x + e * rng.normal(), y: s * a.y + e * rng.normal(), z: s * a.z + e * rng.normal() };
  }
  return quat();
}
function vec() {
  const r = rng.float();
  if (r < 0.7) return rng.vec3(rng.pick([1, 10, 1e-3]));
  if (r < 0.75) return { x: 0, y: 0, z: 0 };
  const scale = rng.pick([1, 1e-200, 1e200]);
  return { x: component(scale), y: component(scale), z: component(scale) };
}
/** An angle: mostly in [−4π, 4π], sometimes huge (2^21 to 2^1023: the reduction of sin and cos), tiny, an edge value, or NaN/±inf. */
function angle() {
  const r = rng.float();
  if (r < 0.7) return rng.range(-4 * Math.PI, 4 * Math.PI);
  if (r < 0.8) return (rng.float() < 0.5 ? -1 : 1) * 2 ** rng.range(21, 1023);
  if (r < 0.85) return rng.range(-2, 2) * pow2(rng.int(1100) - 1074);
  if (r < 0.998) return rng.pick([0, -0, Math.PI, -Math.PI, 2 * Math.PI, Math.PI / 2, 1e22, 1.7976931348623157e308, 5e-324]);
  return rng.pick(nonFinite);
}
/** slerp's parameter: mostly in [0, 1], sometimes an endpoint, extrapolating, huge (|t|·θ overflows), tiny, or NaN/±inf. */
function parameter() {
  const r = rng.float();
  if (r < 0.75) return rng.float();
  if (r < 0.85) return rng.pick([0, -0, 1, 0.5, 1 - 2 ** -53, 2 ** -1074]);
  if (r < 0.95) return rng.range(-3, 4);
  if (r < 0.998) return rng.pick([1e300, -1e300, 1.7976931348623157e308, 1e17, -1e9]);
  return rng.pick(nonFinite);
}
/** An error as the comparison sees it: the argument errors as one kind, the core's by class, code and message. */
const describeError = (e) => (e instanceof TypeError || e instanceof RangeError ? 'an argument error' : `${e.constructor.name} ${e.code} ${e.message}`);

/**
 * Runs `api(i)` (the API) and the `reference` (viaCore) for i < n; each
 * result is flattened into `width` doubles, errors recorded by index; then
 * compares bits and errors.
 */
function compare(name, n, width, api, reference) {
  const flat = (r, into, at) => {
    if (typeof r === 'number') into[at] = r;
    else if (Array.isArray(r)) into.set(r, at);
    else if ('w' in r) ((into[at] = r.w), (into[at + 1] = r.x), (into[at + 2] = r.y), (into[at + 3] = r.z));
    else ((into[at] = r.x), (into[at + 1] = r.y), (into[at + 2] = r.z));
  };
  const run = (call) => {
    const values = new Float64Array(width * n), errors = new Map();
    for (let i = 0; i < n; ++i) {
      try {
        flat(call(i), values, width * i);
      } catch (error) {
        errors.set(i, describeError(error));
      }
    }
    return { values, errors };
  };
  const js = run(api);
  const wasm = { values: new Float64Array(width * n), errors: new Map() };
  const out = core.out();
  for (let i = 0; i < n; ++i) {
    if (reference.call(i) === 0) for (let k = 0; k < width; ++k) wasm.values[width * i + k] = out[k];
    else wasm.errors.set(i, reference.inputs(i).every(Number.isFinite) ? describeError(core.coreError(reference.fn)) : 'an argument error');
  }
  const a = new BigUint64Array(js.values.buffer), b = new BigUint64Array(wasm.values.buffer);
  let mismatches = 0, first = -1;
  for (let k = 0; k < a.length; ++k) {
    if (a[k] !== b[k]) {
      if (first < 0) first = k;
      ++mismatches;
    }
  }
  assert.equal(mismatches, 0, `${name}: ${mismatches} components differ; first at call ${Math.floor(first / width)}: JS ${js.values[first]}, wasm ${wasm.values[first]}`);
  assert.deepEqual(js.errors, wasm.errors, `${name}: the errors differ`);
  return { errors: wasm.errors.size };
}

/** Inputs for n calls, made once (both runs read the same objects). */
const inputs = (n, make) => Array.from({ length: n }, make);

test('multiply, dot: bit-identical with the core on 10⁶ seeded pairs', () => {
  const pairs = inputs(N, () => {
    const a = quat();
    return [a, partner(a)];
  });
  const o = { w: 0, x: 0, y: 0, z: 0 };
  const m = compare('multiply', N, 4, (i) => qk.multiply(pairs[i][0], pairs[i][1], o), pairRef('multiply', pairs));
  assert.ok(m.errors > 1000, `multiply: the inputs reach its errors (${m.errors})`);
  compare('dot', N, 1, (i) => qk.dot(pairs[i][0], pairs[i][1]), pairRef('dot', pairs));
});

test('conjugate, inverse, normalize: bit-identical with the core on 10⁶ seeded quaternions', () => {
  const qs = inputs(N, quat);
  compare('conjugate', N, 4, (i) => qk.conjugate(qs[i]), quatRef('conjugate', qs));
  const o = { w: 0, x: 0, y: 0, z: 0 };
  const inv = compare('inverse', N, 4, (i) => qk.inverse(qs[i], o), quatRef('inverse', qs));
  const nrm = compare('normalize', N, 4, (i) => qk.normalize(qs[i], o), quatRef('normalize', qs));
  assert.ok(inv.errors > 1000 && nrm.errors > 1000, 'the inputs reach the zero and non-finite errors');
});

test('rotate: bit-identical with the core on 10⁶ seeded quaternion–vector pairs', () => {
  const cases = inputs(N, () => [quat(), vec()]);
  const o = { x: 0, y: 0, z: 0 };
  compare('rotate', N, 3, (i) => qk.rotate(cases[i][0], cases[i][1], o), rotateRef(cases));
});

test('fromAxisAngle: bit-identical with the core on 10⁶ seeded axes and angles', () => {
  const cases = inputs(N, () => [vec(), angle()]);
  const r = compare('fromAxisAngle', N, 4, (i) => qk.fromAxisAngle(cases[i][0], cases[i][1]), axisAngleRef(cases));
  assert.ok(r.errors > 1000, `fromAxisAngle: the inputs reach the zero-axis and non-finite errors (${r.errors})`);
});

test('slerp, nlerp: bit-identical with the core on 10⁶ seeded pairs, parameters and arcs', () => {
  const cases = inputs(N, () => {
    const a = quat();
    return [a, partner(a), parameter(), rng.int(3)];
  });
  const o = { w: 0, x: 0, y: 0, z: 0 };
  const r = compare('slerp', N, 4, (i) => qk.slerp(cases[i][0], cases[i][1], cases[i][2], arcs[cases[i][3]], o), slerpRef(cases));
  assert.ok(r.errors > 1000, `slerp: the inputs reach the zero and non-finite errors (${r.errors})`);
  compare('nlerp', N, 4, (i) => qk.nlerp(cases[i][0], cases[i][1], cases[i][2], arcs[cases[i][3]], o), slerpRef(cases, 'nlerp'));
});

test('named edge cases: 0°, 180°, q and −q, non-unit, zero, subnormal, huge, NaN, Infinity', () => {
  const q90 = { w: Math.SQRT1_2, x: Math.SQRT1_2, y: 0, z: 0 }, q180 = { w: 0, x: 0, y: 1, z: 0 }, id = { w: 1, x: 0, y: 0, z: 0 };
  const named = [id, q90, q180, neg(q90), { w: 2, x: -3, y: 0.5, z: 7 }, { w: 0, x: 0, y: 0, z: 0 }, { w: 5e-324, x: 0, y: -5e-324, z: 0 },
    { w: 1e300, x: -1e300, y: 1e300, z: 1e-300 }, { w: 1.7976931348623157e308, x: 1.7976931348623157e308, y: 0, z: 0 },
    { w: NaN, x: 0, y: 0, z: 0 }, { w: 1, x: Infinity, y: 0, z: 0 }, { w: 1e-160, x: 1e-160, y: 0, z: 0 }];
  const pairs = named.flatMap((a) => named.map((b) => [a, b]));
  const n = pairs.length;
  compare('multiply (named)', n, 4, (i) => qk.multiply(...pairs[i]), pairRef('multiply', pairs));
  compare('dot (named)', n, 1, (i) => qk.dot(...pairs[i]), pairRef('dot', pairs));
  for (const fn of ['conjugate', 'inverse', 'normalize']) compare(`${fn} (named)`, named.length, 4, (i) => qk[fn](named[i]), quatRef(fn, named));
  const v = { x: 1, y: -2, z: 3 }, withV = named.map((q) => [q, v]);
  compare('rotate (named)', named.length, 3, (i) => qk.rotate(...withV[i]), rotateRef(withV));
  // fromAxisAngle: 0°, 180°, 360°, huge, tiny and non-finite angles about unit, non-unit, tiny, huge, array and zero axes.
  const axes = [{ x: 1, y: 0, z: 0 }, { x: 0, y: 0, z: -1 }, { x: 2, y: -3, z: 6 }, { x: 5e-324, y: 0, z: 0 }, { x: 1e-300, y: -1e-300, z: 0 },
    { x: 1.7976931348623157e308, y: 1.7976931348623157e308, z: 1.7976931348623157e308 }, [0, 1, 0], { x: 0, y: 0, z: 0 }, { x: -0, y: 0, z: -0 }, { x: NaN, y: 0, z: 0 }];
  const angles = [0, -0, Math.PI, -Math.PI, 2 * Math.PI, 1e-300, 2 ** 30, 1e300, NaN, Infinity, -Infinity];
  const axisAngles = axes.flatMap((v) => angles.map((a) => [v, a]));
  const asVec = axisAngles.map(([v, a]) => [Array.isArray(v) ? { x: v[0], y: v[1], z: v[2] } : v, a]);
  compare('fromAxisAngle (named)', axisAngles.length, 4, (i) => qk.fromAxisAngle(...axisAngles[i]), axisAngleRef(asVec));
  // slerp: every named pair (equal, ±q, antipodal, 0° and 180° apart, tiny, huge, zero, NaN) at the endpoints, inside, outside and far outside, on each arc.
  const ts = [0, -0, 1, 0.5, 0.25, 1e-9, 1 - 1e-9, -1, 2, 1e300, NaN];
  const slerpCases = pairs.flatMap(([a, b]) => ts.flatMap((t) => [0, 1, 2].map((arc) => [a, b, t, arc])));
  for (const fn of ['slerp', 'nlerp']) {
    compare(`${fn} (named)`, slerpCases.length, 4, (i) => qk[fn](slerpCases[i][0], slerpCases[i][1], slerpCases[i][2], arcs[slerpCases[i][3]]), slerpRef(slerpCases, fn));
  }
});

// multiply, dot, rotate, inverse and normalize check their operands for numbers only and take
// finiteness from the result (a NaN or ±∞ component always reaches it: ∞ · 0 is NaN, ∞ − ∞ too):
// every position of each made non-finite, the other components every mix of 0, −0, ±1 and huge.
test('a NaN or infinite component in any position is refused, whatever the other components', () => {
  const others = [0, -0, 1, -1, 1e300];
  /** Every list of `n` numbers with one of nonFinite at one position and `others` elsewhere. */
  const grid = (n) => {
    const lists = [];
    const rest = (k, prefix) => (k === 0 ? [prefix] : others.flatMap((x) => rest(k - 1, [...prefix, x])));
    for (let at = 0; at < n; ++at) for (const bad of nonFinite) for (const r of rest(n - 1, [])) lists.push([...r.slice(0, at), bad, ...r.slice(at)]);
    return lists;
  };
  const q = (c, at = 0) => ({ w: c[at], x: c[at + 1], y: c[at + 2], z: c[at + 3] });
  const pairs = grid(8).map((c) => [q(c), q(c, 4)]);
  compare('multiply (non-finite grid)', pairs.length, 4, (i) => qk.multiply(...pairs[i]), pairRef('multiply', pairs));
  compare('dot (non-finite grid)', pairs.length, 1, (i) => qk.dot(...pairs[i]), pairRef('dot', pairs));
  const qs = grid(4).map((c) => q(c));
  for (const fn of ['inverse', 'normalize']) compare(`${fn} (non-finite grid)`, qs.length, 4, (i) => qk[fn](qs[i]), quatRef(fn, qs));
  const withV = grid(7).map((c) => [q(c), { x: c[4], y: c[5], z: c[6] }]);
  compare('rotate (non-finite grid)', withV.length, 3, (i) => qk.rotate(...withV[i]), rotateRef(withV));
});

test('an argument error names the first bad argument, as reading each in turn would', () => {
  const bad = { w: NaN, x: 0, y: 0, z: 0 }, good = { w: 1, x: 0, y: 0, z: 0 };
  const message = (f) => {
    try {
      f();
    } catch (error) {
      return error.message;
    }
    return 'no error';
  };
  // The first argument's non-finite component is reported before a second argument that is not even a quaternion
  // (multiply, whose hot path stays as it was — with badPair there it measured 1.8× slower in Node —, reports b then).
  for (const second of [null, 'b', { w: 1, x: '0', y: 0, z: 0 }]) {
    assert.match(message(() => qk.dot(bad, second)), /^dot: `a\.w` must be finite, got NaN/);
    assert.match(message(() => qk.rotate(bad, second)), /^rotate: `q\.w` must be finite, got NaN/);
  }
  assert.match(message(() => qk.rotate(bad, [1, 2])), /^rotate: `q\.w` must be finite/);
  assert.match(message(() => qk.dot(good, { w: 1, x: 0, y: Infinity, z: 0 })), /^dot: `b\.y` must be finite, got Infinity/);
  assert.match(message(() => qk.rotate(good, { x: 1, y: 0, z: -Infinity })), /^rotate: `v\.z` must be finite, got -Infinity/);
  assert.match(message(() => qk.rotate(good, [1, NaN, 0])), /^rotate: `v\[1\]` must be finite, got NaN/);
  assert.match(message(() => qk.rotate(good, 5)), /^rotate: `v` must be a vector/);
  for (const fn of ['inverse', 'normalize']) assert.match(message(() => qk[fn]({ w: 1, x: 0, y: -Infinity, z: 0 })), new RegExp(`^${fn}: \`q\\.y\` must be finite`));
  // A bad `out` is reported after the operands, on the JS path and on the way to the core alike.
  assert.match(message(() => qk.multiply(bad, good, 7)), /^multiply: `a\.w` must be finite/);
  assert.match(message(() => qk.dot(good, bad)), /^dot: `b\.w` must be finite/);
  assert.match(message(() => qk.multiply({ w: 1e300, x: 0, y: 0, z: 0 }, { w: 1e300, x: 0, y: 0, z: 0 }, 7)), /^multiply: `out` must be/);
  assert.match(message(() => qk.rotate(good, { x: 1, y: 0, z: 0 }, 7)), /^rotate: `out` must be/);
  assert.match(message(() => qk.rotate(good, { x: 1e300, y: 1e300, z: 1e300 }, 7)), /^rotate: `out` must be/);
  assert.match(message(() => qk.normalize({ w: 0, x: 0, y: 0, z: 0 }, 7)), /^normalize: `out` must be/);
  assert.match(message(() => qk.inverse({ w: 1e-200, x: 0, y: 0, z: 0 }, 7)), /^inverse: `out` must be/);
});

test('the hook is no part of the API: a non-enumerable symbol, not in the declarations', async () => {
  assert.equal(Object.getOwnPropertyDescriptor(qk, Symbol.for('quatkit.core')).enumerable, false);
  const { readFile } = await import('node:fs/promises');
  const declarations = await readFile(new URL('../../wasm/quatkit.d.ts', import.meta.url), 'utf8');
  assert.ok(!declarations.includes('quatkit.core'));
});
