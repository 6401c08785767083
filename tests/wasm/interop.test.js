// Interop: gl-matrix and three.js data — quaternions stored x, y, z, w —
// go through quatkit's conversions (fromXYZW, toArray('xyzw')) and batch
// functions ({ order: 'xyzw' }, Float32Array and Float64Array) and come out
// agreeing with those libraries' own results.
//
// Known differences in semantics, tested as such:
//   - slerp: all three take the shortest path (flip b when a·b < 0), so at
//     t = 1 all three return −b then (the same rotation as b).  For nearly
//     equal inputs gl-matrix lerps without normalizing (1 − a·b ≤ 1e-6) and
//     three.js lerps and normalizes (a·b ≥ 0.9995); quatkit stays on the
//     great circle.  gl-matrix and three.js use acos (quatkit: atan2).
//   - axis–angle: gl-matrix and three.js require a unit axis; quatkit
//     normalizes any non-zero axis.
//   - Euler: three.js Euler orders are intrinsic ('XYZ' = Rx·Ry·Rz), exactly
//     quatkit's upper case 'XYZ'; gl-matrix's fromEuler takes degrees and an
//     intrinsic order named in lower case ('zyx' = quatkit's 'ZYX').
//   - Float32Array: gl-matrix computes in double and rounds each result to
//     float; quatkit's f32 kernels compute in float: a few float ulps apart.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { createQuatkit } from 'quatkit';
import { quat, vec3, mat3, mat4 } from 'gl-matrix';
import { Quaternion, Vector3, Matrix4, Euler } from 'three';
import { createRng } from './support/rng.js';
import { assertArrayClose, assertClose, assertQuatClose, assertSameRotation, quatComponents } from './support/close.js';

const EPS = Number.EPSILON;
const F32 = 2 ** -23;
const N = 500;

let qk;
before(async () => {
  qk = await createQuatkit();
});

const xyzw = (q) => [q.x, q.y, q.z, q.w];
/** n random unit quaternions (xyzw) in an array of type Ctor. */
function randomQuats(rng, n, Ctor) {
  const out = new Ctor(4 * n);
  for (let i = 0; i < n; ++i) out.set(xyzw(rng.unitQuat()), 4 * i);
  return out;
}
function randomVectors(rng, n, Ctor, scale = 5) {
  const out = new Ctor(3 * n);
  for (let i = 0; i < 3 * n; ++i) out[i] = rng.range(-scale, scale);
  return out;
}
const tolFor = (Ctor, doubleTol, floatTol) => (Ctor === Float32Array ? floatTol : doubleTol);
const types = [
  ['Float64Array', Float64Array],
  ['Float32Array', Float32Array],
];

// ---- conversions ----

test('xyzw in and out: gl-matrix quat and three.js Quaternion convert exactly', () => {
  const rng = createRng(100);
  for (let k = 0; k < N; ++k) {
    const u = rng.unitQuat();
    const g = quat.fromValues(u.x, u.y, u.z, u.w); // Float32Array
    const q = qk.fromXYZW(g);
    assert.deepEqual(q, { w: g[3], x: g[0], y: g[1], z: g[2] }, 'fromXYZW of a gl-matrix quat');
    assert.deepEqual(quat.clone(qk.toArray(q, 'xyzw')), g, 'toArray(xyzw) back into gl-matrix');
    const t = new Quaternion(u.x, u.y, u.z, u.w);
    const q2 = qk.fromXYZW(t.toArray());
    assert.deepEqual(q2, { w: t.w, x: t.x, y: t.y, z: t.z }, 'fromXYZW of three.js toArray()');
    assert.ok(new Quaternion().fromArray(qk.toArray(q2, 'xyzw')).equals(t), 'back into three.js');
    assert.deepEqual(qk.toArray(q2, 'wxyz'), [t.w, t.x, t.y, t.z]);
    assert.deepEqual(qk.fromWXYZ([t.w, t.x, t.y, t.z]), q2);
  }
  // the identity is [0, 0, 0, 1] in both libraries
  assert.deepEqual(qk.fromXYZW(quat.create()), qk.identity());
  assert.deepEqual(qk.fromXYZW(new Quaternion().toArray()), qk.identity());
});

