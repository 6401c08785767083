// Motion over time through the package's `quatkit/motion` entry (wasm/js/motion.js): keyframe tracks,
// squad through timed keys, the C² rotation spline, glTF samplers, angular
// velocity along samples, Magnus integration and rotateTowards — against
// scipy 1.10 (tests/core/reference/motion_scipy.txt, the fixture the Catch2
// suites read), the glTF specification's formulas written out here, and
// closed forms; float and double arrays, both component orders, HeapArrays;
// and the errors: TypeError / RangeError naming the argument, QuatkitError
// with the core's code and the offending index.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createQuatkit } from 'quatkit';
import { createMotion, QuatkitError } from 'quatkit/motion';
import { createRng } from './support/rng.js';

// The motion functions and heap arrays of quatkit/motion, beside the main
// entry's single-rotation functions the checks use (multiply, slerp, …).
let qk;
before(async () => {
  qk = { ...(await createQuatkit()), ...(await createMotion()) };
});

// ---- the scipy fixture ----
function readFixture() {
  const text = readFileSync(new URL('../core/reference/motion_scipy.txt', import.meta.url), 'utf8');
  const cases = [];
  for (const line of text.split('\n')) {
    const [word, ...rest] = line.trim().split(/\s+/);
    if (word === '' || word === undefined || word.startsWith('#') || word === 'end') continue;
    if (word === 'case') cases.push({ name: rest[0] });
    else cases.at(-1)[word] = Float64Array.from(rest.map(Number));
  }
  return cases;
}
const xyzwOf = (wxyz) => {
  const r = new Float64Array(wxyz.length);
  for (let i = 0; i < wxyz.length; i += 4) r.set([wxyz[i + 1], wxyz[i + 2], wxyz[i + 3], wxyz[i]], i);
  return r;
};
const wxyzOf = (xyzw) => {
  const r = new Float64Array(xyzw.length);
  for (let i = 0; i < xyzw.length; i += 4) r.set([xyzw[i + 3], xyzw[i], xyzw[i + 1], xyzw[i + 2]], i);
  return r;
};
/** max over quaternions of min(|a − b|, |a + b|) (q and −q are one rotation). */
function signFree(a, b) {
  let worst = 0;
  for (let i = 0; i < a.length; i += 4) {
    let plus = 0, minus = 0;
    for (let k = 0; k < 4; ++k) {
      plus = Math.max(plus, Math.abs(a[i + k] - b[i + k]));
      minus = Math.max(minus, Math.abs(a[i + k] + b[i + k]));
    }
    worst = Math.max(worst, Math.min(plus, minus));
  }
  return worst;
}
const maxDiff = (a, b) => a.reduce((m, x, i) => Math.max(m, Math.abs(x - b[i])), 0);
const maxAbs = (a) => a.reduce((m, x) => Math.max(m, Math.abs(x)), 1);

test('sampleTrack and rotationSpline agree with scipy 1.10 (Slerp, RotationSpline) to 1e-12, both orders', () => {
  const cases = readFixture();
  assert.ok(cases.length >= 5);
  for (const c of cases) {
    for (const order of ['wxyz', 'xyzw']) {
      const keys = order === 'wxyz' ? c.keys : xyzwOf(c.keys);
      const back = (r) => (order === 'wxyz' ? r : wxyzOf(r));
      const slerp = qk.sampleTrack(c.times, keys, c.query_times, { order });
      assert.ok(signFree(back(slerp), c.slerp) <= 1e-12, `${c.name} ${order}: slerp`);
      const s = qk.rotationSpline(c.times, keys, c.query_times, { order });
      assert.ok(signFree(back(s.rotations), c.spline_rotation) <= 1e-12, `${c.name} ${order}: spline rotation`);
      assert.ok(maxDiff(s.angularVelocities, c.spline_velocity) <= 1e-12 * maxAbs(c.spline_velocity), `${c.name}: spline rate`);
      assert.ok(maxDiff(s.angularAccelerations, c.spline_acceleration) <= 1e-12 * maxAbs(c.spline_acceleration), `${c.name}: acceleration`);
    }
  }
});

