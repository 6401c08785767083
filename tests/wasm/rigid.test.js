// Rigid motion through the package's `quatkit/rigid` entry (wasm/js/rigid.js): poses, 4×4 and TRS,
// dual quaternions, screw motion, batches and skinning.  Checked against
// the mpmath fixture the C++ suite reads (tests/core/reference/
// rigid_reference.txt: expm / logm of the 4×4 matrices at 40 digits), against
// three.js's own Matrix4 / Quaternion / Vector3 (the real devDependency), and
// against closed forms written out here.  The last test checks that every
// rigid export was used.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createQuatkit } from 'quatkit';
import { createRigid, QuatkitError } from 'quatkit/rigid';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { rigidExports } from './support/rigid_exports.js';
import { createRng } from './support/rng.js';

let api;
let qk;
const used = new Set();
before(async () => {
  // quatkit/rigid's functions and heap arrays, beside the main entry's the checks use (fromMat4, slerp, …).
  api = { ...(await createQuatkit()), ...(await createRigid()) };
  qk = new Proxy(api, {
    get(target, key) {
      used.add(key);
      return target[key];
    },
  });
});

const { cos, sin, sqrt, PI, abs, max } = Math;
const Q = (w, x, y, z) => ({ w, x, y, z });
const pose = (rotation, translation) => ({ rotation, translation });
const rz = (a) => Q(cos(a / 2), 0, 0, sin(a / 2));
const rx = (a) => Q(cos(a / 2), sin(a / 2), 0, 0);
const near = (a, b, tol, what) => assert.ok(abs(a - b) <= tol, `${what}: ${a} vs ${b} (tol ${tol})`);
const nearVec = (a, b, tol, what) => ['x', 'y', 'z'].forEach((c) => near(a[c], b[c], tol, `${what}.${c}`));
/** The same rigid motion: q ≡ −q. */
function samePose(a, b, tol, what) {
  const s = a.rotation.w * b.rotation.w + a.rotation.x * b.rotation.x + a.rotation.y * b.rotation.y + a.rotation.z * b.rotation.z < 0 ? -1 : 1;
  for (const c of ['w', 'x', 'y', 'z']) near(a.rotation[c], s * b.rotation[c], tol, `${what}.rotation.${c}`);
  nearVec(a.translation, b.translation, tol, `${what}.translation`);
}
/** R(q) x written out (independent of the core), for unit q. */
function rotateByHand(q, v) {
  const { w, x, y, z } = q;
  return {
    x: (1 - 2 * (y * y + z * z)) * v.x + 2 * (x * y - w * z) * v.y + 2 * (x * z + w * y) * v.z,
    y: 2 * (x * y + w * z) * v.x + (1 - 2 * (x * x + z * z)) * v.y + 2 * (y * z - w * x) * v.z,
    z: 2 * (x * z - w * y) * v.x + 2 * (y * z + w * x) * v.y + (1 - 2 * (x * x + y * y)) * v.z,
  };
}
const randomPose = (rng) => pose(rng.unitQuat(), rng.vec3(3));

// ---- the mpmath fixture ----
const fixture = readFileSync(new URL('../core/reference/rigid_reference.txt', import.meta.url), 'utf8')
  .split('\n')
  .filter((l) => l !== '' && !l.startsWith('#'))
  .map((l) => {
    const [kind, ...rest] = l.split(' ');
    return { kind, groups: rest.join(' ').split(' | ').map((g) => g.split(' ').map(Number)) };
  });
const fixturePose = (g, at = 0) => pose(Q(g[at], g[at + 1], g[at + 2], g[at + 3]), { x: g[at + 4], y: g[at + 5], z: g[at + 6] });
/** max difference of a pose's [R t] from a row-major R and t (t relative to max(1, |t|)). */
function matrixDiff(p, r, t) {
  const m = api.poseToMat4(p);
  let e = 0;
  for (let i = 0; i < 3; ++i) for (let j = 0; j < 3; ++j) e = max(e, abs(m[4 * j + i] - r[3 * i + j]));
  for (let i = 0; i < 3; ++i) e = max(e, abs(m[12 + i] - t[i]) / max(1, abs(t[i])));
  return e;
}