// ---- products ----

test('multiply: quatkit = gl-matrix quat.multiply = three.js multiplyQuaternions (single and batch)', () => {
  const rng = createRng(101);
  for (let k = 0; k < N; ++k) {
    const a = rng.quat(), b = rng.quat();
    const g = quat.multiply(new Float64Array(4), xyzw(a), xyzw(b));
    const m = qk.multiply(a, b);
    assertArrayClose(qk.toArray(m, 'xyzw'), g, 8 * EPS * 16, 'vs gl-matrix');
    const t = new Quaternion().multiplyQuaternions(new Quaternion(...xyzw(a)), new Quaternion(...xyzw(b)));
    assertArrayClose(qk.toArray(m, 'xyzw'), t.toArray(), 8 * EPS * 16, 'vs three.js');
  }
  for (const [name, Ctor] of types) {
    const n = 257, a = randomQuats(rng, n, Ctor), b = randomQuats(rng, n, Ctor);
    const out = qk.multiplyPairs(a, b, { order: 'xyzw' });
    assert.ok(out instanceof Ctor && out.length === 4 * n, `${name}: result type and length`);
    const expected = new Ctor(4 * n);
    for (let i = 0; i < n; ++i) expected.set(quat.multiply(new Ctor(4), a.subarray(4 * i, 4 * i + 4), b.subarray(4 * i, 4 * i + 4)), 4 * i);
    assertArrayClose(out, expected, tolFor(Ctor, 8 * EPS, 8 * F32), `${name} multiplyPairs vs gl-matrix`);
    // into a caller's array
    const into = new Ctor(4 * n);
    assert.equal(qk.multiplyPairs(a, b, { order: 'xyzw', out: into }), into);
    assert.deepEqual(into, out);
  }
});

// ---- rotating vectors ----

test('rotate vectors: quatkit = vec3.transformQuat = Vector3.applyQuaternion (single, one q for all, one q each)', () => {
  const rng = createRng(102);
  for (let k = 0; k < N; ++k) {
    const u = rng.unitQuat(), v = [rng.range(-5, 5), rng.range(-5, 5), rng.range(-5, 5)];
    const r = qk.rotate(qk.fromXYZW(xyzw(u)), v);
    const g = vec3.transformQuat(new Float64Array(3), v, xyzw(u));
    assertArrayClose([r.x, r.y, r.z], g, 32 * EPS, 'vs gl-matrix');
    const t = new Vector3(...v).applyQuaternion(new Quaternion(...xyzw(u)));
    assertArrayClose([r.x, r.y, r.z], t.toArray(), 32 * EPS, 'vs three.js');
  }
  for (const [name, Ctor] of types) {
    const n = 300, q = randomQuats(rng, 1, Ctor), v = randomVectors(rng, n, Ctor);
    const out = qk.rotateVectors(qk.fromXYZW(q), v, { order: 'xyzw' });
    assert.ok(out instanceof Ctor && out.length === 3 * n, `${name}: result type and length`);
    const expected = new Ctor(3 * n);
    for (let i = 0; i < n; ++i) expected.set(vec3.transformQuat(new Ctor(3), v.subarray(3 * i, 3 * i + 3), q), 3 * i);
    assertArrayClose(out, expected, tolFor(Ctor, 64 * EPS, 64 * F32), `${name} rotateVectors vs gl-matrix`);

    const qs = randomQuats(rng, n, Ctor);
    const each = qk.rotateVectorsEach(qs, v, { order: 'xyzw' });
    const three = new Vector3();
    for (let i = 0; i < n; ++i) {
      three.fromArray(v, 3 * i).applyQuaternion(new Quaternion().fromArray(qs, 4 * i));
      assertArrayClose(each.subarray(3 * i, 3 * i + 3), three.toArray(), tolFor(Ctor, 64 * EPS, 64 * F32), `${name} rotateVectorsEach [${i}] vs three.js`);
    }
  }
});