test('one time gives objects; many times give arrays of the kind; float arrays run the float kernels; HeapArrays in place', () => {
  const c = readFixture()[1];
  const t = c.query_times[3];
  const one = qk.sampleTrack(c.times, c.keys, t);
  const many = qk.sampleTrack(c.times, c.keys, Float64Array.of(t));
  assert.deepEqual([one.w, one.x, one.y, one.z], Array.from(many));
  const s = qk.rotationSpline(c.times, c.keys, t);
  const sm = qk.rotationSpline(c.times, c.keys, Float64Array.of(t));
  assert.deepEqual([s.angularVelocity.x, s.angularVelocity.y, s.angularVelocity.z], Array.from(sm.angularVelocities));
  // float: the float kernels (within float rounding of double, not equal to it)
  const f = qk.sampleTrack(Float32Array.from(c.times), Float32Array.from(c.keys), Float32Array.from(c.query_times));
  assert.ok(f instanceof Float32Array);
  assert.ok(signFree(f, c.slerp) <= 2e-6);
  // HeapArrays: the same numbers as ordinary arrays, written into options.out
  const times = qk.allocF64(c.times.length), keys = qk.allocF64(c.keys.length), out = qk.allocF64(4 * c.query_times.length);
  times.array.set(c.times);
  keys.array.set(c.keys);
  const r = qk.sampleTrack(times, keys, c.query_times, { out });
  assert.equal(r, out);
  assert.deepEqual(Array.from(out.array), Array.from(qk.sampleTrack(c.times, c.keys, c.query_times)));
  for (const h of [times, keys, out]) h.dispose();
});

test('tracks pass through every key exactly; clamp outside by default, extrapolate on request; resampling', () => {
  const c = readFixture()[3];
  const n = c.times.length;
  const atKeys = qk.sampleTrack(c.times, c.keys, c.times);
  const norms = qk.normalizeArray(c.keys);
  assert.deepEqual(Array.from(atKeys), Array.from(norms));
  const before = qk.sampleTrack(c.times, c.keys, c.times[0] - 1);
  assert.deepEqual([before.w, before.x, before.y, before.z], Array.from(norms.subarray(0, 4)));
  const beyond = qk.sampleTrack(c.times, c.keys, c.times[n - 1] + 0.5, { extrapolate: true });
  const expected = qk.slerp(qk.fromWXYZ(c.keys.subarray(4 * (n - 2), 4 * (n - 1))), qk.fromWXYZ(c.keys.subarray(4 * (n - 1))),
    (c.times[n - 1] + 0.5 - c.times[n - 2]) / (c.times[n - 1] - c.times[n - 2]));
  assert.ok(signFree([beyond.w, beyond.x, beyond.y, beyond.z], [expected.w, expected.x, expected.y, expected.z]) <= 1e-15);
  const step = (c.times[n - 1] - c.times[0]) / 10;
  const resampled = qk.resampleTrack(c.times, c.keys, c.times[0], step, 11);
  const direct = qk.sampleTrack(c.times, c.keys, Float64Array.from({ length: 11 }, (_, k) => c.times[0] + k * step));
  assert.deepEqual(Array.from(resampled), Array.from(direct));
  // squad through the timed keys passes through them too
  assert.deepEqual(Array.from(qk.sampleTrack(c.times, c.keys, c.times, { method: 'squad' })), Array.from(norms));
});