test('exponential coordinates and screw parameters match mpmath logm of the 4x4 (scipy order [r, v])', () => {
  let worst = 0, count = 0;
  for (const { kind, groups } of fixture) {
    if (kind !== 'log') continue;
    ++count;
    const p = fixturePose(groups[0]);
    const xi = qk.toExpCoords(p);
    xi.forEach((c, k) => (worst = max(worst, abs(c - groups[1][k]) / max(1, abs(groups[1][k])))));
    const s = qk.toScrew(p);
    const [lx, ly, lz, mx, my, mz, angle, d] = groups[2];
    const scale = max(1, sqrt(mx * mx + my * my + mz * mz));
    worst = max(worst, abs(s.direction.x - lx), abs(s.direction.y - ly), abs(s.direction.z - lz), abs(s.angle - angle), abs(s.displacement - d));
    worst = max(worst, abs(s.moment.x - mx) / scale, abs(s.moment.y - my) / scale, abs(s.moment.z - mz) / scale);
    samePose(qk.fromScrew(s), p, 1e-12, 'fromScrew(toScrew(p))');
  }
  assert.ok(count > 100);
  assert.ok(worst <= 1e-12, `worst ${worst}`);
});

test('fromExpCoords matches mpmath expm; sclerp matches T0 expm(t logm(T0^-1 T1))', () => {
  let worstExp = 0, worstSclerp = 0;
  for (const { kind, groups } of fixture) {
    if (kind === 'exp') worstExp = max(worstExp, matrixDiff(qk.fromExpCoords(groups[0]), groups[1], groups[2]));
    if (kind === 'sclerp') worstSclerp = max(worstSclerp, matrixDiff(qk.sclerp(fixturePose(groups[0]), fixturePose(groups[1]), groups[2][0]), groups[3], groups[4]));
  }
  assert.ok(worstExp <= 1e-12, `fromExpCoords worst ${worstExp}`);
  assert.ok(worstSclerp <= 1e-12, `sclerp worst ${worstSclerp}`);
});

test('poses: x -> R x + t, composePoses(a, b) applies b first, inverse, directions, text', () => {
  const rng = createRng(1301);
  for (let i = 0; i < 200; ++i) {
    const a = randomPose(rng), b = randomPose(rng), v = rng.vec3(5);
    const expected = rotateByHand(a.rotation, v);
    nearVec(qk.transformPoint(a, v), { x: expected.x + a.translation.x, y: expected.y + a.translation.y, z: expected.z + a.translation.z }, 1e-14, 'transformPoint');
    nearVec(qk.transformDirection(a, [v.x, v.y, v.z]), expected, 1e-14, 'transformDirection');
    nearVec(qk.transformPoint(qk.composePoses(a, b), v), qk.transformPoint(a, qk.transformPoint(b, v)), 1e-13, 'compose');
    samePose(qk.composePoses(a, qk.invertPose(a)), qk.identityPose(), 1e-14, 'a a^-1');
    assert.deepEqual(qk.parsePose(qk.formatPose(a)), a);
  }
  assert.equal(qk.formatPose(pose(Q(1, 0, 0, 0), [1, 0.5, -2])), '{q: [1, (0, 0, 0)], t: (1, 0.5, -2)}');
  const p = randomPose(rng);
  assert.ok(qk.posesApproxEqual(p, pose(Q(-p.rotation.w, -p.rotation.x, -p.rotation.y, -p.rotation.z), p.translation), 0));
  assert.ok(!qk.posesApproxEqual(p, pose(p.rotation, { ...p.translation, x: p.translation.x + 1e-3 }), 1e-4));
  samePose(qk.makePose(Q(0, 0, 0, 2), [1, 2, 3]), pose(Q(0, 0, 0, 1), { x: 1, y: 2, z: 3 }), 0, 'makePose normalizes');
  assert.throws(() => qk.makePose(Q(0, 0, 0, 0), [1, 2, 3]), (e) => e instanceof QuatkitError && e.code === 'zero_norm' && /^makePose: /.test(e.message));
  assert.throws(() => qk.parsePose('{q: [1, (0, 0, 0)], t: (1, 2)}'), (e) => e instanceof QuatkitError && e.code === 'parse_error' && e.position === 28);
  assert.throws(() => qk.composePoses({ rotation: Q(1, 0, 0, 0) }, p), (e) => e instanceof TypeError && /^composePoses: `a.translation`/.test(e.message));
  assert.throws(() => qk.transformPoint([1, 0, 0, 0], [1, 2, 3]), (e) => e instanceof TypeError && /^transformPoint: `p` must be a pose/.test(e.message));
});