// ---- slerp ----

test('slerp: shortest path like gl-matrix and three.js (including their t = 1 and near-equal behaviour)', () => {
  const rng = createRng(103);
  let flipped = 0;
  for (let k = 0; k < N; ++k) {
    const a = rng.unitQuat(), b = rng.unitQuat(), t = rng.float();
    const ga = xyzw(a), gb = xyzw(b);
    if (quat.dot(ga, gb) < 0) ++flipped;
    const s = qk.toArray(qk.slerp(a, b, t), 'xyzw');
    // their lerp fallbacks for nearly equal ends are accurate to ~θ³ only
    const tol = Math.abs(quat.dot(ga, gb)) < 0.9995 ? 1e-13 : 1e-6;
    assertArrayClose(s, quat.slerp(new Float64Array(4), ga, gb, t), tol, 'vs gl-matrix quat.slerp');
    assertArrayClose(s, new Quaternion(...ga).slerp(new Quaternion(...gb), t).toArray(), tol, 'vs three.js slerp');
    // t = 1: all three end at the end of the path taken, −b when a·b < 0
    const end = qk.toArray(qk.slerp(a, b, 1), 'xyzw');
    const sign = quat.dot(ga, gb) < 0 ? -1 : 1;
    assertArrayClose(end, gb.map((e) => sign * e), 4 * EPS, 'the end of the shortest path');
    assertArrayClose(end, quat.slerp(new Float64Array(4), ga, gb, 1), 4 * EPS, 'end vs gl-matrix');
    assertArrayClose(end, new Quaternion(...ga).slerp(new Quaternion(...gb), 1).toArray(), 4 * EPS, 'end vs three.js');
  }
  assert.ok(flipped > N / 4, `${flipped} of ${N} pairs needed the flip`);
  // nearly equal inputs: gl-matrix lerps without normalizing (error ~θ²), three.js and quatkit stay unit
  const a = { w: 1, x: 0, y: 0, z: 0 }, b = qk.fromAxisAngle([0, 0, 1], 1e-4);
  const s = qk.toArray(qk.slerp(a, b, 0.5), 'xyzw');
  assertArrayClose(s, qk.toArray(qk.fromAxisAngle([0, 0, 1], 0.5e-4), 'xyzw'), 4 * EPS, 'quatkit near-equal slerp is exact');
  assertArrayClose(s, quat.slerp(new Float64Array(4), xyzw(a), xyzw(b), 0.5), 1e-9, 'gl-matrix near-equal (lerp)');

  for (const [name, Ctor] of types) {
    const n = 200, qa = randomQuats(rng, n, Ctor), qb = randomQuats(rng, n, Ctor), t = 0.3;
    const out = qk.slerpPairs(qa, qb, t, { order: 'xyzw' });
    assert.ok(out instanceof Ctor && out.length === 4 * n, `${name}: result type and length`);
    for (let i = 0; i < n; ++i) {
      const ai = qa.subarray(4 * i, 4 * i + 4), bi = qb.subarray(4 * i, 4 * i + 4);
      const tol = Math.abs(quat.dot(ai, bi)) < 0.9995 ? tolFor(Ctor, 1e-13, 16 * F32) : 1e-6;
      assertArrayClose(out.subarray(4 * i, 4 * i + 4), quat.slerp(new Float64Array(4), ai, bi, t), tol, `${name} slerpPairs [${i}] vs gl-matrix`);
      const dst = [0, 0, 0, 0];
      Quaternion.slerpFlat(dst, 0, qa, 4 * i, qb, 4 * i, t);
      assertArrayClose(out.subarray(4 * i, 4 * i + 4), dst, tol, `${name} slerpPairs [${i}] vs three.js slerpFlat`);
    }
    // one t per pair
    const ts = new Ctor(n).map(() => rng.float());
    const each = qk.slerpPairs(qa, qb, ts, { order: 'xyzw' });
    for (let i = 0; i < n; ++i) {
      const dst = [0, 0, 0, 0];
      Quaternion.slerpFlat(dst, 0, qa, 4 * i, qb, 4 * i, ts[i]);
      const tol = Math.abs(quat.dot(qa.subarray(4 * i, 4 * i + 4), qb.subarray(4 * i, 4 * i + 4))) < 0.9995 ? tolFor(Ctor, 1e-13, 16 * F32) : 1e-6;
      assertArrayClose(each.subarray(4 * i, 4 * i + 4), dst, tol, `${name} slerpPairs (t per pair) [${i}] vs three.js`);
    }
  }
});

