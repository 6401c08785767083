// The JavaScript API, export by export: each is called with a result checked
// against an independent expectation (a closed form, a hand computation in
// this file, or an identity with other functions), and its error paths are
// exercised — TypeError / RangeError naming the function and the argument,
// QuatkitError with the core's code — each followed by a check that the
// module still computes.  The last test checks that every export was used.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import createQuatkitDefault, { createQuatkit, QuatkitError, simdSupported } from 'quatkit';

const { PI, SQRT1_2, cos, sin, sqrt } = Math;

let api; // the API object
let qk; // the same, through a proxy that records which exports the tests use
const used = new Set();

before(async () => {
  api = await createQuatkit();
  qk = new Proxy(api, {
    get(target, key) {
      used.add(key);
      return target[key];
    },
  });
});

// ---- helpers: independent expectations ----
const Q = (w, x, y, z) => ({ w, x, y, z });
const rz = (a) => Q(cos(a / 2), 0, 0, sin(a / 2)); // rotation by a about +z, closed form
const rx = (a) => Q(cos(a / 2), sin(a / 2), 0, 0);
const ry = (a) => Q(cos(a / 2), 0, sin(a / 2), 0);
/** The Hamilton product, written out here (independent of the core). */
const hamilton = (a, b) =>
  Q(
    a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
    a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
    a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
    a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
  );
const neg = (q) => Q(-q.w, -q.x, -q.y, -q.z);

function closeTo(actual, expected, tol, what = 'value') {
  assert.ok(Math.abs(actual - expected) <= tol, `${what}: ${actual} vs ${expected} (tol ${tol})`);
}
function closeQ(actual, expected, tol = 1e-15) {
  for (const c of ['w', 'x', 'y', 'z']) closeTo(actual[c], expected[c], tol, `.${c} of ${JSON.stringify(actual)} vs ${JSON.stringify(expected)}`);
}
function sameRot(actual, expected, tol = 1e-15) {
  const d = actual.w * expected.w + actual.x * expected.x + actual.y * expected.y + actual.z * expected.z;
  closeQ(actual, d < 0 ? neg(expected) : expected, tol);
}
function closeV(actual, expected, tol = 1e-15) {
  const e = Array.isArray(expected) ? { x: expected[0], y: expected[1], z: expected[2] } : expected;
  for (const c of ['x', 'y', 'z']) closeTo(actual[c], e[c], tol, `.${c} of ${JSON.stringify(actual)}`);
}
function closeArray(actual, expected, tol = 1e-15) {
  assert.equal(actual.length, expected.length, 'length');
  for (let i = 0; i < expected.length; ++i) closeTo(actual[i], expected[i], tol, `[${i}]`);
}

/** After an error: the module still computes (a rotation, a text round trip, a batch). */
function stillWorks() {
  closeV(api.rotate(api.fromAxisAngle([0, 0, 1], PI / 2), [1, 0, 0]), [0, 1, 0], 1e-15);
  assert.equal(api.format(api.parse('[1, (0, 0.5, -2)]')), '[1, (0, 0.5, -2)]');
  assert.deepEqual([...api.multiplyPairs(new Float64Array([1, 0, 0, 0]), new Float64Array([0, 0, 0, 1]))], [0, 0, 0, 1]);
}
/** `call` throws `Kind` whose message matches `message` (function and argument named); then the module still works. */
function rejects(call, Kind, message) {
  assert.throws(call, (e) => {
    assert.equal(e.constructor, Kind, `${e.constructor.name}: ${e.message}`);
    assert.match(e.message, message);
    return true;
  });
  stillWorks();
}
/** `call` throws a QuatkitError with `code` (and message matching `message`); then the module still works. */
function failsWith(call, code, message = /./) {
  assert.throws(call, (e) => {
    assert.ok(e instanceof QuatkitError, `${e.constructor.name}: ${e.message}`);
    assert.equal(e.name, 'QuatkitError');
    assert.equal(e.code, code, e.message);
    assert.match(e.message, message);
    return true;
  });
  stillWorks();
}

const q90z = rz(PI / 2);
const zero = Q(0, 0, 0, 0);

// ---------------------------------------------------------------------------

test('loading: createQuatkit once, the default export, simdSupported, build', async () => {
  assert.equal(await createQuatkit(), api);
  assert.equal(await createQuatkitDefault(), api);
  assert.equal(typeof simdSupported, 'boolean');
  assert.equal(qk.build, simdSupported ? 'simd' : 'scalar');
  assert.ok(Object.isFrozen(api));
  const scalar = await createQuatkit({ simd: false });
  assert.equal(scalar.build, 'scalar');
  assert.notEqual(scalar, api);
  closeQ(scalar.multiply(rx(0.3), ry(0.4)), hamilton(rx(0.3), ry(0.4)), 1e-15);
});

test('construction and component order', () => {
  assert.deepEqual(qk.identity(), Q(1, 0, 0, 0));
  assert.notEqual(qk.identity(), qk.identity(), 'a new object each time');
  assert.deepEqual(qk.fromWXYZ([1, 2, 3, 4]), Q(1, 2, 3, 4));
  assert.deepEqual(qk.fromWXYZ(new Float64Array([1, 2, 3, 4])), Q(1, 2, 3, 4));
  assert.deepEqual(qk.fromXYZW([1, 2, 3, 4]), Q(4, 1, 2, 3));
  assert.deepEqual(qk.fromXYZW(new Float32Array([0, 0, 0, 1])), Q(1, 0, 0, 0));
  assert.deepEqual(qk.fromScalarVector(1, [2, 3, 4]), Q(1, 2, 3, 4));
  assert.deepEqual(qk.fromScalarVector(0, { x: 2, y: 3, z: 4 }), Q(0, 2, 3, 4));
  assert.deepEqual(qk.toArray(Q(1, 2, 3, 4)), [1, 2, 3, 4]);
  assert.deepEqual(qk.toArray(Q(1, 2, 3, 4), 'wxyz'), [1, 2, 3, 4]);
  assert.deepEqual(qk.toArray(Q(1, 2, 3, 4), 'xyzw'), [2, 3, 4, 1]);

  rejects(() => qk.fromWXYZ({ w: 1 }), TypeError, /^fromWXYZ: `array` must be an array \[w, x, y, z\]/);
  rejects(() => qk.fromXYZW([1, 2, 3]), RangeError, /^fromXYZW: `array` must have 4 components, got 3/);
  rejects(() => qk.fromWXYZ([1, 2, NaN, 4]), RangeError, /^fromWXYZ: `array\[2\]` must be finite, got NaN/);
  rejects(() => qk.fromXYZW([1, '2', 3, 4]), TypeError, /^fromXYZW: `array\[1\]` must be a number/);
  rejects(() => qk.fromScalarVector(Infinity, [0, 0, 0]), RangeError, /^fromScalarVector: `s` must be finite/);
  rejects(() => qk.toArray(Q(1, 0, 0, 0), 'zyx'), RangeError, /^toArray: `order` must be one of 'wxyz', 'xyzw'/);
  rejects(() => qk.toArray([1, 0, 0, 0]), TypeError, /^toArray: `q` must be a quaternion \{w, x, y, z\} \(for arrays, name the order: fromWXYZ or fromXYZW\)/);
});