test('three.js Matrix4 interop: compose / decompose, elements column-major, applyMatrix4', () => {
  const rng = createRng(1601);
  for (let i = 0; i < 100; ++i) {
    const q = rng.unitQuat(), t = rng.vec3(5), s = { x: rng.range(0.2, 3), y: rng.range(0.2, 3), z: rng.range(0.2, 3) };
    const three = new Matrix4().compose(new Vector3(t.x, t.y, t.z), new Quaternion(q.x, q.y, q.z, q.w), new Vector3(s.x, s.y, s.z));
    const ours = qk.composeTrs({ translation: t, rotation: q, scale: [s.x, s.y, s.z] });
    ours.forEach((c, k) => near(c, three.elements[k], 1e-14, `composeTrs[${k}]`));
    // A Matrix4 is read through its elements, and written as a target.
    const d = qk.decomposeTrs(three);
    nearVec(d.scale, s, 1e-13, 'decomposeTrs scale');
    samePose(pose(d.rotation, d.translation), pose(q, t), 1e-13, 'decomposeTrs');
    const target = new Matrix4();
    assert.equal(qk.poseToMat4(pose(q, t), target), target);
    const position = new Vector3(), rotation = new Quaternion(), scale = new Vector3();
    target.decompose(position, rotation, scale);
    samePose(pose(Q(rotation.w, rotation.x, rotation.y, rotation.z), position), pose(q, t), 1e-14, 'three decompose of poseToMat4');
    const v = rng.vec3(5);
    nearVec(new Vector3(v.x, v.y, v.z).applyMatrix4(target), qk.transformPoint(pose(q, t), v), 1e-13, 'applyMatrix4');
    samePose(qk.poseFromMat4(target), pose(q, t), 1e-14, 'poseFromMat4(Matrix4)');
  }
  // A reflection: three.js negates sx, as decomposeTrs does.
  const mirrored = new Matrix4().makeScale(1, -2, 3);
  const d = qk.decomposeTrs(mirrored);
  const ts = new Vector3();
  mirrored.decompose(new Vector3(), new Quaternion(), ts);
  nearVec(d.scale, ts, 1e-15, 'reflection folded into x');
  assert.throws(() => qk.decomposeTrs(new Matrix4().makeShear(0.5, 0, 0, 0, 0, 0)), (e) => e.code === 'not_a_rotation' && /^decomposeTrs: .*sheared/.test(e.message));
  assert.throws(() => qk.poseFromMat4(new Matrix4().makePerspective(-1, 1, 1, -1, 1, 10)), (e) => e.code === 'invalid_argument' && /projective/.test(e.message));
  assert.throws(() => qk.fromMat4WithoutTranslation(new Matrix4().makeTranslation(1, 2, 3)), (e) => e.code === 'invalid_argument' && /has a translation.*pose_from_mat4/.test(e.message));
  assert.deepEqual(qk.fromMat4WithoutTranslation(new Matrix4().makeRotationZ(PI / 2)), api.fromMat4(new Matrix4().makeRotationZ(PI / 2).elements));
  assert.throws(() => qk.poseToMat4(qk.identityPose(), [1, 2]), (e) => e instanceof TypeError && /^poseToMat4: `target`/.test(e.message));
});