// ---- normalize ----

test('normalize: quatkit normalizeArray = gl-matrix quat.normalize = three.js normalize()', () => {
  const rng = createRng(104);
  for (const [name, Ctor] of types) {
    const n = 300, q = new Ctor(4 * n);
    for (let i = 0; i < n; ++i) q.set(xyzw(rng.quat()), 4 * i);
    const out = qk.normalizeArray(q, { order: 'xyzw' });
    assert.ok(out instanceof Ctor && out.length === 4 * n, `${name}: result type and length`);
    for (let i = 0; i < n; ++i) {
      const g = quat.normalize(new Float64Array(4), q.subarray(4 * i, 4 * i + 4));
      assertArrayClose(out.subarray(4 * i, 4 * i + 4), g, tolFor(Ctor, 4 * EPS, 4 * F32), `${name} [${i}] vs gl-matrix`);
      const t = new Quaternion().fromArray(q, 4 * i).normalize().toArray();
      assertArrayClose(out.subarray(4 * i, 4 * i + 4), t, tolFor(Ctor, 4 * EPS, 4 * F32), `${name} [${i}] vs three.js`);
      if (i < 20) assertArrayClose(qk.toArray(qk.normalize(qk.fromXYZW(q.subarray(4 * i, 4 * i + 4))), 'xyzw'), g, 4 * EPS, 'single normalize');
    }
  }
});

// ---- matrices, both column-major ----

test('matrices: toMat3Array/toMat4Array = mat3.fromQuat/mat4.fromQuat = Matrix4.makeRotationFromQuaternion (column-major)', () => {
  const rng = createRng(105);
  for (const [name, Ctor] of types) {
    const n = 200, q = randomQuats(rng, n, Ctor);
    const m3 = qk.toMat3Array(q, { order: 'xyzw' }), m4 = qk.toMat4Array(q, { order: 'xyzw' });
    assert.ok(m3 instanceof Ctor && m3.length === 9 * n && m4 instanceof Ctor && m4.length === 16 * n, `${name}: types and lengths`);
    const tol = tolFor(Ctor, 8 * EPS, 8 * F32);
    for (let i = 0; i < n; ++i) {
      const qi = q.subarray(4 * i, 4 * i + 4);
      assertArrayClose(m3.subarray(9 * i, 9 * i + 9), mat3.fromQuat(new Float64Array(9), qi), tol, `${name} mat3 [${i}] vs gl-matrix`);
      assertArrayClose(m4.subarray(16 * i, 16 * i + 16), mat4.fromQuat(new Float64Array(16), qi), tol, `${name} mat4 [${i}] vs gl-matrix`);
      const t = new Matrix4().makeRotationFromQuaternion(new Quaternion().fromArray(qi));
      assertArrayClose(m4.subarray(16 * i, 16 * i + 16), t.elements, tol, `${name} mat4 [${i}] vs three.js`);
    }
  }
  // single conversions, and back: quatkit fromMat3 agrees with gl-matrix quat.fromMat3 and three.js setFromRotationMatrix
  for (let k = 0; k < N; ++k) {
    const u = rng.unitQuat();
    const g3 = mat3.fromQuat(new Float64Array(9), xyzw(u));
    assertArrayClose(qk.toMat3(u), g3, 8 * EPS, 'toMat3 vs gl-matrix');
    assertArrayClose(qk.toMat4(u), mat4.fromQuat(new Float64Array(16), xyzw(u)), 8 * EPS, 'toMat4 vs gl-matrix');
    const back = qk.fromMat3(Array.from(g3));
    assertSameRotation(back, qk.fromXYZW(quat.fromMat3(new Float64Array(4), g3)), 16 * EPS, 'fromMat3 vs gl-matrix');
    const t = new Quaternion().setFromRotationMatrix(new Matrix4().makeRotationFromQuaternion(new Quaternion(...xyzw(u))));
    assertSameRotation(back, qk.fromXYZW(t.toArray()), 16 * EPS, 'fromMat3 vs three.js');
  }
});