test('gltfSample: STEP, LINEAR and CUBICSPLINE as the glTF 2.0 specification writes them (x y z w accessors)', () => {
  const input = Float32Array.of(0, 0.5, 1.75, 2);
  const values = [[0, 0, 0, 1], [0, 0.6, 0, 0.8], [-0.48, 0, 0.64, -0.6], [0.28, 0.96, 0, 0]]; // unit, x y z w; a sign flip
  const linear = Float32Array.from(values.flat());
  const tangents = [[0.1, -0.2, 0.3, 0], [0.5, 0, -0.1, 0.2], [0, 0.3, 0.3, -0.3], [0.2, 0.2, -0.4, 0.1]];
  const cubic = Float32Array.from(values.flatMap((v, k) => [...tangents[k].map((x) => -x), ...v, ...tangents[k]]));
  const f32 = (x) => Math.fround(x);
  for (const tc of [0.2, 0.9, 1.3, 1.9]) {
    const k = tc < 0.5 ? 0 : tc < 1.75 ? 1 : 2;
    const td = input[k + 1] - input[k], t = (f32(tc) - input[k]) / td;
    const vk = Array.from(linear.subarray(4 * k, 4 * k + 4)), vk1 = Array.from(linear.subarray(4 * k + 4, 4 * k + 8));
    // STEP
    const step = qk.gltfSample(input, linear, 'STEP', Float32Array.of(tc), { order: 'xyzw' });
    assert.deepEqual(Array.from(step), vk);
    // LINEAR: a = acos|dot|, s = sign(dot)
    const d = vk.reduce((sum, x, i) => sum + x * vk1[i], 0), a = Math.acos(Math.abs(d)), s = Math.sign(d);
    const spec = vk.map((x, i) => (Math.sin(a * (1 - t)) / Math.sin(a)) * x + (s * Math.sin(a * t) / Math.sin(a)) * vk1[i]);
    const lin = qk.gltfSample(input, linear, 'LINEAR', Float32Array.of(tc), { order: 'xyzw' });
    assert.ok(maxDiff(lin, spec) <= 1e-6, `LINEAR at ${tc}: ${Array.from(lin)} vs ${spec}`);
    // CUBICSPLINE: Hermite with b_k and a_{k+1} scaled by t_d, normalized
    const bk = tangents[k], ak1 = tangents[k + 1].map((x) => -x);
    const t2 = t * t, t3 = t2 * t;
    const v = vk.map((x, i) => (2 * t3 - 3 * t2 + 1) * x + td * (t3 - 2 * t2 + t) * bk[i] + (-2 * t3 + 3 * t2) * vk1[i] + td * (t3 - t2) * ak1[i]);
    const nv = Math.hypot(...v);
    const cub = qk.gltfSample(input, cubic, 'CUBICSPLINE', Float32Array.of(tc), { order: 'xyzw' });
    assert.ok(maxDiff(cub, v.map((x) => x / nv)) <= 2e-6, `CUBICSPLINE at ${tc}`);
    // one time: an object {w, x, y, z}
    const o = qk.gltfSample(input, cubic, 'CUBICSPLINE', tc);
    assert.deepEqual([o.x, o.y, o.z, o.w], Array.from(cub));
  }
});