test('dual quaternions: q + e t q / 2, products compose, conjugates, norm, exp / log / pow, flat orders', () => {
  const rng = createRng(1401);
  for (let i = 0; i < 100; ++i) {
    const a = randomPose(rng), b = randomPose(rng);
    const da = qk.dualQuatFromPose(a), db = qk.dualQuatFromPose(b);
    samePose(qk.dualQuatToPose(da), a, 1e-14, 'round trip');
    samePose(qk.dualQuatToPose(qk.multiplyDualQuats(da, db)), qk.composePoses(a, b), 1e-14, 'product');
    samePose(qk.dualQuatToPose(qk.dualQuatConjugate(da)), qk.invertPose(a), 1e-14, 'quaternion conjugate = inverse');
    samePose(qk.dualQuatToPose(qk.invertDualQuat(da)), qk.invertPose(a), 1e-14, 'invert');
    const n = qk.dualQuatNorm(da);
    near(n.real, 1, 1e-15, 'norm.real');
    near(n.dual, 0, 1e-15, 'norm.dual');
    samePose(qk.dualQuatToPose(qk.dualQuatExp(qk.dualQuatLog(da))), a, 1e-14, 'exp(log)');
    const half = qk.dualQuatPow(da, 0.5);
    samePose(qk.dualQuatToPose(qk.multiplyDualQuats(half, half)), a, 1e-14, 'pow(½)²');
    samePose(qk.dualQuatToPose(half), qk.sclerp(qk.identityPose(), a, 0.5), 1e-14, 'pow = sclerp from identity');
    // The combined conjugate's sandwich moves a point: σ (1 + ε x) σ̄.
    const v = rng.vec3(2);
    const moved = qk.multiplyDualQuats(qk.multiplyDualQuats(da, { real: Q(1, 0, 0, 0), dual: Q(0, v.x, v.y, v.z) }), qk.dualQuatConjugate(da, 'combined'));
    nearVec(moved.dual, qk.transformPoint(a, v), 1e-13, 'sandwich');
    const dd = qk.dualQuatConjugate(da, 'dual');
    assert.deepEqual(dd.real, da.real);
    assert.equal(dd.dual.w, -da.dual.w);
    const scaled = { real: Q(3 * da.real.w, 3 * da.real.x, 3 * da.real.y, 3 * da.real.z), dual: Q(3 * da.dual.w + 0.1, 3 * da.dual.x, 3 * da.dual.y, 3 * da.dual.z) };
    const u = qk.normalizeDualQuat(scaled);
    near(qk.dualQuatNorm(u).real, 1, 1e-15, 'normalized real');
    near(qk.dualQuatNorm(u).dual, 0, 1e-15, 'normalized dual');
  }
  // gl-matrix quat2.fromRotationTranslation(out, [0, 0, 0, 1], [2, 4, 6]) is [0, 0, 0, 1, 1, 2, 3, 0];
  // scipy's from_dual_quat docs example, real then dual, scalar last.
  const t = qk.dualQuatFromPose(pose(Q(1, 0, 0, 0), [2, 4, 6]));
  assert.deepEqual(qk.dualQuatToXYZW(t), [0, 0, 0, 1, 1, 2, 3, 0]);
  assert.deepEqual(qk.dualQuatToWXYZ(t), [1, 0, 0, 0, 0, 1, 2, 3]);
  assert.deepEqual(qk.dualQuatFromWXYZ(qk.dualQuatToWXYZ(t)), qk.dualQuatFromXYZW([0, 0, 0, 1, 1, 2, 3, 0]));
  const scipy = qk.dualQuatToPose(qk.dualQuatFromXYZW([0.0617101, -0.06483886, 0.31432811, 0.94508498, 0.04985168, -0.26119618, 0.1691491, -0.07743254]));
  const m = qk.poseToMat4(scipy);
  [0.79398752, -0.60213598, -0.08376202, 0.24605262].forEach((c, j) => near(m[4 * j], c, 2e-7, `scipy row 0 [${j}]`));
  assert.throws(() => qk.dualQuatToPose({ real: Q(0, 0, 0, 0), dual: Q(1, 0, 0, 0) }), (e) => e.code === 'zero_norm' && /^dualQuatToPose: /.test(e.message));
  assert.throws(() => qk.dualQuatLog({ real: Q(0, 0, 0, 0), dual: Q(0, 0, 0, 0) }), (e) => e.code === 'zero_norm');
  assert.throws(() => qk.dualQuatConjugate(t, 'both'), (e) => e instanceof RangeError && /`which`/.test(e.message));
  assert.throws(() => qk.dualQuatFromXYZW([1, 2, 3]), (e) => e instanceof RangeError && /^dualQuatFromXYZW: `a` must have 8/.test(e.message));
  assert.throws(() => qk.multiplyDualQuats([0, 0, 0, 1, 0, 0, 0, 0], t), (e) => e instanceof TypeError && /dualQuatFromXYZW/.test(e.message));
});