// ---- axis–angle ----

test('axis–angle: fromAxisAngle = quat.setAxisAngle = setFromAxisAngle (unit axes; quatkit also normalizes others)', () => {
  const rng = createRng(106);
  for (let k = 0; k < N; ++k) {
    const u = rng.unitVec3(), axis = [u.x, u.y, u.z], angle = rng.range(-2 * Math.PI, 2 * Math.PI);
    const q = qk.toArray(qk.fromAxisAngle(axis, angle), 'xyzw');
    assertArrayClose(q, quat.setAxisAngle(new Float64Array(4), axis, angle), 4 * EPS, 'vs gl-matrix');
    assertArrayClose(q, new Quaternion().setFromAxisAngle(new Vector3(...axis), angle).toArray(), 4 * EPS, 'vs three.js');
    const k3 = rng.range(0.1, 10);
    assertArrayClose(qk.toArray(qk.fromAxisAngle(axis.map((e) => k3 * e), angle), 'xyzw'), q, 4 * EPS, 'a non-unit axis is normalized');
    // back: gl-matrix getAxisAngle gives θ ∈ [0, 2π]; quatkit θ ∈ [0, π] with the axis flipped to match
    const aa = qk.toAxisAngle(qk.fromXYZW(q));
    const gAxis = new Float64Array(3);
    let gAngle = quat.getAxisAngle(gAxis, q);
    if (gAngle > Math.PI) {
      gAngle = 2 * Math.PI - gAngle;
      gAxis.forEach((e, i) => (gAxis[i] = -e));
    }
    assertClose(aa.angle, gAngle, 1e-7, 'angle vs gl-matrix (acos-based there)');
    if (aa.angle > 1e-3) assertArrayClose([aa.axis.x, aa.axis.y, aa.axis.z], gAxis, 1e-7, 'axis vs gl-matrix');
  }
});

// ---- Euler angles ----

test('Euler: three.js Euler orders are intrinsic, = quatkit upper case, both directions; gl-matrix fromEuler (degrees) likewise', () => {
  const rng = createRng(107);
  const orders = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
  for (let k = 0; k < N; ++k) {
    const order = orders[k % 6];
    // quatkit: angle n about letter n of the sequence (the middle one inside ±π/2, for the way back)
    const angles = [rng.range(-Math.PI, Math.PI), rng.range(-1.5, 1.5), rng.range(-Math.PI, Math.PI)];
    // three.js Euler(x, y, z, order): the angle about each axis, whatever the order
    const byLetter = Object.fromEntries([...order].map((l, i) => [l, angles[i]]));
    const e = new Euler(byLetter.X, byLetter.Y, byLetter.Z, order);
    const t = new Quaternion().setFromEuler(e);
    const q = qk.fromEuler(angles, order);
    assertArrayClose(qk.toArray(q, 'xyzw'), t.toArray(), 8 * EPS, `${order} vs three.js setFromEuler`);
    const g = quat.fromEuler(new Float64Array(4), byLetter.X * 180 / Math.PI, byLetter.Y * 180 / Math.PI, byLetter.Z * 180 / Math.PI, order.toLowerCase());
    assertArrayClose(qk.toArray(q, 'xyzw'), g, 8 * EPS, `${order} vs gl-matrix fromEuler('${order.toLowerCase()}')`);
    // gl-matrix's degrees, passed as they are with { degrees: true }
    const degrees = angles.map((a) => (a * 180) / Math.PI);
    assertArrayClose(qk.toArray(qk.fromEuler(degrees, order, { degrees: true }), 'xyzw'), g, 8 * EPS, `${order} in degrees vs gl-matrix`);
    assertArrayClose(qk.toEuler(q, order, { degrees: true }).angles, degrees, 1e-10, `${order} toEuler in degrees`);
    // back: three.js setFromQuaternion(q, order) vs quatkit toEuler(q, order), when the middle angle is in range
    const back = qk.toEuler(q, order);
    const te = new Euler().setFromQuaternion(t, order);
    assertArrayClose(back.angles, [...order].map((l) => te[l.toLowerCase()]), 1e-10, `${order} toEuler vs three.js setFromQuaternion`);
    assertArrayClose(back.angles, angles, 1e-12, `${order} toEuler(fromEuler(angles))`);
    assertSameRotation(new Quaternion().setFromEuler(te), q, 1e-12, 'three.js round trip');
    assertSameRotation(qk.fromEuler(back.angles, order), q, 16 * EPS, 'quatkit round trip');
  }
});