test('rotateTowards never overshoots; angularVelocities of a constant rate; Magnus integration is fourth order', () => {
  const from = qk.fromAxisAngle([0, 0, 1], 0.2), to = qk.fromAxisAngle([1, 1, 0], 2.0);
  const total = qk.angularDistance(from, to);
  const r = qk.rotateTowards(from, to, 0.5);
  assert.ok(Math.abs(qk.angularDistance(from, r) - 0.5) <= 1e-15 && Math.abs(qk.angularDistance(r, to) - (total - 0.5)) <= 1e-15);
  assert.deepEqual(qk.rotateTowards(from, to, 10), qk.dot(from, to) >= 0 ? qk.normalize(to) : qk.negate(qk.normalize(to)));
  assert.deepEqual(qk.rotateTowards(from, to, -1), qk.normalize(from));
  // a constant body rate w: samples q0·exp(w t) at unequal times
  const w = { x: 0.3, y: -1.1, z: 0.7 }, q0 = qk.fromAxisAngle([1, 2, 3], 1);
  const times = Float64Array.of(0, 0.1, 0.25, 0.3, 0.6);
  const keys = Float64Array.from([...times].flatMap((t) => qk.toArray(qk.integrate(q0, w, t, 'body'), 'wxyz')));
  const rates = qk.angularVelocities(times, keys);
  for (let i = 0; i < times.length; ++i) assert.ok(maxDiff(rates.subarray(3 * i, 3 * i + 3), [w.x, w.y, w.z]) <= 1e-13);
  const world = qk.angularVelocities(times, keys, { frame: 'world' });
  const w2 = qk.rotate(qk.fromWXYZ(keys.subarray(8, 12)), w);
  assert.ok(maxDiff(world.subarray(6, 9), [w2.x, w2.y, w2.z]) <= 1e-13);
  // q(t) = exp(a t) exp(b t²): ω_body(t) = rotate(exp(−b t²), a) + 2 t b; error ÷ 16 per halving
  const a = { x: 1, y: 0.5, z: -0.3 }, b = { x: -0.2, y: 0.6, z: 0.4 };
  const exact = (t) => qk.multiply(qk.fromRotationVector([a.x * t, a.y * t, a.z * t]), qk.fromRotationVector([b.x * t * t, b.y * t * t, b.z * t * t]));
  const omega = (t) => {
    const v = qk.rotateInverse(qk.fromRotationVector([b.x * t * t, b.y * t * t, b.z * t * t]), a);
    return [v.x + 2 * t * b.x, v.y + 2 * t * b.y, v.z + 2 * t * b.z];
  };
  const error = (steps) => qk.angularDistance(qk.integrateAngularVelocity(exact(0), omega, 0, 2, steps), exact(2));
  const e = [10, 20, 40].map(error);
  for (let k = 0; k < 2; ++k) assert.ok(Math.abs(e[k] / e[k + 1] - 16) < 1.5, `ratio ${e[k] / e[k + 1]}`);
});

test('errors name the function and the argument; the core says what is wrong with the keys, and where', () => {
  const times = Float64Array.of(0, 1, 2), keys = Float64Array.of(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0);
  const named = (Kind, fn, name) => (e) => e instanceof Kind && e.message.startsWith(`${fn}: `) && e.message.includes(`\`${name}`);
  const core = (code, position) => (e) => e instanceof QuatkitError && e.code === code && (position === undefined || e.position === position);
  assert.throws(() => qk.sampleTrack([0, 1], keys, 0.5), named(TypeError, 'sampleTrack', 'times'));
  assert.throws(() => qk.sampleTrack(times, keys.subarray(0, 8), 0.5), named(RangeError, 'sampleTrack', 'rotations'));
  assert.throws(() => qk.sampleTrack(times, Float32Array.from(keys), 0.5), named(TypeError, 'sampleTrack', 'rotations'));
  assert.throws(() => qk.sampleTrack(times, keys, NaN), named(RangeError, 'sampleTrack', 'at'));
  assert.throws(() => qk.sampleTrack(times, keys, 0.5, { order: 'zyxw' }), named(RangeError, 'sampleTrack', 'options.order'));
  assert.throws(() => qk.sampleTrack(times, keys, Float64Array.of(0.5), { out: new Float64Array(3) }), named(RangeError, 'sampleTrack', 'options.out'));
  assert.throws(() => qk.sampleTrack(Float64Array.of(0, 1, 1), keys, 0.5), core('invalid_argument', 2));
  assert.throws(() => qk.sampleTrack(Float64Array.of(0, NaN, 1), keys, 0.5), core('non_finite', 1));
  assert.throws(() => qk.sampleTrack(times.subarray(0, 1), keys.subarray(0, 4), 0.5), core('invalid_argument'));
  assert.throws(() => qk.sampleTrack(times, Float64Array.of(1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0), 0.5), core('invalid_argument', 1));
  assert.throws(() => qk.sampleTrack(times, keys, Float64Array.of(0.5, Infinity)), core('non_finite', 1));
  assert.throws(() => qk.rotationSpline(times, keys, Float64Array.of(0.5, NaN)), core('non_finite', 1));
  assert.throws(() => qk.gltfSample(times, keys, 'SLERP', 0.5), named(RangeError, 'gltfSample', 'interpolation'));
  assert.throws(() => qk.gltfSample(times, keys.subarray(0, 8), 'LINEAR', 0.5), core('invalid_argument'));
  assert.throws(() => qk.gltfSample(times, keys, 'CUBICSPLINE', 0.5), core('invalid_argument'));
  assert.throws(() => qk.resampleTrack(times, keys, 0, 0.1, -1), named(RangeError, 'resampleTrack', 'count'));
  assert.throws(() => qk.rotateTowards(qk.identity(), qk.identity(), NaN), named(RangeError, 'rotateTowards', 'maxAngle'));
  assert.throws(() => qk.integrateAngularVelocity(qk.identity(), () => 1, 0, 1, 4), named(TypeError, 'integrateAngularVelocity', 'omega'));
  assert.throws(() => qk.integrateAngularVelocity(qk.identity(), () => [0, 0, 1], 0, 1, 0), named(RangeError, 'integrateAngularVelocity', 'steps'));
  // the module still computes
  assert.deepEqual(qk.sampleTrack(times, keys, 0), { w: 1, x: 0, y: 0, z: 0 });
});