test('sclerp: slerp for pure rotations, lerp for pure translations; screw of a rotation about a displaced axis', () => {
  const rng = createRng(1502);
  for (let i = 0; i < 100; ++i) {
    const qa = rng.unitQuat(), qb = rng.unitQuat(), t = rng.range(-0.5, 1.5);
    const r = qk.sclerp(pose(qa, [0, 0, 0]), pose(qb, [0, 0, 0]), t);
    samePose(r, pose(api.slerp(qa, qb, t), { x: 0, y: 0, z: 0 }), 1e-14, 'pure rotation');
    const ta = rng.vec3(5), tb = rng.vec3(5);
    const l = qk.sclerp(pose(Q(1, 0, 0, 0), ta), pose(Q(1, 0, 0, 0), tb), t);
    nearVec(l.translation, { x: (1 - t) * ta.x + t * tb.x, y: (1 - t) * ta.y + t * tb.y, z: (1 - t) * ta.z + t * tb.z }, 1e-13, 'pure translation');
  }
  // A quarter turn about the line x = 1 along z, sliding 2: p = (1, 0, 0), t = p − R p + (0, 0, 2).
  const s = qk.toScrew(pose(rz(PI / 2), [1, -1, 2]));
  nearVec(s.direction, { x: 0, y: 0, z: 1 }, 1e-15, 'direction');
  nearVec(s.moment, { x: 0, y: -1, z: 0 }, 1e-15, 'moment = p × l');
  near(s.angle, PI / 2, 1e-15, 'angle');
  near(s.displacement, 2, 1e-15, 'displacement');
  near(s.pitch, 4 / PI, 1e-15, 'pitch');
  assert.equal(qk.toScrew(pose(Q(1, 0, 0, 0), [0, 3, 4])).pitch, null); // infinite: the package returns no non-finite number
  samePose(qk.fromExpCoords(qk.toExpCoords(pose(rx(1), [1, 2, 3]))), pose(rx(1), { x: 1, y: 2, z: 3 }), 1e-14, 'exp coords round trip');
  assert.throws(() => qk.sclerp(qk.identityPose(), qk.identityPose(), NaN), (e) => e instanceof RangeError && /^sclerp: `t`/.test(e.message));
  assert.throws(() => qk.fromScrew({ direction: [0, 0, 0], moment: [0, 0, 0], angle: 1, displacement: 0 }), (e) => e.code === 'zero_norm' && /^fromScrew: /.test(e.message));
  assert.throws(() => qk.fromExpCoords([1, 2, 3]), (e) => e instanceof RangeError && /^fromExpCoords: `xi`/.test(e.message));
  assert.throws(() => qk.toExpCoords(pose(Q(0, 0, 0, 0), [0, 0, 0])), (e) => e.code === 'zero_norm' && /^toExpCoords: /.test(e.message));
});

test('blendDualQuats: influences that agree give that motion; sign of each influence does not matter', () => {
  const rng = createRng(1701);
  const p = randomPose(rng), d = qk.dualQuatFromPose(p);
  const neg = { real: Q(-d.real.w, -d.real.x, -d.real.y, -d.real.z), dual: Q(-d.dual.w, -d.dual.x, -d.dual.y, -d.dual.z) };
  samePose(qk.dualQuatToPose(qk.blendDualQuats([d, neg, d], [0.2, 0.5, 0.3])), p, 1e-14, 'agreeing influences');
  assert.throws(() => qk.blendDualQuats([d, d], [0, 0]), (e) => e.code === 'zero_norm' && /^blendDualQuats: .*sum to zero/.test(e.message));
  assert.throws(() => qk.blendDualQuats([], []), (e) => e.code === 'empty_input');
  assert.throws(() => qk.blendDualQuats([d], [1, 2]), (e) => e instanceof RangeError && /`weights`/.test(e.message));
});