test("README's table of other libraries' Euler calls: each row gives the library's rotation", () => {
  const rng = createRng(211);
  const deg = (r) => (r * 180) / Math.PI;
  // An elementary rotation about a fixed axis, written out (independent of quatkit's fromEuler).
  const about = (axis, a) => ({ w: Math.cos(a / 2), x: axis === 'x' ? Math.sin(a / 2) : 0, y: axis === 'y' ? Math.sin(a / 2) : 0, z: axis === 'z' ? Math.sin(a / 2) : 0 });
  const mul = (a, b) => ({
    w: a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
    x: a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
    y: a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
    z: a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
  });
  for (let k = 0; k < 200; ++k) {
    const [x, y, z] = [rng.range(-Math.PI, Math.PI), rng.range(-Math.PI, Math.PI), rng.range(-Math.PI, Math.PI)];
    // three.js: new Euler(x, y, z, 'ZYX') = fromEuler([z, y, x], 'ZYX')
    const three = new Quaternion().setFromEuler(new Euler(x, y, z, 'ZYX'));
    assertSameRotation(three, qk.fromEuler([z, y, x], 'ZYX'), 8 * EPS, 'three.js row');
    // gl-matrix: quat.fromEuler(out, x°, y°, z°, 'zyx') = fromEuler([z°, y°, x°], 'ZYX', { degrees: true })
    const gl = quat.fromEuler(new Float64Array(4), deg(x), deg(y), deg(z), 'zyx');
    assertSameRotation(qk.fromXYZW(gl), qk.fromEuler([deg(z), deg(y), deg(x)], 'ZYX', { degrees: true }), 8 * EPS, 'gl-matrix row');
    // Unity: Quaternion.Euler(x°, y°, z°) rotates z about z, then x about x, then y about y (fixed axes): q = qy qx qz
    const unity = mul(about('y', y), mul(about('x', x), about('z', z)));
    assertSameRotation(unity, qk.fromEuler([deg(z), deg(x), deg(y)], 'zxy', { degrees: true }), 8 * EPS, 'Unity row');
    // ROS setRPY(roll, pitch, yaw): roll about fixed x, then pitch about fixed y, then yaw about fixed z: q = qyaw qpitch qroll
    const ros = mul(about('z', z), mul(about('y', y), about('x', x)));
    assertSameRotation(ros, qk.fromEuler([x, y, z], 'xyz'), 8 * EPS, 'ROS row');
    assertSameRotation(ros, qk.fromEuler([z, y, x], 'ZYX'), 8 * EPS, 'ROS row, intrinsic form');
    // Blender: eul_to_quat (mode 'XYZ', angles by axis), transcribed term by term; its quat is [w, x, y, z]
    const [ci, cj, ch, si, sj, sh] = [Math.cos(x / 2), Math.cos(y / 2), Math.cos(z / 2), Math.sin(x / 2), Math.sin(y / 2), Math.sin(z / 2)];
    const blender = { w: cj * ci * ch + sj * si * sh, x: cj * si * ch - sj * ci * sh, y: cj * si * sh + sj * ci * ch, z: cj * ci * sh - sj * si * ch };
    assertSameRotation(blender, qk.fromEuler([x, y, z], 'xyz'), 8 * EPS, 'Blender row');
    // Blender's other modes: the same elementary rotations about fixed axes, in the mode's order ('ZXY': z, then x, then y)
    assertSameRotation(mul(about('y', y), mul(about('x', x), about('z', z))), qk.fromEuler([z, x, y], 'zxy'), 8 * EPS, "Blender row, mode 'ZXY'");
    // Unreal: FRotator(pitch°, yaw°, roll°).Quaternion(), transcribed term by term (left-handed; components X, Y, Z, W)
    const [pitch, yaw, roll] = [deg(y), deg(z), deg(x)];
    const half = Math.PI / 360;
    const [SP, CP, SY, CY, SR, CR] = [Math.sin(pitch * half), Math.cos(pitch * half), Math.sin(yaw * half), Math.cos(yaw * half), Math.sin(roll * half), Math.cos(roll * half)];
    const unreal = { x: CR * SP * SY - SR * CP * CY, y: -CR * SP * CY - SR * CP * SY, z: CR * CP * SY - SR * SP * CY, w: CR * CP * CY + SR * SP * SY };
    const ported = qk.fromEuler([yaw, -pitch, -roll], 'ZYX', { degrees: true });
    // the same four components (not only the same rotation): a port keeps Unreal's numbers
    assertQuatClose(ported, unreal, 8 * EPS, 'Unreal row');
    // and the trap the table warns of: the angles by axis in a sequence's order are another rotation
    if (Math.abs(x - z) > 0.1) assert.ok(qk.angularDistance(three, qk.fromEuler([x, y, z], 'ZYX')) > 1e-6, 'x and z swapped differ');
  }
});