test('float data: gltfSample and angularVelocities run float kernels (float HeapArrays read in place); squad and rotationSpline give the double results of the widened data, rounded to float; both orders', () => {
  const rng = createRng(1217);
  const n = 12;
  // Keys whose float rounding stays unit to double's tolerance (1.5e-8), so that the
  // double call on the widened data takes them too: a random walk, steps kept when they pass.
  const keys = [];
  let q = qk.identity();
  while (keys.length < 4 * n) {
    const next = qk.normalize(qk.multiply(q, qk.fromRotationVector([rng.range(-0.7, 0.7), rng.range(-0.7, 0.7), rng.range(-0.7, 0.7)])));
    const f = Float32Array.of(next.w, next.x, next.y, next.z);
    if (Math.abs(Math.hypot(...f) - 1) > 1e-8) continue;
    keys.push(...f);
    q = next;
  }
  const times = Float32Array.from({ length: n }, (_, i) => i * 0.25 + (i % 3) * 0.05);
  const at = Float32Array.from({ length: 40 }, (_, j) => -0.1 + (j * (times[n - 1] + 0.2)) / 39);
  const wide = (a) => Float64Array.from(a);
  const rounded = (a) => Array.from(Float32Array.from(a));
  const heapOf = (a) => {
    const h = qk.allocF32(a.length);
    h.array.set(a);
    return h;
  };
  for (const order of ['wxyz', 'xyzw']) {
    const k32 = Float32Array.from(order === 'wxyz' ? keys : xyzwOf(keys));
    const squad = qk.sampleTrack(times, k32, at, { method: 'squad', order });
    assert.ok(squad instanceof Float32Array);
    assert.deepEqual(Array.from(squad), rounded(qk.sampleTrack(wide(times), wide(k32), wide(at), { method: 'squad', order })), `squad ${order}`);
    const spline = qk.rotationSpline(times, k32, at, { order }), spline64 = qk.rotationSpline(wide(times), wide(k32), wide(at), { order });
    for (const part of ['rotations', 'angularVelocities', 'angularAccelerations']) {
      assert.ok(spline[part] instanceof Float32Array);
      assert.deepEqual(Array.from(spline[part]), rounded(spline64[part]), `rotationSpline ${part} ${order}`);
    }
    for (const frame of ['body', 'world']) {
      const w32 = qk.angularVelocities(times, k32, { order, frame }), w64 = qk.angularVelocities(wide(times), wide(k32), { order, frame });
      assert.ok(w32 instanceof Float32Array && w32.length === 3 * n);
      assert.ok(maxDiff(w32, w64) <= 2e-6 * maxAbs(w64), `angularVelocities ${order} ${frame}: float kernel within float rounding (${maxDiff(w32, w64)})`);
      const [ht, hk, hw] = [heapOf(times), heapOf(k32), qk.allocF32(3 * n)];
      assert.equal(qk.angularVelocities(ht, hk, { order, frame, out: hw }), hw);
      assert.deepEqual(Array.from(hw.array), Array.from(w32), `angularVelocities ${order} ${frame} on HeapArrays`);
      for (const h of [ht, hk, hw]) h.dispose();
    }
  }
  // glTF accessors (x y z w; CUBICSPLINE: in-tangent, value, out-tangent), sampled in float
  const linear = Float32Array.from(xyzwOf(keys));
  const cubic = Float32Array.from({ length: 12 * n }, (_, i) => (i % 12 >= 4 && i % 12 < 8 ? linear[4 * Math.floor(i / 12) + (i % 4)] : rng.range(-0.3, 0.3)));
  for (const [mode, output] of [['STEP', linear], ['LINEAR', linear], ['CUBICSPLINE', cubic]]) {
    const f32 = qk.gltfSample(times, output, mode, at, { order: 'xyzw' }), f64 = qk.gltfSample(wide(times), wide(output), mode, wide(at), { order: 'xyzw' });
    assert.ok(f32 instanceof Float32Array);
    assert.ok(signFree(f32, f64) <= 1e-6, `gltfSample ${mode}: ${signFree(f32, f64)}`);
    if (mode === 'LINEAR') assert.notDeepEqual(Array.from(f32), rounded(f64), 'LINEAR is computed in float, not rounded from double');
    const [hi, ho, ha, hr] = [heapOf(times), heapOf(output), heapOf(at), qk.allocF32(4 * at.length)];
    assert.equal(qk.gltfSample(hi, ho, mode, ha, { order: 'xyzw', out: hr }), hr);
    assert.deepEqual(Array.from(hr.array), Array.from(f32), `gltfSample ${mode} on HeapArrays`);
    for (const h of [hi, ho, ha, hr]) h.dispose();
  }
});