test('batches: transformPoints, transformPointsEach, composePosePairs (f32 and f64, both orders, HeapArrays)', () => {
  const rng = createRng(1801);
  const n = 50;
  const p = randomPose(rng);
  for (const Kind of [Float32Array, Float64Array]) {
    const tol = Kind === Float32Array ? 1e-5 : 1e-13;
    const points = Kind.from({ length: 3 * n }, () => rng.range(-3, 3));
    const out = qk.transformPoints(p, points);
    for (let i = 0; i < n; ++i) {
      const v = { x: points[3 * i], y: points[3 * i + 1], z: points[3 * i + 2] };
      const e = qk.transformPoint(p, v);
      nearVec({ x: out[3 * i], y: out[3 * i + 1], z: out[3 * i + 2] }, e, tol * 10, `transformPoints[${i}]`);
    }
    for (const order of ['wxyz', 'xyzw']) {
      const poses = [], others = [];
      const flat = (list) => Kind.from(list.flatMap(({ rotation: q, translation: t }) => [...(order === 'wxyz' ? [q.w, q.x, q.y, q.z] : [q.x, q.y, q.z, q.w]), t.x, t.y, t.z]));
      for (let i = 0; i < n; ++i) {
        poses.push(randomPose(rng));
        others.push(randomPose(rng));
      }
      const each = qk.transformPointsEach(flat(poses), points, { order });
      const pairs = qk.composePosePairs(flat(poses), flat(others), { order });
      const expected = flat(poses.map((a, i) => qk.composePoses(a, others[i])));
      for (let i = 0; i < n; ++i) {
        const e = qk.transformPoint(poses[i], { x: points[3 * i], y: points[3 * i + 1], z: points[3 * i + 2] });
        nearVec({ x: each[3 * i], y: each[3 * i + 1], z: each[3 * i + 2] }, e, tol * 10, `transformPointsEach[${i}]`);
      }
      pairs.forEach((c, k) => near(c, expected[k], tol * 10, `composePosePairs[${k}] ${order}`));
    }
    // A HeapArray works in place.
    const heap = Kind === Float32Array ? qk.allocF32(3 * n) : qk.allocF64(3 * n);
    heap.array.set(points);
    assert.equal(qk.transformPoints(p, heap, { out: heap }), heap);
    assert.deepEqual(Array.from(heap.array), Array.from(out));
    heap.dispose();
  }
  assert.throws(() => qk.transformPointsEach(new Float64Array(7), new Float64Array(6)), (e) => e instanceof RangeError && /^transformPointsEach: `points` must hold 1 elements/.test(e.message));
  assert.throws(() => qk.composePosePairs(new Float64Array(7), new Float32Array(7)), (e) => e instanceof TypeError && /^composePosePairs: `b`/.test(e.message));
});

test('transformPoints: the SIMD build (wasm SIMD kernels, float and double) equals the scalar build (the core loop) bit for bit, NaN and in place included', async () => {
  const builds = [await createRigid({ simd: true }), await createRigid({ simd: false })];
  const rng = createRng(1802);
  for (const Kind of [Float32Array, Float64Array]) {
    for (const n of [1, 2, 7, 1000]) {
      const p = randomPose(rng);
      const points = Kind.from({ length: 3 * n }, () => rng.range(-1e3, 1e3));
      if (n === 7) points.set([NaN, Infinity, -0], 9);  // point 3: propagated, and no other point touched
      const [simd, scalar] = builds.map((b) => b.transformPoints(p, points));
      assert.deepEqual(Array.from(simd), Array.from(scalar), `${Kind.name} n = ${n}`);
      if (n === 7) {
        assert.ok(Number.isNaN(simd[9]), 'NaN propagates');
        for (const k of [6, 7, 8, 12, 13, 14]) assert.ok(Number.isFinite(simd[k]), `the neighbours stay finite (${k})`);
      }
      // In place in each build: the same numbers.
      for (const [b, expected] of [[builds[0], simd], [builds[1], scalar]]) {
        const heap = Kind === Float32Array ? b.allocF32(3 * n) : b.allocF64(3 * n);
        heap.array.set(points);
        b.transformPoints(p, heap, { out: heap });
        assert.deepEqual(Array.from(heap.array), Array.from(expected), `${Kind.name} n = ${n} in place (${b.build})`);
        heap.dispose();
      }
    }
  }
});