// ---- geometry ----

test('fromTwoVectors = quat.rotationTo = setFromUnitVectors; angularDistance = angleTo', () => {
  const rng = createRng(108);
  for (let k = 0; k < N; ++k) {
    const a = rng.unitVec3(), b = rng.unitVec3();
    const A = [a.x, a.y, a.z], B = [b.x, b.y, b.z];
    const q = qk.fromTwoVectors(A, B);
    // both libraries build [a × b, 1 + a·b] and normalize: their error grows like ε / (1 + a·b) near antiparallel
    // vectors (quatkit's does not); gl-matrix returns the identity for a·b > 0.999999 and computes the
    // cross product in its Float32Array scratch vector (float accuracy, even for Float64Array arguments)
    const c = a.x * b.x + a.y * b.y + a.z * b.z;
    if (Math.abs(c) < 0.999999) {
      assertSameRotation(q, qk.fromXYZW(quat.rotationTo(new Float64Array(4), A, B)), 4 * F32 / (1 + c), 'vs gl-matrix rotationTo');
      assertSameRotation(q, qk.fromXYZW(new Quaternion().setFromUnitVectors(new Vector3(...A), new Vector3(...B)).toArray()), 16 * EPS / (1 + c), 'vs three.js setFromUnitVectors');
    }
    const p = rng.unitQuat(), r = rng.unitQuat();
    const d = qk.angularDistance(p, r);
    assertClose(d, new Quaternion(...xyzw(p)).angleTo(new Quaternion(...xyzw(r))), 1e-7, 'vs three.js angleTo (acos-based there)');
    assertClose(d, quat.getAngle(xyzw(p), xyzw(r)), 1e-7, 'vs gl-matrix getAngle');
  }
});

// ---- zero copy on heap arrays, gl-matrix style ----