test('float data: an ordinary Float32Array or a HeapArray as options.out is written and returned, as the result without it', () => {
  const times = Float32Array.of(0, 0.1, 0.3);
  const keys = Float32Array.from([qk.identity(), qk.fromAxisAngle([1, 0, 0], 0.2), qk.fromAxisAngle([1, 0, 0], 0.6)].flatMap((q) => qk.toArray(q, 'wxyz')));
  const at = Float32Array.of(0.05, 0.2);
  const calls = [
    ['angularVelocities', (out) => qk.angularVelocities(times, keys, { out }), 9],
    ['sampleTrack squad', (out) => qk.sampleTrack(times, keys, at, { method: 'squad', out }), 8],
    ['gltfSample CUBICSPLINE', (out) => qk.gltfSample(Float32Array.of(0, 1), Float32Array.of(0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0), 'CUBICSPLINE', at, { out }), 8],
  ];
  for (const [what, call, n] of calls) {
    const fresh = call(undefined);
    assert.ok(fresh instanceof Float32Array && fresh.length === n, what);
    const plain = new Float32Array(n);
    assert.equal(call(plain), plain, `${what}: returns the given Float32Array`);
    assert.deepEqual(Array.from(plain), Array.from(fresh), `${what}: into a Float32Array`);
    const heap = qk.allocF32(n);
    assert.equal(call(heap), heap, `${what}: returns the given HeapArray`);
    assert.deepEqual(Array.from(heap.array), Array.from(fresh), `${what}: into a HeapArray`);
    heap.dispose();
  }
});