test('algebra: sums, products, norms', () => {
  const a = Q(1, 2, 3, 4), b = Q(-0.5, 0.25, 2, -1);
  assert.deepEqual(qk.add(a, b), Q(0.5, 2.25, 5, 3));
  assert.deepEqual(qk.subtract(a, b), Q(1.5, 1.75, 1, 5));
  assert.deepEqual(qk.negate(a), Q(-1, -2, -3, -4));
  assert.deepEqual(qk.scale(a, 2), Q(2, 4, 6, 8));
  assert.deepEqual(qk.divide(a, 4), Q(0.25, 0.5, 0.75, 1));
  // i j = k, j i = −k, and the product written out here.
  assert.deepEqual(qk.multiply(Q(0, 1, 0, 0), Q(0, 0, 1, 0)), Q(0, 0, 0, 1));
  assert.deepEqual(qk.multiply(Q(0, 0, 1, 0), Q(0, 1, 0, 0)), Q(0, 0, 0, -1));
  assert.deepEqual(qk.multiply(a, b), hamilton(a, b));
  // compose(second, first) applies first, then second.
  assert.deepEqual(qk.compose(rz(0.3), rx(0.7)), hamilton(rz(0.3), rx(0.7)));
  closeV(qk.rotate(qk.compose(q90z, rx(PI / 2)), [0, 1, 0]), [0, 0, 1], 1e-15); // x-turn: y → z, then z-turn: z stays
  assert.equal(qk.dot(a, b), -0.5 + 0.5 + 6 - 4);
  assert.equal(qk.norm(Q(3, 4, 0, 0)), 5);
  closeTo(qk.norm(Q(3e300, 4e300, 0, 0)), 5e300, 1e285, 'norm without overflow');
  closeTo(qk.norm(Q(3e-310, 4e-310, 0, 0)), 5e-310, 1e-323, 'norm without underflow');
  assert.equal(qk.squaredNorm(a), 30);
  assert.deepEqual(qk.conjugate(a), Q(1, -2, -3, -4));
  assert.deepEqual(qk.inverse(Q(2, 0, 0, 0)), Q(0.5, -0, -0, -0));
  closeQ(hamilton(qk.inverse(a), a), Q(1, 0, 0, 0), 1e-15);
  closeQ(qk.normalize(Q(3, 4, 0, 0)), Q(0.6, 0.8, 0, 0));
  closeTo(qk.norm(qk.normalize(a)), 1, 1e-15);
  assert.equal(qk.isUnit(q90z), true);
  assert.equal(qk.isUnit(Q(1 + 1e-9, 0, 0, 0)), false);
  assert.equal(qk.isUnit(Q(1 + 1e-9, 0, 0, 0), 1e-8), true);
  assert.equal(qk.approxEqual(a, Q(1, 2, 3, 4 + 1e-10), 1e-9), true);
  assert.equal(qk.approxEqual(q90z, neg(q90z), 1e-9), false);
  assert.equal(qk.sameRotation(q90z, neg(q90z), 1e-15), true);
  assert.equal(qk.sameRotation(q90z, rz(0.1), 1e-3), false);
  assert.deepEqual(qk.canonical(Q(-1, 0, 0, 0)), Q(1, 0, 0, 0));
  assert.deepEqual(qk.canonical(Q(0, 0, -1, 0)), Q(0, 0, 1, 0));
  assert.ok(Object.is(qk.canonical(Q(1, -0, 0, -0)).x, 0), 'signed zeros cleared');

  rejects(() => qk.multiply(Q(1, 0, 0, 0), [1, 0, 0, 0]), TypeError, /^multiply: `b` must be a quaternion \{w, x, y, z\} \(for arrays, name the order/);
  rejects(() => qk.multiply({ w: 1, x: 0, y: 0 }, Q(1, 0, 0, 0)), TypeError, /^multiply: `a\.z` must be a number, got undefined/);
  rejects(() => qk.multiply(Q(1, 0, 0, 0), Q(1, 0, NaN, 0)), RangeError, /^multiply: `b\.y` must be finite, got NaN/);
  rejects(() => qk.multiply(Q(1, Infinity, 0, 0), Q(1, 0, 0, 0)), RangeError, /^multiply: `a\.x` must be finite, got Infinity/);
  rejects(() => qk.multiply(null, Q(1, 0, 0, 0)), TypeError, /^multiply: `a` must be a quaternion.*got null/);
  rejects(() => qk.multiply(Q('1', 0, 0, 0), Q(1, 0, 0, 0)), TypeError, /^multiply: `a\.w` must be a number, got the string "1"/);
  rejects(() => qk.add(Q(1, 0, 0, 0)), TypeError, /^add: `b` must be a quaternion.*got undefined/);
  rejects(() => qk.scale(Q(1, 0, 0, 0), '2'), TypeError, /^scale: `k` must be a number/);
  rejects(() => qk.divide(Q(1, 0, 0, 0), 0), RangeError, /^divide: `k` must be non-zero/);
  rejects(() => qk.norm(undefined), TypeError, /^norm: `q` must be a quaternion/);
  rejects(() => qk.conjugate(Q(NaN, 0, 0, 0)), RangeError, /^conjugate: `q\.w` must be finite/);
  rejects(() => qk.isUnit(Q(1, 0, 0, 0), -1), RangeError, /^isUnit: `tol` must be >= 0/);
  rejects(() => qk.approxEqual(Q(1, 0, 0, 0), Q(1, 0, 0, 0)), TypeError, /^approxEqual: `tol` must be a number/);
  rejects(() => qk.normalize(Q(1, 0, 0, 0), [0, 0, 0, 0]), TypeError, /^normalize: `out` must be an object/);
  failsWith(() => qk.normalize(zero), 'zero_norm', /^normalize: q is the zero quaternion/);
  failsWith(() => qk.inverse(zero), 'zero_norm', /^inverse: /);
  failsWith(() => qk.multiply(Q(1e200, 1e200, 0, 0), Q(1e200, 0, 1e200, 0)), 'non_finite', /^multiply: the result overflows/);
  failsWith(() => qk.squaredNorm(Q(1e200, 0, 0, 0)), 'non_finite', /^squaredNorm: /);
});

test('`out` parameters: written in place, returned, no new object', () => {
  const o = Q(9, 9, 9, 9);
  assert.equal(qk.multiply(rx(0.5), ry(0.25), o), o);
  assert.deepEqual(o, hamilton(rx(0.5), ry(0.25)));
  const a = rx(0.5);
  assert.equal(qk.multiply(a, a, a), a, 'out may be an input');
  closeQ(a, rx(1), 1e-15);
  assert.equal(qk.conjugate(Q(1, 2, 3, 4), o), o);
  assert.deepEqual(o, Q(1, -2, -3, -4));
  assert.equal(qk.normalize(Q(0, 0, 3, 4), o), o);
  closeQ(o, Q(0, 0, 0.6, 0.8));
  assert.equal(qk.slerp(Q(1, 0, 0, 0), q90z, 0.5, o), o);
  closeQ(o, rz(PI / 4), 1e-15);
  assert.equal(qk.nlerp(Q(1, 0, 0, 0), q90z, 0.5, 'shortest', o), o);
  closeQ(o, rz(PI / 4), 1e-15);
  const v = { x: 0, y: 0, z: 0 };
  assert.equal(qk.rotate(q90z, [1, 0, 0], v), v);
  closeV(v, [0, 1, 0], 1e-15);
  rejects(() => qk.rotate(q90z, [1, 0, 0], 5), TypeError, /^rotate: `out` must be an object/);
});

test('rotation of vectors, axis–angle, rotation vector', () => {
  closeV(qk.rotate(q90z, [1, 0, 0]), [0, 1, 0], 1e-15);
  closeV(qk.rotate(q90z, { x: 0, y: 1, z: 0 }), [-1, 0, 0], 1e-15);
  closeV(qk.rotate(q90z, new Float32Array([0, 0, 1])), [0, 0, 1], 0);
  // A non-unit q: rotate applies M_q (scales), rotateSandwich rotates by q/‖q‖.
  closeV(qk.rotate(Q(2, 0, 0, 0), [1, 0, 0]), [1, 0, 0], 0);
  closeV(qk.rotate(qk.scale(q90z, 2), [1, 0, 0]), [-3, 4, 0], 1e-15);
  closeV(qk.rotateSandwich(qk.scale(q90z, 2), [1, 0, 0]), [0, 1, 0], 1e-15);
  closeV(qk.rotateInverse(q90z, [0, 1, 0]), [1, 0, 0], 1e-15);
  closeQ(qk.fromAxisAngle([0, 0, 2], PI / 2), q90z, 1e-15);
  closeQ(qk.fromAxisAngle({ x: 1, y: 0, z: 0 }, 1), rx(1), 1e-15);
  const aa = qk.toAxisAngle(q90z);
  closeV(aa.axis, [0, 0, 1], 1e-15);
  closeTo(aa.angle, PI / 2, 1e-15);
  const aaNeg = qk.toAxisAngle(neg(rx(0.5)));
  closeV(aaNeg.axis, [1, 0, 0], 1e-15);
  closeTo(aaNeg.angle, 0.5, 1e-15);
  assert.deepEqual(qk.toAxisAngle(Q(1, 0, 0, 0)), { axis: { x: 1, y: 0, z: 0 }, angle: 0 });
  closeTo(qk.angle(rx(2.5)), 2.5, 1e-15);
  closeQ(qk.fromRotationVector([0, 0, PI / 2]), q90z, 1e-15);
  assert.deepEqual(qk.fromRotationVector([0, 0, 0]), Q(1, 0, 0, 0));
  closeV(qk.toRotationVector(q90z), [0, 0, PI / 2], 1e-15);
  closeV(qk.toRotationVector(neg(q90z)), [0, 0, PI / 2], 1e-15);

  rejects(() => qk.rotate(q90z, [1, 2]), RangeError, /^rotate: `v` must have 3 components, got 2/);
  rejects(() => qk.rotate(q90z, { x: 1, y: 2 }), TypeError, /^rotate: `v\.z` must be a number/);
  rejects(() => qk.rotate(q90z, 'xyz'), TypeError, /^rotate: `v` must be a vector \{x, y, z\} or \[x, y, z\]/);
  rejects(() => qk.rotate(Q(1, 0, NaN, 0), [1, 0, 0]), RangeError, /^rotate: `q\.y` must be finite/);
  rejects(() => qk.rotateSandwich(q90z, [1, NaN, 0]), RangeError, /^rotateSandwich: `v\[1\]` must be finite/);
  rejects(() => qk.fromAxisAngle([0, 0, 1], '90'), TypeError, /^fromAxisAngle: `angle` must be a number/);
  rejects(() => qk.fromRotationVector([Infinity, 0, 0]), RangeError, /^fromRotationVector: `r\[0\]` must be finite/);
  failsWith(() => qk.fromAxisAngle([0, 0, 0], 1), 'zero_norm', /^fromAxisAngle: axis is the zero vector/);
  failsWith(() => qk.toRotationVector(zero), 'zero_norm', /^toRotationVector: /);
  failsWith(() => qk.rotate(Q(1e300, 1e300, 1e300, 1e300), [1e300, 0, 0]), 'non_finite', /^rotate: the result overflows/);
});

test('matrices', () => {
  // 90° about z, column-major: columns are the images of x, y, z.
  const m = [0, 1, 0, -1, 0, 0, 0, 0, 1];
  closeArray(qk.toMat3(q90z), m, 1e-15);
  closeArray(qk.toMat3Normalized(qk.scale(q90z, 3)), m, 1e-15);
  assert.deepEqual(qk.toMat3Normalized(zero), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  closeArray(qk.toMat4(q90z), [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], 1e-15);
  closeArray(qk.toMat4(q90z, [1, 2, 3]), [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1], 1e-15);
  closeQ(qk.fromMat3(m), q90z, 1e-15);
  closeQ(qk.fromMat3(new Float64Array(m), 1e-12), q90z, 1e-15);
  closeQ(qk.fromMat3(qk.toMat3(neg(rx(1)))), rx(1), 1e-15); // canonical: w ≥ 0
  closeQ(qk.fromMat3Orthogonalized(m.map((e) => 2 * e)), q90z, 1e-15);
  closeQ(qk.fromMat3Orthogonalized([0, 1.001, 0, -1, 0.002, 0, 0, 0, 1]), qk.fromMat3Orthogonalized(m), 2e-3);
  closeQ(qk.fromMat4([0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 7, 8, 9, 1]), q90z, 1e-15);
  closeQ(qk.fromMat4(qk.toMat4(rx(0.3), [1, 2, 3]), 1e-9), rx(0.3), 1e-15);
  assert.equal(qk.orthogonalityError([1, 0, 0, 0, 1, 0, 0, 0, 1]), 0);
  assert.equal(qk.orthogonalityError([2, 0, 0, 0, 1, 0, 0, 0, 1]), 3); // MᵀM − I = diag(3, 0, 0)
  assert.equal(qk.determinant([2, 0, 0, 0, 3, 0, 0, 0, 4]), 24);
  assert.equal(qk.determinant(m), 1);
  assert.equal(qk.isRotation(m, 1e-12), true);
  assert.equal(qk.isRotation([-1, 0, 0, 0, 1, 0, 0, 0, 1], 1e-6), false, 'a reflection');

  rejects(() => qk.fromMat3([1, 0, 0, 0, 1, 0, 0, 0]), RangeError, /^fromMat3: `m` must have 9 numbers \(column-major\), got 8/);
  rejects(() => qk.fromMat3({ length: 9 }), TypeError, /^fromMat3: `m` must be an array of 9 numbers/);
  rejects(() => qk.fromMat4(m), RangeError, /^fromMat4: `m` must have 16 numbers/);
  rejects(() => qk.determinant([1, 0, 0, 0, NaN, 0, 0, 0, 1]), RangeError, /^determinant: `m\[4\]` must be finite/);
  rejects(() => qk.fromMat3(m, -1), RangeError, /^fromMat3: `tol` must be >= 0/);
  rejects(() => qk.isRotation(m), TypeError, /^isRotation: `tol` must be a number/);
  rejects(() => qk.toMat4(q90z, [1, 2]), RangeError, /^toMat4: `translation` must have 3 components/);
  failsWith(() => qk.fromMat3([2, 0, 0, 0, 2, 0, 0, 0, 2]), 'not_a_rotation', /^fromMat3: `m` is not orthogonal/);
  failsWith(() => qk.fromMat3([-1, 0, 0, 0, 1, 0, 0, 0, 1]), 'not_a_rotation', /^fromMat3: `m` has determinant <= 0/);
  failsWith(() => qk.fromMat4([2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]), 'not_a_rotation', /^fromMat4: /);
  failsWith(() => qk.fromMat3Orthogonalized([0, 0, 0, 0, 0, 0, 0, 0, 0]), 'zero_norm', /^fromMat3Orthogonalized: `m` is the zero matrix/);
});

test('interpolation, squad, exp / log / pow', () => {
  const id = Q(1, 0, 0, 0);
  closeQ(qk.slerp(id, q90z, 0.5), rz(PI / 4), 1e-15);
  closeQ(qk.slerp(id, q90z, 0.25), rz(PI / 8), 1e-15);
  assert.deepEqual(qk.slerp(id, q90z, 0), id);
  closeQ(qk.slerp(id, neg(q90z), 0.5), rz(PI / 4), 1e-15, 'shortest arc flips b');
  // The longest arc: from id to −q90z; halfway is the normalized sum id − q90z.
  const longMid = (() => {
    const s = Q(1 - q90z.w, 0, 0, -q90z.z);
    const n = Math.hypot(s.w, s.z);
    return Q(s.w / n, 0, 0, s.z / n);
  })();
  closeQ(qk.slerp(id, q90z, 0.5, 'longest'), longMid, 1e-15);
  closeQ(qk.slerp(id, neg(q90z), 0.5, 'as_given'), longMid, 1e-15);
  closeQ(qk.nlerp(id, q90z, 0.5), rz(PI / 4), 1e-15); // nlerp and slerp agree at t = ½
  closeQ(qk.nlerp(id, q90z, 0.5, 'longest'), longMid, 1e-15);
  closeQ(qk.nlerp(id, Q(0, 0, 0, 2), 1), Q(0, 0, 0, 1), 0, 'inputs normalized');
  // squad with s1 = q1, s2 = q2 is slerp.
  closeQ(qk.squad(rx(0.2), rx(1.2), rx(0.2), rx(1.2), 0.3), rx(0.2 + 0.3 * 1.0), 1e-15);
  // Keys evenly spaced on one great circle: the control point is the key.
  closeQ(qk.squadControlPoint(rz(0), rz(0.5), rz(1)), rz(0.5), 1e-15);
  const keys = [rz(0), rz(0.5), rz(1), rz(1.5)];
  closeQ(qk.squadKeys(keys, 1, 0), rz(0.5), 1e-15);
  closeQ(qk.squadKeys(keys, 1, 1), rz(1), 1e-15);
  closeQ(qk.squadKeys(keys, 1, 0.5), rz(0.75), 1e-15); // interior segment: control points are the keys, so slerp
  assert.deepEqual(qk.makeSignConsistent([rz(0.5), neg(rz(1)), rz(1.5)]), [rz(0.5), rz(1), rz(1.5)]);
  assert.deepEqual(qk.makeSignConsistent([]), []);
  closeQ(qk.exp(Q(0, 0, 0, PI / 4)), q90z, 1e-15); // exp([0, (α/2) u]) is the rotation by α about u
  closeQ(qk.exp(Q(1, 0, 0, 0)), Q(Math.E, 0, 0, 0), 1e-15);
  closeQ(qk.log(q90z), Q(0, 0, 0, PI / 4), 1e-15);
  closeQ(qk.log(Q(Math.E, 0, 0, 0)), Q(1, 0, 0, 0), 1e-15);
  closeQ(qk.pow(q90z, 0.5), rz(PI / 4), 1e-15);
  assert.deepEqual(qk.pow(q90z, 0), id);

  rejects(() => qk.slerp(id, q90z, '0.5'), TypeError, /^slerp: `t` must be a number/);
  rejects(() => qk.slerp(id, q90z, NaN), RangeError, /^slerp: `t` must be finite/);
  rejects(() => qk.slerp(id, q90z, 0.5, 'short'), RangeError, /^slerp: `arc` must be one of 'shortest', 'longest', 'as_given'/);
  rejects(() => qk.slerp(id, Q(0, 0, Infinity, 0), 0.5), RangeError, /^slerp: `b\.y` must be finite/);
  rejects(() => qk.nlerp([1, 0, 0, 0], id, 0.5), TypeError, /^nlerp: `a` must be a quaternion/);
  rejects(() => qk.squad(id, id, id, 5, 0.5), TypeError, /^squad: `s2` must be a quaternion/);
  rejects(() => qk.squadControlPoint(id, id, Q(0, NaN, 0, 0)), RangeError, /^squadControlPoint: `next\.x` must be finite/);
  rejects(() => qk.squadKeys(keys, 3, 0.5), RangeError, /^squadKeys: `i` must be an integer in \[0, 2\], got 3/);
  rejects(() => qk.squadKeys(keys, 0.5, 0.5), RangeError, /^squadKeys: `i` must be an integer/);
  rejects(() => qk.squadKeys([id, Q(1, 0, NaN, 0)], 0, 0.5), RangeError, /^squadKeys: `keys\[1\]\.y` must be finite/);
  rejects(() => qk.makeSignConsistent(id), TypeError, /^makeSignConsistent: `keys` must be an array/);
  rejects(() => qk.pow(id, Infinity), RangeError, /^pow: `t` must be finite/);
  failsWith(() => qk.slerp(zero, q90z, 0.5), 'zero_norm', /^slerp: `a` is the zero quaternion/);
  failsWith(() => qk.nlerp(id, zero, 0.5), 'zero_norm', /^nlerp: `b` is the zero quaternion/);
  failsWith(() => qk.squad(id, id, zero, id, 0.5), 'zero_norm', /^squad: /);
  failsWith(() => qk.squadControlPoint(zero, id, id), 'zero_norm', /^squadControlPoint: /);
  failsWith(() => qk.squadKeys([], 0, 0.5), 'empty_input', /^squadKeys: `keys` is empty/);
  failsWith(() => qk.squadKeys([id, zero], 0, 0.5), 'zero_norm', /^squadKeys: /);
  failsWith(() => qk.log(zero), 'zero_norm', /^log: /);
  failsWith(() => qk.pow(zero, 2), 'zero_norm', /^pow: /);
  failsWith(() => qk.exp(Q(800, 0, 0, 0)), 'non_finite', /^exp: the result overflows/);
});

test('Euler angles: the 24 conventions from the core, both ways', () => {
  const extrinsic = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx', 'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz'];
  assert.deepEqual([...qk.eulerConventions], [...extrinsic, ...extrinsic.map((s) => s.toUpperCase())]);
  assert.ok(Object.isFrozen(api.eulerConventions));
  const R = { x: rx, y: ry, z: rz };
  const angles = [0.3, -0.4, 1.1];
  for (const seq of api.eulerConventions) {
    // Extrinsic "ijk": R_k(c) R_j(b) R_i(a); intrinsic "IJK": R_I(a) R_J(b) R_K(c) — products written out here.
    const [i, j, k] = seq.toLowerCase().split('');
    const expected = seq === seq.toLowerCase()
      ? hamilton(R[k](angles[2]), hamilton(R[j](angles[1]), R[i](angles[0])))
      : hamilton(R[i](angles[0]), hamilton(R[j](angles[1]), R[k](angles[2])));
    const q = qk.fromEuler(angles, seq);
    closeQ(q, expected, 1e-15);
    // Middle angle of proper Euler sequences is in [0, π]: −0.4 comes back as another triple; compare rotations.
    const back = qk.toEuler(q, seq);
    assert.equal(back.gimbalLock, false, seq);
    sameRot(qk.fromEuler(back.angles, seq), q, 1e-15);
    if (i !== k) closeArray(back.angles, angles, 1e-15);
  }
  closeQ(qk.fromEuler(new Float64Array([PI / 2, 0, 0]), 'xyz'), Q(SQRT1_2, SQRT1_2, 0, 0), 1e-15);
  // Gimbal lock (middle angle ±π/2 for Tait–Bryan): as scipy, the third angle is set to zero.
  const locked = qk.toEuler(qk.fromEuler([0.3, PI / 2, 0.2], 'xyz'), 'xyz');
  assert.equal(locked.gimbalLock, true);
  assert.equal(locked.angles[2], 0);
  closeTo(locked.angles[1], PI / 2, 1e-7);

  rejects(() => qk.fromEuler([0, 0, 0], 'xxy'), RangeError, /^fromEuler: `seq` names the same axis twice in a row, got the string "xxy"/);
  rejects(() => qk.fromEuler([0, 0, 0], 'xYz'), RangeError, /^fromEuler: `seq` mixes lower case \(extrinsic\) and upper case \(intrinsic\) axes/);
  rejects(() => qk.toEuler(q90z, 'xy'), RangeError, /^toEuler: `seq` must be exactly 3 letters/);
  rejects(() => qk.toEuler(q90z, 'abc'), RangeError, /^toEuler: `seq` may contain only x, y, z/);
  rejects(() => qk.toEuler(q90z, 'x\u00e9z'), RangeError, /^toEuler: `seq` /);
  rejects(() => qk.toEuler(q90z, 3), TypeError, /^toEuler: `seq` must be a string/);
  rejects(() => qk.fromEuler([0, 0], 'xyz'), RangeError, /^fromEuler: `angles` must have 3 angles, got 2/);
  rejects(() => qk.fromEuler({ 0: 1, 1: 2, 2: 3 }, 'xyz'), TypeError, /^fromEuler: `angles` must be an array/);
  rejects(() => qk.fromEuler([0, NaN, 0], 'xyz'), RangeError, /^fromEuler: `angles\[1\]` must be finite/);
  failsWith(() => qk.toEuler(zero, 'xyz'), 'zero_norm', /^toEuler: q is the zero quaternion/);
});

test('geometry: angular distance, two vectors, look rotation, swing–twist', () => {
  closeTo(qk.angularDistance(Q(1, 0, 0, 0), q90z), PI / 2, 1e-15);
  closeTo(qk.angularDistance(neg(rx(0.2)), rx(0.5)), 0.3, 1e-15);
  assert.equal(qk.angularDistance(q90z, q90z), 0);
  closeQ(qk.fromTwoVectors([1, 0, 0], [0, 3, 0]), q90z, 1e-15);
  closeQ(qk.fromTwoVectors({ x: 0, y: 0, z: 1 }, [0, 0, 1]), Q(1, 0, 0, 0), 0);
  assert.deepEqual(qk.lookRotation([0, 0, -1], [0, 1, 0]), Q(1, 0, 0, 0));
  assert.deepEqual(qk.lookRotation([0, 0, 1], [0, 1, 0], '+z'), Q(1, 0, 0, 0));
  // Local −Z to +X with +Y up: −90° about y.
  const look = qk.lookRotation([2, 0, 0], [0, 1, 0]);
  closeQ(look, ry(-PI / 2), 1e-15);
  closeV(qk.rotate(look, [0, 0, -1]), [1, 0, 0], 1e-15);
  closeQ(qk.lookRotation([2, 0, 0], [0, 1, 0], '+z'), ry(PI / 2), 1e-15);
  // q = swing · twist with twist about z applied first, swing about x.
  const st = qk.swingTwist(hamilton(rx(0.3), rz(0.7)), [0, 0, 5]);
  closeQ(st.swing, rx(0.3), 1e-15);
  closeQ(st.twist, rz(0.7), 1e-15);

  rejects(() => qk.angularDistance(Q(1, 0, 0, 0), 'q'), TypeError, /^angularDistance: `b` must be a quaternion/);
  rejects(() => qk.fromTwoVectors([1, 0, 0], [0, NaN, 0]), RangeError, /^fromTwoVectors: `to\[1\]` must be finite/);
  rejects(() => qk.lookRotation([0, 0, -1], [0, 1, 0], 'z'), RangeError, /^lookRotation: `forwardAxis` must be one of '-z', '\+z'/);
  rejects(() => qk.swingTwist(q90z, { x: 0, y: 0 }), TypeError, /^swingTwist: `axis\.z` must be a number/);
  failsWith(() => qk.angularDistance(zero, q90z), 'zero_norm', /^angularDistance: `a` is the zero quaternion/);
  failsWith(() => qk.fromTwoVectors([0, 0, 0], [1, 0, 0]), 'zero_norm', /^fromTwoVectors: `from` is the zero vector/);
  failsWith(() => qk.lookRotation([0, 0, -1], [0, 0, 2]), 'parallel_vectors', /^lookRotation: `up` is parallel to `forward`/);
  failsWith(() => qk.lookRotation([0, 0, 0], [0, 1, 0]), 'zero_norm', /^lookRotation: `forward` is the zero vector/);
  failsWith(() => qk.swingTwist(q90z, [0, 0, 0]), 'zero_norm', /^swingTwist: `axis` is the zero vector/);
});

test('sets: mean and alignVectors, errors naming the element', () => {
  closeQ(qk.mean([rx(0.4), rx(0.4)]), rx(0.4), 1e-15);
  closeQ(qk.mean([rz(0), rz(0.4)]), rz(0.2), 1e-15); // two on one great circle: the normalized sum
  closeQ(qk.mean([rz(0.2), neg(rz(-0.2))]), Q(1, 0, 0, 0), 1e-15, 'signs do not matter');
  closeQ(qk.mean([rz(0), rz(0.4)], [1, 0]), Q(1, 0, 0, 0), 1e-15);
  closeQ(qk.mean([rz(0), rz(0.4)], new Float64Array([0, 3])), rz(0.4), 1e-15);
  closeQ(qk.mean([qk.scale(rx(1), 7)]), rx(1), 1e-15);
  // Maps `from` onto `to`: x → y, y → −x is 90° about z.
  closeQ(qk.alignVectors([[1, 0, 0], { x: 0, y: 1, z: 0 }], [[0, 1, 0], [-1, 0, 0]]), q90z, 1e-15);
  closeQ(qk.alignVectors([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [-1, 0, 0]], [1, 2]), q90z, 1e-15);
  closeQ(qk.alignVectors([[1, 0, 0]], [[0, 0, 1]]), ry(-PI / 2), 1e-15); // one pair: the shortest arc
  const many = Array.from({ length: 500 }, (_, i) => rz(i * 1e-4)); // grows the staging buffer
  closeQ(qk.mean(many), rz(499e-4 / 2), 1e-12);

  failsWith(() => qk.mean([]), 'empty_input', /^mean: `quats` is empty/);
  failsWith(() => qk.mean([rx(1), rx(2), rx(3), zero]), 'zero_norm', /^mean: `quats\[3\]` is the zero quaternion/);
  assert.throws(() => api.mean([rx(1), zero]), (e) => e.position === 1);
  failsWith(() => qk.mean([rx(1), rx(2)], [0, 0]), 'invalid_argument', /^mean: all `weights` are zero/);
  failsWith(() => qk.alignVectors([], []), 'empty_input', /^alignVectors: `from` and `to` are empty/);
  failsWith(() => qk.alignVectors([[0, 0, 0]], [[1, 0, 0]]), 'zero_norm', /^alignVectors: every pair has a zero vector/);
  rejects(() => qk.mean([rx(1), Q(1, 0, 0, NaN)]), RangeError, /^mean: `quats\[1\]\.z` must be finite/);
  rejects(() => qk.mean([rx(1), [1, 0, 0, 0]]), TypeError, /^mean: `quats\[1\]` must be a quaternion/);
  rejects(() => qk.mean(rx(1)), TypeError, /^mean: `quats` must be an array/);
  rejects(() => qk.mean([rx(1)], [1, 2]), RangeError, /^mean: `weights` must have one weight per element \(1\), got 2/);
  rejects(() => qk.mean([rx(1), rx(2)], [1, -1]), RangeError, /^mean: `weights\[1\]` must be >= 0, got -1/);
  rejects(() => qk.mean([rx(1)], 'w'), TypeError, /^mean: `weights` must be an array/);
  rejects(() => qk.alignVectors([[1, 0, 0]], [[0, 1, 0], [1, 0, 0]]), RangeError, /^alignVectors: `to` must have as many vectors as `from` \(1\), got 2/);
  rejects(() => qk.alignVectors([[1, 0, 0], [0, 1]], [[0, 1, 0], [1, 0, 0]]), RangeError, /^alignVectors: `from\[1\]` must have 3 components/);
  rejects(() => qk.alignVectors([[1, 0, 0]], [[0, Infinity, 0]]), RangeError, /^alignVectors: `to\[0\]\[1\]` must be finite/);
  rejects(() => qk.alignVectors([[1, 0, 0]], [[0, 1, 0]], [NaN]), RangeError, /^alignVectors: `weights\[0\]` must be finite/);
});

test('random rotations: three numbers, or a generator called three times', () => {
  // Shoemake's map, written out here.
  const shoemake = (u1, u2, u3) => {
    const a = sqrt(1 - u1), b = sqrt(u1);
    return Q(a * sin(2 * PI * u2), a * cos(2 * PI * u2), b * sin(2 * PI * u3), b * cos(2 * PI * u3));
  };
  closeQ(qk.randomRotation(0.1, 0.2, 0.3), shoemake(0.1, 0.2, 0.3), 1e-15);
  closeQ(qk.randomRotation(0, 0, 0), Q(0, 1, 0, 0), 0);
  closeQ(qk.randomRotation(1, 0.25, 0.5), shoemake(1, 0.25, 0.5), 1e-15);
  const draws = [0.7, 0.05, 0.9];
  let calls = 0;
  closeQ(qk.randomRotation(() => draws[calls++]), shoemake(0.7, 0.05, 0.9), 1e-15);
  assert.equal(calls, 3);
  for (let i = 0; i < 20; ++i) closeTo(api.norm(qk.randomRotation()), 1, 1e-15, 'unit');

  rejects(() => qk.randomRotation(1.5, 0, 0), RangeError, /^randomRotation: `u1` must be in \[0, 1\], got 1.5/);
  rejects(() => qk.randomRotation(0.5, NaN, 0), RangeError, /^randomRotation: `u2` must be finite/);
  rejects(() => qk.randomRotation(0.5, 0.5), TypeError, /^randomRotation: `u3` must be a number/);
  rejects(() => qk.randomRotation('seed'), TypeError, /^randomRotation: pass three numbers u1, u2, u3 or a generator `next`/);
  rejects(() => qk.randomRotation(() => 2), RangeError, /^randomRotation: `next\(\)` must return numbers in \[0, 1\], got 2 \(call 1\)/);
  let n = 0;
  rejects(() => qk.randomRotation(() => (++n === 2 ? NaN : 0.5)), RangeError, /^randomRotation: `next\(\)` must return numbers in \[0, 1\], got NaN \(call 2\)/);
  rejects(() => qk.randomRotation(() => '0.5'), TypeError, /^randomRotation: `next\(\)` must return a number/);
});

test('integration of a constant angular velocity, and its inverse', () => {
  const id = Q(1, 0, 0, 0);
  closeQ(qk.integrate(id, [0, 0, PI / 2], 1, 'body'), q90z, 1e-15);
  closeQ(qk.integrate(id, { x: 0, y: 0, z: PI }, 0.5, 'world'), q90z, 1e-15);
  // Body vs world: from q90z, ω about body x is about world y.
  closeQ(qk.integrate(q90z, [0.3, 0, 0], 1, 'body'), hamilton(q90z, rx(0.3)), 1e-15);
  closeQ(qk.integrate(q90z, [0.3, 0, 0], 1, 'world'), hamilton(rx(0.3), q90z), 1e-15);
  closeV(qk.angularVelocity(id, q90z, 2, 'body'), [0, 0, PI / 4], 1e-15);
  closeV(qk.angularVelocity(q90z, hamilton(rx(0.3), q90z), 0.1, 'world'), [3, 0, 0], 1e-14);

  rejects(() => qk.integrate(id, [0, 0, 1], 0.1), TypeError, /^integrate: `frame` must be one of 'body', 'world', got undefined/);
  rejects(() => qk.integrate(id, [0, 0, 1], 0.1, 'local'), RangeError, /^integrate: `frame` must be one of 'body', 'world'/);
  rejects(() => qk.integrate(id, [0, 0, 1], Infinity, 'body'), RangeError, /^integrate: `dt` must be finite/);
  rejects(() => qk.angularVelocity(id, 7, 0.1, 'body'), TypeError, /^angularVelocity: `q1` must be a quaternion/);
  failsWith(() => qk.integrate(zero, [0, 0, 1], 0.1, 'body'), 'zero_norm', /^integrate: `q` is the zero quaternion/);
  failsWith(() => qk.integrate(id, [1e300, 0, 0], 1e300, 'world'), 'non_finite', /^integrate: `omega` \* `dt` overflows/);
  failsWith(() => qk.angularVelocity(id, q90z, 0, 'body'), 'invalid_argument', /^angularVelocity: `dt` is zero/);
});

test('text: format in three notations, parse back', () => {
  const q = Q(1, 0, 0.5, -2);
  assert.equal(qk.format(q), '[1, (0, 0.5, -2)]');
  assert.equal(qk.format(q, 'sheet'), '[1, (0, 0.5, -2)]');
  assert.equal(qk.format(q, 'hamilton'), '1 + 0i + 0.5j - 2k');
  assert.equal(qk.format(q, 'array_wxyz'), '[1, 0, 0.5, -2]');
  assert.equal(qk.format(Q(1 / 3, 0, 0, 1e-7), 'array_wxyz', 6), '[0.333333, 0, 0, 1e-07]');
  assert.equal(qk.format(Q(0.1, -0, 5e-324, 1.7976931348623157e308)), '[0.1, (-0, 5e-324, 1.7976931348623157e+308)]');
  for (const text of ['[1, (0, 0.5, -2)]', '1 + 0i + 0.5j - 2k', '[1, 0, 0.5, -2]', '  1+0.5j-2k ']) assert.deepEqual(qk.parse(text), q);
  const r = qk.randomRotation(0.3, 0.6, 0.9);
  assert.deepEqual(qk.parse(qk.format(r)), r, 'exact round trip');
  assert.deepEqual(qk.parse(qk.format(r, 'hamilton')), r);
  assert.deepEqual(qk.parse('-i + k'), Q(0, -1, 0, 1));

  rejects(() => qk.format(q, 'latex'), RangeError, /^format: `notation` must be one of 'sheet', 'hamilton', 'array_wxyz'/);
  rejects(() => qk.format(q, 'sheet', 18), RangeError, /^format: `digits` must be an integer in \[0, 17\]/);
  rejects(() => qk.format(q, 'sheet', '6'), TypeError, /^format: `digits` must be a number/);
  rejects(() => qk.format([1, 0, 0, 0]), TypeError, /^format: `q` must be a quaternion/);
  rejects(() => qk.parse(42), TypeError, /^parse: `text` must be a string, got 42/);
  failsWith(() => qk.parse('[1, (2, 3)]'), 'parse_error', /^parse: expected ',' after the y component/);
  assert.throws(() => api.parse('[1, (2, 3)]'), (e) => e.position === 9);
  assert.throws(() => api.parse('é[1, 2, 3, 4]'), (e) => e.code === 'parse_error' && e.position === 0);
  assert.throws(() => api.parse('[é, 0, 0, 0]'), (e) => e.code === 'parse_error' && e.position === 1, 'UTF-16 offset');
  failsWith(() => qk.parse(''), 'parse_error');
  failsWith(() => qk.parse('[1e400, 0, 0, 0]'), 'parse_error');
  failsWith(() => qk.parse('x'.repeat(100000)), 'parse_error'); // a long text through the staging buffer
});

test('batch over Float64Array: the same numbers as the single operations', () => {
  const quats = [rx(0.3), ry(-1.2), rz(2.5), qk.normalize(Q(1, 2, 3, 4))];
  const vectors = [[1, 2, 3], [-4, 0.5, 6], [0, 0, 1], [7, -8, 9]];
  const flatQ = (qs, order = 'wxyz') => new Float64Array(qs.flatMap((q) => api.toArray(q, order)));
  const flatV = new Float64Array(vectors.flat());
  const q = quats[3];

  assert.deepEqual([...qk.rotateVectors(q, flatV)], vectors.flatMap((v) => Object.values(api.rotate(q, v))));
  assert.ok(qk.rotateVectors(q, flatV) instanceof Float64Array);
  assert.deepEqual([...qk.rotateVectorsEach(flatQ(quats), flatV)], vectors.flatMap((v, i) => Object.values(api.rotate(quats[i], v))));
  const b = [ry(0.1), rz(0.2), rx(0.3), q90z];
  assert.deepEqual([...qk.multiplyPairs(flatQ(quats), flatQ(b))], quats.flatMap((a, i) => api.toArray(hamilton(a, b[i]))));
  // slerpPairs inside (0, 1) is the polynomial batch slerp (within 8 ulp of slerp); at t = 0 and 1 exactly slerp.
  closeArray(qk.slerpPairs(flatQ(quats), flatQ(b), 0.3), quats.flatMap((a, i) => api.toArray(api.slerp(a, b[i], 0.3))), 8 * 2 ** -52);
  const ts = new Float64Array([0, 0.25, 0.5, 1]);
  const each = qk.slerpPairs(flatQ(quats), flatQ(b), ts), eachWant = quats.flatMap((a, i) => api.toArray(api.slerp(a, b[i], ts[i])));
  closeArray(each, eachWant, 8 * 2 ** -52);
  for (const i of [0, 1, 2, 3, 12, 13, 14, 15]) assert.equal(each[i], eachWant[i], `t = ${ts[i >> 2]}: bitwise [${i}]`);
  const raw = [Q(1, 2, 3, 4), Q(0, 0, 0, 0), Q(-3, 0, 4, 0)];
  // Bit-identical to normalize; the zero quaternion becomes the identity (the batch kernel's documented fallback).
  assert.deepEqual([...qk.normalizeArray(flatQ(raw))], [...api.toArray(api.normalize(raw[0])), 1, 0, 0, 0, ...api.toArray(api.normalize(raw[2]))]);
  closeArray(qk.normalizeArray(flatQ(raw)).subarray(8), [-0.6, 0, 0.8, 0], 1e-15);
  assert.deepEqual([...qk.toMat3Array(flatQ(quats))], quats.flatMap((x) => api.toMat3(x)));
  assert.deepEqual([...qk.toMat4Array(flatQ(quats))], quats.flatMap((x) => api.toMat4(x)));
  // xyzw (gl-matrix, three.js, glTF) in and out.
  assert.deepEqual([...qk.multiplyPairs(flatQ(quats, 'xyzw'), flatQ(b, 'xyzw'), { order: 'xyzw' })], quats.flatMap((a, i) => api.toArray(hamilton(a, b[i]), 'xyzw')));
  assert.deepEqual([...qk.toMat3Array(flatQ(quats, 'xyzw'), { order: 'xyzw' })], quats.flatMap((x) => api.toMat3(x)));
  // `out`: written and returned; in place works.
  const out = new Float64Array(16);
  assert.equal(qk.multiplyPairs(flatQ(quats), flatQ(b), { out }), out);
  assert.deepEqual([...out], quats.flatMap((a, i) => api.toArray(hamilton(a, b[i]))));
  const inPlace = flatQ(quats);
  assert.equal(qk.normalizeArray(inPlace, { out: inPlace }), inPlace);
  assert.deepEqual([...qk.normalizeArray(new Float64Array(0))], []);
});

test('batch over Float32Array: float kernels', () => {
  const a = new Float32Array([...api.toArray(rx(0.3)), ...api.toArray(q90z)]);
  const v = new Float32Array([1, 0, 0, 0, 1, 0]);
  const r = qk.rotateVectorsEach(a, v);
  assert.ok(r instanceof Float32Array);
  closeArray(r, [1, 0, 0, -1, 0, 0], 1e-7);
  assert.ok(qk.rotateVectors(rz(PI / 2), v) instanceof Float32Array);
  closeArray(qk.rotateVectors(q90z, v), [0, 1, 0, -1, 0, 0], 1e-7);
  closeArray(qk.multiplyPairs(a, a), [...api.toArray(rx(0.6)), ...api.toArray(rz(PI))], 1e-7);
  closeArray(qk.slerpPairs(a, a, 0.5), a, 1e-7);
  closeArray(qk.normalizeArray(new Float32Array([0, 0, 3, 4])), [0, 0, 0.6, 0.8], 1e-7);
  closeArray(qk.toMat3Array(a.subarray(4)), [0, 1, 0, -1, 0, 0, 0, 0, 1], 1e-7);
  closeArray(qk.toMat4Array(a.subarray(4), { out: new Float32Array(16) }), [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], 1e-7);
});

test('batch errors: kinds, lengths, detached buffers, disposed heap arrays', () => {
  const f32 = new Float32Array(8), f64 = new Float64Array(8);
  rejects(() => qk.multiplyPairs(f32, f64), TypeError, /^multiplyPairs: `b` is a Float64Array but `a` is a Float32Array: use one kind/);
  rejects(() => qk.multiplyPairs([1, 0, 0, 0], [1, 0, 0, 0]), TypeError, /^multiplyPairs: `a` must be a Float32Array, a Float64Array or a HeapArray, got an array of length 4/);
  rejects(() => qk.normalizeArray(new Float32Array(5)), RangeError, /^normalizeArray: `quats`'s length must be a multiple of 4, got 5/);
  rejects(() => qk.rotateVectors(q90z, new Float64Array(4)), RangeError, /^rotateVectors: `vectors`'s length must be a multiple of 3, got 4/);
  rejects(() => qk.rotateVectorsEach(f64, new Float64Array(3)), RangeError, /^rotateVectorsEach: `vectors` must hold 2 elements \(6 numbers\) to match `quats`, got 3/);
  rejects(() => qk.slerpPairs(f64, f64, new Float64Array(3)), RangeError, /^slerpPairs: `t` must hold 2 elements/);
  rejects(() => qk.slerpPairs(f64, f64, new Float32Array(2)), TypeError, /^slerpPairs: `t` is a Float32Array but `a` is a Float64Array/);
  rejects(() => qk.slerpPairs(f64, f64, NaN), RangeError, /^slerpPairs: `t` must be finite/);
  rejects(() => qk.toMat3Array(f64, { out: new Float64Array(9) }), RangeError, /^toMat3Array: `options.out` must have 18 numbers \(2 × 9\), got 9/);
  rejects(() => qk.toMat4Array(f64, { out: new Float32Array(32) }), TypeError, /^toMat4Array: `options.out` is a Float32Array but `quats` is a Float64Array/);
  rejects(() => qk.normalizeArray(f64, { order: 'zyxw' }), RangeError, /^normalizeArray: `options.order` must be one of 'wxyz', 'xyzw'/);
  rejects(() => qk.normalizeArray(f64, 'xyzw'), TypeError, /^normalizeArray: `options` must be an object/);
  rejects(() => qk.rotateVectors([1, 0, 0, 0], new Float64Array(3)), TypeError, /^rotateVectors: `q` must be a quaternion/);
  const detached = new Float64Array(8);
  structuredClone(detached.buffer, { transfer: [detached.buffer] });
  rejects(() => qk.normalizeArray(detached), TypeError, /^normalizeArray: `quats`'s buffer is detached/);
  const h = qk.allocF64(8);
  h.dispose();
  assert.equal(h.disposed, true);
  h.dispose(); // idempotent
  rejects(() => qk.normalizeArray(h), TypeError, /^normalizeArray: `quats` is a HeapArray that was disposed/);
  rejects(() => h.array, TypeError, /^HeapArray: used after dispose\(\)/);
  const live = qk.allocF64(8);
  rejects(() => qk.normalizeArray(live, { out: new Float64Array(8) }), TypeError, /^normalizeArray: `options.out` must be a HeapArray when an input is one/);
  live.dispose();
});

test('heapBytes counts live allocations: up by at least the bytes of a HeapArray, back down exactly on dispose', () => {
  const start = qk.heapBytes();
  assert.ok(Number.isInteger(start) && start > 0, `heapBytes() = ${start}`);
  const sizes = [1, 1000, 1 << 20];
  const held = [];
  let last = start;
  for (const n of sizes) {
    held.push(qk.allocF64(n));
    const now = qk.heapBytes();
    assert.ok(now >= last + 8 * n, `allocF64(${n}): ${last} → ${now} bytes`);
    last = now;
  }
  for (const h of held.reverse()) h.dispose();
  assert.equal(qk.heapBytes(), start, 'all freed');
  // A call that allocates internally (text, mean, the error path) frees what it took.
  qk.format(q90z);
  qk.mean([q90z, rx(0.5)]);
  assert.throws(() => qk.parse('[1, (2'));
  const steady = qk.heapBytes();
  for (let k = 0; k < 100; ++k) {
    qk.parse(qk.format(rx(k), 'hamilton', 6));
    qk.mean([q90z, rx(k)], [1, 2]);
    assert.throws(() => qk.parse('x'.repeat(k)));
  }
  assert.equal(qk.heapBytes(), steady, 'no growth over 100 text / mean / error calls');
});

test('heap arrays: zero copy, views that survive memory growth, dispose', () => {
  const a = qk.allocF64(8);
  const b = qk.allocF64(8);
  assert.ok(a instanceof qk.HeapArray);
  assert.equal(a.kind, 'f64');
  assert.equal(a.length, 8);
  assert.ok(a.array instanceof Float64Array);
  a.array.set([...api.toArray(rx(0.5)), ...api.toArray(ry(0.5))]);
  b.array.set([...api.toArray(q90z), ...api.toArray(rz(-1))]);
  const r = qk.multiplyPairs(a, b);
  assert.ok(r instanceof qk.HeapArray, 'a HeapArray in: a HeapArray out');
  assert.deepEqual([...r.array], [...api.toArray(hamilton(rx(0.5), q90z)), ...api.toArray(hamilton(ry(0.5), rz(-1)))]);
  assert.equal(qk.multiplyPairs(a, b, { out: a }), a, 'in place, in the heap');
  assert.deepEqual([...a.array], [...r.array]);
  // Mixed: a HeapArray and an ordinary array of the same kind.
  assert.deepEqual([...qk.multiplyPairs(b, new Float64Array(b.array)).array], [...api.toArray(hamilton(q90z, q90z)), ...api.toArray(hamilton(rz(-1), rz(-1)))]);
  // A view of the heap passed as an ordinary typed array is used in place.
  const viewOut = qk.allocF64(8);
  assert.equal(qk.normalizeArray(b.array, { out: viewOut.array }).length, 8);
  assert.deepEqual([...viewOut.array], [...b.array]);
  // Growth: allocate well past the initial heap; old views detach, .array is re-made.
  const before = a.array;
  const big = qk.allocF32(8 << 20); // 32 MB
  assert.equal(before.length, 0, 'the old view is detached by growth');
  assert.deepEqual([...a.array], [...r.array], 'the data survived');
  assert.deepEqual([...qk.normalizeArray(a).array], [...qk.normalizeArray(new Float64Array(r.array))]);
  const f32 = qk.allocF32(4);
  assert.equal(f32.kind, 'f32');
  assert.ok(f32.array instanceof Float32Array);
  f32.array.set([0, 3, 0, 4]);
  closeArray(qk.normalizeArray(f32).array, [0, 0.6, 0, 0.8], 1e-7);
  const h = new qk.HeapArray('f32', 3);
  assert.equal(h.length, 3);
  for (const x of [a, b, r, viewOut, big, f32, h]) x.dispose();
  assert.equal(qk.allocF64(0).length, 0);

  rejects(() => qk.allocF32(-1), RangeError, /^allocF32: `length` must be a non-negative integer, got -1/);
  rejects(() => qk.allocF64(1.5), RangeError, /^allocF64: `length` must be a non-negative integer, got 1.5/);
  rejects(() => qk.allocF64('8'), TypeError, /^allocF64: `length` must be a number/);
  rejects(() => new qk.HeapArray('f16', 4), RangeError, /^HeapArray: `kind` must be 'f32' or 'f64'/);
});

test("{ degrees: true }: every function that takes or returns angles, and the conversions (the core's, = x·π/180 and x·180/π)", () => {
  const deg = { degrees: true };
  for (const x of [0, 1, -45, 90, 180, 360, 1e-300, 720.5]) {
    assert.equal(qk.radiansFromDegrees(x), x * (PI / 180));
    assert.equal(qk.degreesFromRadians(x), x * (180 / PI));
  }
  const axis = [1, 2, -2];
  for (const d of [0, 30, 90, 179.5, -120]) {
    const r = qk.radiansFromDegrees(d);
    const q = qk.fromAxisAngle(axis, d, deg);
    assert.deepEqual(q, qk.fromAxisAngle(axis, r));
    const aa = qk.toAxisAngle(q, deg);
    assert.equal(aa.angle, qk.degreesFromRadians(qk.toAxisAngle(q).angle));
    assert.ok(Math.abs(aa.angle - Math.abs(d)) < 1e-12, `${d}° back: ${aa.angle}`);
    assert.equal(qk.angle(q, deg), qk.degreesFromRadians(qk.angle(q)));
    assert.equal(qk.angularDistance(q, qk.identity(), deg), qk.degreesFromRadians(qk.angularDistance(q, qk.identity())));
    const rv = qk.toRotationVector(q, deg);
    const rr = qk.toRotationVector(q);
    assert.deepEqual(rv, { x: qk.degreesFromRadians(rr.x), y: qk.degreesFromRadians(rr.y), z: qk.degreesFromRadians(rr.z) });
    assert.deepEqual(qk.fromRotationVector(rv, deg), qk.fromRotationVector([rv.x, rv.y, rv.z].map((c) => qk.radiansFromDegrees(c))));
    const angles = [d, d / 3, -d / 4];
    for (const seq of ['ZYX', 'xyz', 'ZXZ']) {
      const e = qk.fromEuler(angles, seq, deg);
      assert.deepEqual(e, qk.fromEuler(angles.map((a) => qk.radiansFromDegrees(a)), seq));
      const back = qk.toEuler(e, seq, deg);
      assert.deepEqual(back.angles, qk.toEuler(e, seq).angles.map((a) => qk.degreesFromRadians(a)));
    }
  }
  // { degrees: false } and {} are radians
  assert.deepEqual(qk.fromAxisAngle(axis, 1, { degrees: false }), qk.fromAxisAngle(axis, 1));
  assert.equal(qk.angle(qk.fromAxisAngle(axis, 1), {}), qk.angle(qk.fromAxisAngle(axis, 1)));
  rejects(() => qk.fromAxisAngle(axis, 1, { degrees: 'yes' }), TypeError, /^fromAxisAngle: `options.degrees` must be a boolean/);
  rejects(() => qk.toEuler(qk.identity(), 'xyz', 'degrees'), TypeError, /^toEuler: `options` must be an object/);
  rejects(() => qk.radiansFromDegrees(NaN), RangeError, /^radiansFromDegrees: `degrees` must be finite/);
  rejects(() => qk.degreesFromRadians('1'), TypeError, /^degreesFromRadians: `radians` must be a number/);
  rejects(() => qk.degreesFromRadians(1e308), RangeError, /^degreesFromRadians: `radians` = 1e\+308 is too large/);
});

test("parse(text, { order: 'xyzw' }): the array notation read x, y, z, w; the sheet's and Hamilton's notations unchanged", () => {
  const q = { w: 0.5, x: -0.25, y: 1.5, z: 2 };
  const xyzw = { order: 'xyzw' };
  assert.deepEqual(qk.parse('[-0.25, 1.5, 2, 0.5]', xyzw), q);
  assert.deepEqual(qk.parse('  [ -0.25 , 1.5, 2, 0.5 ]', xyzw), q);
  assert.deepEqual(qk.parse('[0.5, -0.25, 1.5, 2]', { order: 'wxyz' }), q);
  assert.deepEqual(qk.parse(`[${qk.toArray(q, 'xyzw').join(', ')}]`, xyzw), q, 'the text of toArray(q, "xyzw")');
  for (const n of ['sheet', 'hamilton']) assert.deepEqual(qk.parse(qk.format(q, n), xyzw), q, `${n}: names its scalar part`);
  rejects(() => qk.parse('[1, 0, 0, 0]', { order: 'zyxw' }), RangeError, /^parse: `options.order` must be one of 'wxyz', 'xyzw'/);
  rejects(() => qk.parse('[1, 0, 0, 0]', 'xyzw'), TypeError, /^parse: `options` must be an object/);
});

test("{ layout: 'row-major' }: numpy / scipy matrices in and out, single and batch (column-major stays the default)", () => {
  const rowMajor = { layout: 'row-major' };
  const t = (m, n) => Array.from({ length: n * n }, (_, i) => m[(i % n) * n + Math.floor(i / n)]); // transpose, independently
  // A rotation by a about z, as numpy writes it: [[c, -s, 0], [s, c, 0], [0, 0, 1]] flattened row by row.
  const a = 0.7, c = cos(a), s = sin(a);
  const numpy = [c, -s, 0, s, c, 0, 0, 0, 1];
  const q = qk.fromAxisAngle([0, 0, 1], a);
  assert.ok(qk.sameRotation(qk.fromMat3(numpy, undefined, rowMajor), q, 1e-15), 'read row by row: the rotation, not its inverse');
  assert.ok(qk.sameRotation(qk.fromMat3(numpy), qk.conjugate(q), 1e-15), 'read column-major it is the inverse: the trap the option removes');
  assert.ok(qk.sameRotation(qk.fromMat3Orthogonalized(numpy.map((x) => 2 * x), rowMajor), q, 1e-15));
  const u = qk.normalize({ w: 0.3, x: -0.5, y: 0.2, z: 0.7 });
  assert.deepEqual(qk.toMat3(u, rowMajor), t(qk.toMat3(u), 3));
  assert.deepEqual(qk.toMat3Normalized({ w: 3, x: -5, y: 2, z: 7 }, rowMajor), t(qk.toMat3Normalized({ w: 3, x: -5, y: 2, z: 7 }), 3));
  const m4 = qk.toMat4(u, [1, 2, 3], rowMajor);
  assert.deepEqual(m4, t(qk.toMat4(u, [1, 2, 3]), 4));
  assert.deepEqual([m4[3], m4[7], m4[11]], [1, 2, 3], 'row-major: the translation is the last column, read row by row');
  assert.deepEqual(qk.fromMat4(m4, undefined, rowMajor), qk.fromMat4(qk.toMat4(u, [1, 2, 3])));
  assert.deepEqual(qk.fromMat3(qk.toMat3(u, rowMajor), 1e-12, rowMajor), qk.fromMat3(qk.toMat3(u), 1e-12));
  assert.deepEqual(qk.toMat3(u, { layout: 'column-major' }), qk.toMat3(u));
  // batch: each block transposed, both kinds, both orders, into a new array, an out, a HeapArray
  const quats = Float64Array.of(u.w, u.x, u.y, u.z, 1, 0, 0, 0, 0.5, 0.5, 0.5, 0.5);
  const xyzw = Float64Array.of(u.x, u.y, u.z, u.w, 0, 0, 0, 1, 0.5, 0.5, 0.5, 0.5);
  for (const [fn, size, single] of [['toMat3Array', 9, (p) => qk.toMat3(p, rowMajor)], ['toMat4Array', 16, (p) => qk.toMat4(p, undefined, rowMajor)]]) {
    const expected = [0, 1, 2].flatMap((i) => single(qk.fromWXYZ(quats.subarray(4 * i, 4 * i + 4))));
    assert.deepEqual(Array.from(qk[fn](quats, rowMajor)), expected);
    assert.deepEqual(Array.from(qk[fn](xyzw, { order: 'xyzw', layout: 'row-major' })), expected);
    const out = new Float64Array(3 * size);
    assert.equal(qk[fn](quats, { out, layout: 'row-major' }), out);
    assert.deepEqual(Array.from(out), expected);
    const h = qk.allocF64(12);
    h.array.set(quats);
    const r = qk[fn](h, rowMajor);
    assert.deepEqual(Array.from(r.array), expected);
    r.dispose();
    h.dispose();
    const f32 = Array.from(qk[fn](Float32Array.from(quats), rowMajor));
    assert.deepEqual(f32, t(Array.from(qk[fn](Float32Array.from(quats))).slice(0, size), size === 9 ? 3 : 4).concat(
      [1, 2].flatMap((i) => t(Array.from(qk[fn](Float32Array.from(quats))).slice(i * size, (i + 1) * size), size === 9 ? 3 : 4))));
  }
  rejects(() => qk.toMat3(u, { layout: 'rows' }), RangeError, /^toMat3: `options.layout` must be one of 'column-major', 'row-major'/);
  rejects(() => qk.toMat4Array(quats, { layout: 1 }), TypeError, /^toMat4Array: `options.layout`/);
  rejects(() => qk.fromMat3(numpy, undefined, 'row-major'), TypeError, /^fromMat3: `options` must be an object/);
});

test('batch conjugate, inverse, canonical, inverse rotation, angular distance and conversions: closed forms', () => {
  // (tests/wasm/batch_kernels.test.js checks each element against the scalar functions, bit for bit.)
  const q = rz(PI / 2), flat = new Float64Array([...api.toArray(q), 2, 0, 0, 0]);
  assert.deepEqual([...qk.conjugateArray(flat)], [q.w, -0, -0, -q.z, 2, -0, -0, -0]);
  assert.deepEqual([...qk.inverseArray(flat.subarray(4))], [0.5, -0, -0, -0]);
  assert.deepEqual([...qk.canonicalArray(new Float64Array([-1, 0, 0, 0, 0, -0.6, 0, 0.8]))], [1, 0, 0, 0, 0, 0.6, 0, -0.8]);
  closeArray(qk.rotateVectorsInverse(q, new Float64Array([0, 1, 0])), [1, 0, 0], 1e-15);
  closeArray(qk.rotateVectorsInverseEach(flat.subarray(0, 4), new Float64Array([0, 1, 0])), [1, 0, 0], 1e-15);
  closeArray(qk.angularDistancePairs(new Float64Array([1, 0, 0, 0]), flat.subarray(0, 4)), [PI / 2], 1e-15);
  closeArray(qk.fromMat3Array(new Float64Array([0, 1, 0, -1, 0, 0, 0, 0, 1])), api.toArray(q), 1e-15);
  closeArray(qk.fromEulerArray(new Float64Array([0, 0, PI / 2]), 'xyz'), api.toArray(q), 1e-15);
  closeArray(qk.toEulerArray(flat.subarray(0, 4), 'ZYX'), [PI / 2, 0, 0], 1e-15);
  closeArray(qk.fromRotationVectorArray(new Float64Array([0, 0, PI / 2]), { order: 'xyzw' }), [0, 0, q.z, q.w], 1e-15);
  closeArray(qk.toRotationVectorArray(flat.subarray(0, 4)), [0, 0, PI / 2], 1e-15);
});

test('every export was used by this file', () => {
  const unused = Object.keys(api).filter((k) => !used.has(k));
  assert.deepEqual(unused, [], `exports not exercised: ${unused.join(', ')}`);
});