test('gl-matrix data in a wasm heap array: batch calls in place on xyzw views, results readable by gl-matrix', () => {
  const rng = createRng(109);
  const n = 128;
  const qs = qk.allocF32(4 * n), vs = qk.allocF32(3 * n), out = qk.allocF32(3 * n);
  try {
    qs.array.set(randomQuats(rng, n, Float32Array));
    vs.array.set(randomVectors(rng, n, Float32Array));
    const r = qk.rotateVectorsEach(qs.array, vs.array, { order: 'xyzw', out: out.array });
    assert.equal(r, out.array, 'the result is the heap view passed as out');
    for (let i = 0; i < n; ++i) {
      const g = vec3.transformQuat(vec3.create(), vs.array.subarray(3 * i, 3 * i + 3), qs.array.subarray(4 * i, 4 * i + 4));
      assertArrayClose(out.array.subarray(3 * i, 3 * i + 3), g, 64 * F32, `[${i}]`);
    }
    // in place
    qk.normalizeArray(qs.array, { order: 'xyzw', out: qs.array });
    for (let i = 0; i < n; ++i) assertClose(quat.length(qs.array.subarray(4 * i, 4 * i + 4)), 1, 4 * F32, `unit [${i}]`);
  } finally {
    qs.dispose();
    vs.dispose();
    out.dispose();
  }
  assert.deepEqual(quatComponents(qk.identity()), [1, 0, 0, 0]);
});

test('three.js and gl-matrix objects as `out`, and back as inputs: Quaternion and Vector3 (whose length() is a method), gl-matrix vec3', () => {
  const rng = createRng(1111);
  for (let k = 0; k < N; ++k) {
    const a = rng.unitQuat(), b = rng.unitQuat(), v = [rng.range(-2, 2), rng.range(-2, 2), rng.range(-2, 2)];
    // into three.js objects: their setters run (onChange fires), and three's own math agrees
    const tq = new Quaternion();
    let changes = 0;
    tq._onChange(() => ++changes);
    assert.equal(qk.multiply(a, b, tq), tq);
    assert.ok(changes > 0, 'three.js saw the change');
    assert.deepEqual(quatComponents(tq), quatComponents(qk.multiply(a, b)));
    const three = new Quaternion(a.x, a.y, a.z, a.w).multiply(new Quaternion(b.x, b.y, b.z, b.w));
    assertArrayClose(tq.toArray(), three.toArray(), 8 * EPS, 'three.js agrees with the product written into its Quaternion');
    const tv = qk.rotate(a, v, new Vector3());
    assert.ok(tv instanceof Vector3);
    assertArrayClose([tv.x, tv.y, tv.z], new Vector3(...v).applyQuaternion(new Quaternion(a.x, a.y, a.z, a.w)).toArray(), 8 * EPS, 'rotate into a Vector3');
    // and three.js objects as inputs
    assert.deepEqual(qk.multiply(tq, new Quaternion(b.x, b.y, b.z, b.w)), qk.multiply(qk.multiply(a, b), b));
    assert.deepEqual(qk.rotate(tq, tv), qk.rotate(qk.multiply(a, b), qk.rotate(a, v)));
    // gl-matrix: a vec3 (Float32Array of 3) takes a vector result by index, rounded to float
    const gv = qk.rotate(a, v, vec3.create());
    const r = qk.rotate(a, v);
    assert.deepEqual(Array.from(gv), [r.x, r.y, r.z].map(Math.fround));
    assertArrayClose(Array.from(gv), Array.from(vec3.transformQuat(vec3.create(), v, quat.fromValues(a.x, a.y, a.z, a.w))), 4 * F32, 'gl-matrix agrees');
    assert.deepEqual(qk.rotate(a, gv), qk.rotate(a, Array.from(gv)), 'a gl-matrix vec3 as input');
    // a quaternion into a gl-matrix quat would need an order: refused by name, with the way to say it
    assert.throws(() => qk.multiply(a, b, quat.create()), (e) => e instanceof TypeError && /^multiply: `out`/.test(e.message) && /toArray/.test(e.message));
    quat.copy(quat.create(), qk.toArray(qk.multiply(a, b), 'xyzw'));
  }
});