test('skinning: DQ keeps a half-twisted joint round where LBS collapses it; glTF JOINTS_0 / WEIGHTS_0 layout', () => {
  for (const Kind of [Float32Array, Float64Array]) {
    const tol = Kind === Float32Array ? 1e-6 : 1e-14;
    // Bones as poses [x, y, z, w, tx, ty, tz] (three.js / glTF order): identity and a half turn about x.
    const bones = Kind.of(0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0);
    const matrices = Kind.from([...api.poseToMat4(qk.identityPose()), ...api.poseToMat4(pose(rx(PI), [0, 0, 0]))]);
    const positions = Kind.of(0.5, 1, 0, 0.5, 0, 1);
    const weights = Kind.of(0.5, 0.5, 0, 0, 0.5, 0.5, 0, 0);
    for (const Joints of [Uint8Array, Uint16Array]) {
      const joints = Joints.of(0, 1, 0, 0, 0, 1, 0, 0);
      const dq = qk.skinDualQuat(positions, joints, weights, bones, { order: 'xyzw' });
      const lbs = qk.skinLinear(positions, joints, weights, matrices);
      for (let v = 0; v < 2; ++v) {
        near(Math.hypot(dq[3 * v + 1], dq[3 * v + 2]), 1, tol, `DQ radius ${v}`);
        near(Math.hypot(lbs[3 * v + 1], lbs[3 * v + 2]), 0, tol, `LBS radius ${v}`);
      }
    }
    // Every influence on one bone: both kernels give that bone's rigid transform.
    const rng = createRng(1704);
    const p = randomPose(rng);
    const one = Kind.of(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z, p.translation.x, p.translation.y, p.translation.z);
    const moved = qk.skinDualQuat(Kind.of(1, 2, 3), Uint16Array.of(0, 0, 0, 0), Kind.of(0.25, 0.25, 0.5, 0), one);
    const linear = qk.skinLinear(Kind.of(1, 2, 3), Uint16Array.of(0, 0, 0, 0), Kind.of(0.25, 0.25, 0.5, 0), Kind.from(api.poseToMat4(p)));
    const e = qk.transformPoint(p, [1, 2, 3]);
    nearVec({ x: moved[0], y: moved[1], z: moved[2] }, e, tol * 10, 'DQ of one bone');
    nearVec({ x: linear[0], y: linear[1], z: linear[2] }, e, tol * 10, 'LBS of one bone');
    // Errors name the vertex; a plain `options.out` is not written on error.
    const out = new Kind(6).fill(7);
    assert.throws(
      () => qk.skinDualQuat(positions, Uint8Array.of(0, 1, 0, 0, 0, 9, 0, 0), weights, bones, { out }),
      (err) => err instanceof QuatkitError && err.code === 'invalid_argument' && err.position === 1 && /^skinDualQuat: .*joint index/.test(err.message),
    );
    assert.deepEqual(Array.from(out), [7, 7, 7, 7, 7, 7]);
    assert.throws(() => qk.skinLinear(positions, Uint8Array.of(0, 1, 0, 0, 0, 1, 0, 0), Kind.of(1, 0, 0, 0, 0, 0, 0, 0), matrices), (err) => err.code === 'zero_norm' && err.position === 1);
    assert.throws(() => qk.skinDualQuat(positions, new Int16Array(8), weights, bones), (err) => err instanceof TypeError && /^skinDualQuat: `joints`/.test(err.message));
    assert.throws(() => qk.skinDualQuat(positions, new Uint8Array(4), weights, bones), (err) => err instanceof RangeError && /^skinDualQuat: `joints` must hold 4 indices per vertex/.test(err.message));
  }
});

test('every rigid export was used by this file, and the list names every one', () => {
  const unused = rigidExports.filter((k) => !used.has(k));
  assert.deepEqual(unused, [], `rigid exports not exercised: ${unused.join(', ')}`);
  for (const k of rigidExports) assert.equal(typeof api[k], 'function', k);
});
